# Type stubs of the compiled module (crates/py/src). The public functions, with their
# documentation, are those of roadchaos/__init__.py; the options are keyword arguments,
# checked by name in Rust (an unknown one is a TypeError).
from typing import Any, Optional, Sequence, Tuple

import numpy as np
import numpy.typing as npt

__version__: str

__all__ = [
    "rqa",
    "cross_rqa",
    "joint_rqa",
    "windowed_rqa",
    "rqa_thresholds",
    "fan_rqa",
    "adaptive_rqa",
    "recurrence_rates",
    "epsilon_for_recurrence_rate",
    "recurrence_matrix",
    "surrogate_test",
    "simulate_py",
    "sweep",
    "basin",
    "attractor_basin",
    "fractions_along",
    "melnikov_critical",
    "continuation",
    "bifurcation_diagram",
    "ride",
    "escape_map",
    "embedding",
    "recurrence_network",
    "invariants",
    "rqa_part",
    "merge_rqa_parts",
    "sampled_basin",
    "bifurcation_curve",
    "__version__",
]

def rqa(x: npt.ArrayLike, **options: Any) -> dict[str, Any]: ...
def cross_rqa(x: npt.ArrayLike, y: npt.ArrayLike, **options: Any) -> dict[str, Any]: ...
def joint_rqa(x: npt.ArrayLike, y: npt.ArrayLike, **options: Any) -> dict[str, Any]: ...
def windowed_rqa(
    x: npt.ArrayLike, window: int, step: int, **options: Any
) -> dict[str, np.ndarray]: ...
def rqa_thresholds(x: npt.ArrayLike, **options: Any) -> dict[str, np.ndarray]: ...
def fan_rqa(x: npt.ArrayLike, **options: Any) -> dict[str, Any]: ...
def adaptive_rqa(x: npt.ArrayLike, **options: Any) -> dict[str, Any]: ...
def recurrence_rates(
    x: npt.ArrayLike, eps: Sequence[float], **options: Any
) -> npt.NDArray[np.float64]: ...
def epsilon_for_recurrence_rate(x: npt.ArrayLike, rr: float, **options: Any) -> float: ...
def recurrence_matrix(
    x: npt.ArrayLike, y: Optional[npt.ArrayLike] = None, **options: Any
) -> Tuple[np.ndarray, float]: ...
def surrogate_test(x: npt.ArrayLike, n: int, **options: Any) -> dict[str, Any]: ...
def simulate_py(omega: float, a: float, **options: Any) -> dict[str, Any]: ...
def sweep(
    omegas: Sequence[float], amplitudes: Sequence[float], **options: Any
) -> dict[str, Any]: ...
def basin(
    omega: float, a: float, q0: Sequence[float], p0: Sequence[float], **options: Any
) -> dict[str, Any]: ...
def attractor_basin(
    omega: float, a: float, q0: Sequence[float], p0: Sequence[float], **options: Any
) -> dict[str, Any]: ...
def fractions_along(
    omegas: Sequence[float],
    amplitudes: Sequence[float],
    q0: Sequence[float],
    p0: Sequence[float],
    **options: Any,
) -> dict[str, Any]: ...
def melnikov_critical(omega: Sequence[float], **options: Any) -> npt.NDArray[np.float64]: ...
def continuation(start: float, end: float, **options: Any) -> dict[str, Any]: ...
def bifurcation_diagram(values: Sequence[float], **options: Any) -> dict[str, Any]: ...
def ride(**options: Any) -> dict[str, Any]: ...
def escape_map(speeds: Sequence[float], **options: Any) -> dict[str, Any]: ...
def embedding(x: Sequence[float], **options: Any) -> dict[str, Any]: ...
def recurrence_network(x: npt.ArrayLike, **options: Any) -> dict[str, Any]: ...
def invariants(x: npt.ArrayLike, **options: Any) -> dict[str, Any]: ...
def rqa_part(
    x: npt.ArrayLike, part: int, parts: int, y: Optional[npt.ArrayLike] = None, **options: Any
) -> bytes: ...
def merge_rqa_parts(parts: Sequence[bytes]) -> dict[str, Any]: ...
def sampled_basin(
    omega: float,
    a: float,
    q_range: Tuple[float, float],
    p_range: Tuple[float, float],
    samples: int,
    **options: Any,
) -> dict[str, Any]: ...
def bifurcation_curve(
    kind: str, start: float, end: float, omega_range: Tuple[float, float], **options: Any
) -> dict[str, Any]: ...

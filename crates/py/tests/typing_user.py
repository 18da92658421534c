"""A user's script, type-checked by `mypy --strict` in CI against the package's annotations and
stubs (and run, so that it is also right at run time)."""
from typing import Any, Dict, Tuple

import numpy as np
import numpy.typing as npt

import roadchaos as rc

x = np.sin(0.3 * np.arange(1000))
m: Dict[str, Any] = rc.rqa(x, dim=2, delay=3, rr=0.05)
c: Dict[str, Any] = rc.cross_rqa(x, np.cos(0.3 * np.arange(1000)), dim=2, delay=3, eps=0.1)
rates: npt.NDArray[np.float64] = rc.recurrence_rates(x, [0.1, 0.2], dim=2, delay=3)
eps: float = rc.epsilon_for_recurrence_rate(x, 0.05, dim=2, delay=3)
matrix: Tuple[npt.NDArray[Any], float] = rc.recurrence_matrix(x[:100], dim=2, delay=3, eps=0.1)
critical = rc.melnikov.critical(1.5)
version: str = rc.__version__
print(m["DET"], c["RR"], rates.sum(), eps, matrix[1], critical, version)

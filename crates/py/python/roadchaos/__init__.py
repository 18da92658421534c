"""roadchaos: recurrence quantification analysis and the escape experiments of Borowiec & Litak.

The RQA engine is exact in each tool's conventions (``profile=``: ``"paper"``, ``"accrqa"``,
``"pyunicorn"``, ``"recurrenceanalysis"``, ``"pyrqa"``; docs/rqa.md of the repository has the
table), never stores the ``N x N`` matrix (``O(N)`` memory), runs on every core and splits
over machines (``rqa_part``, ``merge_rqa_parts``); ``embedding`` chooses the delay and the
dimension, ``recurrence_network`` builds the network, ``invariants`` estimates the largest
Lyapunov exponent (Rosenstein, Kantz) and the correlation dimension and entropy. The experiments integrate the paper's
quarter car, the Helmholtz-Thompson oscillator or a model file (``model=``): ``simulate``
(with the Lyapunov spectrum), ``sweep``, ``basin``, ``attractor_basin``, ``sampled_basin``,
``fractions_along``, ``continuation``, ``bifurcation_curve``, ``bifurcation_diagram``; on
random roads ``ride`` and ``escape_map``.

Every long call releases the GIL and takes ``threads=`` where it runs in parallel (default:
one per core, or ``RAYON_NUM_THREADS``); results do not depend on the thread count. Ctrl-C
(``KeyboardInterrupt``) stops a call within a moment; ``embedding``, ``rqa_part``,
``bifurcation_curve`` and a branch switch run to their end first. Bad arguments
raise ``ValueError`` naming the value (``TypeError`` for an unknown keyword), a matrix over
``max_bytes`` ``MemoryError``, a computation without an answer ``RuntimeError``: each is also
a ``roadchaos.errors.RoadchaosError`` (``errors``).

Tables are dicts of NumPy columns (``pandas.DataFrame(table)`` has the command line's columns
and dtypes where it writes the same table), or a ``pandas.DataFrame`` with ``as_frame=True``
(pandas is needed only then).
"""

from __future__ import annotations

from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, TypeVar

import numpy as np
import numpy.typing as npt

from . import _roadchaos as _rs
from . import errors, melnikov
from ._docs import (
    _MODEL_DOC,
    _MODEL_OPTIONS,
    _PAPER,
    _RAISES,
    _RQA_OPTIONS,
    _RQA_REFERENCES,
    _SERIES,
    ArrayLike,
    _frame,
    _with_doc,
)
from ._dynamics import bifurcation_curve, bifurcation_diagram, continuation
from ._embedding import _resolve, embedding
from ._invariants import invariants
from ._network import recurrence_network
from ._roads import escape_map, ride
from ._split import merge_rqa_parts, rqa_part

__version__ = _rs.__version__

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
    "rqa_part",
    "merge_rqa_parts",
    "surrogate_test",
    "embedding",
    "recurrence_network",
    "invariants",
    "simulate",
    "sweep",
    "basin",
    "attractor_basin",
    "fractions_along",
    "sampled_basin",
    "continuation",
    "bifurcation_diagram",
    "bifurcation_curve",
    "ride",
    "escape_map",
    "melnikov",
    "errors",
    "MEASURES",
    "PROFILES",
]



def __dir__() -> List[str]:
    """The package's public names (``__all__`` and ``__version__``), not its imports."""
    return sorted(__all__ + ["__version__"])


#: The measures every analysis returns, in the order of the command line's output.
MEASURES = (
    "RR", "DET", "L", "Lmax", "DIV", "ENTR", "TREND", "LAM", "TT", "Vmax", "VENTR", "DET/RR",
    "LAM/DET", "MRT", "RTE", "NMPRT", "Wmax",
)

#: The named sets of conventions (``profile=``).
PROFILES = ("paper", "accrqa", "pyunicorn", "recurrenceanalysis", "pyrqa")

_RQA_DOC = dict(series=_SERIES, options=_RQA_OPTIONS, raises=_RAISES, references=_RQA_REFERENCES)


@_with_doc(**_RQA_DOC)
def rqa(x: ArrayLike, **options: Any) -> Dict[str, Any]:
    """Every RQA measure of one series (auto-recurrence), without the ``N x N`` matrix.

    Parameters
    ----------
    {series}
    {options}
    skeleton : bool, optional
        Analyse the skeleton of the recurrence matrix instead (Kraemer & Marwan 2019, as the
        command line's ``--skeleton``): of every cluster of touching diagonal lines (tangential
        motion thickens a line into a band) only the longest is kept, mirrored. Needs the dense
        matrix (``N^2/8`` bytes, twice; so ``engine`` does not apply) and 20 bytes per diagonal
        line, at most ``max_bytes`` (default 2**31) for the lines.

    Returns
    -------
    dict
        Each measure by name (``MEASURES``; counts as ints), ``epsilon`` (the threshold
        used), ``rows``, ``cols``, ``recurrences``, ``cells`` (the RR's numerator and
        denominator), ``histograms``: ``diagonal``, ``vertical``, ``white`` (uint64
        arrays, index = line length) and ``loi_line``, and ``RR_tau``: the tau-recurrence
        rate, the share of the pairs ``(i, i + tau)`` that recur, as the command line's
        ``--rr-tau`` table (``tau [samples]`` from 0, ``RR_tau [1]``, ``recurrences``,
        ``pairs``; ``cross_rqa`` and ``joint_rqa`` give every diagonal, tau from
        ``1 - rows``).

    {raises}
    Examples
    --------
    >>> import numpy as np, roadchaos as rc
    >>> x = np.sin(0.3 * np.arange(1000))
    >>> m = rc.rqa(x, dim=2, delay=3, rr=0.05, profile="pyunicorn")
    >>> round(m["RR"], 4), round(m["DET"], 4), m["rows"]
    (0.05, 0.9912, 997)
    >>> s = rc.rqa(x, dim=2, delay=3, rr=0.05, profile="pyunicorn", skeleton=True)
    >>> s["recurrences"] < m["recurrences"], s["L"] > m["L"]
    (True, True)

    {references}
    """
    chosen = _resolve(x, options)
    result = _rs.rqa(x, **options)
    if chosen is not None:
        result["embedding"] = chosen
    return result


@_with_doc(**_RQA_DOC)
def cross_rqa(x: ArrayLike, y: ArrayLike, **options: Any) -> Dict[str, Any]:
    """Cross-recurrence analysis ``R_ij = |x_i - y_j| <= eps``.

    ``x`` gives the rows, ``y`` the columns, embedded alike, of any lengths; a relative
    threshold is taken from ``x``. Set ``theiler=0`` unless the two are time-aligned.

    Parameters
    ----------
    {series}
    y : array_like
        The second series, as ``x``.
    {options}

    Returns
    -------
    dict
        What ``rqa`` returns.

    {raises}
    Examples
    --------
    >>> import numpy as np, roadchaos as rc
    >>> t = 0.3 * np.arange(1000)
    >>> c = rc.cross_rqa(np.sin(t), np.cos(t), dim=2, delay=3, eps=0.1, theiler=0)
    >>> round(c["RR"], 4), round(c["DET"], 4)
    (0.0349, 0.9906)

    {references}
    """
    chosen = _resolve(x, options)
    result = _rs.cross_rqa(x, y, **options)
    if chosen is not None:
        result["embedding"] = chosen
    return result


@_with_doc(**_RQA_DOC)
def joint_rqa(x: ArrayLike, y: ArrayLike, **options: Any) -> Dict[str, Any]:
    """Joint-recurrence analysis ``R^x_ij and R^y_ij`` of two equally long series.

    Each series gets its own epsilon by the same threshold rule (``epsilon`` is x's).

    Parameters
    ----------
    {series}
    y : array_like
        The second series, as long as ``x``.
    {options}
    skeleton : bool, optional
        Analyse the skeleton of the joint recurrence matrix instead (as ``rqa``'s
        ``skeleton``; ``max_bytes`` for its lines, ``engine`` does not apply).

    Returns
    -------
    dict
        What ``rqa`` returns.

    {raises}
    Examples
    --------
    >>> import numpy as np, roadchaos as rc
    >>> t = 0.3 * np.arange(1000)
    >>> j = rc.joint_rqa(np.sin(t), np.cos(t), dim=2, delay=3, rr=0.05)
    >>> round(j["RR"], 4)
    0.0391

    {references}
    """
    chosen = _resolve(x, options)
    result = _rs.joint_rqa(x, y, **options)
    if chosen is not None:
        result["embedding"] = chosen
    return result


@_with_doc(**_RQA_DOC)
def windowed_rqa(x: ArrayLike, window: int, step: int, *, as_frame: bool = False, **options: Any) -> Any:
    """Every measure in windows of ``window`` points whose starts are ``step`` apart.

    A relative threshold is resolved in each window. With ``cross=y`` or ``joint=y`` the
    windows are those of the cross or joint recurrence of ``x`` and ``y`` at the same times,
    each equal to ``cross_rqa`` or ``joint_rqa`` of the two slices (``roadchaos rqa --window``
    with ``--cross`` or ``--joint``).

    Parameters
    ----------
    {series}
    window, step : int
        The window's length and the distance of two windows' starts, in embedded points.
    cross, joint : array_like, optional
        A second series, embedded as ``x``: the windows of the cross recurrence (up to the
        shorter one's end; the threshold from ``x``'s window) or of the joint recurrence (as
        long as ``x``; each its own threshold, ``epsilon`` is x's).
    as_frame : bool, optional
        Return a ``pandas.DataFrame`` (pandas is needed only then).
    {options}

    Returns
    -------
    dict or pandas.DataFrame
        Columns, one row per window: ``start``, ``end`` (point indices), ``epsilon``,
        ``recurrences``, ``cells`` and every measure.

    {raises}
    Examples
    --------
    >>> import numpy as np, roadchaos as rc
    >>> w = rc.windowed_rqa(np.sin(0.3 * np.arange(1000)), 500, 250, dim=2, delay=3, eps=0.1)
    >>> w["start"].tolist(), w["end"].tolist(), np.round(w["RR"], 4).tolist()
    ([0, 250], [500, 750], [0.0355, 0.0355])

    {references}
    """
    _resolve(x, options)
    table = _rs.windowed_rqa(x, window, step, **options)
    return _frame(table) if as_frame else table


@_with_doc(series=_SERIES, raises=_RAISES, references=_RQA_REFERENCES)
def fan_rqa(x: ArrayLike, **options: Any) -> Dict[str, Any]:
    """Every measure with a fixed amount of nearest neighbours (FAN) instead of one epsilon.

    Column ``j`` of the matrix holds the ``k`` points nearest to ``x_j`` (itself among them):
    ``R_ij = d(x_i, x_j) <= delta_j`` with ``delta_j`` the distance to its ``k``-th nearest
    point (``strict``: ``< delta_j`` with the ``(k + 1)``-th, pyunicorn's form), so every
    column holds ``k`` recurrences where distances do not tie and RR is ``k / N``. The matrix
    is not symmetric; vertical lines run down the columns (pyunicorn's rows).

    Parameters
    ----------
    {series}
    neighbours : int
        ``k``, the recurrences per column (``1 <= k < N``), or
    local_rr : float
        pyunicorn's ``local_recurrence_rate``: ``k = floor(local_rr * (N - 1))``.
    diagonals : {{"both", "upper-doubled"}}, optional
        The diagonal lines of both triangles, or of the upper one counted twice with the LOI
        left out, as pyunicorn reads every matrix (the default with ``profile="pyunicorn"``).
    **options
        ``dim``, ``delay``, ``norm``, ``profile`` and the conventions, ``threads``, as for
        ``rqa`` (no threshold rule, no ``engine``).

    Returns
    -------
    dict
        What ``rqa`` returns; ``epsilon`` is the mean of the columns' ``delta_j``, ``RR_tau``
        every diagonal.

    {raises}
    Examples
    --------
    >>> import numpy as np, roadchaos as rc
    >>> x = np.sin(0.1 * np.arange(500)) + 0.01 * (np.arange(500) % 7)
    >>> a = rc.fan_rqa(x, neighbours=10, dim=2, delay=5)
    >>> a["recurrences"], round(a["RR"], 4)
    (4950, 0.0202)

    {references}
    """
    _resolve(x, options)
    return _rs.fan_rqa(x, **options)


@_with_doc(series=_SERIES, raises=_RAISES, references=_RQA_REFERENCES)
def adaptive_rqa(x: ArrayLike, **options: Any) -> Dict[str, Any]:
    """Every measure with the adaptive neighbourhood size (Xu et al. 2008, as pyunicorn).

    In each of ``k`` rounds every point, in order, is linked both ways to its nearest point
    it is not linked to yet: each point gets at least its ``k`` nearest points, the matrix is
    symmetric and the LOI is not recurrent (pyunicorn's ``adaptive_neighborhood_size``).

    Parameters
    ----------
    {series}
    neighbours : int
        ``k``, the rounds (``1 <= k < N``).
    diagonals : {{"both", "upper-doubled"}}, optional
        As for ``fan_rqa`` (the same lines but for the LOI: the matrix is symmetric).
    **options
        ``dim``, ``delay``, ``norm``, ``profile`` and the conventions, ``threads``, as for
        ``rqa`` (no threshold rule, no ``engine``).

    Returns
    -------
    dict
        What ``rqa`` returns; ``epsilon`` is the mean distance to the ``k``-th nearest point.

    {raises}
    Examples
    --------
    >>> import numpy as np, roadchaos as rc
    >>> x = np.sin(0.1 * np.arange(400)) + 0.01 * (np.arange(400) % 7)
    >>> a = rc.adaptive_rqa(x, neighbours=5, dim=2, delay=5, profile="pyunicorn")
    >>> a["recurrences"] >= 5 * 395, a["recurrences"] % 2
    (True, 0)

    {references}
    """
    _resolve(x, options)
    return _rs.adaptive_rqa(x, **options)


@_with_doc(series=_SERIES, raises=_RAISES, references=_RQA_REFERENCES)
def rqa_thresholds(x: ArrayLike, *, as_frame: bool = False, **options: Any) -> Any:
    """Every measure at each of several thresholds, from one sweep over the pairs.

    Each distance is computed once and tested against every threshold; each threshold's
    matrix has its own line statistics, so each row equals ``rqa`` (with ``cross=y``,
    ``cross_rqa``) at that threshold bit for bit, in the order given (``roadchaos rqa
    --eps a,b,...``). Faster than separate calls by about the share of the time the
    distances take (docs/benchmarks.md).

    Parameters
    ----------
    {series}
    eps, eps_std, eps_diameter, rr : sequence of float
        The thresholds by one rule, exactly one given (as ``rqa`` takes one of them): fixed
        epsilons, fractions of the standard deviation or of the diameter, or target
        recurrence rates (each resolved exactly, a pass over the pairs each).
    cross : array_like, optional
        A second series, embedded as ``x``: the cross recurrence (``x`` the rows; a relative
        threshold from ``x``).
    as_frame : bool, optional
        Return a ``pandas.DataFrame`` (pandas is needed only then).
    max_bytes : int, optional
        The most working memory allowed (default 2**31): the sweep keeps each threshold's
        run trackers and histograms, ``O(N)`` each.
    **options
        ``dim``, ``delay``, ``norm``, ``profile``, ``lmin``, ``vmin``, ``wmin``, the Theiler
        windows, ``trend_border``, ``strict``, the entropy and border rules and ``threads``,
        as for ``rqa`` (``engine`` does not apply: the sweep is matrix-free).

    Returns
    -------
    dict or pandas.DataFrame
        Columns, one row per threshold: the rule's value where epsilon is relative to the
        data (``fraction_of_std``, ``fraction_of_diameter``, ``target_rr``), ``epsilon``,
        ``recurrences``, ``cells`` and every measure (``MEASURES``).

    {raises}
    Examples
    --------
    >>> import numpy as np, roadchaos as rc
    >>> x = np.sin(0.3 * np.arange(1000))
    >>> t = rc.rqa_thresholds(x, eps=[0.05, 0.1, 0.2], dim=2, delay=3)
    >>> np.round(t["RR"], 4).tolist()
    [0.0177, 0.0348, 0.0696]
    >>> bool(t["DET"][1] == rc.rqa(x, eps=0.1, dim=2, delay=3)["DET"])
    True

    {references}
    """
    _resolve(x, options)
    table = _rs.rqa_thresholds(x, **options)
    return _frame(table) if as_frame else table


@_with_doc(series=_SERIES, raises=_RAISES, references=_RQA_REFERENCES)
def recurrence_rates(x: ArrayLike, eps: Sequence[float], **options: Any) -> npt.NDArray[np.float64]:
    """The recurrence rate at each threshold of ``eps``, in one pass over the pairs.

    RR(eps) is the curve of Fig. 10 of the paper.

    Parameters
    ----------
    {series}
    eps : array_like of float
        The thresholds.
    **options
        ``dim``, ``delay``, ``norm``, ``profile``, ``theiler`` (``theiler_rr``), ``strict``,
        ``threads``, as for ``rqa``.

    Returns
    -------
    numpy.ndarray
        The recurrence rate at each threshold.

    {raises}
    Examples
    --------
    >>> import numpy as np, roadchaos as rc
    >>> r = rc.recurrence_rates(np.sin(0.3 * np.arange(1000)), [0.05, 0.1, 0.2], dim=2, delay=3)
    >>> np.round(r, 4).tolist()
    [0.0177, 0.0348, 0.0696]

    {references}
    """
    _resolve(x, options)
    return _rs.recurrence_rates(x, [float(e) for e in np.ravel(eps)], **options)


@_with_doc(series=_SERIES, raises=_RAISES, references=_RQA_REFERENCES)
def epsilon_for_recurrence_rate(x: ArrayLike, rr: float, **options: Any) -> float:
    """The smallest epsilon whose recurrence rate is at least ``rr``, found exactly.

    A selection over the pair distances in ``O(N)`` memory.

    Parameters
    ----------
    {series}
    rr : float
        The recurrence rate, in (0, 1].
    **options
        As for ``recurrence_rates``.

    Returns
    -------
    float
        The threshold.

    {raises}
    Examples
    --------
    >>> import numpy as np, roadchaos as rc
    >>> x = np.sin(0.3 * np.arange(1000))
    >>> e = rc.epsilon_for_recurrence_rate(x, 0.05, dim=2, delay=3)
    >>> bool(rc.rqa(x, dim=2, delay=3, eps=e)["RR"] >= 0.05)
    True

    {references}
    """
    _resolve(x, options)
    return _rs.epsilon_for_recurrence_rate(x, float(rr), **options)


@_with_doc(
    series=_SERIES,
    options=_RQA_OPTIONS
    + """    packed : bool, optional
        Return ``numpy.packbits(R, axis=1)``'s layout (uint8) instead of booleans.
    max_bytes : int, optional
        Refuse a larger matrix (default 2**30 bytes) with ``MemoryError``.
""",
    raises=_RAISES.rstrip("\n")
    + """
    MemoryError
        The matrix would be larger than ``max_bytes``.

""",
    references=_RQA_REFERENCES,
)
def recurrence_matrix(
    x: ArrayLike, y: Optional[ArrayLike] = None, **options: Any
) -> Tuple[npt.NDArray[Any], float]:
    """The recurrence matrix, for plots and small N.

    Parameters
    ----------
    {series}
    y : array_like, optional
        A second series: the cross-recurrence matrix (``joint=True``: the joint one).
    {options}

    Returns
    -------
    R : numpy.ndarray
        A boolean ``rows x cols`` array: ``R[i, j]`` where point i recurs with point j
        (``plt.imshow(R, origin="lower")`` draws it as the paper does).
    epsilon : float
        The threshold used.

    {raises}
    Examples
    --------
    >>> import numpy as np, roadchaos as rc
    >>> R, eps = rc.recurrence_matrix(np.sin(0.3 * np.arange(200)), dim=2, delay=3, eps=0.1)
    >>> R.shape, R.dtype.name, bool((R == R.T).all())
    ((197, 197), 'bool', True)

    {references}
    """
    _resolve(x, options)
    return _rs.recurrence_matrix(x, y, **options)


@_with_doc(
    series=_SERIES,
    options=_RQA_OPTIONS
    + """    kind : str, optional
        ``"shuffle"``, ``"block-shuffle"`` (with ``block_len``), ``"phase"``, ``"aaft"``,
        ``"iaaft"`` (default; ``iaaft_tolerance``, ``iaaft_iterations``) or ``"twin"``
        (``twin_separation``). A 1-D series is surrogated as a series and then embedded; a
        2-D array's columns are surrogated together (twins: its points walked).
    seed : int, optional
        Surrogate i is drawn from a seed derived from (seed, i): the same on any machine and
        thread count.
""",
    raises=_RAISES,
    references="""    References
    ----------
    T. Schreiber, A. Schmitz, Surrogate time series, Physica D 142, 346 (2000); M. C. Romano
    et al., Hypothesis test for synchronization: twin surrogates revisited, Chaos 19, 015108
    (2009).
""",
)
def surrogate_test(x: ArrayLike, n: int, **options: Any) -> Dict[str, Any]:
    """Every measure of ``x`` against its distribution over ``n`` surrogates.

    Each surrogate is analysed with the same options (a relative threshold is resolved on
    each).

    Parameters
    ----------
    {series}
    n : int
        The number of surrogates (199 resolve p-values to 0.005).
    {options}

    Returns
    -------
    dict
        ``observed`` (the measures of ``x`` and its ``epsilon``), ``measures`` (per measure:
        ``observed``, ``mean``, ``std``, ``quantiles`` at ``quantile_levels``, the rank
        p-values ``p_greater``, ``p_less`` = (k + 1) / (n + 1) and ``p_two_sided``, and ``z``,
        None where the surrogates all agree), ``surrogates`` (columns, one row per surrogate:
        ``seed``, ``epsilon``, every measure, ``iterations``, ``spectral_error``) and
        ``points_with_twins`` (twin surrogates, else None).

    {raises}
    Examples
    --------
    >>> import numpy as np, roadchaos as rc
    >>> s = rc.surrogate_test(np.sin(0.3 * np.arange(400)), 19, dim=2, delay=3, eps=0.2,
    ...                       kind="shuffle", seed=1)
    >>> s["measures"]["DET"]["p_greater"]  # no shuffle is as deterministic: 1 / (19 + 1)
    0.05

    {references}
    """
    chosen = _resolve(x, options)
    result = _rs.surrogate_test(x, int(n), **options)
    if chosen is not None:
        result["embedding"] = chosen
    return result


@_with_doc(**_MODEL_DOC)
def simulate(omega: float, a: float, *, as_frame: bool = False, **options: Any) -> Any:
    """One trajectory at forcing ``(omega, a)``, stopped by the escape.

    Parameters
    ----------
    omega, a : float
        The forcing's frequency and amplitude.
    as_frame : bool, optional
        Return a ``pandas.DataFrame`` of the samples, the rest in ``frame.attrs``.
    {model}
    initial : sequence of float, optional
        The initial state (default: rest); ``steady=True`` starts on the wheel's steady state.
    solver : {"dop853", "dopri5", "rk4"}, optional
        ``"dop853"`` (default) or ``"dopri5"`` (``rtol``, ``atol``), or ``"rk4"`` (``step``).
    dt, transient, duration : float, optional
        The sampling grid (0.00418, 0, 100).
    spectrum : bool, optional
        Also the orbit's Lyapunov spectrum over ``duration`` after ``transient``
        (Benettin/Shimada-Nagashima: the variational equations by DOP853 at ``rtol``, QR once
        per forcing period), as ``roadchaos simulate --spectrum``.

    Returns
    -------
    dict or pandas.DataFrame
        ``t`` and each state component (arrays, named with their units), ``escaped_at``
        (None if it stayed), ``steps``, ``initial``; with ``spectrum=True``,
        ``lyapunov_spectrum``: a dict of ``exponents`` (1/time, largest first),
        ``kaplan_yorke_dimension``, ``sum`` and ``averaged_over`` (time), or None if the
        orbit escaped.

    {raises}
    Examples
    --------
    >>> import roadchaos as rc
    >>> rc.simulate(1.5, 0.08, duration=50)["escaped_at"] is None  # point '1': it stays
    True
    >>> round(rc.simulate(1.5, 0.2, duration=200)["escaped_at"], 6)
    2.060318

    {references}
    """
    run = _rs.simulate_py(float(omega), float(a), **options)
    if not as_frame:
        return run
    columns = {k: v for k, v in run.items() if isinstance(v, np.ndarray)}
    return _frame(columns, {k: v for k, v in run.items() if k not in columns})


@_with_doc(**_MODEL_DOC)
def sweep(omegas: ArrayLike, amplitudes: ArrayLike, *, as_frame: bool = False, **options: Any) -> Any:
    """Every ``(omega, a)`` of ``omegas x amplitudes`` (omega outer) classified from rest.

    Periodic, chaotic or escaped, with the escape time, the largest Lyapunov exponent, the 0-1
    test's K, the period and the settling time (NaN where a class has none).

    Parameters
    ----------
    omegas, amplitudes : array_like of float
        The grid's axes.
    as_frame : bool, optional
        Return a ``pandas.DataFrame`` (``class`` categorical).
    {model}
    time : float, optional
        The integration time per point (1000).
    full_length : bool, optional
        Integrate every point for the whole time instead of until it settles.
    settle_tolerance : float, optional
        The settling test's tolerance.
    threads : int, optional
        Worker threads (default: every core).

    Returns
    -------
    dict or pandas.DataFrame
        Columns ``omega``, ``a``, ``class`` (labels), ``class_code`` (integers),
        ``escape_time``, ``lyapunov``, ``zero_one_K``, ``period``, ``settled_at``.

    {raises}
    Examples
    --------
    >>> import roadchaos as rc
    >>> rc.sweep([1.5], [0.08, 0.2], time=500)["class"]
    ['periodic', 'escaped']

    {references}
    """
    table = _rs.sweep(
        [float(w) for w in np.ravel(omegas)], [float(a) for a in np.ravel(amplitudes)], **options
    )
    return _frame(table) if as_frame else table


@_with_doc(**_MODEL_DOC)
def basin(omega: float, a: float, q0: ArrayLike, p0: ArrayLike, **options: Any) -> Dict[str, Any]:
    """The safe basin at forcing ``(omega, a)`` on the grid ``q0 x p0``.

    Parameters
    ----------
    omega, a : float
        The forcing's frequency and amplitude.
    q0, p0 : array_like of float
        The initial well coordinates (rows) and rates (columns).
    {model}
    time : float, optional
        The horizon (200).
    step : float, optional
        RK4's step (0.01).
    threads : int, optional
        Worker threads (default: every core).

    Returns
    -------
    dict
        ``escape_time`` (``len(q0) x len(p0)``, NaN where the state stayed to the horizon),
        ``in_well`` (the unforced well), ``q0``, ``p0`` and the integrity measures ``GIM``,
        ``LIM``, ``IF``.

    {raises}
    Examples
    --------
    >>> import numpy as np, roadchaos as rc
    >>> b = rc.basin(1.5, 0.08, np.linspace(-0.2, 0.2, 5), np.linspace(-0.2, 0.2, 5))
    >>> b["escape_time"].shape, int(np.isnan(b["escape_time"]).sum())  # 3 of 25 stay
    ((5, 5), 3)

    {references}
    """
    return _rs.basin(
        float(omega), float(a), [float(q) for q in np.ravel(q0)], [float(p) for p in np.ravel(p0)],
        **options,
    )


_BASIN_REFERENCES = """    References
    ----------
    A. Daza, A. Wagemakers, B. Georgeot, D. Guéry-Odelin, M. A. F. Sanjuán, Basin entropy: a
    new tool to analyze uncertainty in dynamical systems, Sci. Rep. 6, 31416 (2016);
    A. Daza et al., Ascertaining when a basin is Wada: the merging method, Sci. Rep. 8, 9954
    (2018); C. Grebogi, S. W. McDonald, E. Ott, J. A. Yorke, Final state sensitivity, Phys.
    Lett. A 99, 415 (1983); L. Halekotte, U. Feudel, Minimal fatal shocks in multistable
    complex networks, Sci. Rep. 10, 11783 (2020). The method: docs/basins.md.
"""

_TWIN = r"""    >>> twin = (
    ...     'rest = [1, 0]\n[parameters]\ndelta = 0.25\n[[state]]\nname = "x"\nrate = "v"\n'
    ...     '[[state]]\nname = "v"\nrate = "-delta*v + x - x^3 + a*sin(omega*t)"\n'
    ...     '[escape]\nmargin = "abs(x) - 10"\n[well]\nmargin = "abs(x) - 9"\n')
"""


@_with_doc(model=_MODEL_OPTIONS, raises=_RAISES, twin=_TWIN, references=_BASIN_REFERENCES)
def attractor_basin(omega: float, a: float, q0: ArrayLike, p0: ArrayLike, **options: Any) -> Dict[str, Any]:
    """The basins of every attractor at forcing ``(omega, a)`` on the grid ``q0 x p0``.

    The attractors are found on the stroboscopic map, as ``roadchaos basin --attractors``
    finds them: each cell followed until it repeats (a periodic orbit), escapes, or runs out
    of periods (an aperiodic set: an invariant curve or a chaotic attractor).

    Parameters
    ----------
    omega, a : float
        The forcing's frequency and amplitude.
    q0, p0 : array_like of float
        The initial well coordinates (rows) and rates (columns).
    {model}
    max_periods : int, optional
        The most forcing periods a cell is followed (2000).
    tolerance : float, optional
        The largest difference of strobe points that counts as a repetition (1e-6).
    entropy_box : int, optional
        The side of the basin entropy's boxes, in cells (5).
    wada_radius : float, optional
        The distance, in cells, within which the Wada test by merging takes two boundaries
        for one (5).
    check_step : bool, optional
        Map the grid again at half the step; ``check_runs=k``: k times, the step divided by 2
        to k + 1.
    shocks : bool, optional
        Find each attractor's minimal fatal shock.
    threads : int, optional
        Worker threads (default: every core).

    Returns
    -------
    dict
        ``label`` (``len(q0) x len(p0)`` integers: the attractor's index, largest basin
        first, or ``len(attractors)`` where the state escapes), ``escape_time`` (NaN unless it
        escaped), ``settled_after`` (forcing periods), ``attractors`` (a list of dicts:
        ``kind`` ``"periodic"`` or ``"aperiodic"``, ``period``, ``cells``, ``points`` (strobe
        points, one row each), ``lyapunov`` (the largest Lyapunov exponent, 1/time),
        ``rotation`` (an invariant curve's rotation number, else None)), ``fractions`` and
        ``standard_errors`` (per attractor, escape last), the basin entropy ``S_b`` and
        ``S_bb``, the ``uncertainty_exponent`` (None without enough boundary), ``wada`` (None
        with fewer than three basins), ``from_rest`` (where the model's rest state goes, coded
        as ``label``; an attractor only it reaches has no cells) and
        ``from_rest_settled_after``, ``q0`` and ``p0``. With ``check_step=True``:
        ``step_sensitive`` (a boolean grid, the cells whose label changes in any run) and
        ``step_sensitive_share``. With ``shocks=True`` each attractor gets ``fatal_shock``: a
        dict of ``size``, ``kick`` (dq, dp), ``from`` (the strobe point kicked) and ``to``
        (coded as ``label``; None for an attractor the grid did not find), or None where every
        kick up to half the grid's larger span returns.

    {raises}
    Examples
    --------
    The unforced twin well ``x'' + 0.25 x' - x + x^3 = 0``: two foci, half of the grid each.

    >>> import numpy as np, roadchaos as rc
    {twin}
    >>> b = rc.attractor_basin(1.2, 0.0, np.linspace(-1.75, 1.75, 8), np.linspace(-1.05, 1.05, 8),
    ...                        model_text=twin)
    >>> [at["kind"] for at in b["attractors"]], b["fractions"].tolist()
    (['periodic', 'periodic'], [0.5, 0.5, 0.0])
    >>> bool(b["from_rest"] == b["label"][-1, -1])  # the rest state (1, 0): the right well
    True

    {references}
    """
    return _rs.attractor_basin(
        float(omega), float(a), [float(q) for q in np.ravel(q0)], [float(p) for p in np.ravel(p0)],
        **options,
    )


@_with_doc(model=_MODEL_OPTIONS, raises=_RAISES, twin=_TWIN, references=_BASIN_REFERENCES)
def sampled_basin(
    omega: float, a: float, q_range: Tuple[float, float], p_range: Tuple[float, float], samples: int,
    **options: Any,
) -> Dict[str, Any]:
    """The basins of every attractor from random initial states, with their fractions.

    ``samples`` states uniform in the rectangle ``q_range x p_range`` (a ChaCha8 stream seeded
    by ``seed``: state i takes draws 2i and 2i + 1, the same states on every machine and thread
    count), mapped and grouped as ``attractor_basin`` maps a grid's cells; the fractions come
    with their binomial standard errors. The same states, labels and table as
    ``roadchaos basin --attractors --samples N --seed S``.

    Parameters
    ----------
    omega, a : float
        The forcing's frequency and amplitude.
    q_range, p_range : (float, float)
        The initial well coordinate's and rate's ranges.
    samples : int
        How many states (at most 10**8).
    seed : int, optional
        The stream's seed (1).
    {model}
    max_periods, tolerance, threads : optional
        As for ``attractor_basin``.

    Returns
    -------
    dict
        ``states``: the command line's label table as columns (each state's coordinates,
        ``label`` ``A0``, ``A1``, ... or ``escaped``, ``label_code``, ``escape_time [time]``,
        ``settled_after [forcing periods]``); ``attractors`` (as ``attractor_basin``'s, without
        cells' grids); ``fractions`` and ``standard_errors`` (sqrt(f (1 - f) / n); escape
        last); ``from_rest`` (coded as ``label_code``) and ``from_rest_settled_after``.

    {raises}
    Examples
    --------
    The unforced twin well's two foci share the plane evenly, within the sampling error:

    >>> import roadchaos as rc
    {twin}
    >>> b = rc.sampled_basin(1.2, 0.0, (-1.75, 1.75), (-1.05, 1.05), 400, seed=3, model_text=twin)
    >>> len(b["attractors"]), bool(abs(b["fractions"][0] - 0.5) < 3 * b["standard_errors"][0])
    (2, True)

    {references}
    """
    return _rs.sampled_basin(
        float(omega), float(a), (float(q_range[0]), float(q_range[1])),
        (float(p_range[0]), float(p_range[1])), int(samples), **options,
    )


@_with_doc(model=_MODEL_OPTIONS, raises=_RAISES, twin=_TWIN, references=_BASIN_REFERENCES)
def fractions_along(omega: ArrayLike, a: ArrayLike, q0: ArrayLike, p0: ArrayLike, **options: Any) -> Dict[str, Any]:
    """Every basin's share along a path of forcings, the attractors tracked along it.

    ``omega`` and ``a`` broadcast against each other (one of them a number sweeps the other);
    the attractors are matched from one forcing to the next by the distance of their strobe
    sets, as ``roadchaos basin --attractors --along-a`` matches them.

    Parameters
    ----------
    omega, a : array_like of float
        The path.
    q0, p0 : array_like of float
        The grid of initial well coordinates and rates, mapped at each forcing.
    {model}
    match_distance : float, optional
        The largest distance of two strobe sets (max norm, state units) that continues a
        track (default: any).
    max_periods, tolerance, threads : optional
        As for ``attractor_basin``.

    Returns
    -------
    dict
        ``omega``, ``a`` (the path), ``escaped`` (the escaping share at each forcing) and
        ``tracks``, a list of dicts in the order they are born: ``born`` and ``died`` (indices
        into the path; ``died`` None if it lasts to the end), ``fraction`` (its share at each
        forcing, NaN where it is not there) and ``period`` (per forcing, None where aperiodic
        or absent); ``from_rest`` (per forcing, the track the model's rest state goes to, None
        where it escapes).

    {raises}
    Examples
    --------
    The twin well's two foci, both kept as the forcing grows a little:

    >>> import numpy as np, roadchaos as rc
    {twin}
    >>> f = rc.fractions_along(1.2, [0.0, 0.02], np.linspace(-1.75, 1.75, 8),
    ...                        np.linspace(-1.05, 1.05, 8), model_text=twin)
    >>> [(t["born"], t["died"]) for t in f["tracks"]], f["escaped"].tolist()
    ([(0, None), (0, None)], [0.0, 0.0])

    {references}
    """
    w, amp = np.broadcast_arrays(np.asarray(omega, dtype=float), np.asarray(a, dtype=float))
    return _rs.fractions_along(
        [float(x) for x in np.ravel(w)], [float(x) for x in np.ravel(amp)],
        [float(q) for q in np.ravel(q0)], [float(p) for p in np.ravel(p0)], **options,
    )

"""roadchaos: recurrence quantification analysis and the escape experiments of Borowiec & Litak.

The RQA engine is exact in each tool's conventions (``profile=``: ``"paper"``, ``"accrqa"``,
``"pyunicorn"``, ``"recurrenceanalysis"``, ``"pyrqa"``; docs/rqa.md of the repository has the
table), never stores the ``N x N`` matrix (``O(N)`` memory) and runs on every core. The
experiments integrate the paper's quarter car (or the Helmholtz-Thompson oscillator).

Every long call releases the GIL, stops on Ctrl-C (``KeyboardInterrupt``) and takes
``threads=`` (default: one per core, or ``RAYON_NUM_THREADS``); results do not depend on the
thread count. Bad arguments raise ``ValueError`` naming the value (``TypeError`` for an
unknown keyword), a matrix over ``max_bytes`` ``MemoryError``.

Tables (``windowed_rqa``, ``sweep``, ``simulate``) are dicts of NumPy columns, or a
``pandas.DataFrame`` with ``as_frame=True`` (pandas is needed only then).
"""

from __future__ import annotations

from typing import Any, Optional, Sequence, Union

import numpy as np

from . import _roadchaos as _rs
from . import melnikov

__version__ = _rs.__version__

__all__ = [
    "rqa",
    "cross_rqa",
    "joint_rqa",
    "windowed_rqa",
    "recurrence_rates",
    "epsilon_for_recurrence_rate",
    "recurrence_matrix",
    "surrogate_test",
    "simulate",
    "sweep",
    "basin",
    "attractor_basin",
    "fractions_along",
    "melnikov",
    "MEASURES",
    "PROFILES",
]



def __dir__() -> list:
    """The package's public names (``__all__`` and ``__version__``), not its imports."""
    return sorted(__all__ + ["__version__"])


#: The measures every analysis returns, in the order of the command line's output.
MEASURES = (
    "RR", "DET", "L", "Lmax", "DIV", "ENTR", "TREND", "LAM", "TT", "Vmax", "VENTR", "DET/RR",
    "LAM/DET", "MRT", "RTE", "NMPRT", "Wmax",
)

#: The named sets of conventions (``profile=``).
PROFILES = ("paper", "accrqa", "pyunicorn", "recurrenceanalysis", "pyrqa")

ArrayLike = Any

_RQA_OPTIONS = """
    x: a 1-D series (embedded with ``dim`` and ``delay``) or a 2-D array of points, one per
        row; float64 or float32 (others are converted), any memory order.
    dim, delay: the time-delay embedding of a 1-D series (m, tau in samples).
    eps, eps_std, eps_diameter, rr: the threshold rule, exactly one: a fixed epsilon, a
        fraction of the data's standard deviation, a fraction of the phase-space diameter, or
        the exact epsilon of this recurrence rate.
    norm: ``"euclidean"``, ``"maximum"`` (``"max"``) or ``"manhattan"``.
    profile: the conventions of a tool (``PROFILES``); the options below override them.
    lmin, vmin, wmin: shortest diagonal, vertical and white vertical line counted.
    theiler: Theiler window of RR, diagonal and vertical lines at once (``theiler_rr``,
        ``theiler_diagonal``, ``theiler_vertical`` one by one); excludes ``|i - j| < w``.
    trend_border: outermost diagonals left out of TREND (10).
    strict: ``d < eps`` instead of ``d <= eps``.
    entropy_all_lines, exclude_border_lines, exclude_border_white: the entropy and border
        rules.
    engine: ``"matrix-free"`` (default, ``O(N)`` memory) or ``"dense"`` (the reference; the
        same numbers).
    threads: worker threads for this call (default: every core).
"""


def _with_doc(extra: str):
    def wrap(f):
        f.__doc__ = (f.__doc__ or "") + extra
        return f

    return wrap


def _frame(table: dict, attrs: Optional[dict] = None):
    try:
        import pandas as pd
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError("as_frame=True needs pandas: pip install pandas") from e
    frame = pd.DataFrame(table)
    if "class" in frame:
        frame["class"] = frame["class"].astype("category")
    if attrs:
        frame.attrs.update(attrs)
    return frame


@_with_doc(_RQA_OPTIONS)
def rqa(x: ArrayLike, **options: Any) -> dict:
    """Every RQA measure of one series (auto-recurrence).

    Returns a dict: each measure by name (``MEASURES``; counts as ints), ``epsilon`` (the
    threshold used), ``rows``, ``cols``, ``recurrences``, ``cells`` (the RR's numerator and
    denominator) and ``histograms``: ``diagonal``, ``vertical``, ``white`` (uint64 arrays,
    index = line length) and ``loi_line``.
    """
    return _rs.rqa(x, **options)


@_with_doc(_RQA_OPTIONS)
def cross_rqa(x: ArrayLike, y: ArrayLike, **options: Any) -> dict:
    """Cross-recurrence analysis ``R_ij = |x_i - y_j| <= eps`` (``x`` the rows, ``y`` the
    columns, embedded alike; any lengths). A relative threshold is taken from ``x``. Set
    ``theiler=0`` unless the two are time-aligned. Returns what ``rqa`` returns.
    """
    return _rs.cross_rqa(x, y, **options)


@_with_doc(_RQA_OPTIONS)
def joint_rqa(x: ArrayLike, y: ArrayLike, **options: Any) -> dict:
    """Joint-recurrence analysis ``R^x_ij and R^y_ij`` of two equally long series, each with
    its own epsilon by the same threshold rule (``epsilon`` is x's). Returns what ``rqa``
    returns.
    """
    return _rs.joint_rqa(x, y, **options)


@_with_doc(_RQA_OPTIONS)
def windowed_rqa(x: ArrayLike, window: int, step: int, *, as_frame: bool = False, **options: Any):
    """Every measure in windows of ``window`` points whose starts are ``step`` apart (a
    relative threshold is resolved in each window).

    Returns a dict of columns, one row per window: ``start``, ``end`` (point indices),
    ``epsilon``, ``recurrences``, ``cells`` and every measure; a ``pandas.DataFrame`` with
    ``as_frame=True``.
    """
    table = _rs.windowed_rqa(x, window, step, **options)
    return _frame(table) if as_frame else table


def recurrence_rates(x: ArrayLike, eps: Sequence[float], **options: Any) -> np.ndarray:
    """The recurrence rate at each threshold of ``eps`` in one pass over the pairs (RR(eps),
    Fig. 10 of the paper). Options: ``dim``, ``delay``, ``norm``, ``profile``, ``theiler``
    (``theiler_rr``), ``strict``, ``threads``, as for ``rqa``.
    """
    return _rs.recurrence_rates(x, [float(e) for e in np.ravel(eps)], **options)


def epsilon_for_recurrence_rate(x: ArrayLike, rr: float, **options: Any) -> float:
    """The smallest epsilon whose recurrence rate is at least ``rr``, found exactly (selection
    over the pair distances, ``O(N)`` memory). Options as for ``recurrence_rates``.
    """
    return _rs.epsilon_for_recurrence_rate(x, float(rr), **options)


@_with_doc(_RQA_OPTIONS + """    y: a second series: the cross-recurrence matrix (``joint=True``: the joint one).
    packed: return ``numpy.packbits(R, axis=1)``'s layout (uint8) instead of booleans.
    max_bytes: refuse a larger matrix (default 2**30 bytes) with ``MemoryError``.
""")
def recurrence_matrix(x: ArrayLike, y: Optional[ArrayLike] = None, **options: Any):
    """The recurrence matrix for plots and small N: ``(R, epsilon)``, ``R`` a boolean
    ``rows x cols`` array (``R[i, j]``: point i recurs with point j; ``plt.imshow(R,
    origin="lower")`` draws it as the paper does).
    """
    return _rs.recurrence_matrix(x, y, **options)


@_with_doc(_RQA_OPTIONS + """    n: the number of surrogates (199 resolve p-values to 0.005).
    kind: ``"shuffle"``, ``"block-shuffle"`` (with ``block_len``), ``"phase"``, ``"aaft"``,
        ``"iaaft"`` (default; ``iaaft_tolerance``, ``iaaft_iterations``) or ``"twin"``
        (``twin_separation``). A 1-D series is surrogated as a series and then embedded; a
        2-D array's columns are surrogated together (twins: its points walked).
    seed: surrogate i is drawn from a seed derived from (seed, i): the same on any machine and
        thread count.
""")
def surrogate_test(x: ArrayLike, n: int, **options: Any) -> dict:
    """Every measure of ``x`` against its distribution over ``n`` surrogates, each analysed
    with the same options (a relative threshold is resolved on each surrogate).

    Returns a dict: ``observed`` (the measures of ``x`` and its ``epsilon``), ``measures``
    (per measure: ``observed``, ``mean``, ``std``, ``quantiles`` at ``quantile_levels``, the rank
    p-values ``p_greater``, ``p_less`` = (k + 1) / (n + 1) and ``p_two_sided``, and ``z``,
    None where the surrogates all agree), ``surrogates`` (columns, one row per surrogate:
    ``seed``, ``epsilon``, every measure, ``iterations``, ``spectral_error``) and
    ``points_with_twins`` (twin surrogates, else None).
    """
    return _rs.surrogate_test(x, int(n), **options)


_MODEL_OPTIONS = """
    model: ``"quarter-car"`` (the paper's Eqs 7-8, state y, v, x2, dx2/dtau),
        ``"helmholtz"`` (x'' + beta x' + x - x^2 = a sin(omega t), state x, v), or the path of
        a model file of 2 to 4 states (TOML, docs/models.md; a ValueError names a bad file's
        line and column).
    model_text: a model file's text instead of its path.
    parameters: a model file's parameters changed from their defaults, ``{"beta": 0.2}``.
    variant: the quarter car's Eq. 8, ``"printed"`` or ``"derived"``.
    beta: Helmholtz-Thompson's damping (0.1).
"""


@_with_doc(_MODEL_OPTIONS + """    initial: the initial state (default: rest); steady: start on the wheel's steady state.
    solver: ``"dop853"`` (default), ``"dopri5"`` (``rtol``, ``atol``) or ``"rk4"`` (``step``).
    dt, transient, duration: the sampling grid (0.00418, 0, 100).
""")
def simulate(omega: float, a: float, *, as_frame: bool = False, **options: Any):
    """One trajectory at forcing ``(omega, a)``, stopped by the escape.

    Returns a dict: ``t`` and each state component (arrays), ``escaped_at`` (None if it
    stayed), ``steps``, ``initial``; with ``as_frame=True`` a DataFrame of the samples with
    the rest in ``frame.attrs``.
    """
    run = _rs.simulate_py(float(omega), float(a), **options)
    if not as_frame:
        return run
    columns = {k: v for k, v in run.items() if isinstance(v, np.ndarray)}
    return _frame(columns, {k: v for k, v in run.items() if k not in columns})


@_with_doc(_MODEL_OPTIONS + """    time: integration time per point (1000).
    full_length: integrate every point for the whole time instead of until it settles.
    settle_tolerance: the settling test's tolerance.
    threads: worker threads (default: every core).
""")
def sweep(omegas: ArrayLike, amplitudes: ArrayLike, *, as_frame: bool = False, **options: Any):
    """Every ``(omega, a)`` of ``omegas x amplitudes`` (omega outer) classified from rest:
    periodic, chaotic or escaped, with the escape time, the largest Lyapunov exponent, the 0-1
    test's K, the period and the settling time (NaN where a class has none).

    Returns a dict of columns (``class`` as labels, ``class_code`` as integers), or a
    DataFrame (``class`` categorical) with ``as_frame=True``.
    """
    table = _rs.sweep(
        [float(w) for w in np.ravel(omegas)], [float(a) for a in np.ravel(amplitudes)], **options
    )
    return _frame(table) if as_frame else table


@_with_doc(_MODEL_OPTIONS + """    time: the horizon (200); step: RK4's step (0.01).
    threads: worker threads (default: every core).
""")
def basin(omega: float, a: float, q0: ArrayLike, p0: ArrayLike, **options: Any) -> dict:
    """The safe basin at forcing ``(omega, a)`` on the grid ``q0 x p0`` of initial well
    coordinates and rates: ``escape_time`` (``len(q0) x len(p0)``, NaN where the state stayed
    to the horizon), ``in_well`` (the unforced well), ``q0``, ``p0`` and the integrity
    measures ``GIM``, ``LIM``, ``IF``.
    """
    return _rs.basin(
        float(omega), float(a), [float(q) for q in np.ravel(q0)], [float(p) for p in np.ravel(p0)],
        **options,
    )


def attractor_basin(omega: float, a: float, q0: ArrayLike, p0: ArrayLike, **options: Any) -> dict:
    r"""The basins of every attractor at forcing ``(omega, a)`` on the grid ``q0 x p0``, found
    on the stroboscopic map (as ``roadchaos basin --attractors``).

    Returns a dict: ``label`` (``len(q0) x len(p0)`` integers: the attractor's index, largest
    basin first, or ``len(attractors)`` where the state escapes), ``escape_time`` (NaN unless it
    escaped), ``settled_after`` (forcing periods), ``attractors`` (a list of dicts: ``kind``
    ``"periodic"`` or ``"aperiodic"``, ``period``, ``cells``, ``points`` (strobe points, one row
    each), ``lyapunov`` (the largest Lyapunov exponent, 1/time), ``rotation`` (an invariant
    curve's rotation number, else None)), ``fractions`` and ``standard_errors`` (per attractor,
    escape last), the basin entropy ``S_b`` and ``S_bb`` (boxes of ``entropy_box`` cells,
    default 5), the ``uncertainty_exponent`` (None without enough boundary), ``wada`` (the
    Wada test by merging at ``wada_radius`` cells, default 5; None with fewer than three
    basins), ``from_rest`` (where the model's rest state goes, coded as ``label``; an attractor
    only it reaches has no cells) and ``from_rest_settled_after``, ``q0`` and ``p0``. With
    ``check_step=True`` the grid is mapped again at half the step (``check_runs=k``: k times,
    the step divided by 2 to k + 1): ``step_sensitive`` (a boolean grid, the cells whose label
    changes in any run) and ``step_sensitive_share``. With
    ``shocks=True`` each attractor gets ``fatal_shock``: its minimal fatal shock (Halekotte &
    Feudel 2020) as a dict of ``size``, ``kick`` (dq, dp), ``from`` (the strobe point kicked)
    and ``to`` (coded as ``label``; None for an attractor the grid did not find), or None where
    every kick up to half the grid's larger span returns. Options: ``max_periods`` (2000),
    ``tolerance`` (1e-6), ``entropy_box``, ``wada_radius``, ``check_step``, ``check_runs``,
    ``shocks``,
    ``model=`` / ``model_text=`` / ``parameters=``, ``threads``.

    Examples
    --------
    >>> import numpy as np, roadchaos as rc
    >>> twin = (
    ...     'rest = [1, 0]\n[parameters]\ndelta = 0.25\n[[state]]\nname = "x"\nrate = "v"\n'
    ...     '[[state]]\nname = "v"\nrate = "-delta*v + x - x^3 + a*sin(omega*t)"\n'
    ...     '[escape]\nmargin = "abs(x) - 10"\n[well]\nmargin = "abs(x) - 9"\n')
    >>> b = rc.attractor_basin(1.2, 0.0, np.linspace(-1.75, 1.75, 8), np.linspace(-1.05, 1.05, 8), model_text=twin)
    >>> [at["kind"] for at in b["attractors"]], b["fractions"].tolist()
    (['periodic', 'periodic'], [0.5, 0.5, 0.0])
    >>> bool(b["from_rest"] == b["label"][-1, -1])  # the rest state (1, 0): the right well
    True
    """
    return _rs.attractor_basin(
        float(omega), float(a), [float(q) for q in np.ravel(q0)], [float(p) for p in np.ravel(p0)],
        **options,
    )


def fractions_along(omega: ArrayLike, a: ArrayLike, q0: ArrayLike, p0: ArrayLike, **options: Any) -> dict:
    """Every basin's share along a path of forcings (``omega`` and ``a`` broadcast against each
    other: one of them a number sweeps the other), the attractors tracked from one forcing to
    the next by the distance of their strobe sets (as ``roadchaos basin --attractors
    --along-a``).

    Returns a dict: ``omega``, ``a`` (the path), ``escaped`` (the escaping share at each
    forcing) and ``tracks``, a list of dicts in the order they are born: ``born`` and ``died``
    (indices into the path; ``died`` None if it lasts to the end), ``fraction`` (its share at
    each forcing, NaN where it is not there) and ``period`` (per forcing, None where aperiodic
    or absent); ``from_rest`` (per forcing, the track the model's rest state goes to, None
    where it escapes). Options: ``match_distance`` (state units; any by default), ``max_periods``,
    ``tolerance``, ``model=`` / ``model_text=`` / ``parameters=``, ``threads``.
    """
    w, amp = np.broadcast_arrays(np.asarray(omega, dtype=float), np.asarray(a, dtype=float))
    return _rs.fractions_along(
        [float(x) for x in np.ravel(w)], [float(x) for x in np.ravel(amp)],
        [float(q) for q in np.ravel(q0)], [float(p) for p in np.ravel(p0)], **options,
    )

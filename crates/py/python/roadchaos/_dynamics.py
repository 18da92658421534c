"""Periodic orbits and their bifurcations: ``continuation`` (``roadchaos continue``),
``bifurcation_curve`` (in two parameters) and ``bifurcation_diagram`` (``roadchaos
bifurcation``), with the command line's tables."""

from __future__ import annotations

from typing import Any, Dict, Tuple

import numpy as np

from . import _roadchaos as _rs
from ._docs import _MODEL_OPTIONS, _RAISES, ArrayLike, _frame, _with_doc

_FAMILY = """    parameter : {"a", "omega"}, optional
        The parameter varied: the forcing amplitude (default) or frequency.
    omega : float, optional
        The fixed frequency when ``parameter="a"`` (1.5); refused otherwise.
    a : float, optional
        The fixed amplitude when ``parameter="omega"`` (0.08); refused otherwise.
"""

_COMPUTATION = """    RuntimeError
        ``errors.ComputationFailed``: no periodic orbit to start from (the orbit from rest
        escapes), or a continuation or branch switch that does not converge, with the
        options that set it.
"""

_CONTINUATION_REFERENCES = """    References
    ----------
    H. B. Keller, Numerical solution of bifurcation and nonlinear eigenvalue problems (1977);
    Yu. A. Kuznetsov, Elements of Applied Bifurcation Theory, 3rd ed., Springer (2004), ch. 10;
    E. J. Doedel et al., AUTO-07P. The method and its checks: docs/bifurcation.md.
"""


@_with_doc(
    model=_MODEL_OPTIONS,
    family=_FAMILY,
    raises=_RAISES + _COMPUTATION,
    references=_CONTINUATION_REFERENCES,
)
def continuation(start: float, end: float, **options: Any) -> Dict[str, Any]:
    """A branch of periodic orbits in one forcing parameter, its multipliers and special points.

    The orbit through the state one forcing period after rest at ``start`` is corrected by
    multiple shooting, then continued by pseudo-arclength towards ``end``; folds, period
    doublings, Neimark-Sacker and branch points are located by bisection in arclength. With
    ``switch=`` the branch that bifurcates at one of them is continued too. The same numbers
    as ``roadchaos continue`` with the same options (``continue`` is Python's keyword).

    Parameters
    ----------
    start, end : float
        The parameter's range; the branch ends where it leaves it.
    {model}
    {family}
    segments : int, optional
        Shooting segments per forcing period (4).
    ds, ds_max : float, optional
        The first and the largest step in arclength (0.005, 0.02).
    max_points : int, optional
        Points of the branch at most (2000).
    switch : {"period-doubling", "branch-point"}, optional
        Also continue the branch born at a special point of this kind: the doubled orbit, or
        the crossing branch.
    switch_index : int, optional
        Which one of that kind, counted along the branch from 1 (1).
    switch_offset : float, optional
        How far from the special point the switched branch starts, in state units (1e-3).
    threads : int, optional
        Worker threads (default: every core).

    Returns
    -------
    dict
        ``branch``: the command line's table as columns (the parameter ``a [forcing
        amplitude]`` or ``omega [rad/time]``, ``point`` (``"branch"`` or the special point's
        kind, in arclength order), ``max_abs_<q>`` (the largest ``|q|`` on the orbit),
        ``max_abs_multiplier [1]``, ``stability``, ``stability_code`` and the multipliers'
        ``multiplier_k_re [1]``, ``multiplier_k_im [1]``); ``special_points`` (a list of dicts
        ``kind``, ``parameter``, ``stable``); ``ended`` (why the branch ended: it passed
        ``end``, or ``max_points`` stopped it); ``switched`` (None, or a dict of its
        ``branch``, ``special_points``, ``periods`` (2 after a period doubling) and
        ``switched_at`` (kind, parameter, index, offset)). ``pandas.DataFrame(r["branch"])``
        is ``pandas.read_csv`` of the command line's file.

    {raises}
    Examples
    --------
    The Helmholtz-Thompson oscillator at omega = 0.8: its period-1 branch folds twice (the
    resonance's hysteresis) and doubles its period; the doubled orbit doubles again (the
    cascade before escape):

    >>> import roadchaos as rc
    >>> r = rc.continuation(0.01, 0.11, model="helmholtz", omega=0.8, switch="period-doubling")
    >>> [(s["kind"], round(s["parameter"], 4)) for s in r["special_points"]]
    [('fold', 0.098), ('fold', 0.0508), ('period-doubling', 0.0808)]
    >>> d = r["switched"]
    >>> d["periods"], [(s["kind"], round(s["parameter"], 4)) for s in d["special_points"]]
    (2, [('period-doubling', 0.0856)])

    {references}
    """
    return _rs.continuation(float(start), float(end), **options)


@_with_doc(model=_MODEL_OPTIONS, family=_FAMILY, raises=_RAISES)
def bifurcation_diagram(values: ArrayLike, *, as_frame: bool = False, **options: Any) -> Any:
    """The brute-force stroboscopic bifurcation diagram, up the parameter and down.

    At each value the state left by the previous value is integrated for a transient and then
    sampled once per forcing period (phase 0); the sweep goes up ``values`` from rest and,
    separately, down them; an escaped state restarts the next value from rest. Hysteresis
    shows as different points up and down. The same numbers as ``roadchaos bifurcation``.

    Parameters
    ----------
    values : array_like of float
        The parameter's values, in sweep order.
    as_frame : bool, optional
        Return a ``pandas.DataFrame``, ``escaped_values`` in ``frame.attrs``.
    {model}
    {family}
    transient_periods : int, optional
        Forcing periods integrated before sampling, at each value (200).
    strobe_points : int, optional
        Section points sampled at each value (100).
    steps_per_period : int, optional
        RK4 steps per forcing period (256); refused beyond RK4's stability limit at rest.
    max_bytes : int, optional
        Refuse a run needing more memory (default 2**31) with ``MemoryError``.
    threads : int, optional
        Worker threads (the two sweeps run side by side).

    Returns
    -------
    dict or pandas.DataFrame
        The command line's table as columns: ``direction`` (``"up"``, ``"down"``),
        ``direction_code`` (0, 1), the parameter (``a [forcing amplitude]`` or ``omega
        [rad/time]``), ``sample`` (the period's index at that value) and each state
        component; values at which the state escaped have no rows, and ``escaped_values``
        (``{"up": n, "down": n}``) counts them.

    {raises}
    Examples
    --------
    The quarter car at omega = 1.5 at the paper's points '1' and '2': one point at a = 0.08
    (the period-1 orbit), a spread set at a = 0.12115:

    >>> import numpy as np, roadchaos as rc
    >>> d = rc.bifurcation_diagram([0.08, 0.12115], strobe_points=50, transient_periods=100)
    >>> up = np.array(d["direction"]) == "up"
    >>> a, y = d["a [forcing amplitude]"][up], d["y [a units]"][up]
    >>> [round(float(np.ptp(y[a == v])), 3) for v in (0.08, 0.12115)]
    [0.0, 0.019]

    References
    ----------
    M. Borowiec, G. Litak (the paper's Figs 5-6 sweep the same way; docs/bifurcation.md).
    """
    table = _rs.bifurcation_diagram([float(v) for v in np.ravel(values)], **options)
    if not as_frame:
        return table
    escaped = table.pop("escaped_values")
    return _frame(table, {"escaped_values": escaped})


@_with_doc(model=_MODEL_OPTIONS, raises=_RAISES + _COMPUTATION, references=_CONTINUATION_REFERENCES)
def bifurcation_curve(
    kind: str, start: float, end: float, omega_range: Tuple[float, float], **options: Any
) -> Dict[str, Any]:
    """A curve of bifurcations in the forcing plane (omega, a).

    The branch of periodic orbits in ``a`` from ``start`` to ``end`` at the fixed ``omega``
    locates its special points; the ``index``-th one of ``kind`` seeds the curve, which is
    continued both ways in omega as one more zero problem: the orbit with the test function
    det(M - I) (fold, branch point), det(M + I) (period doubling) or det(M (.) M - I)
    (Neimark-Sacker, the bialternate product) as its last equation, ``a`` an unknown. What
    ``cargo xtask reproduce`` draws as the stability boundary.

    Parameters
    ----------
    kind : {"fold", "period-doubling", "neimark-sacker", "branch-point"}
        The bifurcation followed.
    start, end : float
        The amplitudes of the seeding branch at ``omega``.
    omega_range : (float, float)
        The curve's range in omega (it must hold ``omega``).
    omega : float, optional
        The seed's frequency (1.5).
    index : int, optional
        Which special point of ``kind`` along the branch, from 1 (1).
    {model}
    segments : int, optional
        Shooting segments per forcing period (1: the curve's test functions cost one
        monodromy matrix each).
    a_max : float, optional
        The curve is cut to its stretch through the seed with ``0 < a <= a_max`` (no bound).
    ds, ds_max, max_points : optional
        The curve's continuation steps (0.01, 0.05) and points per direction (300).
    threads : int, optional
        Worker threads.

    Returns
    -------
    dict
        ``seed`` (``kind``, ``omega``, ``a``), ``curve`` (columns ``omega [rad/time]``,
        ``a [forcing amplitude]``, ``critical_multiplier_modulus [1]`` (1 on the curve),
        ``critical_multiplier_angle [rad]`` (0 at a fold, pi at a period doubling, the torus's
        rotation angle per period at a Neimark-Sacker point), in continuation order) and
        ``notes`` (why a direction ended early).

    {raises}
    Examples
    --------
    The Helmholtz-Thompson oscillator's period doubling, followed from omega = 0.8:

    >>> import numpy as np, roadchaos as rc
    >>> c = rc.bifurcation_curve("period-doubling", 0.01, 0.11, (0.7, 0.9), omega=0.8,
    ...                          model="helmholtz")
    >>> round(c["seed"]["a"], 4), bool(np.allclose(c["curve"]["critical_multiplier_modulus [1]"], 1))
    (0.0808, True)

    {references}
    """
    w0, w1 = omega_range
    return _rs.bifurcation_curve(str(kind), float(start), float(end), (float(w0), float(w1)), **options)

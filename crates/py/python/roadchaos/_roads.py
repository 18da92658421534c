"""The paper's car on random ISO 8608 roads: ``ride`` (``roadchaos ride``) and ``escape_map``
(``roadchaos escape-map``), with the command line's tables."""

from __future__ import annotations

from typing import Any, Dict

import numpy as np

from . import _roadchaos as _rs
from ._docs import _RAISES, ArrayLike, _frame, _with_doc

_ROAD = """    waviness : float, optional
        w of the ISO 8608 spectrum ``G_d(n) = G_d(n0) (n/n0)^-w``, n0 = 0.1 cycles/m (2).
    band : (float, float), optional
        The spatial frequencies drawn, cycles/m (ISO 8608's 0.011 to 2.83).
    method : {"random-phase", "filtered-white-noise"}, optional
        Cosines with random phases (default), or white noise shaped by the spectrum.
    length : float, optional
        The road's length, m (2000; the profile repeats after it).
    seed : int, optional
        The road's seed (1).
    body_frequency, length_unit : float, optional
        The paper's car in physical scales: its body's natural frequency, Hz (1), and unit of
        length, m (0.4).
    sampling_rate : float, optional
        The response's sampling rate, Hz (512).
    rtol, atol : float, optional
        DOP853's tolerances (1e-8, 1e-10).
"""

_ROAD_REFERENCES = """    References
    ----------
    ISO 8608:2016, Mechanical vibration - Road surface profiles; ISO 2631-1:1997, Evaluation
    of human exposure to whole-body vibration; M. Borowiec, G. Litak (the car). The method:
    docs/roads.md.
"""

_COMPUTATION = """    RuntimeError
        ``errors.ComputationFailed``: the drive's integration failed.
"""


@_with_doc(road=_ROAD, raises=_RAISES + _COMPUTATION, references=_ROAD_REFERENCES)
def ride(**options: Any) -> Dict[str, Any]:
    """One drive of the paper's car over a random ISO 8608 road, and its ride numbers.

    The car starts resting on the road and drives at a constant speed to the road's end or
    until the body escapes over the well's saddle. The same numbers as ``roadchaos ride``.

    Parameters
    ----------
    road_class : str, optional
        The road's ISO 8608 class, ``"A"`` to ``"H"`` (its G_d(n0), the class's geometric
        mean); or
    reference_psd : float, optional
        G_d(n0) in m^3.
    speed : float, optional
        m/s (20).
    {road}
    max_bytes : int, optional
        Refuse a drive needing more memory (default 2**31) with ``MemoryError``.

    Returns
    -------
    dict
        ``road`` (columns ``distance [m]``, ``height [m]``), ``response`` (``time [s]``,
        ``distance [m]``, ``road height [m]``, ``road velocity [m/s]``, ``suspension travel
        [m]``, ``wheel displacement [m]``, ``body acceleration [m/s^2]``, ``weighted body
        acceleration [m/s^2]`` (ISO 2631-1 W_k), ``relative dynamic tyre load [1]``), both the
        command line's tables as columns; ``summary``: the ride numbers keyed with their
        units (weighted RMS acceleration, vibration dose value, crest factor, travel and tyre
        load statistics, ``escaped``, ``escape_time [s]``, ``escape_distance [m]``).

    {raises}
    Examples
    --------
    >>> import roadchaos as rc
    >>> r = rc.ride(road_class="C", speed=20.0, length=200.0)
    >>> s = r["summary"]
    >>> s["escaped"], round(s["weighted_rms_acceleration [m/s^2]"], 3)
    (False, 0.258)
    >>> list(r["road"]), len(r["response"]["time [s]"])  # 10 s at 512 Hz
    (['distance [m]', 'height [m]'], 5120)

    {references}
    """
    return _rs.ride(**options)


@_with_doc(road=_ROAD, raises=_RAISES + _COMPUTATION, references=_ROAD_REFERENCES)
def escape_map(speeds: ArrayLike, *, as_frame: bool = False, **options: Any) -> Any:
    """The escape probability of the paper's car over road roughness and speed.

    Each cell drives ``seeds`` roads of its level (seeds ``seed``, ``seed + 1``, ...) at its
    speed and counts the escapes, with a Wilson interval and the escape times' statistics. The
    same numbers as ``roadchaos escape-map`` on one tile.

    Parameters
    ----------
    speeds : array_like of float
        m/s, increasing.
    classes : list of str, optional
        The road levels as ISO 8608 classes (sorted); or
    reference_psd : array_like of float, optional
        G_d(n0) in m^3, increasing.
    seeds : int, optional
        Drives per cell (200).
    as_frame : bool, optional
        Return a ``pandas.DataFrame``.
    {road}
    threads : int, optional
        Worker threads (default: every core).

    Returns
    -------
    dict or pandas.DataFrame
        The command line's ``escape-map.csv`` as columns, one row per cell (level-major):
        ``road class``, ``reference PSD [m^3]``, ``speed [m/s]``, ``road velocity rms [m/s]``,
        ``drives``, ``escaped``, ``escape probability [1]`` with its Wilson 95 % interval
        (``probability lower 95% [1]``, ``probability upper 95% [1]``), ``mean escape time
        [s]`` with its 95 % interval, ``mean escape distance [m]`` (NaN where none escaped).

    {raises}
    Examples
    --------
    >>> import roadchaos as rc
    >>> m = rc.escape_map([20.0], classes=["A", "H"], seeds=4, length=100.0)
    >>> m["road class"], m["escaped"].tolist()  # class A never, class H always
    (['A', 'H'], [0, 4])

    {references}
    """
    psd = options.pop("reference_psd", None)
    if psd is not None:
        options["reference_psd"] = [float(g) for g in np.ravel(psd)]
    table = _rs.escape_map([float(v) for v in np.ravel(speeds)], **options)
    return _frame(table) if as_frame else table

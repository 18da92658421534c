"""Invariants of a measured series: ``invariants`` (``roadchaos invariants``)."""

from __future__ import annotations

from typing import Any, Dict

from . import _roadchaos as _rs
from ._docs import _RAISES, _SERIES, ArrayLike, _with_doc
from ._embedding import _resolve


@_with_doc(series=_SERIES, raises=_RAISES)
def invariants(x: ArrayLike, **options: Any) -> Dict[str, Any]:
    """The largest Lyapunov exponent and the correlation dimension and entropy of a series.

    Rosenstein et al. follow each point and its nearest neighbour, Kantz each point and its
    neighbours within epsilon, for ``horizon`` steps: the mean logarithm of their distance
    grows as ``lambda_1 t`` before it saturates. Grassberger and Procaccia's correlation sum
    ``C_m(eps)`` on a log grid of epsilon in each embedding dimension gives ``D2`` (the slope of
    ``ln C`` against ``ln eps``) and ``K2`` (``ln(C_m / C_m+1) / (tau dt)``). Every slope is read
    off a scaling region by one rule: before the curve reaches ``saturation`` of its rise, the
    longest run of at least ``min_points`` points whose local slopes agree within a factor
    ``1 + tolerance``. The same defaults, numbers and names as ``roadchaos invariants``.

    Parameters
    ----------
    {series}
    dim, delay : int or "auto", optional
        The time-delay embedding of a 1-D series (``"auto"`` as ``embedding`` chooses).
    dt : float, optional
        The sampling interval in your time unit (1: a map); the exponents are per that unit.
    methods : list of str, optional
        Any of ``"rosenstein"``, ``"kantz"``, ``"correlation"`` (default all three).
    norm : {"euclidean", "maximum", "max", "manhattan"}, optional
        The distance of two points (default Euclidean, as Rosenstein et al. and nolds; TISEAN
        takes the maximum norm).
    theiler : int, optional
        Points fewer than this many samples apart are not neighbours (default: the mean
        period plus one, from the variance of the series and of its differences).
    horizon : int, optional
        Steps the pairs are followed (default: ten mean periods, at least 20).
    kantz_eps, kantz_neighbours : float, optional
        Kantz's radius, or the radius of about this many neighbours per reference (10).
    dims : list of int, optional
        The embedding dimensions of the correlation sums of a 1-D series (default ``dim`` and
        the next two); the points of a 2-D array are analysed as they are.
    per_decade, decades, min_pairs : int, optional
        The grid of epsilon (10 per decade over 5 decades below the diameter) and the fewest
        pairs a threshold of the scaling region holds (1000).
    tolerance, min_points, saturation : optional
        The scaling rule (0.1, 5, 0.9).
    threads : int, optional
        Worker threads for this call.

    Returns
    -------
    dict
        ``theiler``, ``horizon``, ``norm``, ``dt``, ``scaling_rule``; ``rosenstein`` and
        ``kantz`` (``exponent``, None without a scaling region, and its ``fit``: slope,
        slope_error, r2, points, from_time, to_time; Kantz's ``epsilon``); ``correlation``
        (``dimensions``: ``m``, ``D2`` and its fit; ``entropy``: ``K2`` between consecutive
        dimensions); and the command line's tables: ``curves`` (the divergence curves, one row
        per step) and ``sums`` (the correlation sums, one row per epsilon).

    {raises}
    Examples
    --------
    The logistic map at r = 4: lambda_1 = ln 2.

    >>> import numpy as np, roadchaos as rc
    >>> x = np.empty(4000); x[0] = 0.3
    >>> for i in range(1, 4000): x[i] = 4 * x[i - 1] * (1 - x[i - 1])
    >>> r = rc.invariants(x, methods=["rosenstein"])
    >>> round(r["rosenstein"]["exponent"], 2), r["theiler"]
    (0.69, 4)

    References
    ----------
    M. T. Rosenstein, J. J. Collins, C. J. De Luca, A practical method for calculating largest
    Lyapunov exponents from small data sets, Physica D 65, 117 (1993); H. Kantz, A robust method
    to estimate the maximal Lyapunov exponent of a time series, Phys. Lett. A 185, 77 (1994);
    P. Grassberger, I. Procaccia, Characterization of strange attractors, Phys. Rev. Lett. 50,
    346 (1983), and Estimation of the Kolmogorov entropy from a chaotic signal, Phys. Rev. A 28,
    2591 (1983).
    """
    chosen = _resolve(x, options)
    if hasattr(x, "to_numpy"):
        x = x.to_numpy()
    result = _rs.invariants(x, **options)
    if chosen is not None:
        result["embedding"] = chosen
    return result

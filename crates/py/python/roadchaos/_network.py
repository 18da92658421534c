"""Recurrence networks: ``recurrence_network`` (``roadchaos rqa --network``)."""

from __future__ import annotations

from typing import Any, Dict

from . import _roadchaos as _rs
from ._docs import _RAISES, _RQA_OPTIONS, _SERIES, ArrayLike, _with_doc
from ._embedding import _resolve


@_with_doc(
    series=_SERIES,
    options=_RQA_OPTIONS,
    raises=_RAISES.rstrip("\n")
    + """
    MemoryError
        ``errors.TooMuchMemory``: the links would take more than ``max_bytes``.

""",
)
def recurrence_network(x: ArrayLike, **options: Any) -> Dict[str, Any]:
    """The recurrence network of a series and its measures.

    The points are the nodes and the recurrences the links (no self-loops, none with
    ``|i - j|`` below the diagonal Theiler window or 1), in the profile's conventions
    (pyunicorn: ``d < eps``). The same numbers and names as ``roadchaos rqa --network``.

    Parameters
    ----------
    {series}
    {options}
    paths : bool, optional
        Also the shortest paths: the average path length over connected pairs, the diameter
        and each node's betweenness (one breadth-first search per node).
    max_bytes : int, optional
        Refuse a network whose links need more (default 2**31; 8 bytes per link).

    Returns
    -------
    dict
        ``network_theiler``, ``links``, ``link_density``, ``mean_degree``, ``max_degree``,
        ``triangles``, ``transitivity``, ``transitivity_dimension`` (ln T / ln(3/4)),
        ``global_clustering``, ``assortativity`` (None where undefined); with ``paths=True``
        ``average_path_length``, ``diameter``, ``connected_pairs``, ``max_betweenness``; and
        per node ``degree``, ``local_clustering`` (0 below degree 2, as pyunicorn),
        ``betweenness``.

    {raises}
    Examples
    --------
    A circle's points: each node links to its neighbours along it, a chain of triangles.

    >>> import numpy as np, roadchaos as rc
    >>> t = 2 * np.pi * np.arange(200) / 200
    >>> n = rc.recurrence_network(np.column_stack([np.cos(t), np.sin(t)]), eps=0.07, paths=True)
    >>> n["links"], n["max_degree"], round(n["transitivity"], 4), n["diameter"]
    (400, 4, 0.5, 50)

    References
    ----------
    R. V. Donner, Y. Zou, J. F. Donges, N. Marwan, J. Kurths, Recurrence networks - a novel
    paradigm for nonlinear time series analysis, New J. Phys. 12, 033025 (2010); the
    transitivity dimension: J. F. Donges et al., Phys. Rev. E 85, 046105 (2012).
    """
    _resolve(x, options)
    return _rs.recurrence_network(x, **options)

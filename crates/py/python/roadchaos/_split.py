"""Split runs of an exact RQA: ``rqa_part`` (one part of the matrix, on any machine) and
``merge_rqa_parts`` (every part into the whole's result, bit for bit)."""

from __future__ import annotations

from typing import Any, Dict, Optional, Sequence

from . import _roadchaos as _rs
from ._docs import _RAISES, _RQA_OPTIONS, _RQA_REFERENCES, _SERIES, ArrayLike, _with_doc
from ._embedding import _resolve


@_with_doc(series=_SERIES, options=_RQA_OPTIONS, raises=_RAISES, references=_RQA_REFERENCES)
def rqa_part(x: ArrayLike, part: int, parts: int, y: Optional[ArrayLike] = None, **options: Any) -> bytes:
    """One part of an exact RQA split over processes or machines.

    The matrix is cut into ``parts`` bands of columns of nearly equal work; each part holds
    its lines and the open ends of the lines that cross its borders, so that
    ``merge_rqa_parts`` joins them into the single run's result exactly. The parts are
    independent: run them as the tasks of a job array (``roadchaos rqa --tile i/n`` does the
    same from the command line). A threshold given by ``rr`` is searched by every part
    (``O(N^2)`` each): for a large run find it once (``epsilon_for_recurrence_rate``) and give
    every part that ``eps``.

    Parameters
    ----------
    {series}
    part, parts : int
        This part's index (0 to ``parts - 1``) and the number of parts.
    y : array_like, optional
        The second series of a cross-recurrence analysis.
    {options}

    Returns
    -------
    bytes
        The part in the command line's part file format (``roadchaos-rqa-part 4``: a line
        naming the format, a line of JSON with the part's layout, the deflated numbers, a
        SHA-256 of all of it; a few bytes per line that crosses the part's borders): write it
        anywhere, merge it later.

    {raises}
    Examples
    --------
    >>> import numpy as np, roadchaos as rc
    >>> x = np.sin(0.3 * np.arange(1500))
    >>> parts = [rc.rqa_part(x, i, 3, dim=2, delay=3, eps=0.1) for i in range(3)]
    >>> merged, whole = rc.merge_rqa_parts(parts), rc.rqa(x, dim=2, delay=3, eps=0.1)
    >>> all(merged[k] == whole[k] for k in rc.MEASURES)
    True

    {references}
    """
    _resolve(x, options)
    return _rs.rqa_part(x, int(part), int(parts), y, **options)


def merge_rqa_parts(parts: Sequence[bytes]) -> Dict[str, Any]:
    """The analysis of the whole matrix from every part of a split run.

    Parameters
    ----------
    parts : sequence of bytes
        The parts ``rqa_part`` returned (or the files ``roadchaos rqa --tile i/n --partial
        DIR`` wrote, read as bytes), every index once, in any order. They are decoded one at
        a time, in band order.

    Returns
    -------
    dict
        What ``rqa`` (or ``cross_rqa``) returns for the whole, bit for bit.

    Raises
    ------
    ValueError
        ``errors.InvalidArgument``: bytes that are not a part or do not match their digest, a
        part missing or given twice, parts of different analyses, a damaged part.

    Examples
    --------
    >>> import numpy as np, roadchaos as rc
    >>> x = np.cos(0.2 * np.arange(800))
    >>> parts = [rc.rqa_part(x, i, 2, dim=2, delay=4, rr=0.05) for i in (1, 0)]
    >>> rc.merge_rqa_parts(parts)["RR"] == rc.rqa(x, dim=2, delay=4, rr=0.05)["RR"]
    True

    References
    ----------
    The method: docs/cluster.md ("An exact RQA as a job array").
    """
    return _rs.merge_rqa_parts([bytes(p) for p in parts])

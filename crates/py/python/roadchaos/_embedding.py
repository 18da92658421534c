"""The embedding choice: ``embedding`` (the delay from the mutual information, the dimension by
false nearest neighbours, with their curves) and the ``dim="auto"``, ``delay="auto"`` of every
RQA function, which it resolves before the analysis."""

from __future__ import annotations

from typing import Any, Dict, Optional, Union

import numpy as np

from . import _roadchaos as _rs
from . import errors
from ._docs import _RAISES, ArrayLike, _with_doc


def _series(x: ArrayLike, what: str) -> Any:
    v = np.asarray(x, dtype=float)
    if v.ndim != 1:
        raise errors.InvalidArgument(
            f"{what}: the embedding is chosen for a 1-D series; this array has shape {v.shape}"
        )
    return v


@_with_doc(raises=_RAISES)
def embedding(x: ArrayLike, dim: Union[int, str] = "auto", delay: Union[int, str] = "auto") -> Dict[str, Any]:
    """A delay embedding for a scalar series, chosen from it, with the evidence.

    The delay is the first minimum of the mutual information (16 bins) above its noise floor,
    else the first lag at which the autocorrelation falls to 1/e; the dimension is the first
    with at most 1 % false nearest neighbours (Kennel et al.: rtol 10, atol 2) at that
    delay, searched on the first 4000 samples. The choice of ``roadchaos rqa --dim auto
    --delay auto``; every RQA function takes ``dim="auto"``, ``delay="auto"`` and makes it.

    Parameters
    ----------
    x : array_like
        A 1-D series.
    dim, delay : int or "auto", optional
        Give one to choose only the other ("auto" both by default).

    Returns
    -------
    dict
        ``dim`` and ``delay`` (samples); for a chosen delay ``delay_rule``
        (``"mutual-information-minimum"`` or ``"autocorrelation-1/e"``),
        ``mutual_information`` (nats, lag 0 to ``max_lag``), ``autocorrelation``, ``bins``,
        ``max_lag``; for a chosen dimension ``false_neighbours`` (the fraction in dimensions
        1, 2, ...), ``false_fraction`` and ``search_samples``.

    {raises}
    Examples
    --------
    >>> import numpy as np, roadchaos as rc
    >>> t = 0.05 * np.arange(4000)
    >>> e = rc.embedding(np.sin(t) + 0.5 * np.sin(2.3 * t))
    >>> e["dim"], e["delay"], e["delay_rule"]
    (3, 20, 'mutual-information-minimum')
    >>> e["false_neighbours"][:3].round(3).tolist()  # false neighbours in 1, 2, 3 dimensions
    [0.996, 0.283, 0.01]

    References
    ----------
    A. M. Fraser, H. L. Swinney, Independent coordinates for strange attractors from mutual
    information, Phys. Rev. A 33, 1134 (1986); M. B. Kennel, R. Brown, H. D. I. Abarbanel,
    Determining embedding dimension for phase-space reconstruction using a geometrical
    construction, Phys. Rev. A 45, 3403 (1992).
    """
    return _rs.embedding(_series(x, "x").tolist(), dim=dim, delay=delay)


def _resolve(x: ArrayLike, options: Dict[str, Any]) -> Optional[Dict[str, Any]]:
    """Replaces ``dim="auto"`` or ``delay="auto"`` in ``options`` by the choice for ``x``;
    returns the choice (None when both were given)."""
    dim, delay = options.get("dim"), options.get("delay")
    if "auto" not in (dim, delay):
        return None
    if hasattr(x, "to_numpy"):
        x = x.to_numpy()
    chosen = _rs.embedding(
        _series(x, "dim='auto', delay='auto'").tolist(),
        dim="auto" if dim is None else dim,
        delay="auto" if delay is None else delay,
    )
    options["dim"], options["delay"] = chosen["dim"], chosen["delay"]
    return chosen

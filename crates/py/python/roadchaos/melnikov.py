"""Melnikov critical amplitudes (Sec. 2 of Borowiec & Litak, Eqs 9-18)."""

from __future__ import annotations

from typing import Any, Union

import numpy as np
import numpy.typing as npt

from . import _roadchaos as _rs


def critical(omega: Union[float, npt.ArrayLike], **options: Any) -> Union[float, npt.NDArray[np.float64]]:
    """The critical forcing amplitude at each ``omega``, by Melnikov's criterion.

    Above it the stable and unstable manifolds of the saddle cross: the transition to chaos
    or escape.

    Parameters
    ----------
    omega : float or array_like of float
        The forcing frequencies.
    curve : {"corrected", "printed"}, optional
        ``"corrected"`` (default: the derivation with the correct heteroclinic orbit) or
        ``"printed"`` (Eq. 18 as printed, what Fig. 4 plots).
    variant : {"printed", "derived"}, optional
        Which Eq. 8, for the corrected curve.
    model : {"quarter-car", "helmholtz"}, optional
        The oscillator (``beta``, the Helmholtz-Thompson damping, default 0.1).

    Returns
    -------
    float or numpy.ndarray
        A float for a float, an array of ``omega``'s shape for an array.

    Raises
    ------
    ValueError
        A bad value, named with the reason.
    TypeError
        An unknown keyword.

    Examples
    --------
    >>> import roadchaos as rc
    >>> round(rc.melnikov.critical(1.5), 10)
    0.0001002333
    >>> rc.melnikov.critical([1.0, 2.0]).shape
    (2,)

    References
    ----------
    M. Borowiec, G. Litak, Transition to chaos and escape phenomenon in two degrees of freedom
    oscillator with a kinematic excitation, Sec. 2, Eqs 9-18 (errata: docs/errata.md).
    """
    w = np.asarray(omega, dtype=np.float64)
    values = _rs.melnikov_critical([float(v) for v in w.ravel()], **options)
    return float(values[0]) if w.ndim == 0 else values.reshape(w.shape)

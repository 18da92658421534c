"""Melnikov critical amplitudes (Sec. 2 of Borowiec & Litak, Eqs 9-18)."""

from __future__ import annotations

from typing import Any, Union

import numpy as np

from . import _roadchaos as _rs


def critical(omega: Union[float, Any], **options: Any):
    """The critical forcing amplitude at each ``omega`` (a float for a float, an array of the
    same shape for an array).

    curve: ``"corrected"`` (default: the derivation with the correct heteroclinic orbit) or
        ``"printed"`` (Eq. 18 as printed, what Fig. 4 plots).
    variant: which Eq. 8 (``"printed"`` or ``"derived"``), for the corrected curve.
    model: ``"quarter-car"`` or ``"helmholtz"`` (with ``beta``, default 0.1).
    """
    w = np.asarray(omega, dtype=np.float64)
    values = _rs.melnikov_critical([float(v) for v in w.ravel()], **options)
    return float(values[0]) if w.ndim == 0 else values.reshape(w.shape)

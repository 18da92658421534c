"""The package's shared plumbing: the docstring blocks that several functions share, the
decorator that fills them in, and the ``pandas`` conversion of a table (pandas imported only
then)."""

from __future__ import annotations

from typing import Any, Callable, Dict, Optional, TypeVar

ArrayLike = Any

_RQA_OPTIONS = """    dim, delay : int or "auto", optional
        The time-delay embedding of a 1-D series (m, and tau in samples); ``"auto"`` chooses
        them as ``embedding`` does, and a dict result holds the choice as ``embedding``.
    eps, eps_std, eps_diameter, rr : float
        The threshold rule, exactly one: a fixed epsilon, a fraction of the data's standard
        deviation, a fraction of the phase-space diameter, or the exact epsilon of this
        recurrence rate.
    norm : {"euclidean", "maximum", "max", "manhattan"}, optional
        The distance of two points.
    profile : str, optional
        The conventions of a tool (``PROFILES``); the options below override them.
    lmin, vmin, wmin : int, optional
        The shortest diagonal, vertical and white vertical line counted.
    theiler : int, optional
        The Theiler window of RR, diagonal and vertical lines at once (``theiler_rr``,
        ``theiler_diagonal``, ``theiler_vertical`` one by one): excludes ``|i - j| < w``.
    trend_border : int, optional
        The outermost diagonals left out of TREND (10).
    strict : bool, optional
        ``d < eps`` instead of ``d <= eps``.
    entropy_all_lines, exclude_border_lines, exclude_border_white : bool, optional
        The entropy and border rules.
    engine : {"matrix-free", "dense"}, optional
        ``"matrix-free"`` (default, ``O(N)`` memory) or the dense reference (the same numbers).
    threads : int, optional
        Worker threads for this call (default: every core, or ``RAYON_NUM_THREADS``).
"""

_SERIES = """    x : array_like
        A 1-D series (embedded with ``dim`` and ``delay``) or a 2-D array of points, one per
        row: a list, a NumPy array (float64 or float32, others converted; any memory order)
        or a pandas object.
"""

_RQA_REFERENCES = """    References
    ----------
    N. Marwan, M. C. Romano, M. Thiel, J. Kurths, Recurrence plots for the analysis of complex
    systems, Phys. Rep. 438, 237 (2007). The conventions of each profile: docs/rqa.md.
"""


_RAISES = """    Raises
    ------
    ValueError
        ``errors.InvalidArgument``: a bad value, named with the reason (``eps=-1.0: must be
        finite and > 0``).
    TypeError
        ``errors.InvalidType``: an unknown keyword.
    KeyboardInterrupt
        Ctrl-C during the call: most calls stop within a moment (the package's docstring
        names the few that finish their integration first).

"""

_F = TypeVar("_F", bound=Callable[..., Any])


def _with_doc(**blocks: str) -> Callable[[_F], _F]:
    """Fills the ``{name}`` lines of a docstring with the shared blocks above."""

    def wrap(f: _F) -> _F:
        doc = f.__doc__ or ""
        for name, text in blocks.items():
            doc = doc.replace("    {" + name + "}\n", text)
        f.__doc__ = doc
        return f

    return wrap


def _frame(table: Dict[str, Any], attrs: Optional[Dict[str, Any]] = None) -> Any:
    try:
        import pandas as pd  # type: ignore[import-untyped]
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError("as_frame=True needs pandas: pip install pandas") from e
    frame = pd.DataFrame(table)
    if "class" in frame:
        frame["class"] = frame["class"].astype("category")
    if attrs:
        frame.attrs.update(attrs)
    return frame


_MODEL_OPTIONS = """    model : str, optional
        ``"quarter-car"`` (the paper's Eqs 7-8, state y, v, x2, dx2/dtau), ``"helmholtz"``
        (x'' + beta x' + x - x^2 = a sin(omega t), state x, v), or the path of a model file
        of 2 to 4 states (TOML, docs/models.md; a ValueError names a bad file's line and
        column).
    model_text : str, optional
        A model file's text instead of its path.
    parameters : dict, optional
        A model file's parameters changed from their defaults, ``{"beta": 0.2}``.
    variant : {"printed", "derived"}, optional
        The quarter car's Eq. 8.
    beta : float, optional
        Helmholtz-Thompson's damping (0.1).
"""

_PAPER = """    References
    ----------
    M. Borowiec, G. Litak, Transition to chaos and escape phenomenon in two degrees of freedom
    oscillator with a kinematic excitation (the paper this package reproduces; its errata in
    docs/errata.md).
"""

_MODEL_DOC = dict(model=_MODEL_OPTIONS, raises=_RAISES, references=_PAPER)

"""The exceptions of ``roadchaos``: each is a ``RoadchaosError`` and the built-in exception a
Python user already catches, and carries the command line's message, with the option named as
a keyword (``eps=-1.0: must be finite and > 0`` where ``roadchaos rqa`` says ``--eps -1``).

>>> import roadchaos as rc
>>> try:
...     rc.rqa([1.0, 2.0, 3.0], eps=-1.0)
... except ValueError as e:  # or rc.errors.InvalidArgument, or rc.errors.RoadchaosError
...     print(type(e).__name__, e)
InvalidArgument eps=-1.0: must be finite and > 0
"""

__all__ = ["RoadchaosError", "InvalidArgument", "InvalidType", "TooMuchMemory", "ComputationFailed"]


class RoadchaosError(Exception):
    """Every exception this package raises (but ``KeyboardInterrupt`` on Ctrl-C)."""


class InvalidArgument(RoadchaosError, ValueError):
    """A bad value: out of range, the wrong length, a model file that does not parse (with its
    line and column), an option that does not apply to the others given."""


class InvalidType(RoadchaosError, TypeError):
    """An unknown keyword option (the message lists the known ones) or an input that is not an
    array of numbers."""


class TooMuchMemory(RoadchaosError, MemoryError):
    """The call would need more memory than its limit (``max_bytes=``, where a function has
    one) or than this machine's address space; refused before the work starts."""


class ComputationFailed(RoadchaosError, RuntimeError):
    """Valid arguments, no answer: a Newton correction or a continuation that does not
    converge, an orbit that escapes where a periodic orbit was to be followed."""

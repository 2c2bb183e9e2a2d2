"""Input validation shared by every layer: :class:`ParameterError` and the finite/positive checks.

Every bad input of the library raises :class:`ParameterError` (a ``ValueError``) with a
one-line message that names the value; the command line turns it into exit status 2.
"""

from __future__ import annotations

import math

__all__ = [
    "ParameterError",
]


class ParameterError(ValueError):
    """A non-physical or out-of-domain parameter value; the message names it."""


def _finite(name: str, value: float) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ParameterError(f"{name} must be a number, got {value!r}") from None
    if not math.isfinite(v):
        raise ParameterError(f"{name} must be finite, got {value!r}")
    return v


def check_positive(name: str, value: float) -> float:
    """Return ``value`` as float, raising :class:`ParameterError` unless it is > 0."""
    v = _finite(name, value)
    if v <= 0.0:
        raise ParameterError(f"{name} must be > 0, got {value!r}")
    return v


def check_nonnegative(name: str, value: float) -> float:
    """Return ``value`` as float, raising :class:`ParameterError` unless it is >= 0."""
    v = _finite(name, value)
    if v < 0.0:
        raise ParameterError(f"{name} must be >= 0, got {value!r}")
    return v

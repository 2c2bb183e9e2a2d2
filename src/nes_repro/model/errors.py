"""Input validation shared by every layer: :class:`ParameterError` and the finite/positive checks.

Every bad input of the library raises :class:`ParameterError` (a ``ValueError``) with a
one-line message that names the value; the command line turns it into exit status 2.
"""

from __future__ import annotations

import math
import re

__all__ = [
    "IntegrationError",
    "NumericalError",
    "ParameterError",
    "WorkLimitError",
    "check_finite",
    "check_nonnegative",
    "check_positive",
    "plain_numbers",
]


#: numpy scalar reprs (``np.float64(0.5)``, ``np.int64(3)``, ``np.True_``) inside a message.
_NUMPY_REPR = re.compile(r"\bnp\.(?:float|int|uint|complex)\d*\(([^()]*)\)|\bnp\.(True|False)_")


def plain_numbers(message: str) -> str:
    """``message`` with numpy scalar reprs shown as plain numbers (``np.float64(2.0)`` -> ``2.0``)."""
    return _NUMPY_REPR.sub(lambda m: m.group(1) if m.group(1) is not None else m.group(2), message)


class ParameterError(ValueError):
    """A non-physical or out-of-domain parameter value; the message names it.

    Messages are formatted with ``!r`` in many places; a numpy scalar there would show as
    ``np.float64(...)``, so the message is cleaned once, here, for every raiser.
    """

    def __init__(self, message: object = "", *args: object) -> None:
        super().__init__(plain_numbers(str(message)), *args)


class WorkLimitError(ParameterError):
    """A run refused by a cost guard (estimated over its limit without ``--force``): a refusal
    of the whole command, never the answer of one cell of a map."""


class NumericalError(ArithmeticError):
    """A computation that cannot be completed to its stated precision (no root in a bracket,
    a non-finite intermediate): a numerical failure of one quantity, not a bad input.

    Callers that null a quantity on failure catch this type (with
    :class:`ParameterError`), never a bare ``ValueError``.
    """

    def __init__(self, message: object = "", *args: object) -> None:
        super().__init__(plain_numbers(str(message)), *args)


class IntegrationError(NumericalError):
    """An integration failed numerically (a non-finite state below the amplitude bound)."""


def check_finite(name: str, value: float) -> float:
    """Return ``value`` as float, raising :class:`ParameterError` unless it is a finite number.

    Parameters
    ----------
    name : str
        The parameter's name, for the message.
    value : float
        The value to check (anything ``float()`` accepts).

    Returns
    -------
    float

    Raises
    ------
    ParameterError
        Naming ``name`` and ``value``: not a number, or ``nan`` / ``inf``.
    """
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ParameterError(f"{name} must be a number, got {value!r}") from None
    if not math.isfinite(v):
        raise ParameterError(f"{name} must be finite, got {value!r}")
    return v


def check_positive(name: str, value: float) -> float:
    """Return ``value`` as float, raising :class:`ParameterError` unless it is > 0."""
    v = check_finite(name, value)
    if v <= 0.0:
        raise ParameterError(f"{name} must be > 0, got {value!r}")
    return v


def check_nonnegative(name: str, value: float) -> float:
    """Return ``value`` as float, raising :class:`ParameterError` unless it is >= 0."""
    v = check_finite(name, value)
    if v < 0.0:
        raise ParameterError(f"{name} must be >= 0, got {value!r}")
    return v

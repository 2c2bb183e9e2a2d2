"""The value-or-reason collector behind :func:`nes_repro.theory.predict.predict`.

Every quantity of a prediction is either a value or ``None`` with the reason it does not
exist; a numerical failure in one quantity nulls that quantity only.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from nes_repro.model.errors import NumericalError, ParameterError
from nes_repro.theory.roots import Root

__all__ = ["NUMERIC_ERRORS", "Collector", "warnings_of"]

#: A quantity that fails with one of these is nulled with the reason; anything else (a bug)
#: propagates. ``NumericalError`` is the deliberate type of the root finders; a bare
#: ``ValueError`` is not caught.
NUMERIC_ERRORS = (ParameterError, NumericalError, ArithmeticError, np.linalg.LinAlgError)


class Collector:
    """Values and the reason of every null."""

    def __init__(self) -> None:
        self.out: dict[str, Any] = {}
        self.reasons: dict[str, str] = {}
        self.notes: list[str] = []

    def put(self, key: str, value: Any, reason: str | None = None) -> None:
        if isinstance(value, (float, np.floating)):
            value = float(value)
            if not math.isfinite(value):
                value = None
        self.out[key] = value
        if value is None:
            self.reasons[key] = reason or "not computed"

    def null(self, keys, reason: str) -> None:
        for k in keys:
            self.put(k, None, reason)

    def root(self, key: str, r: Root) -> None:
        self.put(key, r.value if r.ok else None, r.reason)

    def guarded(self, keys, fn) -> None:
        """``fn()`` returns the values of ``keys``; a numerical failure nulls them all."""
        try:
            vals = fn()
        except NUMERIC_ERRORS as err:
            self.null(keys, f"numerical failure: {err}")
            return
        for k, v in zip(keys, vals):
            if isinstance(v, tuple):
                self.put(k, *v)
            else:
                self.put(k, v)


def warnings_of(reasons: dict[str, str], silent: set[str]) -> list[str]:
    """One warning per distinct reason, naming the keys it nulls."""
    by_reason: dict[str, list[str]] = {}
    for k, r in reasons.items():
        if k not in silent:
            by_reason.setdefault(r, []).append(k)
    return [f"{', '.join(ks)}: {r}" for r, ks in by_reason.items()]

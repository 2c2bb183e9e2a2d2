"""The reproduction check: measure every claim of the registry and give a verdict.

The registry (``config/claims.yaml``) states each claim, its criterion and the expected
verdict; this module holds one measuring function per claim id.  Each function reads the
pipeline intermediates it needs (through :class:`ClaimInputs`) and returns the measured
numbers and a verdict: ``reproduced``, ``partly`` or ``not_reproduced``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import xarray as xr

from nes_repro.pipeline.io import read_dataset

__all__ = [
    "ClaimInputs",
]

VERDICTS = ("reproduced", "partly", "not_reproduced")
_REQUIRED = ("id", "source", "statement", "measure", "criterion", "why", "expected_verdict")


@dataclass
class ClaimInputs:
    """Paths of the intermediates, loaded on first use.

    Keys: ``model``, ``limits``, ``optimal_damping``, ``fig04``, ``fig05``, ``law05``,
    ``jump_scaling`` and ``sweeps`` (a list of paths).
    """

    paths: Mapping[str, Any]
    _cache: dict[str, Any] = field(default_factory=dict)

    def __getitem__(self, key: str) -> Any:
        if key not in self._cache:
            p = self.paths[key]
            self._cache[key] = (
                [read_dataset(x) for x in p] if isinstance(p, (list, tuple)) else read_dataset(p)
            )
        return self._cache[key]

    def sweep(self, system: str, eps: float) -> xr.Dataset | None:
        for ds in self["sweeps"]:
            if ds.attrs["system"] == system and math.isclose(float(ds.attrs["eps"]), eps, rel_tol=1e-9):
                return ds
        return None

    def ab(self) -> tuple[complex, complex]:
        m = self["model"]
        return complex(float(m.a_re), float(m.a_im)), complex(float(m.b_re), float(m.b_im))


def _verdict(flags: list[bool]) -> str:
    if all(flags):
        return "reproduced"
    return "partly" if any(flags) else "not_reproduced"

"""Inputs of the reproduction check: the pipeline intermediates a claim is measured on.

The registry (``config/claims.yaml``) states each claim, its criterion, the verdict rule
and the expected verdict; the measuring functions (``nes_repro.claims.measures*``) read
the intermediates through :class:`ClaimInputs` and return judged points
(:mod:`nes_repro.claims.pointwise`).
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr
import yaml

from nes_repro.claims.pointwise import VERDICTS
from nes_repro.model.errors import ParameterError
from nes_repro.pipeline.io import read_dataset
from nes_repro.simulate.limit_search import LimitSettings
from nes_repro.simulate.local_check import reproducible_band
from nes_repro.theory.scaling_law import rho_eps_U, rho_eps_U_asymptotic
from nes_repro.theory.zeroth_order import mitigation_limit_zeroth_order

__all__ = [
    "ClaimInputs",
    "INPUT_FILES",
    "MeasureError",
    "NotEvaluated",
    "limit_flag",
    "read_claim_records",
    "search_rtol",
]


class NotEvaluated(Exception):
    """The configuration that ran holds no data for this claim (an eps, a sweep, an input).

    The claim is reported "not evaluated here" with this reason, never given a verdict.
    """


class MeasureError(RuntimeError):
    """A measuring function raised: the claims step fails, naming the claims and the errors."""


# the eps of Fig. 6 (its caption): a claim about the figure is evaluated on all four or not at all
FIG6_EPS = (0.001, 0.005, 0.02, 0.1)

# key -> evidence file (relative to the project root), as the claims rule passes them
INPUT_FILES = {
    "model": "results/model/wing_reduction.nc",
    "limits": "results/analytics/mitigation_limits.nc",
    "optimal_damping": "results/analytics/optimal_damping.nc",
    "law05": "results/analytics/scaling_law_fig05.nc",
    "theta_rho": "results/analytics/theta_rho.nc",
    "normal_form": "results/sims/normal_form.nc",
    "fig04": "results/sims/fig04_regimes.nc",
    "fig05": "results/sims/fig05_slow_flow.nc",
    "jump_scaling": "results/sims/jump_scaling.nc",
    "sweeps": "results/sweeps/limits_{system}_eps{eps}.nc",
    "fold_passage": "results/claims/fold_passage.nc",
    "fig04_theory": "results/claims/fig04_theory.nc",
    "fig04_nespar": "results/claims/fig04_nespar.nc",
    "paired_runs": "results/claims/paired_runs.nc",
    "smr_bound": "results/claims/smr_bound.nc",
    "eps_terms": "results/claims/eps_terms.nc",
    "se2_bound": "results/claims/se2_bound.nc",
    "slow_parts": "results/claims/slow_parts.nc",
    "limit_regimes": "results/claims/limit_regimes.nc",
}


@dataclass
class ClaimInputs:
    """Paths of the intermediates (keys of :data:`INPUT_FILES`), loaded on first use."""

    paths: Mapping[str, Any]
    _cache: dict[str, Any] = field(default_factory=dict)

    @classmethod
    def from_results(cls, results_dir: str | Path) -> ClaimInputs:
        """Inputs from a ``results/`` directory laid out as :data:`INPUT_FILES` (any profile)."""
        root = Path(results_dir)
        paths: dict[str, Any] = {
            k: str(root / v.removeprefix("results/")) for k, v in INPUT_FILES.items() if k != "sweeps"
        }
        paths["sweeps"] = sorted(str(p) for p in root.glob("sweeps/limits_*.nc"))
        return cls(paths)

    def __getitem__(self, key: str) -> Any:
        if key not in self._cache:
            if key not in self.paths:
                raise NotEvaluated(f"the intermediate {key!r} was not given to the claims step")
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

    def fig6_eps(self, *systems: str) -> list[float]:
        """The eps of Fig. 6 (:data:`FIG6_EPS`), once every ``systems`` sweep holds them all.

        Raises :class:`NotEvaluated` naming the missing sweeps otherwise: a claim about the
        whole figure is not judged on a part of it.
        """
        missing = [f"{s} at eps = {e:g}" for s in systems for e in FIG6_EPS if self.sweep(s, e) is None]
        if missing:
            raise NotEvaluated(
                f"Fig. 6 sweeps missing in this configuration (fig06.eps): {', '.join(missing)}"
            )
        return list(FIG6_EPS)

    def band(self, system: str, eps: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """``(mu, rho_limit, lo, hi)`` of one sweep; ``[lo, hi]`` is the uncertainty band.

        The band is the search bracket (last harmless, first harmful rho) widened to the
        non-monotone interleaving band where harmless and harmful rho alternate
        (``rho_lo``, ``rho_hi`` of :func:`nes_repro.pipeline.sweeps.limit_sweep_dataset`),
        then by what another machine may move it
        (:func:`nes_repro.simulate.local_check.reproducible_band`), so that a point decided
        here is decided on any machine.
        Raises :class:`NotEvaluated` when the configuration has no such sweep.
        """
        ds = self.sweep(system, eps)
        if ds is None:
            raise NotEvaluated(f"no {system} sweep at eps = {eps:g} in this configuration (fig06.eps)")
        lim = ds.rho_limit.values.astype(float)
        lo = ds.rho_lo.values if "rho_lo" in ds else lim
        hi = ds.rho_hi.values if "rho_hi" in ds else ds.rho_harmful.values if "rho_harmful" in ds else lim
        lo, hi = reproducible_band(
            np.fmin(lo, lim),
            np.fmax(hi, lim),
            limit_flag(ds, "non_monotone", lim.shape),
            limit_flag(ds, "roundoff_sensitive", lim.shape),
            search_rtol(ds),
        )
        return ds.mu.values.astype(float), lim, lo, hi

    def ab(self) -> tuple[complex, complex]:
        m = self["model"]
        return complex(float(m.a_re), float(m.a_im)), complex(float(m.b_re), float(m.b_im))

    def alpha(self) -> float:
        """alpha of the Fig. 6 study (``xi_h / omega^2``, eq:parammualp)."""
        if "limits" in self.paths:
            return float(self["limits"].attrs["alpha"])
        return 5.0 / float(self["model"].omega) ** 2

    def predictions(self, eps: float, mu: np.ndarray) -> dict[str, np.ndarray]:
        """The three theoretical limits evaluated at the simulated ``mu`` themselves.

        Evaluated, not interpolated from the analytic grid, so that a coarse grid (quick
        profile) adds no interpolation error; root-finder tolerance 1e-12 (exact on the
        scale of the limits' bands, >= 1e-4).
        """
        a, b = self.ab()
        return _predictions(a, b, self.alpha(), float(eps), tuple(float(m) for m in mu))


def limit_flag(ds: xr.Dataset, name: str, shape: tuple[int, ...]) -> np.ndarray:
    """A flag of the limits of a dataset (``non_monotone``, ``roundoff_sensitive``) as
    booleans; all False, of ``shape``, where the dataset does not record it."""
    return ds[name].values.astype(int) != 0 if name in ds else np.zeros(shape, bool)


def search_rtol(ds: xr.Dataset) -> float:
    """The limit search's grid step (``search`` attribute of a limit dataset; the search's
    default where a dataset does not record it)."""
    return float(json.loads(ds.attrs.get("search", "{}")).get("rtol", LimitSettings().rtol))


@lru_cache(maxsize=64)
def _predictions(a: complex, b: complex, alpha: float, eps: float, mus: tuple[float, ...]) -> dict:
    return {
        "solved": np.array([rho_eps_U(a, b, m, alpha, eps) for m in mus]),
        "asym": np.array([rho_eps_U_asymptotic(a, b, m, alpha, eps) for m in mus]),
        "zeroth": np.array([mitigation_limit_zeroth_order(a, b, m) for m in mus]),
    }


def read_claim_records(
    path: str | Path,
    required: tuple[str, ...],
    measures: Mapping[str, Any],
    where: str,
    check: Any = None,
) -> dict[str, Any]:
    """Read a claims registry file and validate what every registry shares.

    Each record has the ``required`` keys, valid expected verdicts (``expected_verdict`` and
    the optional ``expected_verdict_quick``), a unique id and a measuring function in
    ``measures``; ``check(record)`` adds the registry's own rules.  Returns the parsed YAML.
    """
    with open(path) as fh:
        doc = yaml.safe_load(fh)
    if not isinstance(doc, dict) or not isinstance(doc.get("claims"), list):
        raise ParameterError(f"{path}: expected a mapping with a 'claims' list")
    seen = set()
    for c in doc["claims"]:
        missing = [k for k in required if k not in c]
        if missing:
            raise ParameterError(f"{path}: claim {c.get('id')!r} lacks {missing}")
        for key in ("expected_verdict", "expected_verdict_quick"):
            if key in c and c[key] not in VERDICTS:
                raise ParameterError(f"claim {c['id']}: {key} {c[key]!r} not in {VERDICTS}")
        if c["id"] in seen:
            raise ParameterError(f"duplicate claim id {c['id']!r}")
        if c["id"] not in measures:
            raise ParameterError(f"claim {c['id']!r} has no measuring function in {where}")
        if check is not None:
            check(c)
        seen.add(c["id"])
    return doc

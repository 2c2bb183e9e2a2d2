"""Measured laws of the validity atlas: new claims, beyond the paper.

The registry ``config/claims_atlas.yaml`` has the same record shape as
``config/claims.yaml`` (``id, source, statement, measure, criterion, why,
expected_verdict``) plus ``beyond_paper: true``; this module holds one measuring function
per claim id, each reading the merged atlas (:func:`nes_repro.pipeline.atlas.merge_atlas`)
and the ``atlas.claims`` config block, and :func:`write_atlas_report` writes
``results/atlas/claims.json`` and the "Beyond the paper" report.

Error model
-----------
Every simulated limit is an interval (its harmless/harmful band), so every relative error
is an interval ``[abs_err_min, abs_err_max]`` of ``|err|``.  A power-law fit uses only the
points where the error is *resolved*: ``abs_err_min > 0`` and
``abs_err_max <= 2 abs_err_min`` (the band changes the error by less than a factor 2);
the others are listed by eps.  "Within 5 %" is decided per grid point: pass when
``abs_err_max <= 0.05``, fail when ``abs_err_min > 0.05`` (or the law is undefined),
undecided otherwise.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr
from scipy import stats

from nes_repro._atomic import atomic_write_text
from nes_repro._json import to_jsonable
from nes_repro.claims.pointwise import extremum_index
from nes_repro.claims.registry import limit_flag, read_claim_records, search_rtol
from nes_repro.model.errors import ParameterError
from nes_repro.pipeline.atlas import LAWS, abs_error_bounds, relative_error_bounds
from nes_repro.simulate.local_check import reproducible_band

__all__ = [
    "fit_power_law",
    "ATLAS_MEASURES",
    "load_atlas_registry",
    "evaluate_atlas_claims",
    "write_atlas_report",
]

VERDICTS = ("reproduced", "partly", "not_reproduced")
_REQUIRED = ("id", "source", "statement", "measure", "criterion", "why", "expected_verdict")
#: A power law "holds" when the exponent's 95 % interval is this narrow ...
CI_HALF_WIDTH_MAX = 0.1
#: ... every fitted point lies within this factor of the fitted law ...
RESIDUAL_FACTOR_MAX = 1.5
#: ... and at least this many resolved points were fitted.
N_FIT_MIN = 6
#: Candidate exponents reported as inside / outside the interval.
CANDIDATES = {"1/3": 1 / 3, "1/2": 0.5, "2/3": 2 / 3, "1": 1.0}


def fit_power_law(x, y, level: float = 0.95) -> dict[str, Any]:
    """Least-squares fit ``log y = log C + p log x`` with a Student-t interval on ``p``.

    Returns
    -------
    dict
        ``exponent, ci_low, ci_high, prefactor, n, max_residual_factor`` (the largest
        ``max(y / fit, fit / y)`` over the points).
    """
    x, y = np.asarray(x, float), np.asarray(y, float)
    if x.size < 3 or np.any(x <= 0) or np.any(y <= 0):
        raise ParameterError(f"power-law fit needs >= 3 positive points, got {x.size}")
    res = stats.linregress(np.log(x), np.log(y))
    t = stats.t.ppf(0.5 + level / 2, x.size - 2)
    fit = res.intercept + res.slope * np.log(x)
    return {
        "exponent": float(res.slope),
        "ci_low": float(res.slope - t * res.stderr),
        "ci_high": float(res.slope + t * res.stderr),
        "prefactor": float(math.exp(res.intercept)),
        "n": int(x.size),
        "max_residual_factor": float(np.exp(np.max(np.abs(np.log(y) - fit)))),
    }


def _fit_mu(atlas: xr.Dataset, settings: Mapping[str, Any]) -> list[float]:
    mus = atlas.mu.values
    # half-way between two grid mu: the smaller one, on any machine
    return sorted({float(mus[extremum_index(np.abs(mus - m))]) for m in settings["fit_mu"]})


def _exponent_claim(atlas, settings, amin_of, amax_of) -> tuple[dict[str, Any], str]:
    """Power-law fit of a resolved |error| against eps at each fixed mu of the settings."""
    eps = atlas.eps.values
    keep_eps = eps <= settings["fit_eps_max"] * (1 + 1e-12)
    per_mu, flags = {}, []
    for m in _fit_mu(atlas, settings):
        amin, amax = amin_of(m), amax_of(m)
        resolved = keep_eps & (amin > 0) & (amax <= 2 * amin) & np.isfinite(amax)
        entry: dict[str, Any] = {
            "mu": m,
            "unresolved_eps": [float(e) for e in eps[keep_eps & ~resolved]],
        }
        if resolved.sum() >= 3:
            y = np.sqrt(amin[resolved] * amax[resolved])  # geometric centre of the interval
            fit = fit_power_law(eps[resolved], y)
            entry |= fit
            entry["eps_range"] = [float(eps[resolved].min()), float(eps[resolved].max())]
            entry["candidates_inside_ci"] = [
                k for k, v in CANDIDATES.items() if fit["ci_low"] <= v <= fit["ci_high"]
            ]
            holds = (
                fit["n"] >= N_FIT_MIN
                and (fit["ci_high"] - fit["ci_low"]) / 2 <= CI_HALF_WIDTH_MAX
                and fit["max_residual_factor"] <= RESIDUAL_FACTOR_MAX
            )
        else:
            entry["n"] = int(resolved.sum())
            holds = False
        entry["power_law_holds"] = bool(holds)
        per_mu[f"mu={m:.4g}"] = entry
        flags.append(holds)
    verdict = "reproduced" if all(flags) else ("partly" if any(flags) else "not_reproduced")
    return {"fits": per_mu}, verdict


def solved_error_exponent(atlas: xr.Dataset, settings: Mapping[str, Any]) -> tuple[dict[str, Any], str]:
    """Exponent of |rho^U_eps (solved eq:defNewrhoml) / full-order limit - 1| against eps."""
    sel = atlas.sel(law="solved", reference="full")
    return _exponent_claim(
        atlas,
        settings,
        lambda m: sel.abs_err_min.sel(mu=m).values,
        lambda m: sel.abs_err_max.sel(mu=m).values,
    )


def gap_exponent(atlas: xr.Dataset, settings: Mapping[str, Any]) -> tuple[dict[str, Any], str]:
    """Exponent of |slow-flow limit / full-order limit - 1| against eps."""
    if "abs_gap_min" not in atlas:
        raise ParameterError("the atlas lacks the slow-flow/full-order gap (needs both systems)")
    return _exponent_claim(
        atlas,
        settings,
        lambda m: atlas.abs_gap_min.sel(mu=m).values,
        lambda m: atlas.abs_gap_max.sel(mu=m).values,
    )


def solved_within_tolerance_eps(atlas: xr.Dataset, settings: Mapping[str, Any]) -> tuple[dict[str, Any], str]:
    """Largest eps up to which the solved law is within ``tolerance`` of the full order at every mu."""
    tol = float(settings["tolerance"])
    sel = atlas.sel(law="solved", reference="full")
    amin, amax = sel.abs_err_min.values, sel.abs_err_max.values  # (eps, mu)
    eps, mus = atlas.eps.values, atlas.mu.values
    passed = np.isfinite(amax) & (amax <= tol)
    failed = ~np.isfinite(amin) | (amin > tol)
    undecided = ~passed & ~failed
    row_pass = passed.all(axis=1)
    n_ok = int(np.argmin(row_pass)) if not row_pass.all() else eps.size  # leading passing rows
    first_fail = next((i for i in range(eps.size) if failed[i].any()), None)
    measured: dict[str, Any] = {
        "tolerance": tol,
        "eps_within": float(eps[n_ok - 1]) if n_ok > 0 else None,
        "eps_first_failure": float(eps[first_fail]) if first_fail is not None else None,
        "failing_mu_at_first_failure": (
            [float(m) for m in mus[failed[first_fail]]] if first_fail is not None else []
        ),
        "undecided_points": [
            {
                "eps": float(eps[i]),
                "mu": float(mus[j]),
                "abs_err_min": float(amin[i, j]),
                "abs_err_max": float(amax[i, j]),
            }
            for i, j in zip(*np.nonzero(undecided), strict=True)
            if first_fail is None or i <= first_fail
        ],
        "within_at_every_grid_eps": bool(row_pass.all()),
    }
    if n_ok == 0:
        return measured, "not_reproduced"
    # decided when the last passing row is followed directly by a row with a certain failure
    bracketed = row_pass.all() or (first_fail is not None and first_fail == n_ok)
    measured["eps_bracket"] = (
        [float(eps[n_ok - 1]), float(eps[first_fail])] if first_fail is not None else None
    )
    return measured, "reproduced" if bracketed else "partly"


ATLAS_MEASURES: dict[str, Callable[[xr.Dataset, Mapping[str, Any]], tuple[dict[str, Any], str]]] = {
    "atlas_solved_error_exponent": solved_error_exponent,
    "atlas_gap_exponent": gap_exponent,
    "atlas_solved_within_5pct_eps": solved_within_tolerance_eps,
}


def load_atlas_registry(path: str | Path) -> list[dict[str, Any]]:
    """Read and validate ``config/claims_atlas.yaml`` (same record shape as the paper's claims)."""

    def check(c: dict[str, Any]) -> None:
        if not c.get("beyond_paper", False):
            raise ParameterError(f"claim {c['id']!r}: atlas claims must be marked beyond_paper: true")

    return read_claim_records(path, _REQUIRED, ATLAS_MEASURES, "nes_repro.claims.atlas", check)["claims"]


def reproducible_errors(atlas: xr.Dataset) -> xr.Dataset:
    """The atlas with ``abs_err_*`` and ``abs_gap_*`` over every limit's band widened by what
    another machine may move it (:func:`nes_repro.simulate.local_check.reproducible_band`):
    a point decided on these bounds is decided on any machine. An atlas without the limits'
    bands (``rho_lo``, ``rho_hi``) is returned as it is."""
    if not {"rho_lo", "rho_hi", "system"} <= set(atlas.variables):
        return atlas
    shape = atlas.rho_lo.shape
    nm, ro = (limit_flag(atlas, k, shape) for k in ("non_monotone", "roundoff_sensitive"))
    lo, hi = reproducible_band(atlas.rho_lo.values, atlas.rho_hi.values, nm, ro, search_rtol(atlas))
    out = atlas.copy(deep=True)
    systems = [str(x) for x in atlas.system.values]
    for law, (pred, _) in LAWS.items():
        p = np.broadcast_to(atlas[pred].transpose(..., "mu").values, lo.shape[1:])
        for ref in atlas.reference.values:
            si = systems.index(str(ref))
            amin, amax = abs_error_bounds(*relative_error_bounds(p, lo[si], hi[si]))
            out["abs_err_min"].loc[{"law": law, "reference": ref}] = amin
            out["abs_err_max"].loc[{"law": law, "reference": ref}] = amax
    if "abs_gap_min" in atlas:
        s_, f_ = systems.index("slow"), systems.index("full")
        gmin, gmax = abs_error_bounds(*relative_error_bounds((lo[s_], hi[s_]), lo[f_], hi[f_]))
        out["abs_gap_min"].values, out["abs_gap_max"].values = gmin, gmax
    return out


def evaluate_atlas_claims(
    registry: list[dict[str, Any]], atlas: xr.Dataset, settings: Mapping[str, Any]
) -> list[dict[str, Any]]:
    """Measure every atlas claim (a measuring error is reported as ``not_reproduced``), on
    the error bounds of :func:`reproducible_errors`."""
    atlas = reproducible_errors(atlas)
    out = []
    for c in registry:
        try:
            measured, verdict = ATLAS_MEASURES[c["id"]](atlas, settings)
        except (KeyError, ValueError, ParameterError) as err:
            measured, verdict = {"error": f"{type(err).__name__}: {err}"}, "not_reproduced"
        out.append(
            {
                "id": c["id"],
                "source": c["source"],
                "statement": c["statement"],
                "measure": c["measure"],
                "measured": to_jsonable(measured),
                "criterion": c["criterion"],
                "why": c["why"],
                "verdict": verdict,
                "expected_verdict": c["expected_verdict"],
                "figure": c.get("figure"),
                "beyond_paper": True,
            }
        )
    return out


def write_atlas_report(
    results: list[dict[str, Any]], json_path: str | Path, md_path: str | Path, profile: str
) -> None:
    """Write ``claims.json`` and the "Beyond the paper" report (atomically)."""
    atomic_write_text(Path(json_path), json.dumps(results, indent=2) + "\n", make_parents=True)
    n_ok = sum(r["verdict"] == r["expected_verdict"] for r in results)
    lines = [
        "# Beyond the paper: measured laws of the validity atlas",
        "",
        f"Generated by `snakemake atlas` (`{profile}` configuration). These claims are not in",
        "Bergeot (2021): they are laws measured on the atlas of simulated mitigation limits over",
        "(eps, mu) (`results/atlas/atlas.nc`), registry `config/claims_atlas.yaml`, code",
        "`src/nes_repro/claims/atlas.py`. Criteria were fixed before the measurement.",
        "",
        f"**{n_ok} of {len(results)} verdicts match the registry's expectation.**",
        "",
        "| claim | source | verdict | expected |",
        "|---|---|---|---|",
    ]
    for r in results:
        mark = "" if r["verdict"] == r["expected_verdict"] else " (!)"
        lines.append(f"| `{r['id']}` | {r['source']} | **{r['verdict']}**{mark} | {r['expected_verdict']} |")
    lines.append("")
    for r in results:
        lines += [
            f"## `{r['id']}` ({r['source']})",
            "",
            f"> {r['statement']}",
            "",
            f"- measured by: {r['measure']}",
            f"- criterion: {r['criterion']} ({r['why']})",
            f"- our numbers: `{json.dumps(r['measured'])}`",
            f"- verdict: **{r['verdict']}** (expected: {r['expected_verdict']})",
        ]
        if r.get("figure"):
            lines.append(f"- figure: [{r['figure']}](../../{r['figure']})")
        lines.append("")
    atomic_write_text(Path(md_path), "\n".join(lines), make_parents=True)

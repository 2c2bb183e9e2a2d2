"""Atlas claims (beyond the paper): power-law fits, the 5 % threshold, registry and report."""

import json

import numpy as np
import pytest
import xarray as xr
import yaml

from nes_repro.claims import atlas as ca
from nes_repro.model.errors import ParameterError
from nes_repro.pipeline.atlas import abs_error_bounds

SETTINGS = {"fit_mu": [0.2], "fit_eps_max": 0.2, "tolerance": 0.05}


def test_fit_power_law_recovers_exponent_and_interval():
    rng = np.random.default_rng(0)
    x = np.geomspace(1e-3, 0.1, 12)
    y = 0.7 * x**0.5 * np.exp(rng.normal(0, 0.02, x.size))
    fit = ca.fit_power_law(x, y)
    assert fit["ci_low"] < 0.5 < fit["ci_high"] and fit["ci_high"] - fit["ci_low"] < 0.05
    assert fit["n"] == 12 and fit["max_residual_factor"] < 1.1
    exact = ca.fit_power_law(x, 2 * x ** (2 / 3))
    assert np.isclose(exact["exponent"], 2 / 3) and np.isclose(exact["prefactor"], 2.0)
    with pytest.raises(ParameterError, match="positive"):
        ca.fit_power_law([1, 2, 3], [1, -1, 2])


def _atlas(err_solved, gap, rel_band=1e-3):
    """Minimal merged-atlas stand-in: errors on (eps, mu), their bounds from a relative band."""
    eps = np.geomspace(1e-3, 0.2, err_solved.shape[0])
    mus = np.linspace(0.1, 0.5, err_solved.shape[1])
    lo, hi = err_solved * (1 - rel_band), err_solved * (1 + rel_band)
    amin, amax = abs_error_bounds(lo, hi)
    shape4 = (1, 1) + err_solved.shape
    glo, ghi = abs_error_bounds(gap * (1 - rel_band), gap * (1 + rel_band))
    return xr.Dataset(
        {
            "abs_err_min": (("law", "reference", "eps", "mu"), amin.reshape(shape4)),
            "abs_err_max": (("law", "reference", "eps", "mu"), amax.reshape(shape4)),
            "abs_gap_min": (("eps", "mu"), glo),
            "abs_gap_max": (("eps", "mu"), ghi),
        },
        coords={"law": ["solved"], "reference": ["full"], "eps": eps, "mu": mus},
    )


def test_exponent_claims_decide_power_laws():
    eps = np.geomspace(1e-3, 0.2, 10)[:, None]
    good = _atlas(0.3 * eps**1.0 * np.ones((1, 3)), 0.5 * eps**0.5 * np.ones((1, 3)))
    m, v = ca.solved_error_exponent(good, SETTINGS)
    (fit,) = m["fits"].values()
    assert (
        v == "reproduced"
        and np.isclose(fit["exponent"], 1.0, atol=1e-6)
        and "1" in fit["candidates_inside_ci"]
    )
    m, v = ca.gap_exponent(good, SETTINGS)
    assert v == "reproduced" and np.isclose(next(iter(m["fits"].values()))["exponent"], 0.5, atol=1e-6)
    # an error that changes sign (|err| dips to ~0 mid-range) is not a power law
    bent = _atlas(np.abs(0.3 * eps - 0.004) * np.ones((1, 3)) + 1e-6, 0.5 * eps**0.5 * np.ones((1, 3)))
    m, v = ca.solved_error_exponent(bent, SETTINGS)
    assert v == "not_reproduced" and not next(iter(m["fits"].values()))["power_law_holds"]
    # points whose band changes the error by more than a factor 2 are left out, by eps
    wide = _atlas(0.3 * eps * np.ones((1, 3)), 0.5 * eps**0.5 * np.ones((1, 3)), rel_band=0.5)
    m, v = ca.solved_error_exponent(wide, SETTINGS)
    assert v == "not_reproduced" and len(next(iter(m["fits"].values()))["unresolved_eps"]) == 10


def test_within_tolerance_threshold_bracketed_and_named():
    eps = np.geomspace(1e-3, 0.2, 8)[:, None]
    err = 0.5 * eps * np.array([[1.0, 1.5, 0.5]])  # worst mu fails first
    ds = _atlas(err, err)
    m, v = ca.solved_within_tolerance_eps(ds, SETTINGS)
    e = ds.eps.values
    worst = 0.75 * e
    k = int(np.argmax(worst > 0.05))
    assert v == "reproduced" and m["eps_within"] == e[k - 1] and m["eps_first_failure"] == e[k]
    assert m["failing_mu_at_first_failure"] == [float(ds.mu[1])]
    # a point whose band straddles 5 % is undecided and named; the threshold is then only "partly" known
    err2 = err.copy()
    err2[k, 1] = 0.05
    m, v = ca.solved_within_tolerance_eps(_atlas(err2, err2), SETTINGS)
    assert v == "partly" and {"eps": e[k], "mu": float(ds.mu[1])}.items() <= m["undecided_points"][0].items()
    # nothing passes at the smallest eps
    m, v = ca.solved_within_tolerance_eps(_atlas(err + 0.1, err), SETTINGS)
    assert v == "not_reproduced" and m["eps_within"] is None
    # an undefined prediction (no root) is a failure, not a pass
    err3 = err.copy()
    err3[0, 0] = np.nan
    m, v = ca.solved_within_tolerance_eps(_atlas(err3, err3), SETTINGS)
    assert v == "not_reproduced" and m["eps_first_failure"] == e[0]


def test_registry_and_report(tmp_path):
    reg = ca.load_atlas_registry("config/claims_atlas.yaml")
    assert {c["id"] for c in reg} == set(ca.ATLAS_MEASURES)
    assert all(c["beyond_paper"] for c in reg)
    eps = np.geomspace(1e-3, 0.2, 10)[:, None]
    ds = _atlas(0.3 * eps * np.ones((1, 3)), 0.5 * eps**0.5 * np.ones((1, 3)))
    res = ca.evaluate_atlas_claims(reg, ds, SETTINGS)
    keys = {
        "id",
        "source",
        "statement",
        "measure",
        "measured",
        "criterion",
        "why",
        "verdict",
        "expected_verdict",
    }
    assert all(keys <= set(r) and r["beyond_paper"] for r in res)
    ca.write_atlas_report(res, tmp_path / "claims.json", tmp_path / "REPORT_atlas.md", "test")
    assert json.loads((tmp_path / "claims.json").read_text())[0]["id"] == reg[0]["id"]
    md = (tmp_path / "REPORT_atlas.md").read_text()
    assert md.startswith("# Beyond the paper") and all(f"`{c['id']}`" in md for c in reg)
    bad = tmp_path / "bad.yaml"
    rec = {k: "x" for k in ("source", "statement", "measure", "criterion", "why")}
    rec |= {"id": "atlas_gap_exponent", "expected_verdict": "reproduced"}  # no beyond_paper flag
    bad.write_text(yaml.safe_dump({"claims": [rec]}))
    with pytest.raises(ParameterError, match="beyond_paper"):
        ca.load_atlas_registry(bad)

import json
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from nes_repro.claims import measures, registry, report
from nes_repro.model.errors import ParameterError
from nes_repro.pipeline.io import write_dataset

ROOT = Path(__file__).resolve().parents[1]


def test_registry_is_complete_and_valid():
    reg = report.load_registry(ROOT / "config/claims.yaml")
    ids = {c["id"] for c in reg}
    assert ids == set(measures.MEASURES)
    # the claims the issue requires
    for needed in (
        "hopf_point",
        "fold_jacobian_eigenvalues",
        "airy_zeros",
        "mu_star_below_bound",
        "zeroth_order_alpha_independent",
        "fig4_regimes",
        "fig5_airy_agreement",
        "fig5_rinf_better_than_rLF",
        "fig6_no_interior_max_eps01",
        "eps23_exponent",
    ):
        assert needed in ids


def test_registry_rejects_bad_entries(tmp_path):
    p = tmp_path / "c.yaml"
    p.write_text(
        "claims:\n  - id: nope\n    source: x\n    statement: x\n    measure: x\n"
        "    criterion: x\n    why: x\n    expected_verdict: reproduced\n"
    )
    with pytest.raises(ParameterError, match="measuring function"):
        report.load_registry(p)
    p.write_text("claims:\n  - id: hopf_point\n")
    with pytest.raises(ParameterError, match="lacks"):
        report.load_registry(p)


def _sweep(path, system, eps, mu, rho):
    ds = xr.Dataset(
        {"rho_limit": ("mu", np.asarray(rho, float))},
        coords={"mu": np.asarray(mu, float)},
        attrs={"system": system, "eps": eps},
    )
    write_dataset(ds, path)
    return str(path)


def test_full_below_slow_measure_can_fail(tmp_path):
    mu = [0.1, 0.2, 0.3]
    slow = _sweep(tmp_path / "s.nc", "slow", 0.005, mu, [1.0, 2.0, 2.5])
    lower = _sweep(tmp_path / "f1.nc", "full", 0.005, mu, [0.97, 1.9, 2.4])
    higher = _sweep(tmp_path / "f2.nc", "full", 0.005, mu, [1.1, 2.2, 2.7])
    ok = measures.fig6_full_below_slow(registry.ClaimInputs({"sweeps": [slow, lower]}))
    bad = measures.fig6_full_below_slow(registry.ClaimInputs({"sweeps": [slow, higher]}))
    assert ok[1] == "reproduced"
    assert bad[1] == "not_reproduced"


def test_fig4_measure_detects_wrong_regime(tmp_path):
    def make(regs):
        ds = xr.Dataset(
            {"regime": ("theta", np.array(regs, dtype=object))}, coords={"theta": [0.94, 0.945, 0.97, 0.98]}
        )
        p = tmp_path / f"{len(regs)}{regs[1]}.nc"
        write_dataset(ds, p)
        return registry.ClaimInputs({"fig04": str(p)})

    good = make(["complete_suppression", "periodic", "smr", "no_mitigation"])
    assert measures.fig4_regimes(good)[1] == "reproduced"
    part = make(["complete_suppression", "smr", "smr", "no_mitigation"])
    assert measures.fig4_regimes(part)[1] == "partly"


def test_report_and_check(tmp_path):
    results = [
        {
            "id": "a",
            "source": "s",
            "statement": "x",
            "measure": "m",
            "measured": {"v": 1},
            "criterion": "c",
            "why": "w",
            "verdict": "reproduced",
            "expected_verdict": "reproduced",
            "figure": None,
        },
        {
            "id": "b",
            "source": "s",
            "statement": "y",
            "measure": "m",
            "measured": {"v": 2},
            "criterion": "c",
            "why": "w",
            "verdict": "partly",
            "expected_verdict": "reproduced",
            "figure": "figures/x.pdf",
        },
    ]
    report.write_report(results, tmp_path / "c.json", tmp_path / "R.md")
    assert json.loads((tmp_path / "c.json").read_text())[1]["verdict"] == "partly"
    md = (tmp_path / "R.md").read_text()
    assert "1 of 2 verdicts" in md and "docs/errata.md" in md
    bad = report.check_verdicts(tmp_path / "c.json")
    assert len(bad) == 1 and bad[0].startswith("b:")


def test_analytic_claims_on_the_model(tmp_path):
    from nes_repro.model.wing import wing_nes, wing_primary
    from nes_repro.pipeline.analytics import reduction_dataset
    from nes_repro.theory.reduction import reduce_system

    red = reduce_system(wing_primary(), wing_nes(0.005, 0.25))
    p = tmp_path / "m.nc"
    write_dataset(reduction_dataset(red), p)
    d = registry.ClaimInputs({"model": str(p)})
    for f in (
        measures.hopf_point,
        measures.fold_jacobian_eigenvalues,
        measures.airy_zeros_claim,
        measures.zeroth_order_alpha_independent,
    ):
        assert f(d)[1] == "reproduced"

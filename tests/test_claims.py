import json
import shutil
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from nes_repro.claims import measures, measures_fig6, measures_figs, registry, report
from nes_repro.claims.run_config import describe_config, shipped_configs
from nes_repro.cli.main import main
from nes_repro.model.errors import ParameterError
from nes_repro.pipeline.io import write_dataset

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def model_files(tmp_path_factory):
    """The wing's reduced model and a minimal analytic dataset (alpha, mu*)."""
    from nes_repro.model.wing import wing_nes, wing_primary
    from nes_repro.pipeline.analytics import reduction_dataset
    from nes_repro.theory.reduction import reduce_system
    from nes_repro.theory.zeroth_order import mu_star

    tmp = tmp_path_factory.mktemp("model")
    red = reduce_system(wing_primary(), wing_nes(0.005, 0.25))
    write_dataset(reduction_dataset(red), tmp / "m.nc")
    lim = xr.Dataset({"mu_star": ((), mu_star(red.a, red.b))}, attrs={"alpha": 5.0 / red.omega**2})
    write_dataset(lim, tmp / "l.nc")
    return {"model": str(tmp / "m.nc"), "limits": str(tmp / "l.nc")}


def _sweep(path, system, eps, mu, rho, lo=None, hi=None):
    rho = np.asarray(rho, float)
    ds = xr.Dataset(
        {
            "rho_limit": ("mu", rho),
            "rho_lo": ("mu", rho if lo is None else np.asarray(lo, float)),
            "rho_hi": ("mu", rho * 1.0005 if hi is None else np.asarray(hi, float)),
        },
        coords={"mu": np.asarray(mu, float)},
        attrs={"system": system, "eps": eps},
    )
    write_dataset(ds, path)
    return str(path)


def test_closer_to_full_is_judged_at_every_mu_with_the_bands(model_files, tmp_path):
    mu = np.array([0.1, 0.2, 0.3, 0.4])
    d0 = registry.ClaimInputs(dict(model_files))
    pred = d0.predictions(0.005, mu)["solved"]
    full = pred - np.array([0.01, 0.01, 0.10, 0.03])
    slow = pred + np.array([0.05, 0.05, 0.02, 0.03])
    full_hi = full + np.array([0.001, 0.001, 0.001, 0.002])  # mu = 0.4: the bands overlap -> undecided
    sweeps = [
        _sweep(tmp_path / "f.nc", "full", 0.005, mu, full, hi=full_hi),
        _sweep(tmp_path / "s.nc", "slow", 0.005, mu, slow),
    ]
    d = registry.ClaimInputs(dict(model_files) | {"sweeps": sweeps})
    pts, _ = measures_fig6.fig6_closer_to_full_eps0005(d)
    assert [p.status for p in pts] == ["holds", "holds", "fails", "undecided"]
    assert report.verdict_of(pts) == "partly"
    assert "fails at mu = 0.3" in report.summary_line(pts)
    # the same sweeps have no eps = 0.02 pair: not evaluated, not a silent pass
    with pytest.raises(registry.NotEvaluated, match="eps = 0.02"):
        measures_fig6.fig6_closer_to_full_eps002(d)


def _fig6_sweeps(tmp_path, tag, full_at_0005, **band):
    """Slow and full sweeps at the four eps of Fig. 6; the full order at eps = 0.005 as given."""
    mu, slow = [0.1, 0.2, 0.3], [1.0, 2.0, 2.5]
    out = []
    for e in registry.FIG6_EPS:
        out.append(_sweep(tmp_path / f"s{tag}{e}.nc", "slow", e, mu, slow))
        full = full_at_0005 if e == 0.005 else [0.97, 1.9, 2.4]
        out.append(_sweep(tmp_path / f"f{tag}{e}.nc", "full", e, mu, full, **(band if e == 0.005 else {})))
    return registry.ClaimInputs({"sweeps": out})


def test_full_below_slow_measure_can_fail(tmp_path):
    ok, _ = measures_fig6.fig6_full_below_slow(_fig6_sweeps(tmp_path, "a", [0.97, 1.9, 2.4]))
    bad, _ = measures_fig6.fig6_full_below_slow(_fig6_sweeps(tmp_path, "b", [1.1, 2.2, 2.7]))
    assert report.verdict_of(ok) == "reproduced"
    assert [p.status for p in bad].count("fails") == 3
    # a gap inside the bands is undecided, not a pass
    d = _fig6_sweeps(tmp_path, "c", [0.999, 1.9, 2.4], hi=[1.002, 1.91, 2.41])
    pts, _ = measures_fig6.fig6_full_below_slow(d)
    assert [p.status for p in pts[3:6]] == ["undecided", "holds", "holds"]
    # a claim about the whole figure is not judged on a part of it
    part = registry.ClaimInputs({"sweeps": d.paths["sweeps"][:-2]})
    with pytest.raises(registry.NotEvaluated, match="eps = 0.1"):
        measures_fig6.fig6_full_below_slow(part)


def test_fig4_measure_detects_wrong_regime(tmp_path):
    def make(regs):
        ds = xr.Dataset(
            {"regime": ("theta", np.array(regs, dtype=object))}, coords={"theta": [0.94, 0.945, 0.97, 0.98]}
        )
        p = tmp_path / f"{len(regs)}{regs[1]}.nc"
        write_dataset(ds, p)
        return registry.ClaimInputs({"fig04": str(p)})

    good, _ = measures_figs.fig4_regimes(make(["complete_suppression", "periodic", "smr", "no_mitigation"]))
    assert report.verdict_of(good) == "reproduced"
    part, _ = measures_figs.fig4_regimes(make(["complete_suppression", "smr", "smr", "no_mitigation"]))
    assert report.verdict_of(part) == "partly" and part[1].status == "fails"


def test_analytic_claims_on_the_model(model_files):
    d = registry.ClaimInputs(dict(model_files))
    for f in (
        measures.hopf_point,
        measures.fold_jacobian_eigenvalues,
        measures.airy_zeros_claim,
        measures.zeroth_order_alpha_independent,
        measures.folds_eq_rNrm,
        measures.projections_eq_N2,
        measures.rho_S_existence,
        measures.rho10_closed_form,
        measures.mu_star_below_bound,
    ):
        pts, _ = f(d)
        assert report.verdict_of(pts) == "reproduced", f.__name__


def _registry(tmp_path, expected="reproduced", quick=None):
    """A one-claim registry; ``tmp_path`` becomes a config dir (``check-claims --config-dir``)."""
    extra = f"    expected_verdict_quick: {quick}\n" if quick else ""
    for f in ("config.yaml", "quick.yaml"):
        shutil.copy(ROOT / "config" / f, tmp_path / f)
    p = tmp_path / "claims.yaml"
    p.write_text(
        "verdict_rule: &rule the rule\nclaims:\n"
        "  - id: airy_zeros\n    section: '4.2'\n    labels: eq:0Aip\n    tex_line: 742\n    phrase: p\n"
        "    statement: s\n    measure: m\n    evidence: []\n    criterion: c\n    band: b\n"
        f"    why: w\n    verdict_rule: *rule\n    expected_verdict: {expected}\n{extra}"
        "unchecked:\n  - {section: '3.1', tex_line: 413, phrase: p, statement: x, reason: why not}\n"
    )
    return report.load_registry(p)


def _shipped_full():
    shipped = shipped_configs(ROOT / "config/config.yaml", ROOT / "config/quick.yaml")
    return describe_config(shipped["full"], shipped, ["config/config.yaml"])


def test_report_json_and_the_ci_guard(tmp_path, capsys):
    res = report.evaluate_claims(_registry(tmp_path), registry.ClaimInputs({}), config=_shipped_full())
    report.write_report(res, tmp_path / "c.json", tmp_path / "R.md")
    doc = json.loads((tmp_path / "c.json").read_text())
    c = doc["claims"][0]
    assert c["verdict"] == "reproduced" and len(c["points"]) == 2 and c["points"][0]["status"] == "holds"
    assert c["closest"]["margin"] > 0 and doc["unchecked"][0]["reason"] == "why not"
    md = (tmp_path / "R.md").read_text()
    # the tally heads the report, the regression statement follows
    first = md.splitlines()[2]
    assert first.startswith(
        "**The paper: 1 sentences judged (by 1 claims): 1 reproduced, 0 partly, 0 not reproduced, "
        "0 depend on the reading, 0 undecided"
    )
    assert md.index("1 sentences judged") < md.index("Regression check: 1 of the 1 evaluated")
    assert "| point | value | band |" in md and "why not" in md
    gate = ["check-claims", "--config-dir", str(tmp_path)]
    assert main([*gate, str(tmp_path / "c.json")]) == 0
    # a verdict that differs from the registry's expectation makes the guard fail
    reg = _registry(tmp_path, expected="partly")
    report.write_report(
        report.evaluate_claims(reg, registry.ClaimInputs({}), config=_shipped_full()),
        tmp_path / "d.json",
        tmp_path / "R.md",
    )
    assert main([*gate, str(tmp_path / "d.json")]) == 1
    assert "airy_zeros: verdict 'reproduced', the registry expects 'partly'" in capsys.readouterr().err
    # against a reference file: the verdicts, not the expectations, are compared
    assert main([*gate, str(tmp_path / "d.json"), "--reference", str(tmp_path / "c.json")]) == 0


def test_quick_profile_expectation(tmp_path):
    reg = _registry(tmp_path, expected="partly", quick="reproduced")
    assert (
        report.evaluate_claims(reg, registry.ClaimInputs({}), "quick")["claims"][0]["expected_verdict"]
        == "reproduced"
    )
    assert (
        report.evaluate_claims(reg, registry.ClaimInputs({}), "full")["claims"][0]["expected_verdict"]
        == "partly"
    )
    with pytest.raises(ParameterError, match="profile"):
        report.evaluate_claims(reg, registry.ClaimInputs({}), "medium")


def _full_registry():
    return report.load_registry(ROOT / "config/claims.yaml")


def test_absent_data_is_not_evaluated_with_its_reason(tmp_path, model_files):
    full = _full_registry()
    keep = ("hopf_point", "fig6_no_interior_max_eps01", "fig4_regimes")
    one = {**full, "claims": [c for c in full["claims"] if c["id"] in keep]}
    lim = xr.Dataset(
        {"rho_eps_U": (("eps", "mu"), np.ones((1, 3)))},
        coords={"eps": [0.005], "mu": [0.1, 0.2, 0.3]},
        attrs={"alpha": 1.0},
    )
    write_dataset(lim, tmp_path / "l.nc")
    d = registry.ClaimInputs({"model": model_files["model"], "limits": str(tmp_path / "l.nc")})
    res = report.evaluate_claims(one, d)
    by = {r["id"]: r for r in res["claims"]}
    assert by["hopf_point"]["verdict"] == "reproduced"
    eps01 = by["fig6_no_interior_max_eps01"]
    assert eps01["verdict"] == report.NOT_EVALUATED and "eps = 0.1" in eps01["reason"]
    assert "not given" in by["fig4_regimes"]["reason"] and "Error" not in by["fig4_regimes"]["reason"]
    report.write_report(res, tmp_path / "c.json", tmp_path / "R.md")
    md = (tmp_path / "R.md").read_text()
    assert "1 sentences judged (by 1 claims): 1 reproduced" in md and "2 not evaluated here" in md
    assert "**not evaluated here**: eps = 0.1 is not in" in md
    # which configurations may leave which claims unevaluated: tests/test_claims_check.py


def test_a_measure_that_raises_fails_the_step(monkeypatch, tmp_path):
    reg = _registry(tmp_path)

    def broken(d):
        raise TypeError("bad data")

    monkeypatch.setitem(report.MEASURES, "airy_zeros", broken)
    with pytest.raises(registry.MeasureError, match="claim airy_zeros: TypeError: bad data"):
        report.evaluate_claims(reg, registry.ClaimInputs({}))

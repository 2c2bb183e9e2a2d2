"""``predict`` on off-paper NES placements: nulls with reasons, never a false error."""

import json
import math
from pathlib import Path

import pytest

from nes_repro.cli.main import main
from nes_repro.theory.equations import eq_number
from nes_repro.theory.roots import rho_f_zero, solve_rho0_limit
from nes_repro.theory.scaling_law import fold_scaling
from nes_repro.theory.zeroth_order import critical_manifold, fixed_points, rho0_U, rho_S

PLACEMENT = [
    "predict",
    "--eps",
    "0.01",
    "--zeta-h",
    "0.3",
    "--theta",
    "0.96",
    "--mh",
    "2",
    "--xi-h",
    "3",
    "--json",
]


def _run(capsys, *extra):
    code = main(PLACEMENT + list(extra))
    out = capsys.readouterr()
    assert code == 0, out.err
    return json.loads(out.out)


def _reasons_complete(d):
    for k, v in d.items():
        if v is None:
            assert d["reasons"].get(k), k


def test_placement_delta_0_5(capsys):
    # b_I < 0 (eq:muopt0 not real) and f^LF = 0 just below rho^U_0: every quantity exists
    d = _run(capsys, "--delta", "0.5")
    _reasons_complete(d)
    assert d["b_im"] < 0
    a, b, mu, alpha, eps = (
        complex(d["a_re"], d["a_im"]),
        complex(d["b_re"], d["b_im"]),
        d["mu"],
        d["alpha"],
        d["eps"],
    )
    for k in (
        "mu_star",
        "mu0_opt",
        "rho0_U",
        "rho0_star",
        "rho_eps_U",
        "rho_eps_U_asym",
        "mu_eps_opt",
        "Kinf",
    ):
        assert d[k] is not None, (k, d["reasons"].get(k))
    assert d["rho0_U_branch"] == "s_e2"
    # the root lies in the short interval between the f^LF = 0 point and rho^U_0
    rf = rho_f_zero(a, b, mu, alpha)
    assert d["rho_f0"] == pytest.approx(rf)
    assert rf < d["rho_eps_U"] < d["rho0_U"] == pytest.approx(rho0_U(a, b, mu))
    assert d["rho0_U"] - rf < 0.02 * (1 + d["rho0_U"])  # shorter than the former step
    # and it solves eq:defNewrhoml
    s2 = fixed_points(d["rho_eps_U"], a, b, mu, alpha)[1]
    fs = fold_scaling(d["rho_eps_U"], a, b, mu, alpha, eps)
    assert float(critical_manifold(s2, mu, alpha)) == pytest.approx(fs.r_inf, abs=1e-10)
    # the CLI names the equation by its label and its number in the paper
    assert any(f"eq:muopt0 (eq. {eq_number('eq:muopt0')}) has no real value" in w for w in d["warnings"])
    assert d["mu0_opt"] < d["mu_star"] < 1 / math.sqrt(3)


def test_placement_delta_0(capsys):
    # b_I > 0 small: mu = 0.36 > mu* = 0.24, the limit is rho^S; rho^U_0(mu) has no interior max
    d = _run(capsys, "--delta", "0")
    _reasons_complete(d)
    a, b, mu, alpha = complex(d["a_re"], d["a_im"]), complex(d["b_re"], d["b_im"]), d["mu"], d["alpha"]
    assert d["mu"] > d["mu_star"]
    assert d["rho0_U_branch"] == "s_e1"
    assert d["rho0_star"] == pytest.approx(rho_S(a, b, mu)) == pytest.approx(d["rho0_limit"])
    assert d["rho_eps_U"] == pytest.approx(d["rho_S"], abs=1e-9)
    assert d["mu0_opt"] is None and "no interior maximum" in d["reasons"]["mu0_opt"]
    assert d["mu_eps_opt_asym"] is None and "mu0_opt" in d["reasons"]["mu_eps_opt_asym"]
    # rho = 1.49 > rho^S: no fixed points, with the reason
    assert d["s_e2"] is None and "rho^S" in d["reasons"]["s_e2"]
    assert solve_rho0_limit(a, b, mu, alpha).kind == "end"


def test_paper_wing_has_no_null_and_the_paper_mechanism_holds(capsys):
    code = main(["predict", "--theta", "0.95", "--json"])
    d = json.loads(capsys.readouterr().out)
    assert code == 0 and d["warnings"] == []
    assert [k for k, v in d.items() if v is None] == []
    assert d["paper_mechanism"] is True and "holds" in d["paper_mechanism_reason"]
    assert d["rho0_limit"] == d["rho0_star"] == d["rho0_U"]
    assert d["rho_f0"] < d["rho_eps_U"] < d["rho0_U"]


def test_mechanism_check_is_wired(wing, wing_red):
    from nes_repro.model.wing import wing_nes
    from nes_repro.theory.predict import predict

    seen = []

    def check(red, r0):
        seen.append(r0)
        return False, "s^e_2 unstable at rho^U_0 (test)"

    d = predict(wing, wing_nes(0.005, 0.25), sigma=0.95, reduction=wing_red, mechanism=check)
    assert seen == [d.rho_eps_U]  # judged where the eps-corrected limit is
    assert d.paper_mechanism is False and d.paper_mechanism_reason.startswith("s^e_2 unstable")
    d = predict(
        wing, wing_nes(0.005, 0.25), sigma=0.95, reduction=wing_red, mechanism=lambda r, x: (None, "unknown")
    )
    assert d.paper_mechanism is None and d.reasons["paper_mechanism"] == "unknown"
    assert any("unknown" in w for w in d.warnings)
    d = predict(wing, wing_nes(0.005, 0.25), sigma=0.95, reduction=wing_red, mechanism=None)
    assert d.paper_mechanism is None and d.paper_mechanism_reason.startswith("not assessed")


def test_the_prediction_is_typed_and_its_json_keeps_the_wing_names(wing, wing_red):
    import dataclasses

    from nes_repro.model.errors import ParameterError
    from nes_repro.model.wing import wing_nes
    from nes_repro.theory.predict import WING_ALIASES, predict

    nes = wing_nes(0.005, 0.25)
    pred = predict(wing, nes, sigma=0.95, reduction=wing_red, with_optimum=False, mechanism=None)
    with pytest.raises(dataclasses.FrozenInstanceError):
        pred.rho = 1.0
    assert not any(hasattr(pred, alias) for alias in WING_ALIASES)  # one name in the library
    js = pred.to_json()
    for alias, name in WING_ALIASES.items():
        assert js[alias] == js[name] == getattr(pred, name)
    assert js["theta"] == 0.95 and json.loads(json.dumps(js)) == js
    assert set(pred.to_json({})) == {f.name for f in dataclasses.fields(pred)}
    with pytest.raises(ParameterError, match="or rho"):
        predict(wing, nes, sigma=0.95, rho=1.0, reduction=wing_red)
    with pytest.raises(ParameterError, match="got inf"):
        predict(wing, nes, sigma=math.inf, reduction=wing_red)


EXAMPLES = sorted((Path(__file__).resolve().parents[1] / "config" / "systems").glob("*.yaml"))


def test_the_example_structures_are_found():
    assert {p.stem for p in EXAMPLES} >= {"wing"}


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.name)
def test_every_example_structure_reduces_and_predicts(path):
    from nes_repro.model.structure_file import load_structure
    from nes_repro.theory.predict import PREDICTION_KEYS, predict
    from nes_repro.theory.reduction import hopf_point, reduce_system

    spec = load_structure(path)
    lo, hi = spec.primary.sigma_range
    sigma_hopf = hopf_point(spec.primary)
    assert lo < sigma_hopf < hi
    nes = spec.nes(0.005, 0.1)
    red = reduce_system(spec.primary, nes, sigma_hopf)
    d = predict(spec.primary, nes, rho=1.0, reduction=red, with_optimum=False).to_json()
    assert set(PREDICTION_KEYS) <= set(d)
    assert d["parameter_name"] == spec.primary.parameter_name
    _reasons_complete(d)

"""The NES design tool: numbers, hand derivation, failure modes, validation and the CLI."""

from __future__ import annotations

import json
import math
import pathlib

import numpy as np
import pytest

from nes_repro.cli.main import main
from nes_repro.design.optimise import (
    DEFAULT_MU_RANGE,
    DESIGN_KEYS,
    DesignError,
    DesignOptions,
    design,
    design_structure,
)
from nes_repro.model.errors import ParameterError
from nes_repro.model.structure_arrays import structure_from_arrays
from nes_repro.model.structure_file import load_structure
from nes_repro.model.wing import wing_nes, wing_primary
from nes_repro.theory.reduction import reduce_system, rho_of_sigma
from nes_repro.theory.scaling_law import mu_eps_opt, rho_eps_U
from nes_repro.theory.zeroth_order import MU_MAX, mu0_opt

SYSTEMS = pathlib.Path(__file__).resolve().parents[1] / "config" / "systems"
EPS = 0.005


@pytest.fixture(scope="module")
def wing_spec():
    return load_structure(SYSTEMS / "wing.yaml")


@pytest.fixture(scope="module")
def wing_design(wing_spec):
    return design_structure(wing_spec, EPS)


# --------------------------------------------------------------------------------------
# the wing: the core's numbers and internal consistency
# --------------------------------------------------------------------------------------


def test_wing_design_reproduces_the_core(wing_design, wing_red):
    d = wing_design
    assert set(DESIGN_KEYS) <= set(d.to_json())
    assert "theta_hopf" not in d.to_json()  # names follow the parameter: sigma_hopf + parameter_name
    assert abs(d.sigma_hopf - wing_red.sigma_hopf) < 1e-12
    assert abs(d.omega - wing_red.omega) < 1e-12
    assert abs(complex(d.a_re, d.a_im) - wing_red.a) < 1e-12
    assert abs(complex(d.b_re, d.b_im) - wing_red.b) < 1e-12
    assert d.sigma_hopf == pytest.approx(0.933046, abs=5e-7)
    assert d.omega == pytest.approx(0.829361, abs=5e-7)
    assert (d.a_re, d.a_im) == pytest.approx((0.052984, 1.251766), abs=5e-7)
    assert d.alpha == pytest.approx(5.0 / wing_red.omega**2)
    assert d.warnings == ()


def test_wing_optimum_matches_the_core_optimisers(wing_design, wing_red):
    d = wing_design
    a, b, alpha = wing_red.a, wing_red.b, d.alpha
    assert d.optimum == "interior"
    assert d.mu0_opt == pytest.approx(mu0_opt(a, b), abs=1e-6)  # closed form eq:muopt0
    assert d.mu_eps_opt == pytest.approx(mu_eps_opt(a, b, alpha, EPS), abs=1e-6)
    assert d.mu_design == d.mu_eps_opt
    assert d.rho_eps_U_max == pytest.approx(rho_eps_U(a, b, d.mu_eps_opt, alpha, EPS), rel=1e-12)
    # the maximum is a maximum of the curve
    assert d.rho_eps_U_max >= max(x for x in d.curve["rho_eps"] if x is not None) - 1e-12
    # eps-correction lowers the limit; mu_eps_opt > mu0_opt (Fig. 8)
    assert d.rho_eps_U_max < d.rho0_U_max
    assert d.mu_eps_opt > d.mu0_opt
    # and the predict() output at the optimum agrees
    assert d.at_optimum["rho_eps_U"] == pytest.approx(d.rho_eps_U_max, rel=1e-12)


def test_wing_physical_values(wing_design, wing):
    d = wing_design
    assert rho_of_sigma(wing, d.sigma_limit, EPS, d.omega) == pytest.approx(d.rho_eps_U_max, rel=1e-9)
    assert d.sigma_margin == pytest.approx(d.sigma_limit - d.sigma_hopf, rel=1e-14)
    assert 0 < d.sigma_margin < d.sigma0_limit - d.sigma_hopf
    assert d.sigma_margin_percent == pytest.approx(100 * d.sigma_margin / d.sigma_hopf)
    assert d.zeta_h == pytest.approx(d.mu_eps_opt * d.omega, rel=1e-14)
    assert d.c_h_tilde == pytest.approx(EPS * d.zeta_h)
    assert d.m_h_tilde == EPS and d.k_h_tilde == 5.0


def test_result_is_strict_json(wing_design):
    text = json.dumps(wing_design.to_json(), allow_nan=False)
    assert json.loads(text)["mu_eps_opt"] == wing_design.mu_eps_opt


def test_limit_in_rho_does_not_depend_on_the_nes_stiffness(wing_spec, wing_design):
    d = design_structure(wing_spec, EPS, xi_h=1.0, n_mu=21)
    assert d.rho_eps_U_max == pytest.approx(wing_design.rho_eps_U_max, rel=1e-8)
    assert d.mu_eps_opt == pytest.approx(wing_design.mu_eps_opt, abs=1e-6)
    assert d.at_optimum["s_LF"] == pytest.approx(
        wing_design.at_optimum["s_LF"] * math.sqrt(wing_design.alpha / d.alpha)
    )


def test_python_api_accepts_plain_arrays(wing_design):
    w = wing_primary()
    d = design(w, [1.0, 0.8], [1.0, 0.8], EPS, m_h=1.0, xi_h=5.0)
    assert d.mu_eps_opt == pytest.approx(wing_design.mu_eps_opt, abs=1e-12)
    assert d.sigma_limit == pytest.approx(wing_design.sigma_limit, abs=1e-12)


# --------------------------------------------------------------------------------------
# Van der Pol: hand derivation (docs/design.md) against the generic reduction
# --------------------------------------------------------------------------------------


def vdp(m=2.0, k=8.0, c0=0.1, A=1.0, Bt=1.0, m_h=1.0):
    return structure_from_arrays(
        [[m]],
        [np.array([[c0]]), np.array([[-1.0]])],
        [[k]],
        [A],
        [Bt],
        sigma_range=(0.0, 0.5),
        coupling=None if A == Bt else "non-lagrangian",
        name="vdp",
        m_h=m_h,
        xi_h=4.0,
    )


@pytest.mark.parametrize(
    "m, k, c0, A, Bt, m_h",
    [
        (2.0, 8.0, 0.1, 1.0, 1.0, 1.0),
        (1.0, 1.0, 0.02, 1.0, 1.0, 1.0),
        (0.5, 3.0, 0.3, 2.0, 0.5, 1.7),
        (3.0, 0.7, 0.05, -1.0, -1.0, 0.4),
    ],
)
def test_van_der_pol_hand_derivation(m, k, c0, A, Bt, m_h):
    spec = vdp(m, k, c0, A, Bt, m_h)
    red = reduce_system(spec.primary, spec.nes(EPS, 0.3))
    omega = math.sqrt(k / m)
    a_hand = 1j * m_h * A * Bt / (2 * m)
    b_hand = -m_h * A * Bt / (2 * m)
    assert abs(red.sigma_hopf - c0) < 1e-10
    assert abs(red.omega - omega) < 1e-10
    assert abs(red.a - a_hand) < 1e-10
    assert abs(red.b - b_hand) < 1e-10
    for sigma in (c0 - 0.01, c0 + 0.013, c0 + 0.05):
        assert red.rho(sigma) == pytest.approx((sigma - c0) / (2 * m * EPS * omega), abs=1e-10)


def test_van_der_pol_yaml_is_the_hand_example():
    spec = load_structure(SYSTEMS / "van_der_pol.yaml")
    red = reduce_system(spec.primary, spec.nes(EPS, 0.3))
    assert abs(red.sigma_hopf - 0.1) < 1e-10 and abs(red.omega - 2.0) < 1e-10
    assert abs(red.a - 0.25j) < 1e-10 and abs(red.b + 0.25) < 1e-10


def test_van_der_pol_design():
    spec = load_structure(SYSTEMS / "van_der_pol.yaml")
    d = design_structure(spec, EPS)
    m, c0, omega = 2.0, 0.1, 2.0
    # rho is linear in sigma: the sigma limit follows by hand from rho_eps_U_max
    assert d.sigma_limit == pytest.approx(c0 + 2 * m * EPS * omega * d.rho_eps_U_max, abs=1e-10)
    # b real: rho^S = |b|/mu touches rho^U_0 at mu* = 1/2 exactly (docs/design.md)
    assert d.mu_star == pytest.approx(0.5, abs=1e-6)
    # the closed form eq:muopt0 is undefined for b_I = 0; the numeric optimum is used
    assert d.mu0_opt_closed_form is None
    assert 0.3 < d.mu0_opt < 0.45 and d.optimum == "interior"
    assert any("eq:muopt0" in w for w in d.warnings)
    # a_R = 0: the NES mass alone does not delay the instability
    assert d.curve["rho0"][0] == pytest.approx(0.0, abs=0.01)


# --------------------------------------------------------------------------------------
# failure modes: clear messages, not wrong numbers
# --------------------------------------------------------------------------------------


def test_divergence_is_not_a_hopf_bifurcation():
    spec = structure_from_arrays(
        [[1.0]], [[0.1]], [np.array([[1.0]]), np.array([[-1.0]])], [1.0], [1.0], name="div"
    )
    with pytest.raises(DesignError, match="real eigenvalue .divergence., not a Hopf"):
        design(spec.primary, spec.A, spec.B_tilde, EPS)


def test_two_modes_at_once_are_refused():
    C = [np.diag([0.1, 0.1]), np.diag([-1.0, -1.0])]
    spec = structure_from_arrays(np.eye(2), C, np.diag([1.0, 1.0]), [1.0, 1.0], [1.0, 1.0], name="twin")
    with pytest.raises(DesignError, match="two oscillatory modes become unstable together"):
        design(spec.primary, spec.A, spec.B_tilde, EPS)


def test_never_unstable_and_already_unstable():
    stable = structure_from_arrays([[1.0]], [[0.1]], [[1.0]], [1.0], [1.0], name="stable")
    with pytest.raises(DesignError, match="no instability found"):
        design(stable.primary, stable.A, stable.B_tilde, EPS)
    unstable = structure_from_arrays([[1.0]], [[-0.1]], [[1.0]], [1.0], [1.0], name="unst")
    with pytest.raises(DesignError, match="already unstable"):
        design(unstable.primary, unstable.A, unstable.B_tilde, EPS)


def test_nes_at_a_node_of_the_unstable_mode():
    C = [np.diag([0.1, 0.1]), np.diag([-1.0, 0.0])]
    spec = structure_from_arrays(np.eye(2), C, np.diag([1.0, 4.0]), [0.0, 1.0], [0.0, 1.0])
    with pytest.raises(DesignError, match="does not see the unstable mode"):
        design(spec.primary, spec.A, spec.B_tilde, EPS)


def test_anti_reciprocal_coupling_cannot_mitigate():
    spec = vdp(Bt=-1.0)  # B~ = -A: b = +|b|, rho^U_0 <= 0 for every mu
    with pytest.raises(DesignError, match="no mitigation.*Attach it elsewhere"):
        design(spec.primary, spec.A, spec.B_tilde, EPS)


def test_nes_at_the_chain_tip_has_no_eps_corrected_limit():
    # at the tip the NES mass destabilises (a_R < 0): rho^U_0 <= 0.05 and the
    # eps-corrected law has no root for any mu (f^LF changes sign above rho^U_0): not an
    # input error: the eps quantities are null with the reason, the design
    # point is the zeroth-order optimum
    spec = load_structure(SYSTEMS / "chain3.yaml")
    d = design(spec.primary, [1, 1, 1], [1, 1, 1], EPS, optimise="theory")
    assert d.optimum == "zeroth_order" and d.rho_eps_U_max is None and d.sigma_limit is None
    assert d.mu_design == pytest.approx(DEFAULT_MU_RANGE[1])
    assert "f^LF changing sign" in d.reasons["rho_eps_U_max"]
    assert any("eq:defNewrhoml has no root for any mu" in w for w in d.warnings)
    assert d.rho0_U_max == pytest.approx(0.04505, abs=1e-4)


def test_printed_coupling_sign_has_its_optimum_at_mu_to_zero(wing):
    n = wing_nes(EPS, 0.25, coupling="paper_eq")
    d = design(wing, n.A, n.B_tilde, EPS, xi_h=5.0, n_mu=21, optimise="theory")
    assert d.optimum == "boundary" and d.mu_eps_opt is None and d.mu0_opt is None
    assert d.mu_design == DEFAULT_MU_RANGE[0]
    assert any("no interior optimum" in w and "added mass" in w for w in d.warnings)


def test_no_interior_optimum_below_one_over_sqrt3(wing):
    # NES at delta = +1 (behind the elastic axis): rho^U_eps(mu) increases up to 1/sqrt(3)
    d = design(wing, [1.0, -1.0], [1.0, -1.0], EPS, xi_h=5.0, n_mu=31, optimise="theory")
    assert d.optimum == "boundary" and d.mu_eps_opt is None
    assert d.mu_design == DEFAULT_MU_RANGE[1] < MU_MAX
    assert any("mu >= 1/sqrt(3)" in w for w in d.warnings)
    assert d.rho_eps_U_max > 0 and d.sigma_limit > d.sigma_hopf


@pytest.mark.slow
def test_boundary_optimum_of_the_theory_is_replaced_by_the_simulated_one(wing):
    # NES at delta = +1: the theory's optimum sits at 1/sqrt(3), where the fold passage is
    # not of Airy type; the simulated optimum is interior and beats the boundary's limit
    d = design(wing, [1.0, -1.0], [1.0, -1.0], EPS, xi_h=5.0, n_mu=31, options=DesignOptions(progress=False))
    so = d.simulated_optimum
    assert d.design_source == "simulation" and d.limit_source == "simulated full order, maximum over mu"
    lo, hi = DEFAULT_MU_RANGE
    assert lo < so["mu_bracket"][0] <= d.mu_design <= so["mu_bracket"][1] < hi
    at_end = [p for p in d.validation["points"] if p["mu"] == hi]
    assert at_end and d.rho_limit_answer > at_end[0]["rho"]
    assert d.sigma_margin_answer == pytest.approx(d.sigma_limit_sim - d.sigma_hopf, rel=1e-12)
    assert so["n_limits"] <= 14


def test_restricted_mu_range_reports_the_end(wing_spec):
    d = design_structure(wing_spec, EPS, mu_range=(0.05, 0.3), n_mu=11)
    assert d.optimum == "boundary" and d.mu_design == 0.3
    assert any("upper end mu=0.3" in w and "widen" in w for w in d.warnings)


@pytest.mark.parametrize(
    "kwargs, needle",
    [
        ({"eps": 0.0}, "eps"),
        ({"eps": float("nan")}, "eps"),
        ({"m_h": -1.0}, "m_h"),
        ({"xi_h": 0.0}, "xi_h"),
        ({"mu_range": (0.1, 0.6)}, "mu_range"),
        ({"mu_range": (0.3, 0.2)}, "mu_range"),
    ],
)
def test_bad_arguments(wing, kwargs, needle):
    args = dict(eps=EPS)
    args.update(kwargs)
    with pytest.raises(ParameterError, match=needle):
        design(wing, [1.0, 0.8], [1.0, 0.8], **args)


# --------------------------------------------------------------------------------------
# full-order validation
# --------------------------------------------------------------------------------------


def _check_validation(d, tol=0.05):
    v = d.validation
    assert d.validated is True
    assert v["verdict"].startswith("confirmed"), v
    assert abs(d.rho_limit_sim - d.rho_eps_U_max) <= tol * d.rho_eps_U_max
    lo, hi = d.rho_limit_sim_bracket
    assert lo == d.rho_limit_sim < hi
    assert d.sigma_hopf < d.sigma_limit_sim < d.sigma_limit_sim_bracket[1]
    assert [p["mu"] for p in v["points"]] == [d.mu_design]
    assert not v["non_monotone"]


def test_wing_validation_confirms_the_prediction(wing_spec):
    d = design_structure(wing_spec, EPS, validate=True, validate_mu=(), n_mu=21)
    _check_validation(d)


def test_van_der_pol_validation_confirms_the_prediction():
    spec = load_structure(SYSTEMS / "van_der_pol.yaml")
    d = design_structure(spec, EPS, validate=True, validate_mu=(), n_mu=21)
    _check_validation(d, tol=0.02)


def test_chain3_full_order_validation():
    spec = load_structure(SYSTEMS / "chain3.yaml")
    d = design_structure(spec, EPS, validate=True, validate_mu=(), n_mu=21)
    assert d.n_dof == 3 and d.optimum == "interior"
    _check_validation(d)


def test_boundary_optimum_is_validated_at_the_boundary_adjacent_mu(wing):
    d = design(
        wing,
        [1.0, -1.0],
        [1.0, -1.0],
        EPS,
        xi_h=5.0,
        n_mu=21,
        validate=True,
        validate_mu=(),
        optimise="theory",
    )
    v = d.validation
    assert v["mu"] == DEFAULT_MU_RANGE[1]
    assert any("boundary-adjacent" in n for n in v["notes"])
    assert d.rho_limit_sim is not None


# --------------------------------------------------------------------------------------
# command line
# --------------------------------------------------------------------------------------


def run(capsys, *argv):
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


def test_cli_design_json_and_files(capsys, tmp_path, wing_design):
    code, out, err = run(
        capsys,
        "design",
        "--system",
        str(SYSTEMS / "wing.yaml"),
        "--eps",
        "0.005",
        "--json",
        "--out",
        str(tmp_path),
    )
    assert code == 0, err
    d = json.loads(out)
    for k in (
        "sigma_hopf",
        "omega",
        "a_re",
        "a_im",
        "b_re",
        "b_im",
        "mu0_opt",
        "mu_eps_opt",
        "rho_eps_U_max",
        "sigma_limit",
        "zeta_h",
        "sigma_margin",
    ):
        assert d[k] == pytest.approx(getattr(wing_design, k), rel=1e-9), k
    assert d["validated"] is False and "rho_limit_sim" not in d
    saved = json.loads((tmp_path / "design_wing.json").read_text())
    assert saved == d
    pdf = (tmp_path / "design_wing.pdf").read_bytes()
    assert pdf.startswith(b"%PDF") and b"/Count 1" in pdf
    assert b"CreationDate" not in pdf


def test_cli_pdf_is_deterministic(capsys, tmp_path):
    paths = []
    for sub in ("a", "b"):
        code, _, _ = run(
            capsys,
            "design",
            "--system",
            str(SYSTEMS / "van_der_pol.yaml"),
            "--eps",
            "0.01",
            "--out",
            str(tmp_path / sub),
        )
        assert code == 0
        paths.append(tmp_path / sub / "design_van_der_pol.pdf")
    assert paths[0].read_bytes() == paths[1].read_bytes()


def test_cli_design_validate_van_der_pol(capsys, tmp_path):
    code, out, err = run(
        capsys,
        "design",
        "--system",
        str(SYSTEMS / "van_der_pol.yaml"),
        "--eps",
        "0.005",
        "--validate",
        "--out",
        str(tmp_path),
    )
    assert code == 0, err
    assert "confirmed" in out and "sigma_limit_sim" in out
    d = json.loads((tmp_path / "design_van_der_pol.json").read_text())
    assert len(d["validation"]["points"]) >= 3  # optimum + points along the curve


def test_cli_done_when_wing_validate(capsys, tmp_path):
    code, out, err = run(
        capsys,
        "design",
        "--system",
        str(SYSTEMS / "wing.yaml"),
        "--eps",
        "0.005",
        "--validate",
        "--json",
        "--out",
        str(tmp_path),
    )
    assert code == 0, err
    d = json.loads(out)
    assert d["sigma_hopf"] == pytest.approx(0.933046, abs=5e-7)
    assert d["validation"]["verdict"].startswith("confirmed")


@pytest.mark.parametrize(
    "argv, needle",
    [
        (["--eps", "0"], "--eps"),
        (["--eps", "abc"], "--eps"),
        (["--eps", "-1"], "--eps"),
        (["--eps", "0.005", "--mu-range", "0.1", "0.9"], "--mu-range"),
        (["--eps", "0.005", "--xi-h", "0"], "--xi-h"),
        (["--eps", "0.005", "--mh", "nan"], "--mh"),
    ],
)
def test_cli_bad_options_exit_2_one_line(capsys, tmp_path, argv, needle):
    try:
        code = main(["design", "--system", str(SYSTEMS / "wing.yaml"), "--out", str(tmp_path), *argv])
    except SystemExit as exc:  # argparse type errors
        code = exc.code
    err = capsys.readouterr().err
    assert code == 2
    assert len(err.strip().splitlines()) == 1 and needle in err
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize(
    "text, needle",
    [
        ("mass: [[1]]\n", "missing required key"),
        ("name: [\n", "invalid YAML"),
        (
            "parameter: {name: s, range: [0, 1]}\nmass: [[1]]\ndamping: [[0.1]]\n"
            "stiffness: [['1 - s']]\nnes: {A: [1], B_tilde: [1]}\n",
            "not a Hopf bifurcation",
        ),
    ],
)
def test_cli_bad_structure_exit_2_one_line(capsys, tmp_path, text, needle):
    f = tmp_path / "bad.yaml"
    f.write_text(text)
    code = main(["design", "--system", str(f), "--eps", "0.005", "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err
    assert code == 2
    assert len(err.strip().splitlines()) == 1 and needle in err and err.startswith("nes-repro")

"""Conditions of the paper's limit mechanism (nes_repro.theory.mechanism, docs/mechanism.md)."""

import math

import numpy as np
import pytest

from nes_repro.model.structure import state_matrix
from nes_repro.model.wing import wing_nes, wing_primary
from nes_repro.simulate.limit_search import LimitSettings
from nes_repro.simulate.limits import mitigation_limit
from nes_repro.theory.centre_manifold import centre_manifold_coefficients_numeric
from nes_repro.theory.mechanism import (
    KAPPA_MAX,
    SEP_MAX,
    check_mechanism,
    check_reduction,
    fold_passage_kappa,
    fold_slope,
    paper_mechanism,
    reduced_flow,
    rho_fold_singular,
    rho_fold_singular_numeric,
    s_e2_is_threshold,
    time_scale_ratio,
    zeroth_order_limit,
)
from nes_repro.theory.reduction import reduce_system
from nes_repro.theory.scaling_law import fold_scaling
from nes_repro.theory.zeroth_order import (
    critical_manifold,
    critical_manifold_phase,
    fixed_points,
    fold_points,
    mitigation_limit_zeroth_order,
    rho0_U,
)

OMEGA = 0.8293607061639237  # Im lambda_1 of the wing at its Hopf point (only sets mu here)

#: (delta, m_h, xi_h, mu): the paper's NES, the offset placement (docs/mechanism.md), two placements
#: whose folded singularity lies above rho^U_0 (found by a random scan, docs/mechanism.md).
PLACEMENTS = {
    "paper": (-0.8, 1.0, 5.0, 0.25 / OMEGA),
    "offset": (0.5, 2.0, 3.0, 0.3 / OMEGA),
    "fold_A": (-1.381, 1.821, 5.134, 0.081),
    "fold_B": (1.066, 2.653, 8.889, 0.286),
    "trap": (0.424, 2.632, 6.336, 0.180),
}


def _red(name, eps=0.005):
    d, mh, xi, mu = PLACEMENTS[name]
    primary = wing_primary()
    nes = wing_nes(eps, mu * OMEGA, xi_h=xi, m_h=mh, delta=d)
    return primary, nes, reduce_system(primary, nes)


def _coeffs(red):
    return red.a, red.b, red.mu, red.alpha


@pytest.mark.parametrize("name", list(PLACEMENTS))
def test_rho_F_closed_form_matches_fixed_point_crossing(name):
    a, b, mu, alpha = _coeffs(_red(name)[2])
    rF = rho_fold_singular(a, b, mu, alpha)
    assert rho_fold_singular_numeric(a, b, mu, alpha) == pytest.approx(rF, rel=1e-9)
    # and f^LF of the scaling-law module (an independent evaluation) vanishes there
    assert abs(fold_scaling(rF, a, b, mu, alpha, 0.005).f_LF) < 1e-12
    assert fold_scaling(rF + 0.01, a, b, mu, alpha, 0.005).f_LF > 0


def test_rho_F_does_not_depend_on_alpha():
    a, b, mu, alpha = _coeffs(_red("offset")[2])
    assert rho_fold_singular(a, b, mu, 3.7 * alpha) == pytest.approx(
        rho_fold_singular(a, b, mu, alpha), rel=1e-12
    )


@pytest.mark.parametrize("name", ["paper", "offset", "fold_B"])
def test_kappa_is_normalisation_free_and_scales_as_eps_one_third(name):
    a, b, mu, alpha = _coeffs(_red(name)[2])
    rho = rho_fold_singular(a, b, mu, alpha) + 0.3
    k = fold_passage_kappa(rho, a, b, mu, alpha, 1e-3)
    fp = fold_points(mu, alpha)
    fLF = float(fold_scaling(rho, a, b, mu, alpha, 1e-3).f_LF)
    s0, d0, h = fp["s_LF"], fp["Delta_LF"], 1e-6
    for second in (1.0, -2.5):
        # numeric centre manifold with another r_a normalisation, f_q by differences of f
        a1, a2, r_a = centre_manifold_coefficients_numeric(mu, alpha, r_a_second=second)

        def f(q, r_a=r_a):
            s, d = s0 + q * r_a[0], d0 + q * r_a[1]
            return (rho - a.real) * fp["r_LF"] - (b.real * math.cos(d) - b.imag * math.sin(d)) * s

        fq = (f(h) - f(-h)) / (2 * h)
        k_num = abs(fq) * abs(1e-3 * a2 / a1**2) ** (1 / 3) / fLF ** (2 / 3)
        assert k_num == pytest.approx(k, rel=1e-5)
    assert fold_passage_kappa(rho, a, b, mu, alpha, 8e-3) == pytest.approx(2 * k, rel=1e-12)
    assert math.isinf(fold_passage_kappa(rho - 0.6, a, b, mu, alpha, 1e-3))
    assert fold_slope(a, b, mu, alpha) < 0  # the slow drift decreases past the fold


@pytest.mark.parametrize("name", ["paper", "offset"])
def test_s_e2_is_an_unstable_threshold_of_the_reduced_flow(name):
    # The paper's "largest unstable fixed point": below it the flow on the right branch runs
    # down to the right fold (SMR), above it to infinity.  This holds on the offset placement
    # too, so stability of s^e_2 is not what breaks the mechanism there.
    a, b, mu, alpha = _coeffs(_red(name)[2])
    rho = rho0_U(a, b, mu)
    ok, why = s_e2_is_threshold(rho, a, b, mu, alpha)
    assert ok, why
    s2 = fixed_points(rho, a, b, mu, alpha)[1]
    sRF = fold_points(mu, alpha)["s_RF"]
    below = np.linspace(sRF * 1.001, s2 * 0.999, 50)
    above = np.linspace(s2 * 1.001, 3 * s2, 50)
    assert np.all(reduced_flow(below, rho, a, b, mu, alpha) < 0)
    assert np.all(reduced_flow(above, rho, a, b, mu, alpha) > 0)


def test_stable_s_e2_is_reported():
    # placement "trap" (random scan): rho^U_0 = -0.888 < a_R = -0.797, so the large-amplitude
    # flow decays there and s^e_2 attracts instead of separating
    a, b, mu, alpha = _coeffs(_red("trap")[2])
    rho = rho0_U(a, b, mu)
    assert rho < a.real
    ok, why = s_e2_is_threshold(rho, a, b, mu, alpha)
    assert not ok and "is stable" in why
    s2 = fixed_points(rho, a, b, mu, alpha)[1]
    assert reduced_flow(s2 * 0.99, rho, a, b, mu, alpha) > 0 > reduced_flow(s2 * 1.01, rho, a, b, mu, alpha)
    chk = check_mechanism(a, b, mu, alpha, 0.005)
    assert not chk.conditions["s_e2_threshold"]
    assert any("is stable" in r for r in chk.reasons)
    # the folded singularity is far above, and there s^e_2 is a threshold below s^U
    assert chk.rho0_branch == "rho_F" and chk.rho0_limit == rho_fold_singular(a, b, mu, alpha)


def test_reduced_flow_is_the_slow_flow_on_the_manifold():
    # s' from r' = f and r = H(s): compare with the slow-flow vector field at eps -> 0
    from nes_repro.theory.zeroth_order import critical_manifold_derivative, f_on_manifold

    a, b, mu, alpha = _coeffs(_red("offset")[2])
    s = np.array([0.2, 0.6, 0.9])
    rho = 1.3
    expect = f_on_manifold(s, rho, a, b, mu, alpha) / critical_manifold_derivative(s, mu, alpha)
    assert np.allclose(reduced_flow(s, rho, a, b, mu, alpha), expect)
    assert np.all(np.isfinite(critical_manifold(s, mu, alpha)))
    assert np.all(np.cos(critical_manifold_phase(s, mu, alpha)) < 0)


def test_paper_wing_satisfies_every_condition():
    a, b, mu, alpha = _coeffs(_red("paper")[2])
    chk = check_mechanism(a, b, mu, alpha, 0.005)
    assert chk.applies and not chk.reasons
    assert chk.rho0_branch == "rho0_U"
    assert chk.rho0_limit == pytest.approx(mitigation_limit_zeroth_order(a, b, mu))
    assert chk.kappa < KAPPA_MAX
    assert chk.sep == pytest.approx(time_scale_ratio(chk.rho_ref, a, mu, 0.005)) and chk.sep < SEP_MAX


def test_time_scale_ratio_flags_weak_separation():
    # fold_A has mu = 0.081: at rho = 3.4 (its simulated full-order limit at eps = 0.005)
    # the slow rate is a quarter of the fast one
    a, b, mu, alpha = _coeffs(_red("fold_A")[2])
    assert time_scale_ratio(3.4, a, mu, 0.005) == pytest.approx(0.005 * (3.4 - a.real) / mu)
    assert time_scale_ratio(3.4, a, mu, 0.005) > 0.25
    chk = check_mechanism(a, b, mu, alpha, 0.005, rho_pred=3.4)
    assert not chk.conditions["time_scales"]
    assert any("time scales do not separate" in r for r in chk.reasons)


def test_offset_placement_fails_the_fold_passage_condition():
    a, b, mu, alpha = _coeffs(_red("offset")[2])
    chk = check_mechanism(a, b, mu, alpha, 0.01)
    assert chk.conditions == {
        "s_e2_threshold": True,
        "fold_reached": True,
        "airy_passage": False,
        "time_scales": True,
    }
    assert not chk.applies
    assert len(chk.reasons) == 1 and chk.reasons[0].startswith("paper mechanism does not apply: ")
    assert chk.kappa > 5
    d = chk.to_dict()
    assert d["mechanism_applies"] is False and d["rho0_branch"] == "rho0_U"
    d_red = check_reduction(_red("offset", eps=0.01)[2]).to_dict()
    from nes_repro.theory.mechanism import DRIFT_MAX, MODE_SEPARATION_MIN

    ok = d_red["mode_separation_ratio"] >= MODE_SEPARATION_MIN
    frozen = abs(d_red["coefficient_drift"]) <= DRIFT_MAX
    assert d_red["mechanism_conditions"] == {
        **d["mechanism_conditions"],
        "single_mode": ok,
        "frozen_coefficients": frozen,
    }
    assert d_red["mode_decay_ratio"] == pytest.approx(21.3, abs=0.1)  # 0.176 / (0.01 x 0.829)
    # the wing's other pair at the Hopf point, by numpy directly: |lambda_2 - lambda_1| / (eps omega)
    red = _red("offset", eps=0.01)[2]
    ev = np.linalg.eigvals(state_matrix(red.primary, red.sigma_hopf))
    lam1 = ev[np.argmin(np.abs(ev - 1j * red.omega))]
    lam2 = ev[(ev.imag > 0) & (np.abs(ev - lam1) > 1e-9)][0]
    assert d_red["mode_separation_ratio"] <= abs(lam2 - lam1) / (0.01 * red.omega) * (1 + 1e-12)
    assert d_red["mode_separation_ratio"] == pytest.approx(abs(lam2 - lam1) / (0.01 * red.omega), rel=0.05)
    skip = ("mechanism_conditions", "mode_decay_ratio", "mode_separation_ratio", "coefficient_drift")
    skip += ("mechanism_reasons",)
    assert {k: v for k, v in d_red.items() if k not in skip} == {k: v for k, v in d.items() if k not in skip}
    assert d_red["mechanism_reasons"][: len(d["mechanism_reasons"])] == d["mechanism_reasons"]


@pytest.mark.parametrize("name", ["fold_A", "fold_B"])
def test_folded_singularity_above_rho0U_sets_the_zeroth_order_limit(name):
    a, b, mu, alpha = _coeffs(_red(name)[2])
    rF = rho_fold_singular(a, b, mu, alpha)
    assert rF > mitigation_limit_zeroth_order(a, b, mu)
    lim, branch, why = zeroth_order_limit(a, b, mu, alpha)
    assert branch == "rho_F" and lim == rF and why == ""
    chk = check_mechanism(a, b, mu, alpha, 0.005)
    assert not chk.conditions["fold_reached"] and not chk.applies
    assert chk.rho0_limit == rF
    # between rho^U_0 and rho^F the trajectory is held by s^e_1 on the left branch
    rho = 0.5 * (rho0_U(a, b, mu) + rF)
    s1 = fixed_points(rho, a, b, mu, alpha)[0]
    assert s1 < fold_points(mu, alpha)["s_LF"]
    assert reduced_flow(s1 * 0.99, rho, a, b, mu, alpha) > 0 > reduced_flow(s1 * 1.01, rho, a, b, mu, alpha)


@pytest.mark.slow
def test_slow_flow_limit_tends_to_rho_F_not_rho0U():
    # fold_A: rho^U_0 = 1.511, rho^F = 1.760; simulated slow-flow limit at eps = 3e-4
    # (t_end = 30, rtol = 2e-3; 1.767 measured, 3.7 s) is within 1 % of rho^F
    primary, nes, red = _red("fold_A", eps=3e-4)
    a, b, mu, alpha = _coeffs(red)
    rF = rho_fold_singular(a, b, mu, alpha)
    st = LimitSettings(t_end=30.0, rtol=2e-3, n_verify=0, rho_min=0.6, rho_max=3.6, n_scan=13)
    res = mitigation_limit("slow", primary, nes, st, red, progress=False)
    assert abs(res.rho_limit / rF - 1) < 0.01
    assert res.rho_limit > 1.1 * rho0_U(a, b, mu)


def test_predict_hook():
    # the signature predict(..., mechanism=paper_mechanism) expects: (red, rho) -> (bool, str)
    from nes_repro.theory.predict import predict

    primary, nes, red = _red("offset", eps=0.01)
    ok, why = paper_mechanism(red, rho0_U(red.a, red.b, red.mu))
    assert ok is False and why.startswith("paper mechanism does not apply: fold passage")
    ok, why = paper_mechanism(_red("paper")[2], 2.2)
    assert ok is True and "holds" in why
    d = predict(primary, nes, sigma=0.955, reduction=red, mechanism=paper_mechanism)
    assert d.paper_mechanism is False
    assert "kappa" in d.paper_mechanism_reason


@pytest.mark.slow
def test_offset_full_order_limit_is_far_above_the_papers_and_the_check_says_so():
    # limit full = 1.405 at eps = 0.01 (benchmarks/mechanism_eps_scan.py offset_full), rho^U_0 = 1.1807
    primary, nes, red = _red("offset", eps=0.01)
    a, b, mu, alpha = _coeffs(red)
    st = LimitSettings(rtol=2e-3, n_verify=0, rho_min=0.8, rho_max=2.0, n_scan=13)
    res = mitigation_limit("full", primary, nes, st, red, progress=False)
    assert res.rho_limit > 1.15 * rho0_U(a, b, mu)
    assert not check_reduction(red).applies


def test_single_mode_premise_fails_for_a_weakly_damped_second_mode(tmp_path):
    # chain3 with light damping: the second mode (-0.07 + 0.69j) decays at about 6 eps omega
    # at eps = 0.02 and lies about 13 eps omega from the critical one (0.563j), less than the
    # 20 eps omega the reduction needs
    import yaml

    from nes_repro.model.structure_file import load_structure
    from nes_repro.theory.mechanism import MODE_SEPARATION_MIN, other_modes_decay, other_modes_separation
    from nes_repro.theory.reduction import reduce_system

    d = yaml.safe_load(open("config/systems/chain3.yaml"))
    d["constants"].update(c_e=0.05, c_h=0.02)
    f = tmp_path / "light.yaml"
    f.write_text(yaml.safe_dump(d))
    spec = load_structure(f)
    red = reduce_system(spec.primary, spec.nes(0.02, 0.3 * 0.563))
    ratio, decay, _ = other_modes_decay(red, 1.0)
    assert decay == pytest.approx(0.07, abs=0.01)
    assert ratio == pytest.approx(decay / (0.02 * red.omega))
    assert other_modes_separation(red, 1.0)[0] < MODE_SEPARATION_MIN
    chk = check_reduction(red)
    assert chk.conditions["single_mode"] is False and not chk.applies
    assert any("single-mode reduction's premise" in r for r in chk.reasons)
    # the shipped damping separates the modes
    spec = load_structure("config/systems/chain3.yaml")
    red = reduce_system(spec.primary, spec.nes(0.005, 0.15))
    assert check_reduction(red).conditions["single_mode"] is True


def _two_modes(omega2: float, zeta2: float):
    """A 2-DOF primary of two uncoupled modes: mode 1 (omega 1) loses stability at sigma = 0.02
    (damping 0.02 - sigma), mode 2 at ``omega2`` with damping ratio ``zeta2``, its own."""
    from nes_repro.model.structure import PrimaryStructure

    zero = np.zeros((2, 2))
    return PrimaryStructure(
        mass=np.eye(2),
        damping=(np.diag([0.02, 2 * zeta2 * omega2]), np.diag([-1.0, 0.0])),
        stiffness=(np.diag([1.0, omega2**2]), zero),
        sigma_range=(0.0, 0.2),
    )


@pytest.mark.parametrize(
    ("omega2", "zeta2", "holds"),
    [
        (3.0, 0.001, True),  # barely damped (decay ratio 0.6) but far in frequency: the premise holds
        (1.05, 0.001, False),  # as barely damped and close in frequency: it fails
        (1.05, 0.5, True),  # close in frequency but strongly damped: far in the complex plane
    ],
)
def test_single_mode_premise_is_the_distance_in_the_complex_plane(omega2, zeta2, holds):
    from nes_repro.theory.single_mode import MODE_SEPARATION_MIN, other_modes_separation

    primary = _two_modes(omega2, zeta2)
    from nes_repro.model.structure import NES

    unit = np.array([1.0, 0.0])
    nes = NES(eps=0.005, mass=1.0, damping=0.2, stiffness=4 / 3, A=unit, B_tilde=unit)
    red = reduce_system(primary, nes)
    ratio, dist, _ = other_modes_separation(red, 1.0)
    lam2 = complex(-zeta2 * omega2, omega2 * math.sqrt(1 - zeta2**2))
    assert dist == pytest.approx(abs(lam2 - 1j * red.omega), rel=0.05)
    assert (ratio >= MODE_SEPARATION_MIN) is holds
    assert check_reduction(red, 1.0).conditions["single_mode"] is holds

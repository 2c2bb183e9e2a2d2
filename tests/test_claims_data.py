import numpy as np
import pytest

from nes_repro.claims import data, data_figures, data_slow
from nes_repro.model.wing import wing_nes, wing_primary
from nes_repro.simulate.full_order import FullOrderSystem
from nes_repro.simulate.slow_flow import SlowFlowSystem
from nes_repro.theory.first_order_terms import first_order_terms, phi2_rate
from nes_repro.theory.reduction import hopf_point, reduce_system, rho_of_sigma
from nes_repro.theory.zeroth_order import critical_manifold, fold_points, s_down, s_up


def test_regime_thresholds_order_the_fig4_regimes():
    primary = wing_primary()
    red = reduce_system(primary, wing_nes(0.01, 0.3, xi_h=4.0))
    th = data.regime_thresholds(red, 0.01)
    assert th["rho_T"] < th["rho_P"] < th["rho_U"]
    # the four Theta of Fig. 4 fall one in each window (section 3.4's sequence)
    rhos = [rho_of_sigma(primary, t, 0.01, red.omega) for t in (0.94, 0.945, 0.97, 0.98)]
    edges = [th["rho_T"], th["rho_P"], th["rho_U"]]
    assert [sum(r > e for e in edges) for r in rhos] == [0, 1, 2, 3]
    # alpha drops out at this order: the thresholds are those of xi_h = 5
    th5 = data.regime_thresholds(reduce_system(primary, wing_nes(0.01, 0.3, xi_h=5.0)), 0.01)
    assert th5 == pytest.approx(th, rel=1e-9)


@pytest.mark.slow
def test_relaxation_needs_the_folds():
    red = reduce_system(wing_primary(), wing_nes(0.01, 0.25))
    ds = data.smr_bound_dataset(red, 0.01, [0.5, 0.65], [1.75, 3.0], 30.0, 0.5)
    assert ds.relaxing.values.tolist() == [[1, 0], [0, 0]]


# ---------------------------------------------------------------- the claims first listed as not checkable


def _averaged_full_order_phi2_rate(primary, red, phi1t: complex, phi2: complex, n: int = 256) -> complex:
    """``dphi2/dT`` of the full-order system at frozen slow variables, averaged over a period.

    The state is built from ``q1 = phi~1 e^{jT}`` (critical mode only) and
    ``psi = w_T + j w = phi2 e^{jT}`` by inverting ``v = x + eps B h``, ``h = w + A x``; the
    full-order field gives ``w''``, and ``psi_T - j psi = w_TT + w``.
    """
    full = FullOrderSystem.from_model(primary, red.nes, red.sigma_hopf, red)
    nd, A, B, om, eps = primary.n_dof, full.A, full.B, red.omega, red.nes.eps
    M = np.eye(nd) + eps * np.outer(B, A)
    acc = 0j
    for T in 2 * np.pi * np.arange(n) / n:
        q1, psi = phi1t * np.exp(1j * T), phi2 * np.exp(1j * T)
        v, vd = 2 * (red.r1[:nd] * q1).real, 2 * (red.r1[nd:] * q1).real
        w, wd = psi.imag, om * psi.real
        x, xd = np.linalg.solve(M, v - eps * B * w), np.linalg.solve(M, vd - eps * B * wd)
        dy = full.rhs(0.0, np.concatenate([x, xd, [w + A @ x, wd + A @ xd]]))
        wdd = dy[2 * nd + 1] - A @ dy[nd : 2 * nd]
        acc += (wdd / om**2 + w) * np.exp(-1j * T)
    return acc / n


def test_first_order_terms_against_the_averaged_full_order():
    # the O(eps) terms leave an O(eps^2) residual; eq:slowcomplex2 (terms dropped) an O(eps) one
    primary = wing_primary()
    th = hopf_point(primary)
    phi1t, phi2 = 0.1 + 0.05j, 0.3 - 0.2j
    kept, dropped = [], []
    for eps in (0.02, 0.01):
        red = reduce_system(primary, wing_nes(eps, 0.25), th)
        ref = _averaged_full_order_phi2_rate(primary, red, phi1t, phi2)
        phi1 = -2 * red.kappa * phi1t
        zero = -0.5 * phi1 - 0.5 * (red.mu + 1j) * phi2 + 0.375j * red.alpha * abs(phi2) ** 2 * phi2
        kept.append(abs(ref - phi2_rate(first_order_terms(red), red.mu, red.alpha, eps, phi1, phi2)))
        dropped.append(abs(ref - zero))
    assert kept[0] / kept[1] == pytest.approx(4.0, rel=0.1)  # O(eps^2)
    assert dropped[0] / dropped[1] == pytest.approx(2.0, rel=0.1)  # O(eps)
    assert kept[1] < 0.02 * dropped[1]


def test_equivalent_coefficients_reproduce_the_corrected_slow_flow(wing_red):
    # eq:slowcomplex2 with the effective coefficients, in T' = nu T and phi1' = (g/nu) phi1,
    # is the slow flow with the O(eps) terms
    eps, rho = 0.05, 1.3
    terms = first_order_terms(wing_red)
    eff = terms.effective(wing_red.a, wing_red.b, wing_red.mu, wing_red.alpha, eps)
    kept = SlowFlowSystem(eff.a, eff.b, eff.mu, eff.alpha, eff.eps, rho)
    rng = np.random.default_rng(1)
    for _ in range(5):
        phi1, phi2 = complex(*rng.normal(size=2)) * 0.3, complex(*rng.normal(size=2)) * 0.3
        p1 = eff.phi1_factor * phi1
        dy = kept.rhs(0.0, np.array([p1.real, p1.imag, phi2.real, phi2.imag]))
        dphi1 = -eps * ((wing_red.a - rho) * phi1 + wing_red.b * phi2)  # eq:slowcomplexa, unchanged
        rate2 = phi2_rate(terms, wing_red.mu, wing_red.alpha, eps, phi1, phi2)
        nu = eff.time_factor
        assert complex(dy[0], dy[1]) == pytest.approx(eff.phi1_factor * dphi1 / nu, abs=1e-13)
        assert complex(dy[2], dy[3]) == pytest.approx(rate2 / nu, abs=1e-13)


def test_nearest_simulated_mu_without_repeats():
    assert data_slow.nearest_simulated_mu([0.05, 0.2256, 0.4012, 0.5768], [0.15, 0.3, 0.45]) == [1, 2]
    assert data_slow.nearest_simulated_mu(np.linspace(0.05, 0.5768, 15), [0.15, 0.3, 0.45]) == [3, 7, 11]


def test_slow_part_distances_keep_the_slow_direction_only():
    mu, alpha = 0.3, 7.27
    fp = fold_points(mu, alpha)
    sd, su = s_down(mu, alpha), s_up(mu, alpha)
    left = np.linspace(sd, fp["s_LF"], 400)  # slow ascent, 1e-3 above M_0
    right = np.linspace(su, fp["s_RF"], 400)  # slow descent, 2e-3 above M_0
    jump = np.linspace(fp["s_LF"], su, 50)  # fast jump across the right window, far from M_0
    s = np.concatenate([left, jump, right])
    r = np.concatenate(
        [
            critical_manifold(left, mu, alpha) + 1e-3,
            np.full(jump.size, fp["r_LF"]),
            critical_manifold(right, mu, alpha) + 2e-3,
        ]
    )
    tau = np.concatenate([np.linspace(0, 1, 400), 1 + np.linspace(1e-5, 1e-3, 50), np.linspace(1.01, 2, 400)])
    out = data_figures.slow_part_distances(s, r, tau, mu, alpha)
    assert out["left"][0] == pytest.approx(1e-3, rel=1e-6) and out["left"][1] > 150
    assert out["right"][0] == pytest.approx(2e-3, rel=1e-6) and out["right"][1] > 150


def test_se2_points_sit_on_both_sides_of_the_condition(wing_red):
    st = data_slow.Se2Settings(0.001, (0.3,), (0.5, 0.8), (1.2, 1.6))
    pts = data_slow.se2_points(wing_red, st.eps, st)
    assert [p[1] for p in pts] == [True, True, False, False]
    assert all(p[2] > s_up(wing_red.mu, wing_red.alpha) for p in pts[:2])


def test_printed_phi1_term_of_slowcomplexb_has_a_stray_half():
    # docs/errata.md E16: with the printed 1/2 on the A C B term the residual is O(eps)
    from dataclasses import replace

    primary = wing_primary()
    th = hopf_point(primary)
    phi1t = 0.3 + 0.1j  # phi2 = 0: only the phi~1 term of the bracket acts
    ours, printed = [], []
    for eps in (0.002, 0.001):
        red = reduce_system(primary, wing_nes(eps, 0.25), th)
        ref = _averaged_full_order_phi2_rate(primary, red, phi1t, 0j)
        terms = first_order_terms(red)
        n, A = primary.n_dof, red.nes.A
        half = (0.5 * terms.ACB * (A @ red.r1[n:]) + terms.AKB * (A @ red.r1[:n])) / red.omega**2
        phi1 = -2 * red.kappa * phi1t
        for out, t in ((ours, terms), (printed, replace(terms, kappa_e=complex(half)))):
            out.append(abs(ref - phi2_rate(t, red.mu, red.alpha, eps, phi1, 0j)))
    assert ours[0] / ours[1] == pytest.approx(4.0, rel=0.05)
    assert printed[0] / printed[1] < 3.0

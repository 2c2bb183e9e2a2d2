import math

import numpy as np
import pytest
from scipy.optimize import brentq, minimize_scalar

from nes_repro.model.errors import ParameterError
from nes_repro.theory.centre_manifold import fast_rhs
from nes_repro.theory.roots import largest_fixed_point
from nes_repro.theory.zeroth_order import (
    MU_MAX,
    critical_manifold,
    critical_manifold_derivative,
    critical_manifold_phase,
    f_on_manifold,
    fixed_point_stability,
    fixed_points,
    fold_points,
    is_attracting,
    left_fold,
    mitigation_limit_zeroth_order,
    mu0_opt,
    mu0_opt_numeric,
    mu_star,
    rho0_U,
    rho0_U_numeric,
    rho_S,
    right_fold,
    s_down,
    s_up,
)

MUS = [0.05, 0.15, 0.25, 0.35, 0.45, 0.55]


@pytest.mark.parametrize("mu", MUS)
def test_folds_are_roots_of_H_prime(mu):
    alpha = 5.0

    def H(s):
        return critical_manifold(s, mu, alpha)

    def dH(s):
        return critical_manifold_derivative(s, mu, alpha)

    sLF, sRF = left_fold(mu, alpha), right_fold(mu, alpha)
    s_mid = math.sqrt(8 / (9 * alpha))  # X = 2/3 lies between the folds, where H' < 0
    assert brentq(dH, 1e-6, s_mid, xtol=1e-14) == pytest.approx(sLF, rel=1e-10)
    assert brentq(dH, s_mid, 3.0, xtol=1e-14) == pytest.approx(sRF, rel=1e-10)
    # derivative formula against a centred difference
    for s in (0.3 * sLF, 0.5 * (sLF + sRF), 1.5 * sRF):
        h = 1e-6
        assert dH(s) == pytest.approx((H(s + h) - H(s - h)) / (2 * h), rel=1e-7)


@pytest.mark.parametrize("mu", MUS)
def test_s_up_and_s_down_are_horizontal_projections(mu):
    alpha = 5.0

    def H(s):
        return float(critical_manifold(s, mu, alpha))

    sLF, sRF = left_fold(mu, alpha), right_fold(mu, alpha)
    sU = brentq(lambda s: H(s) - H(sLF), sRF, 5.0, xtol=1e-14)
    sD = brentq(lambda s: H(s) - H(sRF), 1e-9, sLF, xtol=1e-14)
    assert s_up(mu, alpha) == pytest.approx(sU, rel=1e-10)
    assert s_down(mu, alpha) == pytest.approx(sD, rel=1e-10)


def test_critical_manifold_solves_fast_equations():
    mu, alpha = 0.25, 5.0
    s = np.linspace(0.01, 1.2, 50)
    r = critical_manifold(s, mu, alpha)
    d = critical_manifold_phase(s, mu, alpha)
    g1, g2 = fast_rhs(r, s, d, mu, alpha)
    np.testing.assert_allclose(g1, 0, atol=1e-14)
    np.testing.assert_allclose(g2, 0, atol=1e-13)
    np.testing.assert_allclose(np.tan(d), (3 * alpha * s**2 - 4) / (4 * mu), rtol=1e-9)


def test_attracting_where_H_increasing():
    # fast-subsystem Jacobian eigenvalues on the manifold, computed numerically
    mu, alpha = 0.25, 5.0
    sLF, sRF = left_fold(mu, alpha), right_fold(mu, alpha)
    for s, expected in ((0.5 * sLF, True), (0.5 * (sLF + sRF), False), (1.3 * sRF, True)):
        r = float(critical_manifold(s, mu, alpha))
        d = float(critical_manifold_phase(s, mu, alpha))
        h = 1e-7
        J = np.column_stack(
            [
                (np.array(fast_rhs(r, s + h, d, mu, alpha)) - np.array(fast_rhs(r, s - h, d, mu, alpha)))
                / (2 * h),
                (np.array(fast_rhs(r, s, d + h, mu, alpha)) - np.array(fast_rhs(r, s, d - h, mu, alpha)))
                / (2 * h),
            ]
        )
        stable = bool(np.all(np.linalg.eigvals(J).real < 0))
        assert stable == expected
        assert bool(is_attracting(s, mu, alpha)) == expected


def test_fold_points_need_mu_below_inverse_sqrt3():
    with pytest.raises(ParameterError, match="mu="):
        left_fold(MU_MAX, 5.0)
    with pytest.raises(ParameterError, match="0.6"):
        fold_points(0.6, 5.0)


def test_fixed_points_are_zeros_of_f_on_manifold(wing_red):
    a, b, alpha = wing_red.a, wing_red.b, wing_red.alpha
    mu = wing_red.mu
    for rho in (0.8, 1.5, 2.5):
        s1, s2 = fixed_points(rho, a, b, mu, alpha)
        assert s1 < s2
        for s in (s1, s2):
            assert f_on_manifold(s, rho, a, b, mu, alpha) == pytest.approx(0, abs=1e-12)
    # beyond rho^S no nontrivial fixed point
    rs = rho_S(a, b, mu)
    assert all(math.isnan(x) for x in fixed_points(rs + 1e-3, a, b, mu, alpha))
    assert all(math.isfinite(x) for x in fixed_points(rs - 1e-3, a, b, mu, alpha))


def test_single_fixed_point_is_s_e2(wing_red):
    """Where only one root of eq:eqPFSF has s^2 > 0 it is the larger one and fills the s^e_2 slot."""
    a, b, alpha, mu = wing_red.a, wing_red.b, wing_red.alpha, wing_red.mu
    rho = 0.25  # between a_R and the rho where s^e_1 appears: the smaller root has s^2 < 0
    s1, s2 = fixed_points(rho, a, b, mu, alpha)
    assert math.isnan(s1)
    assert s2 == pytest.approx(largest_fixed_point(rho, a, b, mu, alpha), rel=1e-12)
    assert f_on_manifold(s2, rho, a, b, mu, alpha) == pytest.approx(0, abs=1e-12)
    # f on the manifold changes sign once for s > 0: there is no smaller fixed point
    grid = np.linspace(1e-4, 2 * s2, 20001)
    f = f_on_manifold(grid, rho, a, b, mu, alpha)
    crossings = grid[1:][np.sign(f[1:]) != np.sign(f[:-1])]
    assert crossings.size == 1 and crossings[0] == pytest.approx(s2, abs=1e-3)
    # continuity with the two-root range: s^e_2 moves little as s^e_1 appears
    s1_next, s2_next = fixed_points(0.5, a, b, mu, alpha)
    assert math.isfinite(s1_next) and abs(s2_next - s2) < abs(s1_next - s2)


def test_fixed_point_stability_on_left_branch(wing_red):
    a, b, alpha, mu = wing_red.a, wing_red.b, wing_red.alpha, wing_red.mu
    rho = 0.6  # s^e_1 on the left attracting branch: a stable periodic response
    s1, s2 = fixed_points(rho, a, b, mu, alpha)
    assert s1 < left_fold(mu, alpha)
    assert fixed_point_stability(s1, rho, a, b, mu, alpha) == "stable"
    assert fixed_point_stability(s2, rho, a, b, mu, alpha) == "unstable"


@pytest.mark.parametrize("mu", [0.05, 0.2, 0.3, 0.4, 0.45])
def test_rho0_U_closed_form_against_root_find(wing_red, mu):
    a, b, alpha = wing_red.a, wing_red.b, wing_red.alpha
    assert rho0_U(a, b, mu) == pytest.approx(rho0_U_numeric(a, b, mu, alpha), rel=1e-9)


def test_mu_star_is_a_touching_point(wing_red):
    a, b, alpha = wing_red.a, wing_red.b, wing_red.alpha
    ms = mu_star(a, b)
    assert 0 < ms < MU_MAX
    grid = np.linspace(0.01, MU_MAX - 1e-6, 500)
    diff = np.array([rho0_U(a, b, m) - rho_S(a, b, m) for m in grid])
    assert np.all(diff <= 1e-9)  # rho^U_0 <= rho^S: touch, never cross
    assert rho0_U(a, b, ms) == pytest.approx(rho_S(a, b, ms), abs=1e-8)
    # beyond mu*, s^e_2 never reaches s^U: the root find fails and the limit is rho^S
    assert math.isnan(rho0_U_numeric(a, b, ms + 0.02, alpha))
    assert mitigation_limit_zeroth_order(a, b, ms + 0.02) == rho_S(a, b, ms + 0.02)
    assert mitigation_limit_zeroth_order(a, b, ms - 0.02) == rho0_U(a, b, ms - 0.02)


def test_zeroth_order_limit_independent_of_alpha(wing_red):
    a, b = wing_red.a, wing_red.b
    for alpha in (1.0, 7.3, 40.0):
        assert rho0_U_numeric(a, b, 0.3, alpha) == pytest.approx(rho0_U(a, b, 0.3), rel=1e-9)


def test_mu0_opt_closed_form_against_numeric(wing_red):
    a, b = wing_red.a, wing_red.b
    m_closed = mu0_opt(a, b)
    m_num = mu0_opt_numeric(a, b)
    assert m_closed == pytest.approx(m_num, abs=1e-6)
    res = minimize_scalar(lambda m: -rho0_U(a, b, m), bounds=(0.01, MU_MAX - 1e-6), method="bounded")
    assert m_closed == pytest.approx(res.x, abs=1e-4)

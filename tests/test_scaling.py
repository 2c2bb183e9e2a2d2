import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import minimize_scalar

from nes_repro.model.errors import ParameterError
from nes_repro.theory.centre_manifold import (
    airy_zeros,
    centre_manifold_coefficients,
    centre_manifold_coefficients_numeric,
    centre_manifold_coefficients_printed,
    fold_jacobian,
    fold_jacobian_printed,
)
from nes_repro.theory.scaling_law import (
    airy_law_qa,
    airy_law_s,
    drho_dmu,
    fold_scaling,
    mu_eps_opt,
    mu_eps_opt_asymptotic,
    rho_eps_U,
    rho_eps_U_asymptotic,
)
from nes_repro.theory.zeroth_order import (
    MU_MAX,
    critical_manifold,
    fixed_points,
    mu0_opt,
    rho0_U,
)

MUS = [0.05, 0.2, 0.3014, 0.45, 0.55]


@pytest.mark.parametrize("mu", MUS)
def test_fold_jacobian_eigenvalues_and_printed_form(mu):
    alpha = 7.27
    J = fold_jacobian(mu, alpha)
    ev = np.sort(np.linalg.eigvals(J).real)
    np.testing.assert_allclose(ev, [-mu, 0.0], atol=1e-12)
    np.testing.assert_allclose(J, fold_jacobian_printed(mu, alpha), rtol=1e-12)


@pytest.mark.parametrize("mu", MUS)
def test_centre_manifold_coefficients(mu):
    alpha = 7.27
    a1, a2, r_a = centre_manifold_coefficients(mu, alpha)
    # paper's normalisation (Delta-component of r_a equal to 1) reproduces eq:aa
    a1p, a2p = centre_manifold_coefficients_printed(mu, alpha)
    assert (a1, a2) == pytest.approx((a1p, a2p), rel=1e-10)
    # independent numeric tangent-space reduction (finite differences, numpy eig)
    a1n, a2n, r_an = centre_manifold_coefficients_numeric(mu, alpha)
    assert (a1n, a2n) == pytest.approx((a1, a2), rel=1e-4)  # O(h^2), h = 1e-4
    np.testing.assert_allclose(r_an, r_a, rtol=1e-4)
    # another normalisation changes a1, a2 but not their product
    a1m, a2m, _ = centre_manifold_coefficients_numeric(mu, alpha, r_a_second=-2.5)
    assert a1m == pytest.approx(-2.5 * a1, rel=1e-4)
    assert a1m * a2m == pytest.approx(a1 * a2, rel=1e-4)


def test_K_constants_do_not_depend_on_normalisation():
    mu, alpha, f = 0.3, 7.27, 0.2
    z0, zi = airy_zeros()
    out = []
    for c in (1.0, -2.5, 0.1):
        a1, a2, _ = centre_manifold_coefficients_numeric(mu, alpha, r_a_second=c)
        out.append(zi * (a1 / a2) * (f * a2 / a1**2) ** (2 / 3) if f * a2 / a1**2 > 0 else np.nan)
    # eps_hat must be positive for the normal form; the sign of r_a is fixed by a1 > 0
    assert out[0] == pytest.approx(out[2], rel=1e-4)


def test_airy_zeros_are_the_papers():
    z_aip, z_ai = airy_zeros()
    # the paper prints 5 decimals, truncated (2.338107 -> 2.33810): one unit of the last digit
    assert z_aip == pytest.approx(1.01879, abs=1e-5)  # eq:0Aip
    assert z_ai == pytest.approx(2.33810, abs=1e-5)  # eq:0Ai


def test_airy_law_solves_normal_form():
    eh = 0.01
    from scipy.special import airy

    v = np.linspace(-0.5, 2.0 * eh ** (2 / 3), 200)
    q = airy_law_qa(v, eh)
    # exact derivative from Ai'' = x Ai
    x = -(eh ** (-2 / 3)) * v
    ai, aip, _, _ = airy(x)
    dq = eh ** (1 / 3) * (x * ai**2 - aip**2) / ai**2 * (-(eh ** (-2 / 3)))
    np.testing.assert_allclose(eh * dq, q**2 + v, rtol=1e-10, atol=1e-12)
    # attracting branch far from the fold
    assert airy_law_qa(-1.0, eh) == pytest.approx(-1.0, abs=0.01)
    # zero and singularity
    z0, zi = airy_zeros()
    assert airy_law_qa(z0 * eh ** (2 / 3), eh) == pytest.approx(0.0, abs=1e-9)
    assert math.isnan(float(airy_law_qa(zi * eh ** (2 / 3) * 1.0001, eh)))
    with pytest.raises(ParameterError):
        airy_law_qa(0.0, -1.0)


def test_normal_form_integration_converges_to_airy_law():
    # Fig. 2 set-up: q(0) = -1, v(0) = -0.5, eps_hat = 0.01; the integrated trajectory
    # is attracted to the Ai solution exponentially fast.
    eh = 0.01
    sol = solve_ivp(
        lambda t, y: [(y[0] ** 2 + y[1]) / eh, 1.0],
        (0, 0.5 + 2.0 * eh ** (2 / 3)),
        [-1.0, -0.5],
        method="DOP853",
        rtol=1e-10,
        atol=1e-12,
        dense_output=True,
    )
    v = np.linspace(-0.2, 1.5 * eh ** (2 / 3), 50)
    q = sol.sol(v + 0.5)[0]
    np.testing.assert_allclose(q, airy_law_qa(v, eh), atol=1e-6)


def test_fold_scaling_on_fig5_setting(wing_red):
    red = wing_red
    rho = red.rho(0.95)
    fs = fold_scaling(rho, red.a, red.b, red.mu, red.alpha, red.eps)
    assert fs.f_LF > 0  # the slow flow climbs the left branch to the fold
    assert fs.r_LF < fs.r0 < fs.r_inf
    # s*(r) crosses s^LF at r^0 and diverges at r^inf
    assert float(airy_law_s(fs.r0, fs)) == pytest.approx(fs.s_LF, abs=1e-9)
    assert float(airy_law_s(fs.r_LF - 0.05, fs)) < fs.s_LF
    z0, zi = airy_zeros()
    assert fs.Kinf / fs.K0 == pytest.approx(zi / z0, rel=1e-12)


def test_rho_eps_U_solves_its_equation(wing_red):
    red = wing_red
    a, b, alpha = red.a, red.b, red.alpha
    for mu in (0.2, 0.3, 0.5):
        for eps in (0.001, 0.02, 0.1):
            rho = rho_eps_U(a, b, mu, alpha, eps)
            fs = fold_scaling(rho, a, b, mu, alpha, eps)
            s2 = fixed_points(rho, a, b, mu, alpha)[1]
            assert float(critical_manifold(s2, mu, alpha)) == pytest.approx(fs.r_inf, abs=1e-9)
            assert rho < rho0_U(a, b, mu) + 1e-9 or mu > 0.49


def test_asymptotic_rho_is_first_order_expansion(wing_red):
    red = wing_red
    a, b, alpha, mu = red.a, red.b, red.alpha, 0.3
    r0 = rho0_U(a, b, mu)
    errs = []
    for eps in (1e-6, 1e-5, 1e-4):
        exact = rho_eps_U(a, b, mu, alpha, eps)
        asym = rho_eps_U_asymptotic(a, b, mu, alpha, eps)
        errs.append(abs(exact - asym) / abs(exact - r0))
    assert errs[0] < errs[1] < errs[2] < 0.1  # relative error of the correction -> 0


def test_mu_eps_opt_asymptotic_sign(wing_red):
    red = wing_red
    a, b, alpha = red.a, red.b, red.alpha
    eps = 1e-5
    # maximise the asymptotic limit rho0 + nu rho1 directly
    res = minimize_scalar(
        lambda m: -rho_eps_U_asymptotic(a, b, m, alpha, eps),
        bounds=(0.2, 0.5),
        method="bounded",
        options={"xatol": 1e-10},
    )
    m0 = mu0_opt(a, b)
    m_asym = mu_eps_opt_asymptotic(a, b, alpha, eps)
    assert (m_asym - m0) == pytest.approx(res.x - m0, rel=0.05)
    # and it agrees with the maximiser of the solved rho^U_eps at small eps
    assert mu_eps_opt(a, b, alpha, eps) == pytest.approx(m_asym, abs=3e-3)


def test_mu_eps_opt_large_eps_at_boundary(wing_red):
    red = wing_red
    m = mu_eps_opt(red.a, red.b, red.alpha, 0.1)
    assert m == pytest.approx(MU_MAX, abs=2e-3)


def test_drho_dmu_corrected_formula(wing_red):
    red = wing_red
    a, b, alpha, eps = red.a, red.b, red.alpha, 0.005
    for mu in (0.25, 0.45):
        h = 1e-5
        fd = (rho_eps_U(a, b, mu + h, alpha, eps) - rho_eps_U(a, b, mu - h, alpha, eps)) / (2 * h)
        assert drho_dmu(a, b, mu, alpha, eps) == pytest.approx(fd, rel=1e-3, abs=1e-4)


def test_asymptotic_series_are_converged_and_insensitive_to_round_off(wing_red):
    # what another machine changes is round-off: a relative 1e-15 in the coefficients may
    # move eq:mitlimEps and eq:muoptEpsAs only far below the 1e-9 of an analytic curve, and
    # halving the difference steps must not move them beyond it either
    red = wing_red
    a, b, alpha, eps = red.a, red.b, red.alpha, 0.02
    a2, b2 = a * (1 + 1e-15), b * (1 - 1e-15)
    # eq:muoptEpsAs differentiates a series that is itself a difference: known to ~2e-8 at
    # eps = 0.1 (measured 1.3e-8 under the perturbation, 1.9e-8 when h is halved), the
    # reason for its own reproduction tolerance (config/reproduction.yaml: series_derivative)
    m = mu_eps_opt_asymptotic(a, b, alpha, 0.1)
    assert mu_eps_opt_asymptotic(a2, b2, alpha, 0.1) == pytest.approx(m, rel=5e-8)
    assert mu_eps_opt_asymptotic(a, b, alpha, 0.1, h=5e-4) == pytest.approx(m, rel=5e-8)
    for mu in (0.1, 0.3, 0.5, 0.57):
        r = rho_eps_U_asymptotic(a, b, mu, alpha, eps)
        assert rho_eps_U_asymptotic(a2, b2, mu, alpha, eps) == pytest.approx(r, rel=1e-9)
        assert rho_eps_U_asymptotic(a, b, mu, alpha, eps, h=5e-6) == pytest.approx(r, rel=1e-9)


@pytest.mark.parametrize("c", [1e-6, 1e-3, 1e3])
def test_scaling_law_is_invariant_under_the_scale_of_a_and_b(wing_red, c):
    # the slow flow eq:slowcomplex2 is unchanged by a, b, rho -> c a, c b, c rho with
    # eps -> eps / c: the limits scale with c. A light NES on a heavy structure (a, b ~ 1e-6)
    # is this case; a finite-difference step fixed in rho broke it (nan)
    a, b, mu, alpha, eps = wing_red.a, wing_red.b, 0.2, wing_red.alpha, 0.005
    ref_asym = rho_eps_U_asymptotic(a, b, mu, alpha, eps)
    ref = rho_eps_U(a, b, mu, alpha, eps)
    assert rho_eps_U_asymptotic(c * a, c * b, mu, alpha, eps / c) == pytest.approx(c * ref_asym, rel=1e-6)
    assert rho_eps_U(c * a, c * b, mu, alpha, eps / c) == pytest.approx(c * ref, rel=1e-6)
    assert rho0_U(c * a, c * b, mu) == pytest.approx(c * rho0_U(a, b, mu), rel=1e-12)


def test_airy_zero_constants_are_scipys_to_the_last_bit():
    from scipy.special import ai_zeros

    from nes_repro.theory.centre_manifold import AIRY_ZEROS, airy_zeros

    a, ap, _, _ = ai_zeros(1)
    assert airy_zeros() == AIRY_ZEROS == (float(-ap[0]), float(-a[0]))

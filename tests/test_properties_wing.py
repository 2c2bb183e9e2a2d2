"""Property tests: random NES placements on the paper's wing.

Every closed form against a numeric counterpart found independently from its defining
equation, on placements that include ``b_I < 0``, ``b_I ~ 0``, ``mu > mu*`` and ``f^LF``
changing sign near ``rho^U_0`` -- none of which the paper's own NES has.  Profiles:
tests/conftest.py (``HYPOTHESIS_PROFILE=thorough`` for the long run).
"""

import math
from functools import lru_cache

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st
from scipy.optimize import brentq, minimize_scalar

from nes_repro.design.optimise import DesignError, design
from nes_repro.design.options import DesignOptions
from nes_repro.model.wing import wing_nes, wing_primary
from nes_repro.theory.centre_manifold import (
    airy_zeros,
    centre_manifold_coefficients_numeric,
)
from nes_repro.theory.predict import predict
from nes_repro.theory.reduction import critical_eigenpair, hopf_point, reduce_system
from nes_repro.theory.roots import (
    largest_fixed_point,
    rho_f_zero,
    solve_mu0_opt,
    solve_mu_star,
    solve_rho0_limit,
    solve_rho0_U,
    solve_rho_eps_U,
)
from nes_repro.theory.scaling_law import fold_scaling, mu_eps_opt, rho_eps_U, rho_eps_U_asymptotic
from nes_repro.theory.zeroth_order import (
    MU_MAX,
    critical_manifold,
    critical_manifold_derivative,
    f_on_manifold,
    fixed_points,
    fold_points,
    mu0_opt,
    mu0_opt_numeric,
    mu_star_numeric,
    rho0_U,
    rho0_U_numeric,
    rho_S,
)


@lru_cache(maxsize=1)
def _wing():
    p = wing_primary()
    th = hopf_point(p)
    return p, th, critical_eigenpair(p, th)[0].imag


placements = st.fixed_dictionaries(
    {
        "delta": st.floats(-1.5, 1.5),
        "m_h": st.floats(0.5, 3.0),
        "xi_h": st.floats(1.0, 10.0),
        "mu": st.floats(0.05, 0.55),
        "eps": st.floats(1e-3, 3e-2),
    }
)


def _reduce(pl):
    p, th, omega = _wing()
    nes = wing_nes(pl["eps"], pl["mu"] * omega, xi_h=pl["xi_h"], m_h=pl["m_h"], delta=pl["delta"])
    return p, nes, reduce_system(p, nes, th)


def _args(pl):
    red = _reduce(pl)[2]
    return red.a, red.b, red.mu, red.alpha, red.eps


# --------------------------------------------------------------------------------------
# zeroth order
# --------------------------------------------------------------------------------------


@given(placements)
def test_folds_and_projections_against_root_finding(pl):
    _, _, mu, alpha, _ = _args(pl)
    fp = fold_points(mu, alpha)

    def dH(s):
        return float(critical_manifold_derivative(s, mu, alpha))

    def H(s):
        return float(critical_manifold(s, mu, alpha))

    s_mid = math.sqrt(8 / (9 * alpha))  # H' < 0 there (X = 2/3)
    assert brentq(dH, 1e-9, s_mid, xtol=1e-15) == pytest.approx(fp["s_LF"], rel=1e-9)
    assert brentq(dH, s_mid, 10 / math.sqrt(alpha), xtol=1e-15) == pytest.approx(fp["s_RF"], rel=1e-9)
    sU = brentq(lambda s: H(s) - fp["r_LF"], fp["s_RF"], 10 / math.sqrt(alpha), xtol=1e-15)
    sD = brentq(lambda s: H(s) - fp["r_RF"], 1e-12, fp["s_LF"], xtol=1e-15)
    assert (fp["s_U"], fp["s_D"]) == pytest.approx((sU, sD), rel=1e-9)


@given(placements, st.floats(0.02, 0.98))
def test_fixed_points_are_the_sign_changes_of_f(pl, t):
    a, b, mu, alpha, _ = _args(pl)
    c_lo, c_hi = (b.real - abs(b)) / (2 * mu), (b.real + abs(b)) / (2 * mu)
    rho = a.real - (c_hi + t * (c_lo - c_hi))  # inside the existence interval (disc > 0)
    s1, s2 = fixed_points(rho, a, b, mu, alpha)
    found = [s for s in (s1, s2) if math.isfinite(s)]
    assume(found and all(s > 0.02 / math.sqrt(alpha) for s in found))
    for s in found:
        scale = float(critical_manifold(s, mu, alpha)) * (abs(rho) + abs(a) + abs(b))
        assert f_on_manifold(s, rho, a, b, mu, alpha) == pytest.approx(0, abs=1e-11 * scale)
    # an independent dense scan of f on the manifold finds exactly these roots
    grid = np.linspace(1e-3, 1.5 * max(found) + 1 / math.sqrt(alpha), 20001) * 1.0
    f = f_on_manifold(grid, rho, a, b, mu, alpha)
    idx = np.flatnonzero(np.sign(f[:-1]) * np.sign(f[1:]) < 0)
    roots = [
        brentq(lambda s: float(f_on_manifold(s, rho, a, b, mu, alpha)), grid[i], grid[i + 1]) for i in idx
    ]
    assert len(roots) == len(found)
    assert sorted(roots) == pytest.approx(sorted(found), rel=1e-7)
    assert largest_fixed_point(rho, a, b, mu, alpha) == pytest.approx(max(found), rel=1e-12)


@given(placements)
def test_rho_S_is_where_the_fixed_points_merge(pl):
    a, b, mu, alpha, _ = _args(pl)
    rS = rho_S(a, b, mu)
    y_d = b.imag * mu / (b.real - abs(b))  # the double root, in Y = 1 - 3 alpha s^2/4
    assume(-4.0 < y_d < 0.95)
    s_hi = math.sqrt(4 * (1 + 5.0) / (3 * alpha))
    grid = np.linspace(1e-3, s_hi, 4001)

    def g(rho):  # min over s of r f / s^2 (= P(Y)), numerically
        v = critical_manifold(grid, mu, alpha) * f_on_manifold(grid, rho, a, b, mu, alpha) / grid**2
        k = int(np.argmin(v))
        lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, grid.size - 1)]
        res = minimize_scalar(
            lambda s: float(critical_manifold(s, mu, alpha) * f_on_manifold(s, rho, a, b, mu, alpha) / s**2),
            bounds=(lo, hi),
            method="bounded",
            options={"xatol": 1e-12},
        )
        return float(res.fun)

    w = 0.3 * (1 + abs(rS))
    assert g(rS - w) < 0 < g(rS + w)
    assert brentq(g, rS - w, rS + w, xtol=1e-13) == pytest.approx(rS, abs=1e-7 * (1 + abs(rS)))
    assert all(math.isfinite(x) for x in fixed_points(rS - 1e-6 * (1 + abs(rS)), a, b, mu, alpha))


@given(placements)
def test_rho0_U_is_the_root_of_its_defining_equation(pl):
    a, b, mu, alpha, _ = _args(pl)
    r = solve_rho0_U(a, b, mu, alpha)
    assert r.ok and abs(r.residual) < 1e-12
    sU = fold_points(mu, alpha)["s_U"]
    # f(s^U; rho) = 0, bracket grown from rho^S, independent of eq:rho10
    rS, step = rho_S(a, b, mu), 1.0

    def F(x):
        return float(f_on_manifold(sU, x, a, b, mu, alpha))

    while F(rS - step) * F(rS + step) > 0:
        step *= 2
    assert brentq(F, rS - step, rS + step, xtol=1e-14) == pytest.approx(
        r.value, abs=1e-9 * (1 + abs(r.value))
    )
    if r.kind == "s_e2":  # the paper's definition, s^e_2 = s^U (scan and Brent)
        num = rho0_U_numeric(a, b, mu, alpha, n_scan=4000)
        assert num == pytest.approx(r.value, abs=1e-8 * (1 + abs(r.value)))
    ms = solve_mu_star(a, b)
    if r.value > a.real + 1e-6 and (not ms.ok or abs(mu - ms.value) > 1e-3):
        # docs/derivation.md section 8: for rho > a_R, s^U is s^e_2 iff mu < mu* (all mu
        # when there is no mu*)
        assert r.kind == ("s_e2" if not ms.ok or mu < ms.value else "s_e1")


@given(placements)
def test_zeroth_order_limit_separates_harmless_from_harmful(pl):
    a, b, mu, alpha, _ = _args(pl)
    lim = solve_rho0_limit(a, b, mu, alpha)
    assert lim.ok, lim.reason
    sU = fold_points(mu, alpha)["s_U"]
    lo = max(a.real, rho_f_zero(a, b, mu, alpha))
    rS = rho_S(a, b, mu)

    def harmless(x):  # the landing point s^U is below the largest fixed point, independently
        s = [v for v in fixed_points(x, a, b, mu, alpha) if math.isfinite(v)]
        return bool(s) and max(s) > sU

    d = 1e-6 * (1 + abs(lim.value))
    assert lo - 1e-9 <= lim.value <= rS
    if lim.value < rS - 2 * d:
        assert not harmless(lim.value + d)
    if lim.value > lo + 2 * d:
        assert harmless(lim.value - d)
    # eq:laidNES where its assumptions hold
    r0 = solve_rho0_U(a, b, mu, alpha)
    if r0.kind == "s_e2" and r0.value > lo + 1e-6:
        assert lim.value == pytest.approx(r0.value, abs=1e-9 * (1 + abs(r0.value)))


@given(placements)
def test_mu_star_closed_form_against_the_touching_point(pl):
    a, b, _, _, _ = _args(pl)
    ms = solve_mu_star(a, b)
    grid = np.linspace(1e-3, MU_MAX - 1e-6, 800)
    diff = np.array([rho0_U(a, b, m) - rho_S(a, b, m) for m in grid])
    assert np.all(diff <= 1e-9 * (1 + np.abs(diff)))  # rho^U_0 <= rho^S: touch, never cross
    if ms.ok:
        assert abs(ms.residual) < 1e-10
        assert mu_star_numeric(a, b) == pytest.approx(ms.value, abs=2e-6)
    else:
        assert "1/sqrt(3)" in ms.reason or "real and positive" in ms.reason
        assert np.max(diff) < -1e-9


@given(placements)
def test_mu0_opt_against_numeric_maximisation(pl):
    a, b, _, _, _ = _args(pl)
    m = solve_mu0_opt(a, b)
    num = mu0_opt_numeric(a, b)
    grid = np.linspace(1e-4, MU_MAX - 1e-9, 4000)
    vals = np.array([rho0_U(a, b, x) for x in grid])
    if m.ok:
        assert abs(m.residual) < 1e-5 * (1 + abs(b))  # d rho^U_0 / d mu = 0
        h = 1e-4
        assert rho0_U(a, b, m.value) >= max(rho0_U(a, b, m.value - h), rho0_U(a, b, m.value + h))
        k = int(np.argmax(vals))
        if 0 < k < grid.size - 1:  # global maximum inside: it is this one
            assert num == pytest.approx(m.value, abs=1e-5)
        cf = mu0_opt(a, b)
        if b.imag > 0 and math.isfinite(cf):
            assert cf == pytest.approx(m.value, abs=1e-6)
    else:
        assert "no interior maximum" in m.reason
        assert int(np.argmax(vals)) in (0, grid.size - 1)


# --------------------------------------------------------------------------------------
# scaling law
# --------------------------------------------------------------------------------------


@given(placements, st.floats(-3.0, 3.0).filter(lambda c: abs(c) > 0.1))
def test_K_constants_against_the_numeric_centre_manifold(pl, norm):
    a, b, mu, alpha, eps = _args(pl)
    rho = max(rho_f_zero(a, b, mu, alpha), a.real) + 0.5
    fs = fold_scaling(rho, a, b, mu, alpha, eps)
    assert fs.f_LF > 0
    # finite-difference tangent-space reduction, another normalisation of r_a
    a1, a2, _ = centre_manifold_coefficients_numeric(mu, alpha, r_a_second=norm)
    z0, zi = airy_zeros()
    K = (fs.f_LF / (a1 * a2) ** 0.5) ** (2 / 3) if a1 * a2 > 0 else math.nan
    assert z0 * K == pytest.approx(fs.K0, rel=1e-4)
    assert zi * K == pytest.approx(fs.Kinf, rel=1e-4)


@given(placements)
def test_rho_eps_U_solves_eq_defNewrhoml(pl):
    a, b, mu, alpha, eps = _args(pl)
    r = solve_rho_eps_U(a, b, mu, alpha, eps)
    if not r.ok:
        assert r.reason
        return
    zeroth = solve_rho0_limit(a, b, mu, alpha).value
    assert r.value <= zeroth + 1e-9 * (1 + abs(zeroth))  # eps shrinks the harmless range
    assert r.value > rho_f_zero(a, b, mu, alpha)  # the Airy law needs f^LF > 0
    if r.kind == "end":
        assert r.value == pytest.approx(rho_S(a, b, mu), abs=1e-9 * (1 + abs(rho_S(a, b, mu))))
        return
    fs = fold_scaling(r.value, a, b, mu, alpha, eps)
    s2 = np.nanmax(fixed_points(r.value, a, b, mu, alpha))
    assert float(critical_manifold(s2, mu, alpha)) == pytest.approx(fs.r_inf, abs=1e-9)
    # harmless (s^e_2 above the landing point) just below, harmful just above
    d = 1e-6 * (1 + abs(r.value))

    def F(x):
        s = np.nanmax(fixed_points(x, a, b, mu, alpha))
        return float(critical_manifold(s, mu, alpha)) - fold_scaling(x, a, b, mu, alpha, eps).r_inf

    assert F(r.value - d) > 0 > F(r.value + d) or not math.isfinite(F(r.value + d))


@given(placements)
def test_rho_eps_U_tends_to_rho0_U_at_the_eps_two_thirds_rate(pl):
    a, b, mu, alpha, _ = _args(pl)
    r0 = solve_rho0_U(a, b, mu, alpha)
    # the paper's geometry: s^U is s^e_2 at rho^U_0 and rho^U_0 is inside the domain
    assume(r0.kind == "s_e2" and r0.value > max(a.real, rho_f_zero(a, b, mu, alpha)) + 1e-3)
    f0 = fold_scaling(r0.value, a, b, mu, alpha, 1e-6).f_LF
    assume(f0 > 1e-2 * fold_points(mu, alpha)["r_LF"])
    # eps small enough for the O(eps^(4/3)) term to be negligible even next to mu*, where
    # d s^e_2 / d rho diverges (the touch): the local slope tends to 2/3 as eps decreases
    eps = (1e-10, 1e-9, 1e-8)
    d = [r0.value - solve_rho_eps_U(a, b, mu, alpha, e).value for e in eps]
    assert all(x > 0 for x in d)
    slopes = np.diff(np.log(d)) / np.diff(np.log(eps))
    err = np.abs(slopes - 2 / 3)
    assert err[0] < 0.01 and err[0] <= err[1] + 1e-3
    # and the coefficient is the first-order term of eq:mitlimEps
    c1 = (r0.value - rho_eps_U_asymptotic(a, b, mu, alpha, 1e-10)) / 1e-10 ** (2 / 3)
    assert d[0] / 1e-10 ** (2 / 3) == pytest.approx(c1, rel=0.01)


@given(placements)
def test_mu_eps_opt_is_the_maximiser_of_rho_eps_U(pl):
    a, b, _, alpha, eps = _args(pl)
    m = mu_eps_opt(a, b, alpha, eps, refine_ends=True)
    assume(math.isfinite(m))
    grid = np.linspace(1e-3, MU_MAX * (1 - 1e-3), 25)
    vals = np.array([rho_eps_U(a, b, x, alpha, eps) for x in grid])
    best = rho_eps_U(a, b, m, alpha, eps)
    assert best >= np.nanmax(vals) - 1e-9 * (1 + abs(best))  # no grid point does better
    h = 1e-4
    for x in (m - h, m + h):
        if 1e-3 <= x <= MU_MAX * (1 - 1e-3):
            assert rho_eps_U(a, b, x, alpha, eps) <= best + 1e-9 * (1 + abs(best))


# --------------------------------------------------------------------------------------
# predict and design: every quantity on its own, every null with a reason
# --------------------------------------------------------------------------------------


def _check_nulls(pred):
    out = pred.to_json({})
    reasons = out["reasons"]
    for k, v in out.items():
        if v is None:
            assert reasons.get(k), f"{k} is null without a reason"
    assert all(isinstance(w, str) and w for w in out["warnings"])


@given(placements, st.floats(0.001, 0.05))
def test_predict_gives_every_quantity_that_exists(pl, dtheta):
    p, nes, red = _reduce(pl)
    out = predict(p, nes, sigma=red.sigma_hopf + dtheta, reduction=red)
    _check_nulls(out)
    # the quantities that exist for every placement with folds are never null
    for k in ("s_LF", "s_U", "rho_S", "rho0_U", "rho0_star", "rho_f0", "a1", "a2", "f_LF", "mu_eps_opt"):
        assert getattr(out, k) is not None, (k, out.reasons.get(k))
    if solve_rho_eps_U(red.a, red.b, red.mu, red.alpha, red.eps).ok:
        assert out.rho_eps_U is not None


@given(placements)
def test_design_never_raises_but_for_an_undesignable_structure(pl):
    p, nes, _ = _reduce(pl)
    try:
        d = design(
            p,
            nes.A,
            nes.B_tilde,
            pl["eps"],
            m_h=pl["m_h"],
            xi_h=pl["xi_h"],
            n_mu=9,
            check_convergence=False,  # its own tests: test_design_convergence.py
            # the paths, not the limits' accuracy, are under test: short, coarse searches
            options=DesignOptions(limit={"t_end": 30.0, "rtol": 1e-2, "n_verify": 0}),
        )
    except DesignError as err:
        msg = str(err)
        assert "\n" not in msg and "no mitigation" in msg
        return
    reasons = d.reasons
    for k, v in d.to_json().items():
        if v is None:
            assert reasons.get(k), f"{k} is null without a reason"
    assert d.mu_design is not None and d.rho0_U_max is not None

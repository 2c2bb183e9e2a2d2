"""Right-hand sides: polar/Cartesian consistency, full-order equations, rescaling, and
the required slow-flow vs full-order envelope validation."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from nes_repro.model.errors import ParameterError
from nes_repro.model.structure import coupling_vector, mass_normalised_matrices
from nes_repro.model.wing import WingParameters, wing_nes, wing_primary
from nes_repro.simulate.full_order import (
    FullOrderSystem,
    cubic_eps_power,
    full_order_system,
)
from nes_repro.simulate.integrate import simulate
from nes_repro.simulate.jumps import detect_jumps
from nes_repro.simulate.slow_flow import (
    NormalFormSystem,
    SlowFlowSystem,
    slow_flow_polar_rhs,
)
from nes_repro.theory.reduction import reduce_system

RNG = np.random.default_rng(12345)


def polar_from_cartesian_rate(sys, y):
    """(r', s', Delta') implied by the Cartesian field at state y."""
    z1, z2 = y[0] + 1j * y[1], y[2] + 1j * y[3]
    d = sys.rhs(0.0, y)
    dz1, dz2 = d[0] + 1j * d[1], d[2] + 1j * d[3]
    r, s = abs(z1), abs(z2)
    dr = (np.conj(z1) * dz1).real / r
    ds = (np.conj(z2) * dz2).real / s
    dth1 = (np.conj(z1) * dz1).imag / r**2
    dth2 = (np.conj(z2) * dz2).imag / s**2
    return np.array([dr, ds, dth2 - dth1])


@pytest.mark.parametrize("variant", ["complex", "radial"])
def test_cartesian_field_equals_polar_form(wing_red, variant):
    """eq:slowReal (with s/r in the eps-bracket) / eq:slowRealSlow2 from the Cartesian field."""
    for _ in range(50):
        r, s = RNG.uniform(0.02, 0.6, 2)
        th1, D = RNG.uniform(-math.pi, math.pi, 2)
        rho = RNG.uniform(-1, 4)
        phase1 = th1 if variant == "radial" else 0.0
        sys = SlowFlowSystem.from_reduction(wing_red, rho, variant, phase1=phase1)
        y = np.array([r * math.cos(th1), r * math.sin(th1), s * math.cos(th1 + D), s * math.sin(th1 + D)])
        got = polar_from_cartesian_rate(sys, y)
        want = slow_flow_polar_rhs(0.0, np.array([r, s, D]), sys)
        np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-13)


def test_printed_one_over_r_is_a_typo(wing_red):
    """With the printed eps (b_I cos D + b_R sin D)/r the phase rate does not match."""
    sys = SlowFlowSystem.from_reduction(wing_red, 1.0)
    r, s, D = 0.1, 0.4, 1.0
    y = np.array([r, 0.0, s * math.cos(D), s * math.sin(D)])
    got = polar_from_cartesian_rate(sys, y)[2]
    a, b, eps = sys.a, sys.b, sys.eps
    printed = (
        0.375 * sys.alpha * s**2
        - 0.5
        + r * math.sin(D) / (2 * s)
        + eps * (a.imag + (b.imag * math.cos(D) + b.real * math.sin(D)) / r)
    )
    assert abs(got - printed) > 1e-3


def test_radial_variant_is_the_briefs_projection_formula(wing_red):
    """dphi1 = eps phi1 Re(((rho - a) phi1 - b phi2) conj(phi1)) / |phi1|^2 on the frozen line."""
    th = 0.7
    sys = SlowFlowSystem.from_reduction(wing_red, 1.3, "radial", phase1=th)
    for r in (0.3, -0.2):  # r is signed on the frozen line
        z1 = r * np.exp(1j * th)
        z2 = 0.25 * np.exp(0.4j)
        y = np.array([z1.real, z1.imag, z2.real, z2.imag])
        d = sys.rhs(0.0, y)
        F = (sys.rho - sys.a) * z1 - sys.b * z2
        want = sys.eps * z1 * (F * np.conj(z1)).real / abs(z1) ** 2
        assert d[0] + 1j * d[1] == pytest.approx(want, rel=1e-12, abs=1e-15)


@pytest.mark.parametrize("variant", ["complex", "radial"])
def test_cartesian_and_polar_trajectories_agree(wing_red, variant):
    sys = SlowFlowSystem.from_reduction(wing_red, 1.845, variant)
    y0p = np.array([0.04, 0.15, 0.3])
    y0c = sys.initial_state(0.04, 0.15, 0.3)
    T = 100.0
    tt = np.linspace(0, T, 201)
    kw = dict(method="DOP853", rtol=1e-11, atol=1e-13, t_eval=tt)
    sc = solve_ivp(sys.rhs, (0, T), y0c, **kw)
    sp = solve_ivp(slow_flow_polar_rhs, (0, T), y0p, args=(sys,), **kw)
    r, s = SlowFlowSystem.amplitudes(sc.y.T)
    np.testing.assert_allclose(r, sp.y[0], rtol=1e-8)
    np.testing.assert_allclose(s, sp.y[1], rtol=1e-8)


def test_slow_time_is_fast_time_over_eps(wing_red):
    sys = SlowFlowSystem.from_reduction(wing_red, 1.0)
    y = sys.initial_state(0.1, 0.2, 0.5)
    np.testing.assert_allclose(sys.rhs(0, y, time="slow"), sys.rhs(0, y) / sys.eps)
    nf = NormalFormSystem(0.01)
    np.testing.assert_allclose(nf.rhs(0, np.array([-1.0, -0.5]), time="slow"), [(1 - 0.5) / 0.01, 1.0])


def numpy_full_rhs(primary, nes, sigma, y, with_nes=True, cubic=True):
    """Independent implementation of eq:systprotec4 + eps^2 M^-1 (xi o x^3)."""
    C, K = mass_normalised_matrices(primary, sigma)
    B = coupling_vector(primary, nes)
    n = primary.n_dof
    x, xd, h, hd = y[:n], y[n : 2 * n], y[2 * n], y[2 * n + 1]
    w = h - nes.A @ x
    wd = hd - nes.A @ xd
    hdd = -nes.damping * wd - nes.stiffness * w**3 if with_nes else 0.0
    xdd = -C @ xd - K @ x - (nes.eps * B * hdd if with_nes else 0.0)
    if cubic and primary.cubic is not None:
        xdd = xdd - nes.eps**2 * np.linalg.solve(primary.mass, primary.cubic * x**3)
    return np.concatenate([xd, xdd, [hd if with_nes else 0.0, hdd]])


@pytest.mark.parametrize("with_nes", [True, False])
@pytest.mark.parametrize("cubic", [True, False])
def test_full_order_rhs_matches_numpy(with_nes, cubic):
    primary = wing_primary(WingParameters(xi_x=4, xi_phi=8))
    nes = wing_nes(0.01, 0.3, xi_h=4)
    sys = full_order_system(primary, nes, 0.97, with_nes=with_nes, nonlinear=cubic)
    for _ in range(20):
        y = RNG.normal(size=6)
        np.testing.assert_allclose(
            sys.rhs(0, y), numpy_full_rhs(primary, nes, 0.97, y, with_nes, cubic), rtol=1e-13, atol=1e-13
        )


def test_cubic_eps_power_from_the_unscaled_wing():
    """The rescaled cubic term carries eps^2: compare with eq:airfiolnodim in tilde variables.

    Tilde system (m~_h = eps m_h, zeta~_h = eps zeta_h, xi~ = eps xi, xi~_h = xi_h for
    m_h = 1, Lagrangian coupling sign) integrated from x~ = sqrt(eps) x: x~/sqrt(eps)
    must follow the rescaled system exactly (the rescaling neglects nothing here).
    """
    assert cubic_eps_power == 2
    p = WingParameters(xi_x=4, xi_phi=8)
    eps, zeta, xi_h, delta, th = 0.01, 0.3, 4.0, -0.8, 0.98
    primary = wing_primary(p)
    nes = wing_nes(eps, zeta, xi_h=xi_h, delta=delta)
    sys = full_order_system(primary, nes, th)
    M = primary.mass

    def tilde(t, y):
        x, ph, xd, phd, h, hd = y
        w = h - x + delta * ph  # h - A x, A = (1, -delta)
        wd = hd - xd + delta * phd
        hdd = -(eps * zeta * wd + xi_h * w**3) / eps  # m~_h h'' = -zeta~ w' - xi~_h w^3
        f1 = -(
            p.Omega**2 * x + p.zeta_x * xd + p.gamma * th * (th * ph + xd) + eps * p.xi_x * x**3 + eps * hdd
        )
        f2 = -(
            p.r_phi**2 * ph
            + p.zeta_phi * phd
            - p.eta * p.gamma * th * (th * ph + xd)
            + eps * p.xi_phi * ph**3
            - delta * eps * hdd
        )
        acc = np.linalg.solve(M, [f1, f2])
        return [xd, phd, acc[0], acc[1], hd, hdd]

    y0 = np.array([0.5, 2.0, 0.0, 0.3, 0.1, -0.2])  # large: cubic terms matter
    T = 300.0
    tt = np.linspace(0, T, 301)
    kw = dict(method="DOP853", rtol=1e-11, atol=1e-13, t_eval=tt)
    a = solve_ivp(sys.rhs, (0, T), y0, **kw).y
    b = solve_ivp(tilde, (0, T), math.sqrt(eps) * y0, **kw).y / math.sqrt(eps)
    np.testing.assert_allclose(a, b, rtol=1e-7, atol=1e-8)
    # and with eps^1 (a wrong power) the trajectories separate
    wrong = FullOrderSystem(
        sys.C, sys.K, sys.B, sys.A, sys.eta, sys.k, sys.eps, sys.G / eps, True, sys.omega, sys.kappa, sys.l1
    )
    c = solve_ivp(wrong.rhs, (0, T), y0, **kw).y
    assert np.max(np.abs(c - b)) > 1e-2


def test_full_order_initial_state_and_projection(wing_red, wing):
    nes = wing_nes(0.005, 0.25)
    sys = full_order_system(wing, nes, 0.95, wing_red)
    y0 = sys.initial_state(0.01)
    r, s = sys.amplitudes(y0)
    assert r == pytest.approx(0.01, rel=0.02)  # O(eps) correction of v = x + eps B h
    assert s == pytest.approx(0.0, abs=1e-15)
    phi1, phi2 = sys.slow_flow_phases(y0[None, :], np.array([0.0]))
    assert abs(phi1[0]) == pytest.approx(r, rel=1e-12)
    assert abs(phi2[0]) == pytest.approx(s, abs=1e-15)


def test_bad_parameters_raise(wing_red):
    with pytest.raises(ParameterError, match="variant"):
        SlowFlowSystem.from_reduction(wing_red, 1.0, "polar")
    with pytest.raises(ParameterError, match="eps"):
        SlowFlowSystem(wing_red.a, wing_red.b, 0.3, 7.0, -0.1, 1.0)
    with pytest.raises(ParameterError, match="rho"):
        SlowFlowSystem(wing_red.a, wing_red.b, 0.3, 7.0, 0.1, float("nan"))
    with pytest.raises(ParameterError, match="eps_hat"):
        NormalFormSystem(0.0)
    with pytest.raises(ParameterError, match="time"):
        SlowFlowSystem.from_reduction(wing_red, 1.0).param_vector("medium")
    primary = wing_primary()
    with pytest.raises(ParameterError, match="cubic"):
        full_order_system(primary, wing_nes(0.01, 0.3), 0.95, nonlinear=True)


# --------------------------------------------------------------------------------------
# Required validation: slow flow (red.a, red.b) vs full-order envelope at eps = 0.005
# --------------------------------------------------------------------------------------
#
# Tolerances.  The slow flow is a first-order averaging with a, b frozen at the Hopf
# point and the O(eps) terms of eq:slowcomplexb dropped.  Measured relative
# discrepancies (docs/engine.md) decrease with eps: periodic amplitude 3.0 / 1.8 / 1.1 /
# 0.7 % and relaxation period 8.3 / 4.6 / 3.8 / 3.4 % at eps = 0.01 / 0.005 / 0.0025 /
# 0.00125.  At eps = 0.005 the test asserts 3 % on the periodic amplitudes and 7 % on
# the relaxation-cycle quantities (period, first-jump time, jump and landing r, r and s
# extremes).

EPS_V = 0.005


def _paired_runs(rho, t_end):
    primary = wing_primary()
    nes = wing_nes(EPS_V, 0.25)
    red = reduce_system(primary, nes)
    full = full_order_system(primary, nes, red.sigma(rho), red)
    rf = simulate(
        full, full.initial_state(0.05), t_end=t_end, dt=0.05, sample_dt=2 * math.pi * EPS_V, bound=10.0
    ).run(0)
    phi1, phi2 = full.slow_flow_phases(rf["y"][:1], rf["t"][:1])
    slow = SlowFlowSystem.from_reduction(red, rho)
    y0 = np.array([phi1[0].real, phi1[0].imag, phi2[0].real, phi2[0].imag])
    rs = simulate(slow, y0, t_end=t_end, dt=0.05, sample_dt=2 * math.pi * EPS_V, bound=10.0).run(0)
    return red, rf, rs


def test_slow_flow_tracks_full_order_periodic():
    red, rf, rs = _paired_runs(0.5, 60.0)
    m = min(len(rf["tau"]), len(rs["tau"]))
    tau = rf["tau"][:m]
    # transient: the envelopes coincide while growing from the perturbation
    early = tau < 10
    np.testing.assert_allclose(rf["r"][:m][early], rs["r"][:m][early], rtol=0.03)
    late_f, late_s = rf["tau"] > 40, rs["tau"] > 40
    assert np.mean(rf["r"][late_f]) == pytest.approx(np.mean(rs["r"][late_s]), rel=0.03)
    assert np.mean(rf["s_env"][late_f]) == pytest.approx(np.mean(rs["s"][late_s]), rel=0.03)
    # both constant envelopes
    assert np.ptp(rf["r"][late_f]) < 0.01 * np.mean(rf["r"][late_f])
    assert np.ptp(rs["r"][late_s]) < 1e-4


def test_slow_flow_tracks_full_order_relaxation():
    red, rf, rs = _paired_runs(1.845, 60.0)
    ef = detect_jumps(rf["tau"], rf["r"], rf["s_env"], red.mu, red.alpha)
    es = detect_jumps(rs["tau"], rs["r"], rs["s"], red.mu, red.alpha)
    assert len(ef) > 40 and len(es) > 40
    tol = 0.07
    assert ef[0].tau_jump == pytest.approx(es[0].tau_jump, rel=tol)
    period_f = np.mean(np.diff([e.tau_jump for e in ef]))
    period_s = np.mean(np.diff([e.tau_jump for e in es]))
    assert period_f == pytest.approx(period_s, rel=tol)
    for key in ("r_jump", "r_land"):
        assert np.mean([getattr(e, key) for e in ef[1:]]) == pytest.approx(
            np.mean([getattr(e, key) for e in es[1:]]), rel=tol
        )
    lf, ls = rf["tau"] > 10, rs["tau"] > 10
    assert rf["r"][lf].max() == pytest.approx(rs["r"][ls].max(), rel=tol)
    assert rf["r"][lf].min() == pytest.approx(rs["r"][ls].min(), rel=tol)
    assert rf["s_env"][lf].max() == pytest.approx(rs["s"][ls].max(), rel=tol)

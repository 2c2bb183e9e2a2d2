"""Jump/landing detection and the measured eps^(2/3) law (section 5)."""

import numpy as np
import pytest

from nes_repro.model.errors import ParameterError
from nes_repro.simulate.integrate import simulate
from nes_repro.simulate.jumps import detect_jumps, fit_power_law, measure_jump_scaling
from nes_repro.simulate.slow_flow import SlowFlowSystem
from nes_repro.theory.scaling_law import fold_scaling
from nes_repro.theory.zeroth_order import critical_manifold, fold_points

RHO = 1.845  # Theta = 0.95 at eps = 0.005 (Fig. 5), zeta_h = 0.25
EPS = np.logspace(-4, -2, 9)


@pytest.fixture(scope="module")
def scaling_radial(wing_red):
    red = wing_red
    return measure_jump_scaling(red.a, red.b, red.mu, red.alpha, RHO, EPS, variant="radial")


def test_detected_jumps_are_left_to_right_and_ordered(wing_red):
    red = wing_red
    sys = SlowFlowSystem.from_reduction(red, RHO, "radial")
    run = simulate(sys, sys.initial_state(0.04, 0.15), t_end=20.0, dt=0.05, sample_dt=2e-3).run(0)
    ev = detect_jumps(run["tau"], run["r"], run["s"], red.mu, red.alpha)
    fp = fold_points(red.mu, red.alpha)
    assert len(ev) >= 15  # about one relaxation cycle per slow-time unit
    for e in ev:
        assert e.tau_jump < e.tau_mid < e.tau_land
        assert fp["r_LF"] < e.r_jump < e.r_mid
        assert abs(e.r_land - e.r_mid) < 0.01  # r barely moves during the fast jump
        assert e.s_land > fp["s_RF"]
        assert critical_manifold(e.s_land, red.mu, red.alpha) == pytest.approx(e.r_land, abs=1e-3)
    # jumps leave near r^0 of the Airy law (eq:0Aip)
    fs = fold_scaling(RHO, red.a, red.b, red.mu, red.alpha, red.eps)
    assert np.mean([e.r_jump for e in ev]) == pytest.approx(fs.r0, rel=0.01)


def test_exponent_of_the_jump_point_is_two_thirds(scaling_radial):
    """Required: fit of r_jump - r^LF over eps in [1e-4, 1e-2] within 0.05 of 2/3."""
    fit = scaling_radial.fit_jump
    assert abs(fit.exponent - 2 / 3) < 0.05
    assert abs(fit.exponent - 2 / 3) < 0.01  # measured 0.6647
    assert fit.max_log_residual < 0.02


def test_jump_point_matches_the_airy_prediction(scaling_radial):
    """r_jump - r^LF against K^0 eps^(2/3) (eq:0Aip): < 2 % at eps <= 1e-3."""
    js = scaling_radial
    small = js.eps <= 1e-3
    np.testing.assert_allclose((js.r_jump - js.r_LF)[small], (js.r0_pred - js.r_LF)[small], rtol=0.02)


def test_landing_is_better_estimated_by_r_inf_than_by_r_LF(scaling_radial):
    """Fig. 5's claim, at every eps."""
    err = scaling_radial.landing_errors()
    assert np.all(err["vs_rinf"] < err["vs_rLF"])
    assert np.all(scaling_radial.r_land > scaling_radial.r_LF)


def test_complex_slow_flow_gives_the_same_exponent(wing_red):
    red = wing_red
    js = measure_jump_scaling(red.a, red.b, red.mu, red.alpha, RHO, EPS, variant="complex")
    assert abs(js.fit_jump.exponent - 2 / 3) < 0.05


def test_exponent_is_converged_in_dt(wing_red, scaling_radial):
    red = wing_red
    half = measure_jump_scaling(red.a, red.b, red.mu, red.alpha, RHO, EPS, dt=0.025)
    assert abs(half.fit_jump.exponent - scaling_radial.fit_jump.exponent) < 1e-4
    np.testing.assert_allclose(half.r_jump, scaling_radial.r_jump, rtol=1e-4)


def test_fit_power_law_recovers_a_known_law():
    x = np.logspace(-4, -2, 7)
    fit = fit_power_law(x, 0.3 * x**0.7)
    assert fit.exponent == pytest.approx(0.7, abs=1e-12)
    assert fit.prefactor == pytest.approx(0.3, rel=1e-10)
    with pytest.raises(ParameterError):
        fit_power_law(x, -x)
    with pytest.raises(ParameterError):
        fit_power_law(x[:2], x[:2])


def test_no_jump_raises(wing_red):
    """rho = 0.5: stable fixed point on the left branch, no relaxation oscillation."""
    red = wing_red
    with pytest.raises(ParameterError, match="no complete"):
        measure_jump_scaling(red.a, red.b, red.mu, red.alpha, 0.5, EPS[:3])

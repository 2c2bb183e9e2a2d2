"""Regime classification: constructed cases, the slow flow, and Fig. 4's four regimes."""

import math

import numpy as np
import pytest

from nes_repro.model.errors import ParameterError
from nes_repro.model.wing import WingParameters, wing_nes, wing_primary
from nes_repro.simulate.full_order import full_order_system
from nes_repro.simulate.integrate import simulate
from nes_repro.simulate.regimes import (
    REGIMES,
    RegimeCriteria,
    classify_response,
    classify_run,
    count_cycles,
    modulation_depth,
)
from nes_repro.simulate.slow_flow import SlowFlowSystem
from nes_repro.theory.reduction import reduce_system

TAU = np.linspace(0.0, 200.0, 4001)


def relaxation(tau, period=3.0, lo=0.13, hi=0.5, rise=0.02):
    """Sawtooth-like s: slow decay on each branch, fast jumps (fraction `rise`)."""
    ph = (tau / period) % 1.0
    up = np.clip(ph / rise, 0, 1)
    return lo + (hi - lo) * np.where(ph < rise, up, 1 - 0.6 * (ph - rise) / (1 - rise))


# ------------------------------------------------------------------ constructed cases


def test_exponential_decay_is_complete_suppression():
    r = 1e-2 * np.exp(-0.05 * TAU)
    c = classify_response(TAU, r, 0.5 * r)
    assert c.regime == "complete_suppression" and c.converged


def test_slow_exponential_decay_not_yet_small_is_unconverged_suppression():
    r = 1e-2 * np.exp(-0.005 * TAU)  # A3/A1 = 0.85, still 37 % of the peak
    c = classify_response(TAU, r, r)
    assert c.regime == "complete_suppression" and not c.converged


def test_convergence_to_a_constant_envelope_is_periodic():
    r = 0.16 + 0.05 * np.exp(-0.1 * TAU) * np.cos(2 * TAU)
    s = 0.19 + 0.05 * np.exp(-0.1 * TAU) * np.sin(2 * TAU)
    c = classify_response(TAU, r, s)
    assert c.regime == "periodic" and c.converged


def test_constant_envelope_with_ripple_is_periodic_with_no_cycles():
    rng = np.random.default_rng(0)
    r = 0.16 * (1 + 1e-3 * rng.standard_normal(TAU.size))
    s = 0.19 * (1 + 5e-3 * np.sin(37 * TAU))
    c = classify_response(TAU, r, s)
    assert c.regime == "periodic" and c.n_cycles == 0


def test_relaxation_oscillation_is_smr():
    s = relaxation(TAU)
    r = 0.12 + 0.2 * (s - 0.13)
    c = classify_response(TAU, r, s)
    assert c.regime == "smr" and c.converged
    assert c.cycle_period == pytest.approx(3.0, rel=0.01)
    assert c.jump_fraction < 0.05
    assert c.n_cycles >= 10


def test_dying_modulation_is_periodic_not_smr():
    s = 0.3 + 0.2 * np.exp(-0.03 * TAU) * np.sin(2 * TAU)
    c = classify_response(TAU, np.full_like(TAU, 0.16), s)
    assert c.regime == "periodic"


def test_blowup_and_lco_are_no_mitigation():
    r = np.full_like(TAU, 0.2)
    assert classify_response(TAU, r, r, blew_up=True).regime == "no_mitigation"
    lco = np.full_like(TAU, 5.7)
    c = classify_response(TAU, lco, 3.0 + 0 * TAU, reference_amplitude=5.8)
    assert c.regime == "no_mitigation" and c.converged
    # a mitigated response next to the same reference is not
    c = classify_response(TAU, relaxation(TAU), relaxation(TAU), reference_amplitude=5.8)
    assert c.regime == "smr"


def test_growth_without_oscillation_is_unconverged_no_mitigation():
    r = 1e-3 * np.exp(0.03 * TAU)
    c = classify_response(TAU, r, r)
    assert c.regime == "no_mitigation" and not c.converged


def test_static_floor_in_r_with_decaying_primary_is_suppression():
    """Purely cubic NES: r keeps a static floor while the primary displacement decays."""
    x = 1e-2 * np.exp(-0.05 * TAU)
    r = x + 8e-4  # floor above zero_fraction * peak
    assert classify_response(TAU, r, 0 * r + 1e-4).regime != "complete_suppression"
    c = classify_response(TAU, r, 0 * r + 1e-4, rest_amplitude=x)
    assert c.regime == "complete_suppression"


def test_helpers_and_criteria_validation():
    assert modulation_depth(np.array([1.0, 3.0])) == pytest.approx(0.5)
    assert modulation_depth(np.array([])) == 0.0
    n, per, jf = count_cycles(TAU, relaxation(TAU, period=5.0))
    assert n == pytest.approx(200 / 5 - 1, abs=1) and per == pytest.approx(5.0, rel=1e-2)
    assert count_cycles(TAU, np.ones_like(TAU))[0] == 0
    with pytest.raises(ParameterError):
        RegimeCriteria(window_fraction=0)
    with pytest.raises(ParameterError):
        RegimeCriteria(min_cycles=0)
    with pytest.raises(ParameterError, match="equal length"):
        classify_response(TAU, TAU[:-1], TAU)
    with pytest.raises(ParameterError, match="samples"):
        classify_response(TAU[:5], TAU[:5], TAU[:5])
    assert set(REGIMES) == {"complete_suppression", "periodic", "smr", "no_mitigation"}


# ------------------------------------------------------------------ slow flow


def test_slow_flow_regimes_along_rho(wing_red):
    """eps = 0.005, zeta_h = 0.25: trivial stable / stable s^e_1 / relaxation / harmful."""
    expected = {0.3: "complete_suppression", 0.5: "periodic", 1.845: "smr", 2.6: "no_mitigation"}
    systems = [SlowFlowSystem.from_reduction(wing_red, rho) for rho in expected]
    res = simulate(systems, systems[0].initial_state(1e-3), t_end=200.0, dt=0.05, bound=5 * 0.182)
    for b, want in enumerate(expected.values()):
        assert classify_run(res, b).regime == want


# ------------------------------------------------------------------ Fig. 4


FIG4 = {0.94: "complete_suppression", 0.945: "periodic", 0.97: "smr", 0.98: "no_mitigation"}


def fig4_regimes(t_end, r0, dt=0.05):
    """Fig. 4 setting; every Theta with the NES and its no-NES reference in one batch."""
    eps = 0.01
    primary = wing_primary(WingParameters(xi_x=4, xi_phi=8))
    nes = wing_nes(eps, 0.3, xi_h=4, m_h=1, delta=-0.8)
    red = reduce_system(primary, nes)
    systems = [full_order_system(primary, nes, th, red, with_nes=w) for th in FIG4 for w in (True, False)]
    y0 = np.array([s.initial_state(r0) for s in systems])
    res = simulate(systems, y0, t_end=t_end, dt=dt, sample_dt=2 * 2 * math.pi * eps, bound=1e4)
    out = {}
    for k, th in enumerate(FIG4):
        ref = classify_run(res, 2 * k + 1)
        assert ref.regime == "periodic"  # the no-NES LCO
        out[th] = classify_run(res, 2 * k, reference_amplitude=ref.r_mean)
    return out


def test_fig4_four_regimes():
    got = fig4_regimes(400.0, 1e-2)
    assert {th: c.regime for th, c in got.items()} == FIG4
    assert all(c.converged for c in got.values())


@pytest.mark.parametrize("t_end, r0, dt", [(800.0, 1e-2, 0.05), (400.0, 1e-3, 0.05), (400.0, 1e-2, 0.025)])
def test_fig4_regimes_do_not_depend_on_horizon_ic_or_step(t_end, r0, dt):
    got = fig4_regimes(t_end, r0, dt)
    assert {th: c.regime for th, c in got.items()} == FIG4

"""Compiled RK4 batch kernel: scipy DOP853 agreement, convergence, early stop, envelopes,
determinism and input validation."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from nes_repro.model.errors import ParameterError
from nes_repro.model.wing import WingParameters, wing_nes, wing_primary
from nes_repro.simulate.full_order import full_order_system
from nes_repro.simulate.integrate import IntegrationError, integrate_batch, simulate
from nes_repro.simulate.rk4 import BLOWUP, COMPLETED, NONFINITE
from nes_repro.simulate.slow_flow import NormalFormSystem, SlowFlowSystem
from nes_repro.theory.centre_manifold import airy_zeros
from nes_repro.theory.reduction import reduce_system


def _reference(sys, y0, t):
    sol = solve_ivp(sys.rhs, (0, t[-1]), y0, method="DOP853", rtol=1e-10, atol=1e-12, t_eval=t)
    assert sol.success
    return sol.y.T


def _cases():
    primary = wing_primary()
    nes = wing_nes(0.005, 0.25)
    red = reduce_system(primary, nes)
    nl_primary = wing_primary(WingParameters(xi_x=4, xi_phi=8))
    nl_nes = wing_nes(0.01, 0.3, xi_h=4)
    nl_red = reduce_system(nl_primary, nl_nes)
    sc = SlowFlowSystem.from_reduction(red, 1.845, "complex")
    sr = SlowFlowSystem.from_reduction(red, 1.845, "radial")
    full = full_order_system(primary, nes, 0.95, red)
    full_nl = full_order_system(nl_primary, nl_nes, 0.98, nl_red)
    bare = full_order_system(nl_primary, nl_nes, 0.98, nl_red, with_nes=False)
    return {
        # name: (system, y0, fast-time horizon)
        "slow_complex": (sc, sc.initial_state(0.04, 0.15), 400.0),
        "slow_radial": (sr, sr.initial_state(0.04, 0.15), 400.0),
        "normal_form": (NormalFormSystem(0.01), np.array([-1.0, -0.5]), 40.0),
        "full_linear": (full, full.initial_state(0.1, 0.05), 300.0),
        # large primary amplitude (cubic terms active), NES moving with the primary
        "full_cubic": (full_nl, np.array([0.3, 2.0, 0.0, 0.1, 0.3 + 0.8 * 2.0, 0.0]), 300.0),
        "full_no_nes": (bare, np.array([0.3, 2.0, 0.0, 0.1, 0.0, 0.0]), 300.0),
    }


CASES = _cases()


@pytest.mark.parametrize("name", list(CASES))
def test_rk4_agrees_with_dop853_and_converges(name):
    """dt = 0.05 and 0.025 against DOP853 rtol 1e-10: small errors, fourth order."""
    sys, y0, T = CASES[name]
    errs = []
    for dt in (0.05, 0.025):
        res = simulate(sys, y0, t_end=T, dt=dt, sample_dt=T / 50, time="fast")
        run = res.run(0)
        assert res.status[0] == COMPLETED
        ref = _reference(sys, y0, run["t"])
        scale = np.max(np.abs(ref))
        errs.append(np.max(np.abs(run["y"] - ref)) / scale)
    assert errs[1] < 2e-6, errs
    ratio = errs[0] / errs[1]
    assert 10 < ratio < 24, (errs, ratio)  # 2^4 = 16


def test_early_stop_on_bound_matches_scipy_event():
    sys = SlowFlowSystem.from_reduction(reduce_system(wing_primary(), wing_nes(0.005, 0.25)), 3.0, "radial")
    y0 = sys.initial_state(1e-3)
    bound = 5 * 0.182
    res = simulate(sys, y0, t_end=50, dt=0.05, bound=bound)
    assert res.status[0] == BLOWUP and res.blew_up[0]
    run = res.run(0)
    assert run["r"][-1] > bound >= run["r"][-2] or run["r_env"][-2] <= bound

    def ev(t, y):
        return math.hypot(y[0], y[1]) - bound

    ev.terminal = True
    sol = solve_ivp(sys.rhs, (0, 50 / sys.eps), y0, method="DOP853", rtol=1e-10, atol=1e-12, events=ev)
    assert sol.status == 1
    assert res.t_stop[0] == pytest.approx(sol.t_events[0][0], abs=0.05 + 1e-9)


def test_window_envelope_is_max_over_the_window():
    sys, y0, T = CASES["full_linear"]
    fine = simulate(sys, y0, t_end=T, dt=0.05, sample_dt=0.05, time="fast").run(0)
    coarse = simulate(sys, y0, t_end=T, dt=0.05, sample_dt=1.0, time="fast").run(0)
    # sample k of the coarse run covers the closed window of fine steps (k-1)*20 .. k*20
    n = len(coarse["t"]) - 1
    r_fine = np.array([fine["r"][20 * (k - 1) : 20 * k + 1].max() for k in range(1, n + 1)])
    np.testing.assert_array_equal(coarse["r_env"][1:], r_fine)
    peak_fine = np.array([np.abs(fine["y"][20 * (k - 1) : 20 * k + 1]).max(axis=0) for k in range(1, n + 1)])
    np.testing.assert_array_equal(coarse["peak"][1:], peak_fine)
    assert np.all(coarse["r_env"] >= coarse["r"])
    np.testing.assert_array_equal(coarse["y"][1:], fine["y"][20::20])


def test_batch_is_deterministic_and_independent_of_composition():
    sys, y0, T = CASES["slow_complex"]
    other = SlowFlowSystem.from_reduction(reduce_system(wing_primary(), wing_nes(0.005, 0.25)), 0.5)
    single = simulate(sys, y0, t_end=T, dt=0.05, sample_dt=1.0, time="fast")
    batch = simulate([other, sys, other], y0, t_end=[T / 2, T, T], dt=0.05, sample_dt=1.0, time="fast")
    again = simulate([other, sys, other], y0, t_end=[T / 2, T, T], dt=0.05, sample_dt=1.0, time="fast")
    n = single.n_valid[0]
    np.testing.assert_array_equal(single.y[0, :n], batch.y[1, :n])
    np.testing.assert_array_equal(batch.y, again.y)
    assert batch.n_valid[0] < batch.n_valid[1]  # per-run horizons
    assert np.isnan(batch.t[0, batch.n_valid[0] :]).all()


@pytest.mark.parametrize("n_threads", [2, 3])
def test_threads_over_the_batch_give_identical_results(monkeypatch, n_threads):
    """Batch slices on threads (nogil kernel): bitwise the same as one thread, every output."""
    import numba

    sys, y0, T = CASES["slow_complex"]
    red = reduce_system(wing_primary(), wing_nes(0.005, 0.25))
    systems = [SlowFlowSystem.from_reduction(red, r) for r in np.linspace(0.5, 3.0, 7)]
    kw = dict(t_end=T, dt=0.05, sample_dt=1.0, time="fast", bound=0.5, raise_on_nonfinite=False)
    monkeypatch.setattr(numba.config, "NUMBA_NUM_THREADS", 1)
    one = simulate(systems, y0, **kw)
    monkeypatch.setattr(numba.config, "NUMBA_NUM_THREADS", n_threads)
    many = simulate(systems, y0, **kw)
    assert len(set(one.status.tolist())) > 1  # early stops and full runs mixed
    for name in ("t", "y", "amp", "env", "peak", "status", "t_stop", "n_valid", "r_max"):
        np.testing.assert_array_equal(getattr(one, name), getattr(many, name), err_msg=name)


def test_nonfinite_is_reported_clearly():
    sys = NormalFormSystem(0.01)
    y0 = np.array([-1.0, -0.5])
    with pytest.raises(IntegrationError, match="reduce dt"):
        simulate(sys, y0, t_end=100.0, dt=0.05, time="fast", bound=np.inf)
    res = simulate(sys, y0, t_end=100.0, dt=0.05, time="fast", bound=np.inf, raise_on_nonfinite=False)
    assert res.status[0] == NONFINITE


def test_normal_form_blowup_at_the_airy_zero():
    """q -> inf at v = 2.33811 eps_hat^(2/3) (eq:0Ai) from the attracting branch."""
    for eps_hat in (0.01, 0.001):
        sys = NormalFormSystem(eps_hat)
        res = simulate(sys, np.array([-1.0, -1.0]), t_end=2.0, dt=0.005, bound=1e4)
        assert res.status[0] == BLOWUP
        v = res.run(0)["y"][-1, 1]
        assert v == pytest.approx(airy_zeros()[1] * eps_hat ** (2 / 3), rel=2e-3)


def test_envelope_converges_under_step_halving():
    """Full-order SMR at eps = 0.005, 30 slow-time units (~30 relaxation cycles).

    Stated tolerances: halving dt moves the r envelope by < 1e-5 and the s envelope by
    < 5e-4 (window maxima over step points of a signal with a fast ripple: second order
    in dt; measured 2.2e-6 and 1.3e-4, and 5.5e-7, 2.7e-5 for the next halving).
    """
    primary = wing_primary()
    nes = wing_nes(0.005, 0.25)
    red = reduce_system(primary, nes)
    sys = full_order_system(primary, nes, red.sigma(1.845), red)
    y0 = sys.initial_state(1e-3)
    # sample every 24 time units (a multiple of both steps), 30 slow-time units
    t_end = 30.0 / sys.slow_time_factor
    runs = [simulate(sys, y0, t_end=t_end, dt=dt, sample_dt=24.0, time="fast").run(0) for dt in (0.05, 0.025)]
    np.testing.assert_allclose(runs[0]["t"][:100], runs[1]["t"][:100])
    m = min(len(runs[0]["r_env"]), len(runs[1]["r_env"]))
    assert np.max(np.abs(runs[0]["r_env"][:m] - runs[1]["r_env"][:m])) < 1e-5
    assert np.max(np.abs(runs[0]["s_env"][:m] - runs[1]["s_env"][:m])) < 5e-4


def test_bad_input_raises():
    sys, y0, T = CASES["slow_complex"]
    with pytest.raises(ParameterError, match="dt"):
        simulate(sys, y0, t_end=T, dt=0.0)
    with pytest.raises(ParameterError, match="t_end"):
        simulate(sys, y0, t_end=-1.0, dt=0.05)
    with pytest.raises(ParameterError, match="y0"):
        simulate(sys, np.zeros(3), t_end=T, dt=0.05)
    with pytest.raises(ParameterError, match="single system kind"):
        simulate([sys, CASES["normal_form"][0]], y0, t_end=T, dt=0.05)
    with pytest.raises(ParameterError, match="non-finite"):
        simulate(sys, np.array([np.nan, 0, 0, 0]), t_end=T, dt=0.05)
    with pytest.raises(ParameterError, match="bound"):
        simulate(sys, y0, t_end=T, bound=-1.0, dt=0.05)
    with pytest.raises(ParameterError, match="decim"):
        integrate_batch(sys.kind, sys.param_vector()[None], sys.projections(), y0[None], 0.05, 10, 0)

"""Work estimate of nes_repro.simulate.cost: scaling, refusal threshold, --force, sample guard.

No timing here: the estimate uses documented constants, and the count of simulations of a
limit search is checked against the search itself with a synthetic (instant) oracle.
"""

import math

import numpy as np
import pytest

from nes_repro.model.errors import ParameterError
from nes_repro.simulate import cost
from nes_repro.simulate.cost import (
    MAX_SAMPLES,
    MAX_SECONDS,
    WorkEstimate,
    bisection_rounds,
    check_samples,
    check_work,
    estimate_limit,
    estimate_runs,
    format_duration,
    limit_simulations,
    step_cost_s,
    steps_per_run,
)
from nes_repro.simulate.limit_search import LimitSettings, search_limit


def _seconds(eps=0.005, t_end=100.0, dt=0.05, omega=0.7, system="full"):
    return estimate_runs(system, t_end=t_end, dt=dt, slow_time_factor=eps * omega).seconds


@pytest.mark.parametrize("factor", [2.0, 10.0, 1e3])
def test_estimate_is_linear_in_inverse_eps_horizon_and_inverse_step(factor):
    base = _seconds()
    assert _seconds(eps=0.005 / factor) == pytest.approx(factor * base, rel=1e-12)
    assert _seconds(t_end=100.0 * factor) == pytest.approx(factor * base, rel=1e-12)
    assert _seconds(dt=0.05 / factor) == pytest.approx(factor * base, rel=1e-12)


def test_steps_per_run_formula():
    # full order: tau = eps omega t, so t_end/(eps omega dt) steps
    assert steps_per_run(100.0, 0.05, 0.005 * 0.5) == pytest.approx(100.0 / (0.005 * 0.5 * 0.05))
    assert steps_per_run(1e-9, 0.05, 1.0) == 1.0  # at least one step
    with pytest.raises(ParameterError, match="dt"):
        steps_per_run(1.0, 0.0, 1.0)


def test_estimate_is_linear_in_the_number_of_runs_and_searches():
    one = estimate_runs("slow", t_end=200.0, dt=0.05, slow_time_factor=0.005, n_runs=1)
    three = estimate_runs("slow", t_end=200.0, dt=0.05, slow_time_factor=0.005, n_runs=3)
    assert three.seconds == pytest.approx(3 * one.seconds)
    st = LimitSettings()
    s1 = estimate_limit("full", st, 0.05, 1.5, 0.0035, n_searches=1)
    s5 = estimate_limit("full", st, 0.05, 1.5, 0.0035, n_searches=5)
    assert s5.n_runs == 5 * s1.n_runs and s5.seconds == pytest.approx(5 * s1.seconds)


def test_limit_estimate_scales_with_inverse_eps():
    st = LimitSettings()
    a = estimate_limit("slow", st, 0.05, 1.5, 0.005).seconds
    b = estimate_limit("slow", st, 0.05, 1.5, 0.005e-3).seconds
    assert b == pytest.approx(1e3 * a)


def test_step_cost_grows_with_the_number_of_dof():
    costs = [step_cost_s("full", n) for n in (1, 2, 3, 4)]
    assert all(b > a for a, b in zip(costs, costs[1:]))
    assert step_cost_s("slow") == step_cost_s("normal-form") == cost.SLOW_STEP_S
    with pytest.raises(ParameterError):
        step_cost_s("scipy")


def test_bisection_rounds():
    # cell = 1.45/15, target = 1e-3 * 0.775: ratio 124.7 -> 7 halvings (2^7 = 128)
    assert bisection_rounds(0.05, 1.5, 16, 1e-3, 1) == 7
    # k-section with 3 points per round divides by 4: 4^4 = 256 > 124.7 > 64
    assert bisection_rounds(0.05, 1.5, 16, 1e-3, 3) == 4
    # scale-invariant: only the relative range matters
    assert bisection_rounds(5.0, 150.0, 16, 1e-3) == bisection_rounds(0.05, 1.5, 16, 1e-3)
    assert bisection_rounds(1.0, 1.0001, 16, 1e-3) == 0


class _StepOracle:
    """Harmful above ``rho_c`` (instant: no simulation)."""

    def __init__(self, rho_c):
        self.rho_c = rho_c

    def __call__(self, rhos):
        return np.asarray(rhos) > self.rho_c


@pytest.mark.parametrize("k", [1, 3])
def test_limit_simulations_counts_what_the_unseeded_search_runs(k):
    # transition at the middle of the range: the estimate's assumption
    st = (
        LimitSettings(seeded=False, points_per_round=k)
        if _has_seeded()
        else LimitSettings(points_per_round=k)
    )
    out = search_limit(_StepOracle(0.7751), 0.05, 1.5, st, progress=False)
    n_run = len(out.scan_rho)
    assert abs(limit_simulations(st, 0.05, 1.5) - n_run) <= k, (limit_simulations(st, 0.05, 1.5), n_run)


def _has_seeded():
    return "seeded" in LimitSettings.__dataclass_fields__


def test_refusal_above_the_threshold_names_the_driver_value_and_force():
    est = estimate_runs(
        "full",
        t_end=100.0,
        dt=0.05,
        slow_time_factor=1e-9 * 0.7,
        n_runs=31,
        defaults={"--eps": 0.005, "--t-end": 100.0, "--dt": 0.05},
        values={"--eps": 1e-9, "--t-end": 100.0, "--dt": 0.05},
    )
    assert est.seconds > MAX_SECONDS and est.driver == "--eps"
    with pytest.raises(ParameterError) as exc:
        check_work(est)
    msg = str(exc.value)
    assert len(msg.splitlines()) == 1
    assert "--eps 1e-09" in msg and "--force" in msg and "ns/step" in msg and "31 simulation" in msg


def test_force_bypasses_and_a_short_run_passes():
    long = WorkEstimate(n_runs=1, steps_per_run=1e13, step_s=1e-7)
    check_work(long, force=True)  # no error
    short = WorkEstimate(n_runs=31, steps_per_run=4.8e5, step_s=1.24e-7)  # default limit full, ~2 s
    check_work(short)


def test_threshold_is_at_max_seconds():
    step = 1e-7
    n = MAX_SECONDS / step
    check_work(WorkEstimate(1, n * 0.999, step))
    with pytest.raises(ParameterError):
        check_work(WorkEstimate(1, n * 1.001, step))


def test_threshold_read_at_call_time(monkeypatch):
    est = WorkEstimate(1, 10.0, 1e-7)
    check_work(est)
    monkeypatch.setattr(cost, "MAX_SECONDS", 1e-9)
    with pytest.raises(ParameterError):
        check_work(est)


@pytest.mark.parametrize(
    "changed, driver",
    [
        ({"--eps": 1e-8}, "--eps"),
        ({"--t-end": 1e7}, "--t-end"),
        ({"--dt": 1e-6}, "--dt"),
    ],
)
def test_the_named_driver_is_the_option_furthest_from_its_default(changed, driver):
    defaults = {"--eps": 0.005, "--t-end": 100.0, "--dt": 0.05}
    values = {**defaults, **changed}
    est = estimate_runs(
        "slow",
        t_end=values["--t-end"],
        dt=values["--dt"],
        slow_time_factor=values["--eps"],
        defaults=defaults,
        values=values,
    )
    assert est.driver == driver and est.driver_value == values[driver]


@pytest.mark.parametrize(
    "field, value, driver",
    [
        ("n_verify", 2000, "--n-verify"),
        ("n_scan", 500, "--n-scan"),
        ("points_per_round", 400, "--points-per-round"),
    ],
)
def test_limit_driver_is_the_option_that_multiplies_the_simulations(field, value, driver):
    st = LimitSettings(**{field: value})
    est = estimate_limit("slow", st, 0.05, 1.5, 0.005, values={"--eps": 0.005})
    assert est.driver == driver and est.driver_value == value
    assert est.n_runs == limit_simulations(st, 0.05, 1.5) > limit_simulations(LimitSettings(), 0.05, 1.5)


def test_limit_driver_eps_against_the_count():
    st = LimitSettings(n_scan=32)  # twice the scan, but eps 1000 times smaller
    est = estimate_limit("slow", st, 0.05, 1.5, 0.005e-3, values={"--eps": 0.005e-3})
    assert est.driver == "--eps" and est.driver_value == 0.005e-3


def test_sample_guard():
    check_samples(1e12, 100.0, None)  # the command's default sampling
    check_samples(1e5, 100.0, 1e-12)  # one sample per step at most
    with pytest.raises(ParameterError, match="--sample-dt"):
        check_samples(1e12, 100.0, 100.0 / (10 * MAX_SAMPLES))


def test_duration_text():
    assert "s" in WorkEstimate(1, 1.0, 1.0).describe()
    assert "days" in WorkEstimate(1, 86400.0 * 5, 1.0).describe()
    assert math.isfinite(WorkEstimate(1, 1e300, 1.0).seconds)


def test_format_duration_units():
    assert format_duration(42.0) == "42 s"
    assert format_duration(600.0) == "10 min"
    assert format_duration(3 * 3600.0) == "3.0 h"
    assert format_duration(math.inf) == "forever"

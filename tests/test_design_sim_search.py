"""The bracketing search of the simulated optimum, on functions with a known maximum."""

from __future__ import annotations

import math

import pytest

from nes_repro.design.sim_search import simulated_optimum


def _sim(f, unc=1e-4):
    calls = []

    def sim(mu, seed):
        calls.append((mu, seed))
        rho = f(mu)
        return {"mu": mu, "rho": rho, "uncertainty": unc, "n_simulations": 10}

    return sim, calls


@pytest.mark.parametrize("peak, seed", [(0.34, 0.5768), (0.34, 0.05), (0.2, 0.2), (0.5, 0.1)])
def test_interior_maximum_is_found_from_a_wrong_seed(peak, seed):
    sim, calls = _sim(lambda m: 6.0 - 20.0 * (m - peak) ** 2)
    res = simulated_optimum(sim, 1e-3, 0.5768, seed, mu_tolerance=0.01)
    assert abs(res["mu"] - peak) < 0.02
    a, b = res["mu_bracket"]
    assert a <= res["mu"] <= b
    assert res["n_limits"] == len(calls) <= 14 and not res["at_end"]
    # every search after the first is seeded with the nearest simulated limit
    assert calls[0][1] is None and all(s is not None for _, s in calls[1:])


def test_stops_when_the_bracket_values_are_within_the_uncertainty():
    sim, calls = _sim(lambda m: 6.0 - 0.01 * (m - 0.3) ** 2, unc=0.01)
    res = simulated_optimum(sim, 1e-3, 0.5768, 0.3, mu_tolerance=1e-6)
    assert "uncertainty" in res["stopped"] and res["n_limits"] <= 4


def test_maximum_at_the_end_of_the_range_is_reported():
    sim, _ = _sim(lambda m: m)
    res = simulated_optimum(sim, 0.1, 0.5, 0.2, mu_tolerance=0.01)
    assert res["mu"] == 0.5 and res["at_end"]


def test_failed_limit_searches_are_not_the_optimum():
    sim, _ = _sim(lambda m: None if m > 0.4 else 5.0 - (m - 0.45) ** 2)
    res = simulated_optimum(sim, 0.05, 0.55, 0.5, mu_tolerance=0.01)
    assert res["rho"] is not None and res["mu"] <= 0.4
    assert math.isfinite(res["rho"])


def test_search_budget_is_respected():
    sim, calls = _sim(lambda m: math.sin(40 * m))
    res = simulated_optimum(sim, 0.01, 0.57, 0.3, mu_tolerance=1e-9, n_limits_max=6)
    assert len(calls) <= 6 and res["n_limits"] <= 6


def _sim_unc(f, unc):
    """As :func:`_sim`, with an uncertainty depending on mu (a non-monotone band somewhere)."""

    def sim(mu, seed):
        return {"mu": mu, "rho": f(mu), "uncertainty": unc(mu), "n_simulations": 10}

    return sim


def test_two_equal_bracket_points_do_not_hide_the_peak_between_them():
    """The held-out wing placement delta = +0.731, eps = 0.0289 (benchmarks/design_heldout.py):
    the bracket (0.128, 0.316, 0.433) had equal limits at 0.128 (inside an interleaving band)
    and 0.316, the far end well below; the peak between them is 5 % higher. Equal values at
    two bracket points say nothing about the interior: only a flat bracket (both ends within
    the uncertainty of the middle) may stop the search."""
    peak = 0.22

    def f(m):
        return 2.22 - 12.0 * (m - peak) ** 2

    sim = _sim_unc(f, lambda m: 0.0162 if m < 0.15 else 0.002)
    res = simulated_optimum(sim, 1e-3, 0.5768, 0.5768, mu_tolerance=0.02)
    assert res["rho"] >= 0.98 * f(peak), res["stopped"]
    assert abs(res["mu"] - peak) < 0.05


def test_a_noisy_far_end_does_not_stop_the_search():
    """A wide interleaving band at mu -> 0 (large uncertainty) next to a clear interior peak."""

    def f(m):
        return 3.0 - 10.0 * (m - 0.35) ** 2

    sim = _sim_unc(f, lambda m: 2.0 if m < 0.05 else 0.003)
    res = simulated_optimum(sim, 1e-3, 0.5768, 0.02, mu_tolerance=0.02)
    assert res["rho"] >= 0.995 * f(0.35) and abs(res["mu"] - 0.35) < 0.03

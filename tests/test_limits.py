"""Mitigation-limit search: synthetic oracles, protocol invariances, slow vs full, CLI."""

import dataclasses
import json
import math

import numpy as np
import pytest
from scipy_baseline import ScipyFullOrderOracle

from nes_repro.cli.main import main
from nes_repro.model.errors import ParameterError
from nes_repro.model.wing import wing_nes, wing_primary
from nes_repro.pipeline.sweeps import limit_sweep_dataset
from nes_repro.simulate.limit_search import (
    RTOL_MIN,
    FullOrderOracle,
    LimitSettings,
    SearchOutcome,
    SlowFlowOracle,
    search_limit,
)
from nes_repro.simulate.limits import mitigation_limit, reachable_rho_max, theory_seed
from nes_repro.simulate.seeded_search import grid_step
from nes_repro.simulate.slow_flow import SlowFlowSystem, fast_jacobian_radius, rk4_step_limit
from nes_repro.theory.reduction import critical_eigenpair, hopf_point, reduce_system
from nes_repro.theory.scaling_law import rho_eps_U
from nes_repro.theory.zeroth_order import rho0_U


class Threshold:
    """Synthetic oracle: harmful above `limit` except on `holes` (harmless islands)."""

    def __init__(self, limit, holes=()):
        self.limit, self.holes, self.calls = limit, holes, 0

    def __call__(self, rhos):
        self.calls += len(rhos)
        return np.array([r > self.limit and not any(a < r < b for a, b in self.holes) for r in rhos])


# ------------------------------------------------------------------ search logic


@pytest.mark.parametrize("k", [1, 2, 5])
def test_search_finds_a_threshold_to_tolerance(k):
    st = LimitSettings(points_per_round=k, n_verify=6)
    out = search_limit(Threshold(1.2345), 0.1, 3.0, st)
    assert isinstance(out, SearchOutcome) and out.n_simulations == len(out.scan_rho)
    with pytest.raises(dataclasses.FrozenInstanceError):
        out.rho_limit = 0.0  # a typed, immutable outcome
    assert out.rho_limit <= 1.2345 < out.rho_harmful
    assert out.rho_harmful - out.rho_limit <= st.rtol * out.rho_limit
    assert not out.non_monotone
    # a monotone transition: the band, ordered (low, high), is the bracket
    assert out.band == (out.rho_limit, out.rho_harmful)


def test_search_flags_interleaving_and_reports_the_band():
    oracle = Threshold(1.0, holes=[(1.03, 1.05)])
    out = search_limit(oracle, 0.1, 3.0, LimitSettings(n_scan=30, n_verify=40))
    assert out.non_monotone
    lo, hi = out.band
    assert lo < hi and lo == pytest.approx(1.0, rel=2e-2)
    # high: the highest harmless rho seen (inside the hole) or the bracket's harmful end
    harmless = [r for r, h in zip(out.scan_rho, out.scan_harmful) if not h]
    assert 1.03 < max(harmless) < 1.05
    assert hi == max(max(harmless), out.rho_harmful)
    # the bisection answer is path dependent but always inside the band
    assert lo - 2e-3 <= out.rho_limit <= hi


def test_search_extends_the_range_and_gives_up_cleanly():
    out = search_limit(Threshold(7.0), 0.1, 2.0, LimitSettings())
    assert out.rho_limit <= 7.0 < out.rho_harmful
    assert "no harmful" in out.message
    out = search_limit(Threshold(0.05), 1.0, 2.0, LimitSettings())
    assert out.rho_limit <= 0.05 < out.rho_harmful
    out = search_limit(Threshold(1e9), 0.1, 1.0, LimitSettings(max_extend=1))
    assert math.isnan(out.rho_limit) and "no harmless" in out.message


def test_settings_validation():
    with pytest.raises(ParameterError, match="rtol"):
        LimitSettings(rtol=0)
    with pytest.raises(ParameterError, match="n_scan"):
        LimitSettings(n_scan=2)
    with pytest.raises(ParameterError, match="rho_min"):
        LimitSettings(rho_min=2.0, rho_max=1.0)
    with pytest.raises(ParameterError, match="variant"):
        LimitSettings(variant="polar")
    # each count is named with its own value; a tolerance below double precision is refused
    for name, bad in (("n_verify", -1), ("n_dense", 0), ("points_per_round", 0), ("max_extend", -1)):
        with pytest.raises(ParameterError, match=f"^{name} must be >= .*, got {bad}$"):
            LimitSettings(**{name: bad})
    with pytest.raises(ParameterError, match="below the resolvable"):
        LimitSettings(rtol=RTOL_MIN / 2)


@pytest.mark.parametrize("seed", [0.5, 1.2, 1.2345, 1.3, 4.0, 20.0])
@pytest.mark.parametrize("k", [1, 3])
def test_seeded_search_is_seed_independent_on_its_grid(seed, k):
    """Any seed finds the same grid cell of width rtol holding the threshold, in fewer runs."""
    st = LimitSettings(points_per_round=k)
    oracle = Threshold(1.2345)
    out = search_limit(oracle, 0.1, 3.0, st, seed=seed)
    q = grid_step(st.rtol)
    i = math.floor(math.log(1.2345) / q)
    assert out.rho_limit == pytest.approx(math.exp(i * q), rel=1e-12)
    assert out.rho_limit <= 1.2345 < out.rho_harmful
    assert out.rho_harmful - out.rho_limit <= st.rtol * out.rho_limit
    assert not out.non_monotone and "coarse scan" not in out.message
    if abs(seed / 1.2345 - 1) < st.seed_width:
        unseeded = Threshold(1.2345)
        search_limit(unseeded, 0.1, 3.0, st)
        assert oracle.calls < 0.6 * unseeded.calls


def test_seeded_search_keeps_the_verification_and_falls_back():
    # the interleaving is still flagged by the verification scan around the seeded bracket
    out = search_limit(Threshold(1.0, holes=[(1.02, 1.04)]), 0.1, 3.0, LimitSettings(n_verify=40), seed=1.0)
    harmless = [r for r, h in zip(out.scan_rho, out.scan_harmful) if not h]
    assert out.non_monotone and 1.02 < max(harmless) < 1.04
    harmful = [r for r, h in zip(out.scan_rho, out.scan_harmful) if h]
    # the band: the cells that enclose the interleaving (last harmless below the lowest
    # harmful, first harmful above the highest harmless)
    low = max(r for r in harmless if r < min(harmful))
    high = min(r for r in harmful if r > max(harmless))
    assert out.band == pytest.approx((low, high), rel=2e-9)  # a probe counts at its end
    assert low < 1.0 < min(harmful) and out.band[0] == pytest.approx(1.0, rel=2e-2)
    # a seed in a range without any transition: the coarse scan takes over
    out = search_limit(Threshold(1e9), 0.1, 1.0, LimitSettings(max_extend=0), seed=0.5)
    assert math.isnan(out.rho_limit) and "coarse scan" in out.message
    # seeded=False ignores the seed (the unseeded protocol, benchmarks/bench_atlas.py)
    a = search_limit(Threshold(1.2345), 0.1, 3.0, LimitSettings(seeded=False), seed=1.2)
    b = search_limit(Threshold(1.2345), 0.1, 3.0, LimitSettings())
    assert a == b


def test_theory_seed_is_rho_eps_U_or_none():
    primary = wing_primary()
    red = reduce_system(primary, wing_nes(0.005, 0.25))
    assert theory_seed(red) == pytest.approx(rho_eps_U(red.a, red.b, red.mu, red.alpha, red.eps))


# ------------------------------------------------------------------ slow-flow step


def test_fast_jacobian_radius_matches_the_numerical_jacobian():
    """The phi2-block eigenvalues bound the spectrum of the whole slow flow (up to O(eps))."""
    primary = wing_primary()
    red = reduce_system(primary, wing_nes(0.005, 0.25))
    sf = SlowFlowSystem.from_reduction(red, 2.0, "radial")
    for s in (0.0, 0.1, 0.25, 0.4, 0.6, 0.7):
        y = np.array([0.1, 0.0, s, 0.0])
        h = 1e-7
        J = np.column_stack([(sf.rhs(0, y + h * e) - sf.rhs(0, y - h * e)) / (2 * h) for e in np.eye(4)])
        formula = float(fast_jacobian_radius(s, red.mu, red.alpha))
        # exact for the phi2 block; the O(eps) phi1 coupling shifts the whole spectrum a little
        assert np.max(np.abs(np.linalg.eigvals(J[2:, 2:]))) == pytest.approx(formula, rel=1e-6)
        assert np.max(np.abs(np.linalg.eigvals(J))) == pytest.approx(formula, abs=0.02)


def test_slow_flow_step_is_checked_against_the_stability_limit():
    primary = wing_primary()
    red = reduce_system(primary, wing_nes(0.005, 0.25))
    dt_max = rk4_step_limit(red.mu, red.alpha, SlowFlowOracle(red, LimitSettings()).bound)
    assert 1.5 < dt_max < 2.0
    with pytest.raises(ParameterError, match="stability limit"):
        SlowFlowOracle(red, LimitSettings(dt=1.05 * dt_max))


@pytest.mark.parametrize("mu", [0.05, 0.3, 0.55])
def test_slow_flow_limit_converged_at_the_pipeline_step(mu):
    """dt = 0.5 (DEFAULT_DT["slow"], the pipeline's slow-flow step) against dt/2: limit moves < rtol."""
    primary = wing_primary()
    th = hopf_point(primary)
    omega = critical_eigenpair(primary, th)[0].imag
    nes = wing_nes(0.005, mu * omega)
    red = reduce_system(primary, nes, th)
    a = mitigation_limit("slow", primary, nes, LimitSettings(dt=0.5), red)
    b = mitigation_limit("slow", primary, nes, LimitSettings(dt=0.25), red)
    assert abs(a.rho_limit - b.rho_limit) <= a.settings.rtol * b.rho_limit
    assert not a.non_monotone and not b.non_monotone


def test_sweep_limits_do_not_depend_on_the_chunking():
    """Seeds differ between one job and two chunks; the limits must not (fixed grid)."""
    primary = wing_primary()
    th = hopf_point(primary)
    omega = critical_eigenpair(primary, th)[0].imag

    def nes_for_mu(mu):
        nes = wing_nes(0.005, mu * omega)
        return nes, reduce_system(primary, nes, th)

    mus = [0.2, 0.3, 0.4, 0.5]
    st = LimitSettings(dt=0.5)
    whole = limit_sweep_dataset("slow", primary, nes_for_mu, mus, st, progress=False)
    parts = [
        limit_sweep_dataset("slow", primary, nes_for_mu, m, st, progress=False) for m in (mus[:2], mus[2:])
    ]
    np.testing.assert_array_equal(whole.rho_limit.values, np.concatenate([p.rho_limit.values for p in parts]))


# ------------------------------------------------------------------ wing, eps = 0.005


@pytest.fixture(scope="module")
def wing5():
    primary = wing_primary()
    nes = wing_nes(0.005, 0.25)
    return primary, nes, reduce_system(primary, nes)


@pytest.fixture(scope="module")
def base_limits(wing5):
    primary, nes, red = wing5
    return {s: mitigation_limit(s, primary, nes, LimitSettings(), red) for s in ("slow", "full")}


VARIATIONS = {
    "horizon x2": dict(t_end=200.0),
    "initial perturbation x2": dict(r0=2e-3),
    "bound x2": dict(bound_factor=10.0),
    "step / 2": dict(dt=0.025),
}


@pytest.mark.parametrize("system", ["slow", "full"])
@pytest.mark.parametrize("change", list(VARIATIONS))
def test_limit_invariant_under_protocol_changes(wing5, base_limits, system, change):
    """Doubling horizon, perturbation and bound or halving dt moves the limit < tolerance."""
    primary, nes, red = wing5
    base = base_limits[system]
    other = mitigation_limit(system, primary, nes, LimitSettings(**VARIATIONS[change]), red)
    assert abs(other.rho_limit - base.rho_limit) <= base.tolerance
    assert not other.non_monotone


def test_limits_are_consistent_with_the_theory(wing5, base_limits):
    primary, nes, red = wing5
    slow, full = base_limits["slow"], base_limits["full"]
    for res in (slow, full):
        assert res.rho_harmful - res.rho_limit <= res.tolerance
        assert res.tolerance == pytest.approx(1e-3 * res.rho_limit)
        assert res.sigma_limit == pytest.approx(red.sigma(res.rho_limit))
        assert not res.non_monotone
    # full order slightly below the slow flow (section 6.2), both below rho^U_0 and
    # within a few percent of rho^U_eps (eq:defNewrhoml)
    assert full.rho_limit < slow.rho_limit < rho0_U(red.a, red.b, red.mu)
    r_eps = rho_eps_U(red.a, red.b, red.mu, red.alpha, red.eps)
    assert abs(slow.rho_limit / r_eps - 1) < 0.05
    assert abs(full.rho_limit / r_eps - 1) < 0.05


def test_scipy_reference_oracle_agrees_with_the_engine():
    primary = wing_primary()
    nes = wing_nes(0.02, 0.25)
    red = reduce_system(primary, nes)
    st = LimitSettings(t_end=20.0)
    rhos = [1.2, 2.6]
    eng = FullOrderOracle(primary, nes, red, st)(rhos)
    ref = ScipyFullOrderOracle(primary, nes, red, st)(rhos)
    np.testing.assert_array_equal(eng, ref)
    np.testing.assert_array_equal(eng, [False, True])


def test_full_order_range_is_capped_at_the_reachable_rho():
    primary = wing_primary()
    nes = wing_nes(0.1, 0.25)
    red = reduce_system(primary, nes)
    rmax, th = reachable_rho_max(red)
    assert 3.3 < rmax < 3.6 and 1.7 < th < 2.1
    res = mitigation_limit("full", primary, nes, LimitSettings(n_verify=0), red)
    assert "capped" in res.message
    d = res.to_json()  # JSON-ready: plain types, no NaN
    assert json.loads(json.dumps(d, allow_nan=False)) == d
    assert d["sigma_limit"] == res.sigma_limit == pytest.approx(red.sigma(res.rho_limit))
    assert d["parameter_name"] == res.parameter_name == "Theta" and d["settings"]["n_verify"] == 0
    assert 0.9 < res.rho_limit < 1.3


def test_large_eps_interleaving_is_flagged():
    """eps = 0.1, zeta_h = 0.1: harmless and harmful rho interleave over a band (numerics.md)."""
    primary = wing_primary()
    nes = wing_nes(0.1, 0.1)
    red = reduce_system(primary, nes)
    res = mitigation_limit("slow", primary, nes, LimitSettings(n_verify=64, verify_width=0.1), red)
    assert res.non_monotone
    low, high = res.band
    assert high - low > res.tolerance
    assert low <= res.rho_limit < res.rho_harmful <= high


# ------------------------------------------------------------------ CLI


def test_limit_cli_json_contract(capsys):
    code = main(["limit", "slow", "--eps", "0.005", "--zeta-h", "0.25", "--json"])
    assert code == 0
    d = json.loads(capsys.readouterr().out)
    for key in ("rho_limit", "theta_limit", "sigma_limit", "n_simulations", "wall_s", "tolerance"):
        assert key in d
    assert d["rho_limit"] == pytest.approx(2.2859, rel=2e-3)
    assert d["n_simulations"] > 10 and d["tolerance"] > 0


@pytest.mark.parametrize(
    "argv, needle",
    [
        (["--eps", "0"], "--eps"),
        (["--zeta-h", "0.6"], "--zeta-h"),
        (["--rtol", "-1"], "--rtol"),
        (["--n-scan", "2"], "--n-scan"),
        (["--rho-min", "3", "--rho-max", "1"], "--rho-min"),
        (["--bound-factor", "0.5"], "--bound-factor"),
    ],
)
def test_limit_cli_bad_input(capsys, argv, needle):
    assert main(["limit", "slow", *argv]) == 2
    err = capsys.readouterr().err
    assert needle in err and len(err.strip().splitlines()) == 1

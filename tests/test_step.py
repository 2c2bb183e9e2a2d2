"""The full-order RK4 step from the structure's time scales, and answers that do not depend on units."""

import math

import numpy as np
import pytest
from scipy_baseline import ScipyFullOrderOracle

from nes_repro.design.convergence import structure_step
from nes_repro.design.optimise import DEFAULT_MU_RANGE
from nes_repro.design.options import DesignOptions
from nes_repro.design.step import (
    DT_REF,
    R0_FRACTION,
    STEP_FRACTION,
    full_order_step,
    initial_amplitude,
    ladder_step,
)
from nes_repro.design.theory_path import reduce_for_design
from nes_repro.design.units import scaled_copy
from nes_repro.model.errors import ParameterError
from nes_repro.model.structure import state_matrix
from nes_repro.model.structure_file import load_structure, with_constants
from nes_repro.simulate.limit_search import DEFAULT_DT, LimitSettings
from nes_repro.simulate.limits import mitigation_limit
from nes_repro.theory.reduction import critical_eigenpair, hopf_point, reduce_system

WING = "config/systems/wing.yaml"


@pytest.fixture(scope="module")
def wing_spec():
    return load_structure(WING)


def _settings(red):
    """The design's settings of a search on ``red``: its step and initial amplitude."""
    return LimitSettings(
        dt=full_order_step(red, (0.3,)).dt, r0=initial_amplitude(red)[0], n_verify=0, n_dense=1
    )


def _reduction(spec, eps, mu=0.3):
    p = spec.primary
    sh = hopf_point(p)
    nes = spec.nes(eps, mu * critical_eigenpair(p, sh)[0].imag)
    return nes, reduce_system(p, nes, sh)


def test_ladder_step_is_the_largest_rung_below():
    assert ladder_step(0.05) == (0.05, 0)
    assert ladder_step(0.0999) == (0.05, 0)
    assert ladder_step(0.1) == (0.1, 1)
    assert ladder_step(0.0499) == (0.025, -1)
    assert ladder_step(1.226) == (0.8, 4)
    for bad in (0.0, -1.0, math.inf, math.nan):
        with pytest.raises(ParameterError):
            ladder_step(bad)


@pytest.mark.parametrize("eps", [0.001, 0.01, 0.05])
@pytest.mark.parametrize("delta", [-1.5, 0.0, 1.5])
def test_wing_keeps_its_design_step(wing_spec, eps, delta):
    spec = with_constants(wing_spec, {"delta": delta})
    red, _ = reduce_for_design(spec.primary, spec.A, spec.B_tilde, eps, spec.m_h, spec.xi_h)
    opts, rec = structure_step(red, DesignOptions(), DEFAULT_MU_RANGE)
    # bit for bit: the design map's step, half the pipeline's search step
    assert opts.limit["dt"] == DT_REF == DEFAULT_DT["full"] / 2 == 0.05
    assert rec["rung"] == 0 and rec["source"] == "structure"


def test_an_nes_heavier_than_the_wing_at_its_point_is_refused(wing_spec):
    # at delta = 1.5 the wing's mass seen by the NES, 1/(A M~^-1 A^T), is 0.0677: an NES of
    # eps m_h = 0.1 outweighs it, and the coupling is no longer a small perturbation
    from nes_repro.model.errors import ParameterError

    spec = with_constants(wing_spec, {"delta": 1.5})
    with pytest.raises(ParameterError, match=r"eps m_h = 0.1 x 1 = 0.1: .*0.06774"):
        reduce_for_design(spec.primary, spec.A, spec.B_tilde, 0.1, spec.m_h, spec.xi_h)


def test_a_given_step_is_kept(wing_spec):
    s = wing_spec
    red, _ = reduce_for_design(s.primary, s.A, s.B_tilde, 0.01, s.m_h, s.xi_h)
    opts, rec = structure_step(red, DesignOptions(limit={"dt": 0.013}), DEFAULT_MU_RANGE)
    assert opts.limit["dt"] == 0.013 and rec["dt"] == 0.013 and rec["source"] == "given"
    assert opts.limit["r0"] == rec["r0"] == 1e-3  # the wing's


@pytest.mark.parametrize("c", [32.0, 30.0, 7.3, 0.048, 1 / 16])
def test_step_follows_the_time_unit(wing_spec, c):
    _, red1 = _reduction(wing_spec, 0.01)
    _, red = _reduction(scaled_copy(wing_spec, time=c), 0.01)
    s1, s = full_order_step(red1, (0.001, 0.3, 0.577)), full_order_step(red, (0.001, 0.3, 0.577))
    assert s.omega_fastest == pytest.approx(c * s1.omega_fastest, rel=1e-9)
    assert STEP_FRACTION / 2 < s.fraction <= STEP_FRACTION
    if math.log2(c).is_integer():  # a power-of-two copy gets exactly the scaled step
        assert s.dt == s1.dt / c


@pytest.mark.parametrize("L", [1.0, 2.0**10, 1000.0, 1e-3])
def test_initial_amplitude_follows_the_length_unit(wing_spec, L):
    _, red1 = _reduction(wing_spec, 0.01)
    _, red = _reduction(scaled_copy(wing_spec, time=7.3, length=L), 0.01)
    r0, k = initial_amplitude(red)
    assert initial_amplitude(red1) == (1e-3, 0)  # the wing's published r0
    assert R0_FRACTION / 2 < r0 * math.sqrt(red.alpha) <= R0_FRACTION
    if math.log2(L).is_integer():
        assert r0 == 1e-3 * L and k == round(math.log2(L))


@pytest.fixture(scope="module")
def wing_limit(wing_spec):
    nes, red = _reduction(wing_spec, 0.05)
    st = _settings(red)
    assert (st.dt, st.r0) == (0.05, 1e-3)  # the wing's published protocol
    return mitigation_limit("full", wing_spec.primary, nes, st, red, progress=False)


@pytest.mark.parametrize("c, L", [(32.0, 1.0), (30.0, 1.0), (0.048, 1.0), (1.0, 10.0), (30.0, 1000.0)])
def test_limit_does_not_depend_on_the_units(wing_spec, wing_limit, c, L):
    spec = scaled_copy(wing_spec, time=c, length=L)
    nes, red = _reduction(spec, 0.05)
    st = _settings(red)
    res = mitigation_limit("full", spec.primary, nes, st, red, progress=False)
    tol = st.rtol * wing_limit.rho_limit + (wing_limit.rho_harmful - wing_limit.rho_limit)
    assert res.rho_limit == pytest.approx(wing_limit.rho_limit, abs=tol)
    assert res.sigma_limit == pytest.approx(wing_limit.sigma_limit, abs=1e-3 * wing_limit.sigma_limit)


@pytest.mark.parametrize("c", [30.0, 0.048])  # omega = 24.9 and omega = 0.040
def test_structure_step_agrees_with_lsoda_and_the_fixed_step_does_not(wing_spec, c):
    """The defect: dt = 0.05 in seconds on omega = 25 moves the limit by +8 % (unsafe side)."""
    spec = scaled_copy(wing_spec, time=c)
    nes, red = _reduction(spec, 0.05)
    st = _settings(red)
    good = mitigation_limit("full", spec.primary, nes, st, red, progress=False)
    lsoda = ScipyFullOrderOracle(spec.primary, nes, red, st, method="LSODA", rtol=1e-9, atol=1e-12)
    harmful = lsoda([good.rho_limit * (1 - 2 * st.rtol), good.rho_harmful * (1 + st.rtol)])
    assert list(harmful) == [False, True]
    if c > 1:
        old = LimitSettings(dt=0.05, n_verify=0, n_dense=1)
        bad = mitigation_limit("full", spec.primary, nes, old, red, progress=False)
        assert bad.rho_limit > 1.05 * good.rho_harmful


def test_a_limit_beyond_the_range_keeps_its_value_with_one_note():
    from nes_repro.design.answer import limit_answer
    from nes_repro.design.optimise import design_structure

    spec = load_structure("config/systems/tower_si.yaml")
    out = design_structure(spec, 0.02, optimise="theory")
    lo, hi = spec.primary.sigma_range
    assert out.sigma_limit is not None and out.sigma_limit > hi
    assert sum("beyond the parameter range" in w for w in out.warnings) == 1
    c = out.curve  # every limit of the curve has its parameter value, beyond the range too
    assert sum(v is not None for v in c["sigma_eps"]) == sum(v is not None for v in c["rho_eps"]) > 10
    # the answer (here the theory's, as if its mechanism held) carries the note
    answer = limit_answer({**out.to_json(), "at_optimum": {"paper_mechanism": True}})
    assert answer.sigma_limit_answer == out.sigma_limit
    assert answer.sigma_limit_answer_note.startswith(f"beyond parameter.range [{lo:g}, {hi:g}]")
    inside = design_structure(spec, 0.005, optimise="theory")
    assert lo <= inside.sigma_limit <= hi
    assert (
        limit_answer({**inside.to_json(), "at_optimum": {"paper_mechanism": True}}).sigma_limit_answer_note
        is None
    )


def test_a_strongly_damped_mode_bounds_the_step_by_its_decay():
    """An overdamped mode (lambda = -200) needs |Re lambda| dt <= 0.5, not 40 steps per e-fold."""
    from nes_repro.design.step import DECAY_STEP, mode_frequency
    from nes_repro.model.structure_arrays import structure_from_arrays

    C = [np.diag([0.1, 200.0]), np.diag([-1.0, 0.0])]  # dof 1: Hopf at sigma = 0.1, omega = 2
    spec = structure_from_arrays(np.eye(2), C, np.diag([4.0, 1.0]), [1.0, 0.0], [1.0, 0.0])
    nes, red = _reduction(spec, 0.01)
    fast = max(-np.linalg.eigvals(state_matrix(spec.primary, red.sigma_hopf)).real)
    assert fast == pytest.approx(200.0, rel=1e-3)
    w = mode_frequency(red)
    assert w == pytest.approx(2 * math.pi * STEP_FRACTION / DECAY_STEP * fast, rel=1e-3)
    dt = full_order_step(red, (0.3,)).dt
    assert fast * dt <= DECAY_STEP < 2 * fast * dt

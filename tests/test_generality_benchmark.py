"""The case generator and one case of benchmarks/generality.py (the benchmark itself is not a test)."""

import math

import numpy as np
import pytest
from generality import EPS, named_cases, random_case, run_case, single_mode_flags, wing_case

from nes_repro.theory.reduction import hopf_point, reduce_system


@pytest.mark.parametrize("seed", range(8))
def test_random_structures_have_a_hopf_point_and_are_deterministic(seed):
    label, primary, nes = random_case(seed)
    assert primary.n_dof == 1 + seed % 4
    sH = hopf_point(primary)
    assert primary.sigma_range[0] < sH < primary.sigma_range[1]
    assert nes.eps == EPS
    label2, primary2, nes2 = random_case(seed)
    assert label2 == label
    assert np.array_equal(primary2.stiffness[1], primary.stiffness[1]) and np.array_equal(nes2.A, nes.A)
    red = reduce_system(primary, nes)
    assert 0.05 <= red.mu <= 0.55


def test_wing_cases_are_deterministic_and_in_range():
    for seed in range(4):
        label, _, nes = wing_case(seed)
        assert label == wing_case(seed)[0]
        assert 0.5 <= nes.mass <= 3 and 1 <= nes.stiffness <= 10 and abs(nes.A[1]) <= 1.5


def test_close_modes_are_flagged():
    label, primary, nes = random_case(2)  # N = 3 with a second pair at w = 1.03 (w1 = 0.879)
    red = reduce_system(primary, nes)
    flags, notes = single_mode_flags(red, 0.35, 10.0)
    assert any("close mode" in f for f in flags)
    flags, _ = single_mode_flags(red, 20.0, 10.0)
    assert any("beyond reachable" in f for f in flags)


@pytest.mark.slow
def test_paper_wing_case_agrees_with_its_simulated_limit():
    # benchmark row 0: simulated 2.1886, rho^U_eps 2.2135 (+1.1 %), mechanism holds
    row = run_case(*named_cases()[0])
    assert row["applies"] and not row["flags"]
    assert math.isfinite(row["rho_sim"]) and abs(row["err_eps_U"]) < 0.03

"""The limit with the slow-flow coefficients taken at the limit's own sigma."""

from pathlib import Path

import numpy as np
import pytest

from nes_repro.model.structure_file import load_structure, with_constants
from nes_repro.model.wing import wing_nes, wing_primary
from nes_repro.theory.coefficient_drift import DRIFT_MAX, _mismatch, drifted_limit, with_mu
from nes_repro.theory.mechanism import MODE_SEPARATION_MIN, check_reduction
from nes_repro.theory.reduction import reduce_system
from nes_repro.theory.scaling_law import rho_eps_U
from nes_repro.theory.single_mode import other_modes_separation
from nes_repro.theory.zeroth_order import mitigation_limit_zeroth_order

SYSTEMS = Path(__file__).resolve().parents[1] / "config" / "systems"


def _wing(eps, zeta_h=0.34):
    red = reduce_system(wing_primary(), wing_nes(eps, zeta_h))
    return red, rho_eps_U(red.a, red.b, red.mu, red.alpha, eps)


def test_the_drifted_limit_solves_its_equation():
    red, frozen = _wing(0.005)
    rho = drifted_limit(red, frozen)
    assert rho is not None and rho != frozen
    assert _mismatch(red, red.sigma(rho)) == pytest.approx(0.0, abs=1e-8)


def test_the_drift_vanishes_linearly_with_eps():
    # the coefficients move by O(sigma_limit - sigma_Hopf) = O(eps rho / slope)
    drift = []
    for eps in (0.001, 0.002, 0.004):
        red, frozen = _wing(eps)
        drift.append(drifted_limit(red, frozen) / frozen - 1.0)
    assert drift[1] / drift[0] == pytest.approx(2.0, rel=0.05)
    assert drift[2] / drift[1] == pytest.approx(2.0, rel=0.05)


@pytest.mark.parametrize("rho_pred", [None, float("nan"), -1.0, 0.0])
def test_no_prediction_no_drifted_limit(rho_pred):
    red, _ = _wing(0.005)
    assert drifted_limit(red, rho_pred) is None


def test_the_zeroth_order_drift_solves_its_own_law():
    red, _ = _wing(0.005)
    frozen = mitigation_limit_zeroth_order(red.a, red.b, red.mu)
    rho = drifted_limit(red, frozen, order="zeroth")
    assert rho is not None and rho != frozen
    assert _mismatch(red, red.sigma(rho), "zeroth") == pytest.approx(0.0, abs=1e-8)


def _ziegler(joint, eps=0.005, mu=0.3985):
    spec = with_constants(load_structure(SYSTEMS / "ziegler.yaml"), {"joint": joint})
    red = reduce_system(spec.primary, spec.nes(eps, 0.1))
    return with_mu(red, mu)


def test_a_flat_eigenvalue_curve_fails_the_frozen_coefficients_premise():
    # Ziegler's pendulum: d Re lambda / dP = 0.0047, the limit lies far from the Hopf point
    red = _ziegler(1)
    chk = check_reduction(red, rho_eps_U(red.a, red.b, red.mu, red.alpha, red.eps))
    assert chk.conditions["frozen_coefficients"] is False and not chk.applies
    assert chk.extra["coefficient_drift"] > DRIFT_MAX
    assert any("drift along the parameter" in r and "P" in r for r in chk.reasons)
    # the paper's wing at eps = 0.005 drifts by -1.6 %: the premise holds
    wing, frozen = _wing(0.005)
    chk = check_reduction(wing, frozen)
    assert chk.conditions["frozen_coefficients"] is True
    assert chk.extra["coefficient_drift"] == pytest.approx(drifted_limit(wing, frozen) / frozen - 1)


def test_the_design_grid_flags_are_the_mechanism_check_at_each_mu():
    from nes_repro.design.theory_path import _mechanism_on_grid

    red, _ = _wing(0.015)
    grid = np.linspace(0.1, 0.55, 10)
    rho = np.array([rho_eps_U(red.a, red.b, m, red.alpha, red.eps) for m in grid])
    flags = _mechanism_on_grid(red, grid, rho)
    # the grid checks the separation once, up to its largest limit
    sep = other_modes_separation(red, float(np.nanmax(rho)))[0] >= MODE_SEPARATION_MIN
    expected, drifts = [], []
    for m, r in zip(grid, rho):
        chk = check_reduction(with_mu(red, m), float(r))
        expected.append(sep and all(v for k, v in chk.conditions.items() if k != "single_mode"))
        drifts.append(chk.conditions["frozen_coefficients"])
    assert flags == tuple(expected)
    assert True in drifts and False in drifts  # the drift crosses 5 % inside this mu range


@pytest.mark.parametrize(
    "name, joint, eps", [("wing", None, 0.01), ("ziegler", 2, 0.005), ("chain4", 3, 0.005)]
)
def test_interpolated_coefficients_give_the_computed_drift(name, joint, eps):
    from nes_repro.theory.coefficient_drift import coefficient_curves, coefficient_drift

    spec = load_structure(SYSTEMS / f"{name}.yaml")
    if joint is not None:
        spec = with_constants(spec, {"joint": joint})
    red = reduce_system(spec.primary, spec.nes(eps, 0.1))
    top = max(rho_eps_U(red.a, red.b, m, red.alpha, eps) for m in (0.2, 0.4))
    curves = coefficient_curves(red, red.sigma_hopf + 3.0 * (red.sigma(top) - red.sigma_hopf))
    assert curves is not None
    for mu in (0.2, 0.3, 0.4):
        r = with_mu(red, mu)
        direct, interp = coefficient_drift(r)[0], coefficient_drift(r, 1e-10, curves)[0]
        assert interp == pytest.approx(direct, abs=1e-6)
        a, b, om, gr = curves.at(0.5 * (curves.lo + curves.hi))
        loc = reduce_system(spec.primary, r.nes, 0.5 * (curves.lo + curves.hi))
        assert abs(a - loc.a) <= 1e-6 * abs(loc.a) and om == pytest.approx(loc.omega, rel=1e-7)

"""The limit with the slow-flow coefficients taken at the limit's own sigma."""

import pytest

from nes_repro.model.wing import wing_nes, wing_primary
from nes_repro.theory.coefficient_drift import _mismatch, drifted_limit
from nes_repro.theory.reduction import reduce_system
from nes_repro.theory.scaling_law import rho_eps_U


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

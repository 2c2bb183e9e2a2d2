import pytest

from nes_repro.claims import data
from nes_repro.model.wing import wing_nes, wing_primary
from nes_repro.theory.reduction import reduce_system, rho_of_sigma


def test_regime_thresholds_order_the_fig4_regimes():
    primary = wing_primary()
    red = reduce_system(primary, wing_nes(0.01, 0.3, xi_h=4.0))
    th = data.regime_thresholds(red, 0.01)
    assert th["rho_T"] < th["rho_P"] < th["rho_U"]
    # the four Theta of Fig. 4 fall one in each window (section 3.4's sequence)
    rhos = [rho_of_sigma(primary, t, 0.01, red.omega) for t in (0.94, 0.945, 0.97, 0.98)]
    edges = [th["rho_T"], th["rho_P"], th["rho_U"]]
    assert [sum(r > e for e in edges) for r in rhos] == [0, 1, 2, 3]
    # alpha drops out at this order: the thresholds are those of xi_h = 5
    th5 = data.regime_thresholds(reduce_system(primary, wing_nes(0.01, 0.3, xi_h=5.0)), 0.01)
    assert th5 == pytest.approx(th, rel=1e-9)


@pytest.mark.slow
def test_relaxation_needs_the_folds():
    red = reduce_system(wing_primary(), wing_nes(0.01, 0.25))
    ds = data.smr_bound_dataset(red, 0.01, [0.5, 0.65], [1.75, 3.0], 30.0)
    assert ds.relaxing.values.tolist() == [[1, 0], [0, 0]]

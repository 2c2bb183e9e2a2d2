"""Measured fold passage of the slow flow against the Airy law (nes_repro.simulate.fold_passage)."""

import pytest

from nes_repro.model.errors import ParameterError
from nes_repro.model.wing import wing_nes, wing_primary
from nes_repro.simulate.fold_passage import fold_exit
from nes_repro.theory.mechanism import fold_passage_kappa
from nes_repro.theory.reduction import reduce_system


def _red(eps, **kw):
    return reduce_system(wing_primary(), wing_nes(eps, **kw))


def test_paper_wing_exits_at_the_airy_amplitude_with_an_order_kappa_error():
    # measured (docs/mechanism.md): ratio 0.849, 0.890, 0.940 at eps = 0.01, 0.005, 0.002
    ratios = []
    for eps, rho in ((0.01, 2.03), (0.005, 2.19), (0.002, 2.4)):
        red = _red(eps, zeta_h=0.25)
        out = fold_exit(red, rho)
        kap = fold_passage_kappa(rho, red.a, red.b, red.mu, red.alpha, eps)
        assert 0 < 1 - out["ratio"] < kap  # the Airy excess, up to a relative O(kappa)
        # no loss of amplitude between the fold and the middle of the jump
        assert out["r_exit"] - out["r_LF"] > 0.99 * (out["r_max"] - out["r_LF"])
        ratios.append(out["ratio"])
    assert ratios[0] < ratios[1] < ratios[2] < 1


def test_fold_exit_is_step_converged():
    red = _red(0.005, zeta_h=0.25)
    a, b = fold_exit(red, 2.19, dt=0.02), fold_exit(red, 2.19, dt=0.01)
    assert a["r_exit"] == pytest.approx(b["r_exit"], rel=1e-5)


def test_offset_placement_does_not_exit_at_the_airy_amplitude():
    # kappa ~ 1.2 at its simulated limit: the trajectory leaves the fold region at r ~ r^LF,
    # not r^inf (ratio 0.13 measured at eps = 0.005, rho = 1.44)
    red = _red(0.005, zeta_h=0.3, xi_h=3.0, m_h=2.0, delta=0.5)
    out = fold_exit(red, 1.44)
    assert out["ratio"] < 0.3
    # it rises past r^LF, then loses most of that amplitude before the middle of the jump
    assert out["r_exit"] - out["r_LF"] < 0.5 * (out["r_max"] - out["r_LF"])


def test_no_jump_is_an_error():
    # below rho^F on the offset placement (docs/mechanism.md) s^e_1 holds the trajectory on the left branch
    red = _red(0.005, zeta_h=0.3, xi_h=3.0, m_h=2.0, delta=0.5)
    with pytest.raises(ParameterError, match="does not jump"):
        fold_exit(red, 0.9, t_end=10.0)

"""Roots that round-off cannot break (nes_repro.model.rootfind)."""

import math

import numpy as np
import pytest

from nes_repro.model.errors import NumericalError
from nes_repro.model.rootfind import refine_root


def test_a_zero_at_an_end_is_the_root():
    assert refine_root(lambda x: x - 2.0, 1.0, 2.0) == 2.0
    assert refine_root(lambda x: x - 1.0, 1.0, 2.0) == 1.0


def test_an_ordinary_bracket_is_solved_to_its_tolerance():
    r = refine_root(lambda x: x * x - 2.0, 1.0, 2.0, xtol=1e-14)
    assert r == pytest.approx(math.sqrt(2.0), abs=1e-13)


def test_an_end_that_another_evaluation_put_across_the_root_is_the_root():
    # the scan saw (+, 0-) at the ends; the refining function rounds the upper end to +tiny
    f = lambda x: 5.6e-17 if x == 2.0 else 2.0 - x + 5.6e-17  # noqa: E731
    assert refine_root(f, 1.0, 2.0, sign_hint=(1.0, -0.0 - 1e-300)) == 2.0
    with pytest.raises(NumericalError, match="no sign change"):
        refine_root(f, 1.0, 2.0)


def test_failures_are_numerical_errors_never_value_errors():
    with pytest.raises(NumericalError, match="non-finite"):
        refine_root(lambda x: math.nan, 0.0, 1.0)
    with pytest.raises(NumericalError):
        refine_root(lambda x: 1.0 + x, 0.0, 1.0)
    assert issubclass(NumericalError, ArithmeticError) and not issubclass(NumericalError, ValueError)


def test_the_zeroth_order_limit_is_the_same_under_a_last_bit_change_of_the_scan():
    """The crossing found by the vectorised scan is refined by the same function: a scan
    value that is exactly 0 (the closed form rho^U_0 among the scan points) is the root."""
    from nes_repro.model.wing import wing_nes, wing_primary
    from nes_repro.theory.reduction import reduce_system
    from nes_repro.theory.roots import solve_rho0_limit, solve_rho0_U

    red = reduce_system(wing_primary(), wing_nes(eps=0.01, zeta_h=0.25))
    for mu in np.linspace(0.05, 0.55, 11):
        lim = solve_rho0_limit(red.a, red.b, float(mu), red.alpha)
        r0 = solve_rho0_U(red.a, red.b, float(mu), red.alpha)
        assert lim.ok, lim.reason
        if r0.kind == "s_e2":
            assert lim.value == pytest.approx(r0.value, abs=1e-9 * (1 + abs(r0.value)))


def test_brent_is_called_through_refine_root_only():
    from pathlib import Path

    src = Path(__file__).resolve().parents[1] / "src" / "nes_repro"
    users = [p.relative_to(src).as_posix() for p in src.rglob("*.py") if "brent_root(" in p.read_text()]
    assert sorted(users) == ["model/brent.py", "model/rootfind.py"]
    assert not [p for p in src.rglob("*.py") if "brentq(" in p.read_text()]


def test_prediction_failures_are_caught_by_type_not_as_any_value_error():
    from nes_repro.theory._collector import NUMERIC_ERRORS

    assert ValueError not in NUMERIC_ERRORS and NumericalError in NUMERIC_ERRORS

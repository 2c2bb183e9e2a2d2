"""Brent's root and bounded minimum (nes_repro.model.brent) against scipy.optimize."""

from __future__ import annotations

import ast
import math
import sys
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import brentq, minimize_scalar

from nes_repro.model.brent import bounded_minimum, brent_root
from nes_repro.model.errors import NumericalError

SRC = Path(__file__).resolve().parents[1] / "src" / "nes_repro"


def _cubic(root: float, k: float, c: float):
    # monotone through its one real root: (x - root) (k + c (x - root)^2), k, c > 0
    return lambda x: (x - root) * (k + c * (x - root) ** 2)


@settings(max_examples=200, deadline=None)
@given(
    root=st.floats(-50, 50),
    k=st.floats(1e-3, 1e3),
    c=st.floats(0, 1e2),
    left=st.floats(1e-6, 30),
    right=st.floats(1e-6, 30),
    xtol=st.sampled_from([1e-14, 2e-12, 1e-8, 1e-3]),
)
def test_root_is_within_its_tolerance_as_scipys(root, k, c, left, right, xtol):
    f = _cubic(root, k, c)
    a, b = root - left, root + right
    if f(a) == 0 or f(b) == 0 or (f(a) > 0) == (f(b) > 0):
        return  # a bracket end that rounds onto the root: nothing to find
    rtol = 4 * sys.float_info.epsilon
    x = brent_root(f, a, b, xtol=xtol, rtol=rtol)
    ref = brentq(f, a, b, xtol=xtol, rtol=rtol)
    # both stop when the bracket is shorter than xtol + rtol |x|; f is monotone, so the
    # root of f as computed lies within a few ulps of `root`
    tol = xtol + rtol * abs(root) + 8 * math.ulp(max(abs(root), abs(a), abs(b)))
    assert abs(x - root) <= tol
    assert abs(x - ref) <= 2 * tol


def test_root_accepts_known_end_values_and_refuses_no_sign_change():
    calls = []

    def f(x):
        calls.append(x)
        return x - 0.3

    assert brent_root(f, 0.0, 1.0, 1e-12, 1e-15, f_ends=(-0.3, 0.7)) == pytest.approx(0.3, abs=1e-12)
    assert 0.0 not in calls and 1.0 not in calls
    with pytest.raises(NumericalError, match="no sign change"):
        brent_root(f, 0.5, 1.0, 1e-12, 1e-15)
    with pytest.raises(NumericalError, match="did not converge in 3"):
        brent_root(lambda x: math.tan(x), 1.0, 2.0, 1e-15, 1e-15, maxiter=3)


@settings(max_examples=200, deadline=None)
@given(
    centre=st.floats(-10, 10),
    curv=st.floats(1e-2, 1e2),
    ripple=st.floats(0, 0.2),
    lo_off=st.floats(0.05, 5),
    hi_off=st.floats(0.05, 5),
    xatol=st.sampled_from([1e-12, 1e-9, 1e-5]),
)
def test_minimum_agrees_with_scipys_bounded_minimiser(centre, curv, ripple, lo_off, hi_off, xatol):
    # strictly convex on the interval (ripple's second derivative ripple * curv < curv)
    def f(x):
        return curv * ((x - centre) ** 2 + ripple * math.cos(x - centre))

    lo, hi = centre - lo_off, centre + hi_off
    res = bounded_minimum(f, lo, hi, xatol=xatol)
    ref = minimize_scalar(f, bounds=(lo, hi), method="bounded", options={"xatol": xatol})
    assert res.converged and lo <= res.x <= hi
    # the minimum's position is known to xatol plus the flat-bottom resolution sqrt(eps)
    tol = 2 * xatol + 3e-8 * (1 + abs(centre))
    assert abs(res.x - centre) <= tol
    assert abs(res.x - float(ref.x)) <= 2 * tol
    assert res.fun == f(res.x) and res.fun <= float(ref.fun) + 1e-12 * (1 + abs(float(ref.fun)))


def test_minimum_at_an_end_and_its_refusals():
    res = bounded_minimum(lambda x: x, 1.0, 2.0, xatol=1e-10)
    assert res.x == pytest.approx(1.0, abs=3e-8)  # the flat-bottom resolution sqrt(eps) |x|
    capped = bounded_minimum(lambda x: (x - 0.3) ** 2, 0.0, 1.0, xatol=1e-14, maxiter=4)
    assert not capped.converged and capped.nfev == 4
    for lo, hi in ((1.0, 0.0), (0.0, math.inf), (math.nan, 1.0)):
        with pytest.raises(NumericalError, match="finite lo <= hi"):
            bounded_minimum(lambda x: x * x, lo, hi)


def _top_level_imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text())
    names = set()
    for node in tree.body:
        if isinstance(node, ast.Import):
            names |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module:
            names.add(node.module)
    return names


def test_no_module_below_the_claims_imports_scipy_optimize_or_special_at_import():
    # a job pays ~0.3 s of start-up for scipy.optimize and ~0.2 s for scipy.special: the
    # science below the claims reaches them only inside the functions that need them
    heavy = {"scipy.optimize", "scipy.special", "scipy.integrate", "scipy.stats"}
    offenders = [
        p.relative_to(SRC).as_posix()
        for p in SRC.rglob("*.py")
        if not p.relative_to(SRC).as_posix().startswith("claims/") and _top_level_imports(p) & heavy
    ]
    assert offenders == []


def test_a_nan_minimum_is_not_converged_and_a_nan_root_search_fails_by_type():
    assert not bounded_minimum(lambda x: math.nan, 0.0, 1.0).converged
    with pytest.raises(NumericalError, match="NaN at 0.5"):
        brent_root(lambda x: math.nan if 0.2 < x < 0.8 else x - 0.5, 0.0, 1.0, 1e-12, 1e-15)
    with pytest.raises(NumericalError, match="NaN at a bracket end"):
        brent_root(lambda x: math.nan, 0.0, 1.0, 1e-12, 1e-15)

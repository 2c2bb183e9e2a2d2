"""Brent's methods on an interval: a root of a sign change, the minimum of a unimodal function.

Two classic one-dimensional algorithms (R. P. Brent, *Algorithms for Minimization without
Derivatives*, Prentice-Hall 1973: ``zero``, chapter 4, and ``localmin``, chapter 5), written
here so that a job which only needs them does not import :mod:`scipy.optimize` (a third of a
second of start-up per job, most of it its linear-programming and sparse modules). Their
contracts are those of :func:`scipy.optimize.brentq` and of
:func:`scipy.optimize.minimize_scalar` with ``method="bounded"``, which the tests compare
them with (tests/test_brent.py).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from nes_repro.model.errors import NumericalError

__all__ = ["BoundedMinimum", "bounded_minimum", "brent_root"]

_GOLDEN = 0.5 * (3.0 - math.sqrt(5.0))
#: Relative resolution of the minimiser: a minimum is flat, so its position is known only to
#: about the square root of the machine epsilon of its scale.
_SQRT_EPS = math.sqrt(2.2e-16)


def brent_root(
    f: Callable[[float], float],
    a: float,
    b: float,
    xtol: float,
    rtol: float,
    maxiter: int = 200,
    f_ends: tuple[float, float] | None = None,
) -> float:
    """Root of ``f`` between ``a`` and ``b`` by Brent's method (bisection, secant, inverse quadratic).

    Parameters
    ----------
    f : callable
        ``f(x) -> float``, of opposite signs (or zero) at ``a`` and ``b``.
    a, b : float
        Bracket ends.
    xtol, rtol : float
        The returned ``x`` is within ``xtol + rtol |x|`` of a sign change of ``f``.
    maxiter : int
        Largest number of iterations.
    f_ends : (float, float), optional
        ``f(a)`` and ``f(b)`` when the caller has them (they are not evaluated again).

    Returns
    -------
    float

    Raises
    ------
    NumericalError
        No sign change between the ends, a NaN value of ``f``, or no convergence within
        ``maxiter`` iterations.
    """
    fa, fb = (float(f(a)), float(f(b))) if f_ends is None else (float(f_ends[0]), float(f_ends[1]))
    if math.isnan(fa) or math.isnan(fb):
        raise NumericalError(f"f is NaN at a bracket end: f({a:.17g})={fa}, f({b:.17g})={fb}")
    if fa == 0.0:
        return float(a)
    if fb == 0.0:
        return float(b)
    if (fa > 0) == (fb > 0):
        raise NumericalError(f"no sign change on [{a:.17g}, {b:.17g}]: f = {fa:.6g}, {fb:.6g}")
    # b is the best estimate, c the other end of the bracket, a the previous b
    c, fc = a, fa
    d = e = b - a
    for _ in range(maxiter):
        if (fb > 0) == (fc > 0):
            c, fc = a, fa
            d = e = b - a
        if abs(fc) < abs(fb):
            a, fa = b, fb
            b, fb = c, fc
            c, fc = a, fa
        tol = 0.5 * (xtol + rtol * abs(b))
        m = 0.5 * (c - b)
        if abs(m) <= tol or fb == 0.0:
            return float(b)
        if abs(e) < tol or abs(fa) <= abs(fb):
            d = e = m  # the last steps shrank too slowly: bisect
        else:
            d, e = _interpolated_step(a, b, c, fa, fb, fc, m, tol, d, e)
        a, fa = b, fb
        b += d if abs(d) > tol else math.copysign(tol, m)
        fb = float(f(b))
        if math.isnan(fb):
            raise NumericalError(f"f is NaN at {b:.17g}, inside the bracket: no root can be refined")
    raise NumericalError(f"Brent's method did not converge in {maxiter} iterations on [{a:.17g}, {b:.17g}]")


def _interpolated_step(a, b, c, fa, fb, fc, m, tol, d, e) -> tuple[float, float]:
    """Secant (two points) or inverse quadratic (three) step from ``b``; bisection if it is not safe."""
    s = fb / fa
    if a == c:
        p, q = 2.0 * m * s, 1.0 - s
    else:
        q, r = fa / fc, fb / fc
        p = s * (2.0 * m * q * (q - r) - (b - a) * (r - 1.0))
        q = (q - 1.0) * (r - 1.0) * (s - 1.0)
    if p > 0:
        q = -q
    else:
        p = -p
    # accept the step only inside the bracket and shorter than half the step before last
    if 2.0 * p < min(3.0 * m * q - abs(tol * q), abs(e * q)):
        return p / q, d
    return m, m


@dataclass(frozen=True)
class BoundedMinimum:
    """A minimum found by :func:`bounded_minimum`.

    Attributes
    ----------
    x : float
        Its position.
    fun : float
        ``f(x)``.
    nfev : int
        Evaluations of ``f``.
    converged : bool
        False when ``maxiter`` evaluations were spent before the tolerance was met, or
        ``f`` gave NaN at the point returned.
    """

    x: float
    fun: float
    nfev: int
    converged: bool


def bounded_minimum(
    f: Callable[[float], float], lo: float, hi: float, xatol: float = 1e-5, maxiter: int = 500
) -> BoundedMinimum:
    """Minimum of ``f`` on ``[lo, hi]`` by Brent's method (golden section and parabolic steps).

    Parameters
    ----------
    f : callable
        ``f(x) -> float``.
    lo, hi : float
        The interval, finite with ``lo <= hi``; ``f`` is evaluated strictly inside it.
    xatol : float
        Absolute tolerance of the position.
    maxiter : int
        Largest number of evaluations of ``f``.

    Returns
    -------
    BoundedMinimum

    Raises
    ------
    NumericalError
        An interval that is not finite or not ordered.
    """
    if not (math.isfinite(lo) and math.isfinite(hi)) or lo > hi:
        raise NumericalError(f"bounded_minimum needs finite lo <= hi, got [{lo!r}, {hi!r}]")
    a, b = float(lo), float(hi)
    # x: the best point so far, w: the second best, v: the previous w
    x = w = v = a + _GOLDEN * (b - a)
    fx = fw = fv = float(f(x))
    d = e = 0.0
    nfev = 1
    while True:
        m = 0.5 * (a + b)
        tol = _SQRT_EPS * abs(x) + xatol / 3.0
        if abs(x - m) <= 2.0 * tol - 0.5 * (b - a):
            return BoundedMinimum(x, fx, nfev, not math.isnan(fx))
        if nfev >= maxiter:
            return BoundedMinimum(x, fx, nfev, False)
        d, e = _minimum_step(a, b, x, w, v, fx, fw, fv, m, tol, d, e)
        u = x + (d if abs(d) >= tol else math.copysign(tol, d))
        fu = float(f(u))
        nfev += 1
        if fu <= fx:
            if u >= x:
                a = x
            else:
                b = x
            v, fv, w, fw, x, fx = w, fw, x, fx, u, fu
        else:
            if u < x:
                a = u
            else:
                b = u
            if fu <= fw or w == x:
                v, fv, w, fw = w, fw, u, fu
            elif fu <= fv or v == x or v == w:
                v, fv = u, fu


def _minimum_step(a, b, x, w, v, fx, fw, fv, m, tol, d, e) -> tuple[float, float]:
    """Parabolic step through ``(x, w, v)`` when it is safe, else a golden-section step."""
    if abs(e) > tol:
        r = (x - w) * (fx - fv)
        q = (x - v) * (fx - fw)
        p = (x - v) * q - (x - w) * r
        q = 2.0 * (q - r)
        if q > 0:
            p = -p
        else:
            q = -q
        # the parabola's step must be inside (a, b) and shorter than half the step before last
        if abs(p) < abs(0.5 * q * e) and q * (a - x) < p < q * (b - x):
            step = p / q
            if (x + step) - a < 2.0 * tol or b - (x + step) < 2.0 * tol:
                step = tol if x < m else -tol
            return step, d
    e = (a if x >= m else b) - x
    return _GOLDEN * e, e

"""Roots of a bracketed sign change that round-off cannot break.

A sign change found by one evaluation of a function (a vectorised scan, say) need not
survive a second evaluation by another code path (the scalar one): the two can round
differently at the 1e-16 level, so that on another BLAS kernel or processor the bracket
seems to hold no root and a root finder that checks the signs again refuses it. Here:

* the ends are evaluated by the function that refines the root, once;
* a zero at an end is a root (the closed form that a scan point often is);
* an end that the caller's scan put across the sign change but the refining function does
  not is within round-off of a root: it is returned as the root, to the function's
  resolution, instead of failing;
* anything else that cannot be solved raises :class:`NumericalError`, a deliberate type
  that callers catch, never a bare ``ValueError``.
"""

from __future__ import annotations

import math
from collections.abc import Callable

from nes_repro.model.brent import brent_root
from nes_repro.model.errors import NumericalError

__all__ = ["NumericalError", "refine_root"]

#: Smallest relative tolerance of Brent's method: four units of round-off (as scipy's brentq).
RTOL_MIN = 4.0 * 2.220446049250313e-16


def refine_root(
    f: Callable[..., float],
    a: float,
    b: float,
    args: tuple = (),
    xtol: float = 2e-12,
    rtol: float = RTOL_MIN,
    maxiter: int = 200,
    sign_hint: tuple[float, float] | None = None,
) -> float:
    """Root of ``f`` in ``[a, b]`` by Brent's method, robust to round-off at the ends.

    Parameters
    ----------
    f : callable
        ``f(x, *args) -> float``.
    a, b : float
        Bracket ends.
    args : tuple
        Extra arguments of ``f``.
    xtol, rtol, maxiter
        As :func:`nes_repro.model.brent.brent_root` (``rtol`` at least :data:`RTOL_MIN`).
    sign_hint : (float, float), optional
        The values another evaluation (the scan that found the bracket) gave at ``a`` and
        ``b``, of opposite signs. Where ``f`` itself does not change sign between the ends,
        the end with the smaller ``|f|`` is within round-off of the root and is returned.

    Returns
    -------
    float

    Raises
    ------
    NumericalError
        A non-finite value at an end, or no sign change with no hint that there is one.
    """
    fa, fb = float(f(a, *args)), float(f(b, *args))
    if fa == 0.0:
        return float(a)
    if fb == 0.0:
        return float(b)
    if not (math.isfinite(fa) and math.isfinite(fb)):
        raise NumericalError(f"non-finite value at a bracket end: f({a:.17g})={fa}, f({b:.17g})={fb}")
    if (fa > 0) == (fb > 0):
        hinted = sign_hint is not None and (sign_hint[0] > 0) != (sign_hint[1] > 0)
        if not hinted:
            raise NumericalError(f"no sign change on [{a:.17g}, {b:.17g}]: f = {fa:.6g}, {fb:.6g}")
        return float(a) if abs(fa) <= abs(fb) else float(b)
    g = (lambda x: f(x, *args)) if args else f
    return brent_root(g, a, b, xtol=xtol, rtol=max(rtol, RTOL_MIN), maxiter=maxiter, f_ends=(fa, fb))

"""One-dimensional maximisation of a mitigation limit over the NES damping mu, with boundary diagnostics."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from scipy.optimize import minimize_scalar

from nes_repro.theory.zeroth_order import (
    MU_MAX,
)


def _maximise(
    f: Callable[[float], float], lo: float, hi: float, n_grid: int
) -> tuple[float, float, str, np.ndarray, np.ndarray]:
    """Maximise ``f`` on ``[lo, hi]``: grid search, then bounded Brent refinement.

    ``f`` may be ``nan`` where it is undefined; the maximum is searched on the finite
    values.

    Returns
    -------
    x, f(x), where, grid, values
        ``where`` is ``"interior"``, ``"upper"`` / ``"lower"`` (maximum at an end of the
        interval, ``f`` still increasing towards it), ``"upper_domain"`` /
        ``"lower_domain"`` (maximum next to values of mu where ``f`` is undefined) or
        ``"none"`` (``f`` undefined on the whole grid).
    """
    grid = np.linspace(lo, hi, n_grid)
    vals = np.array([f(x) for x in grid], dtype=float)
    fin = np.isfinite(vals)
    if not np.any(fin):
        return math.nan, math.nan, "none", grid, vals
    k = int(np.nanargmax(vals))
    h = 1e-7 * (hi - lo)
    if k == n_grid - 1 and not f(hi - h) > vals[k]:
        return hi, float(vals[k]), "upper", grid, vals
    if k == 0 and not f(lo + h) > vals[k]:
        return lo, float(vals[k]), "lower", grid, vals
    if k < n_grid - 1 and not fin[k + 1]:
        return float(grid[k]), float(vals[k]), "upper_domain", grid, vals
    if k > 0 and not fin[k - 1]:
        return float(grid[k]), float(vals[k]), "lower_domain", grid, vals
    a_, b_ = grid[max(k - 1, 0)], grid[min(k + 1, n_grid - 1)]
    res = minimize_scalar(lambda x: -f(x), bounds=(a_, b_), method="bounded", options={"xatol": 1e-10})
    x = float(res.x)
    fx = f(x)
    if not fx >= vals[k]:
        x, fx = float(grid[k]), float(vals[k])
    return x, float(fx), "interior", grid, vals


def _boundary_message(
    where: str, x: float, lo: float, hi: float, order: str, default: bool, a_re: float
) -> str:
    rng = f"[{lo:.6g}, {hi:.6g}]"
    if where == "upper":
        if default:
            return (
                f"{order}: no interior optimum: the mitigation limit still increases at "
                f"mu={hi:.6g}, next to 1/sqrt(3)={MU_MAX:.6f} (mu^opt would need "
                "mu >= 1/sqrt(3), where the critical manifold has no folds, eq:rocond); "
                "the boundary-adjacent mu is used"
            )
        return f"{order}: maximum at the upper end mu={hi:.6g} of the mu range {rng}; widen the range"
    if where == "lower":
        if default:
            return (
                f"{order}: no interior optimum: the mitigation limit decreases with mu from "
                f"mu={lo:.6g} on; the NES acts through its added mass (a_R={a_re:.4g}) and "
                "its damping only reduces the limit; the boundary-adjacent mu is used"
            )
        return f"{order}: maximum at the lower end mu={lo:.6g} of the mu range {rng}; widen the range"
    side = "above" if where == "upper_domain" else "below"
    return (
        f"{order}: maximum at mu={x:.6g}, next to values of mu ({side}) where "
        "eq:defNewrhoml has no root (f^LF <= 0: the slow flow does not reach the fold); "
        "no interior optimum of the eps-corrected limit"
    )

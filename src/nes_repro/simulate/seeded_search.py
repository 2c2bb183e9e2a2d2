"""Seeded bracket of a mitigation limit: bracket a guess, refine on a fixed geometric grid.

Used by :func:`nes_repro.simulate.limit_search.search_limit` when a seed is given (the
theory's ``rho^U_eps``, eq:defNewrhoml, or the neighbouring mu's limit).  It replaces the
coarse scan and its bisection, not the verification scan that follows it.

Grid
----
Every simulated rho lies on ``rho_k = exp(k q)`` with ``q = log(1 + rtol)`` (slightly
less, so that the final bracket ``(rho_k, rho_(k+1))`` is never wider than
``rtol * rho_k``).  For a monotone oracle the answer is therefore the grid cell that holds
the transition, *whatever the seed*: a sweep gives the same limits whether its mu values
are searched in one job or in several (chunked) jobs seeded differently.

Steps
-----
1. evaluate ``k_s -+ w`` around the seed ``k_s`` (``w`` grid cells for the relative
   half-width ``seed_width``);
2. while both ends are harmless (harmful) step the upper (lower) end outward, doubling
   the step, within ``[rho_lo, rho_hi]``; a harmful lower end with a harmless upper end
   is a non-monotone bracket (flagged), searched below;
3. k-section (``points_per_round`` points per round) on grid indices to adjacent cells.
Returns ``None`` when no harmless -> harmful pair is found in ``[rho_lo, rho_hi]``: the
caller then falls back to the full coarse scan.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

__all__ = ["seeded_bracket", "grid_step"]

#: Outward steps of the seeded bracket before falling back to the coarse scan.
MAX_STEPS = 12


def grid_step(rtol: float) -> float:
    """Log step ``q`` of the search grid (a hair below ``log(1 + rtol)``)."""
    return math.log1p(rtol) * (1.0 - 1e-9)


def seeded_bracket(
    run: Callable[[list[float]], np.ndarray],
    seed: float,
    rho_lo: float,
    rho_hi: float,
    rtol: float,
    seed_width: float,
    points_per_round: int = 1,
) -> tuple[float, float, bool] | None:
    """Bracket ``(last harmless, first harmful)`` of width ``<= rtol`` near ``seed``.

    Parameters
    ----------
    run : callable
        ``run(rhos) -> bool array`` (True = harmful), records what it simulates.
    seed : float
        Guess of the limit (> 0).
    rho_lo, rho_hi : float
        Range the bracket may explore (``0 < rho_lo < rho_hi``).
    rtol, seed_width : float
        Tolerance (grid ratio) and relative half-width of the first bracket.
    points_per_round : int
        Simulations per refinement round.

    Returns
    -------
    (b_lo, b_hi, non_monotone) or None
    """
    q = grid_step(rtol)
    k_min = math.ceil(math.log(rho_lo) / q)
    k_max = math.floor(math.log(rho_hi) / q)
    if k_max - k_min < 1:
        return None
    rho = lambda k: math.exp(k * q)  # noqa: E731
    k_s = min(max(round(math.log(seed) / q), k_min), k_max)
    w = max(1, math.ceil(math.log1p(seed_width) / q))
    lo, hi = max(k_s - w, k_min), min(k_s + w, k_max)
    if lo == hi:
        lo, hi = (lo - 1, hi) if lo > k_min else (lo, hi + 1)
    h_lo, h_hi = (bool(x) for x in run([rho(lo), rho(hi)]))
    non_monotone = False
    step = 2 * w
    for _ in range(MAX_STEPS):
        if h_hi and not h_lo:
            break
        if h_lo:  # harmful at the lower end: the transition is below
            non_monotone |= not h_hi
            if lo == k_min:
                return None
            hi, h_hi = lo, True
            lo = max(lo - step, k_min)
            h_lo = bool(run([rho(lo)])[0])
        else:  # harmless at both ends: the transition is above
            if hi == k_max:
                return None
            lo = hi
            hi = min(hi + step, k_max)
            h_hi = bool(run([rho(hi)])[0])
        step *= 2
    else:
        return None
    while hi - lo > 1:
        pts = sorted({int(round(x)) for x in np.linspace(lo, hi, points_per_round + 2)[1:-1]} - {lo, hi})
        h = np.asarray(run([rho(k) for k in pts]), dtype=bool)
        if not h.any():
            lo = pts[-1]
            continue
        j = int(np.argmax(h))
        if np.any(~h[j:]):
            non_monotone = True
        hi = pts[j]
        if j > 0:
            lo = pts[j - 1]
    return rho(lo), rho(hi), non_monotone

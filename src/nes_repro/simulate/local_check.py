"""The dense local check of a mitigation limit: what the band around a bracket really is.

A bracket ``(b_lo, b_hi)`` of adjacent grid cells says that ``b_lo`` was harmless and
``b_hi`` harmful. Near a limit the harmless/harmful verdict need not be a function of rho
alone at machine precision: harmless islands a fraction of a percent wide can sit just
above the transition (measured at eps = 0.1), and a verdict right at the boundary can flip
under a change of round-off (another BLAS kernel, another compiled target). A bisection
then ends on another cell on another machine. This module decides, after the bracket:

* **dense points**: ``n_dense`` grid cells of ratio ``1 + rtol`` on each side of the
  bracket (the grid of :mod:`nes_repro.simulate.seeded_search`, so that a point the
  bracket already simulated is not simulated again);
* **round-off probes**: each bracket end again, nudged by ``ROUNDOFF`` towards the other
  end (``b_lo (1 + ROUNDOFF)``, ``b_hi (1 - ROUNDOFF)``: the direction in which a verdict
  at a boundary flips); a verdict that differs from its end's makes that end *ambiguous*
  (both verdicts), and the limit is flagged ``roundoff_sensitive``;
* **the band** from every point simulated for this limit, each end's probes counted at
  that end: ``low`` is the highest point that is only harmless below the lowest point with
  a harmful verdict, ``high`` the lowest point that is only harmful above the highest point
  with a harmless verdict (one grid cell beyond the last seen when there is none). A clean
  monotone transition gives ``(b_lo, b_hi)``; an island or an ambiguous end widens the band
  to the cells that enclose it. ``non_monotone``: a harmless verdict above a harmful one;
* **the zone** of an interleaving: where the verdicts interleave, the cells around the
  bracket are extended outwards (:func:`zone_points`) until ``n_dense`` consecutive grid
  cells below the lowest harmful verdict are harmless and ``n_dense`` above the highest
  harmless verdict are harmful (at most ``MAX_ZONE_CELLS`` cells on each side). Which
  transition of an interleaving zone a bisection lands on depends on its path, and so on
  round-off; the zone does not, so the band of a non-monotone limit is its zone.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from nes_repro.simulate.seeded_search import grid_step

__all__ = [
    "ROUNDOFF",
    "MAX_ZONE_CELLS",
    "LocalCheck",
    "dense_points",
    "probe_points",
    "zone_points",
    "decide_band",
    "local_check",
    "reproducible_band",
]

#: Relative size of the round-off probes: far above the 1e-16 by which two machines'
#: coefficients differ, far below the search grid's cell (rtol >= 1e-4).
ROUNDOFF = 1e-9

#: Farthest extension of an interleaving zone, in grid cells on each side of the bracket
#: (10 % at the search tolerance 1e-3; the widest zone measured on the wing was about 7 %).
MAX_ZONE_CELLS = 100

#: How many grid cells a limit's band is known to across numerical environments: rebuilt
#: elsewhere (docs/reproduction.md), an unflagged limit moved by at most one cell, one with
#: an end whose verdict flips under round-off by two, and the zone of an interleaving by up
#: to 84 (bounded by the zone's cap).
CELLS_PLAIN, CELLS_ROUNDOFF, CELLS_FLAGGED = 1, 2, MAX_ZONE_CELLS

#: Two simulated rho closer than this (relative) are the same point.
_SAME = 1e-12


@dataclass(frozen=True)
class LocalCheck:
    """Outcome of the dense local check.

    Attributes
    ----------
    band : (float, float)
        ``(low, high)``: the interval the limit is known within.
    non_monotone : bool
        A harmless verdict was seen above a harmful one.
    roundoff_sensitive : bool
        A round-off probe of a bracket end disagreed with that end.
    """

    band: tuple[float, float]
    non_monotone: bool
    roundoff_sensitive: bool


def dense_points(b_lo: float, b_hi: float, q: float, n_dense: int, seen: list[float]) -> list[float]:
    """The ``n_dense`` grid cells (log step ``q``) below ``b_lo`` and above ``b_hi`` not in ``seen``."""
    pts = [b_lo * math.exp(-j * q) for j in range(1, n_dense + 1)]
    pts += [b_hi * math.exp(j * q) for j in range(1, n_dense + 1)]
    seen_a = np.asarray(seen, dtype=float)
    return sorted(p for p in pts if not np.any(np.abs(seen_a - p) <= _SAME * p))


def probe_points(b_lo: float, b_hi: float) -> list[float]:
    """The bracket ends nudged towards each other: ``b_lo (1 + ROUNDOFF)``, ``b_hi (1 - ROUNDOFF)``."""
    return [b_lo * (1 + ROUNDOFF), b_hi * (1 - ROUNDOFF)]


def _verdicts(rhos, harmful, b_lo: float, b_hi: float) -> dict[float, set[bool]]:
    """Every simulated rho with the set of its verdicts, each probe counted at its end."""
    verdicts: dict[float, set[bool]] = {}
    for r, h in zip(rhos, harmful):
        base = r
        for end in (b_lo, b_hi):
            if abs(r - end) <= 2 * ROUNDOFF * end:
                base = end
        verdicts.setdefault(base, set()).add(bool(h))
    return verdicts


def zone_points(
    rhos: list[float], harmful: list[bool], b_lo: float, b_hi: float, q: float, n_clear: int
) -> list[float]:
    """The grid cells still to simulate before the interleaving zone is closed on both sides.

    Below: the ``n_clear`` cells ``b_lo exp(-j q)`` (``j >= 0``) nearest under the lowest
    harmful verdict; above: the ``n_clear`` cells ``b_hi exp(j q)`` nearest over the highest
    harmless verdict; those not simulated yet are returned (none once both sides are clear,
    or where the cells would pass ``MAX_ZONE_CELLS``). A clean transition whose dense cells
    agree needs none.
    """
    verdicts = _verdicts(rhos, harmful, b_lo, b_hi)
    first_h = min((r for r, v in verdicts.items() if True in v), default=b_hi)
    last_s = max((r for r, v in verdicts.items() if False in v), default=b_lo)
    below = [b_lo * math.exp(-j * q) for j in range(MAX_ZONE_CELLS + 1)]
    above = [b_hi * math.exp(j * q) for j in range(MAX_ZONE_CELLS + 1)]
    need = [g for g in below if g < first_h * (1 - _SAME)][:n_clear]
    need += [g for g in above if g > last_s * (1 + _SAME)][:n_clear]
    seen = np.asarray(sorted(verdicts), dtype=float)
    return sorted(g for g in need if not np.any(np.abs(seen - g) <= _SAME * g))


def decide_band(
    rhos: list[float], harmful: list[bool], b_lo: float, b_hi: float, q: float, flagged: bool = False
) -> LocalCheck:
    """The band and flags from every simulated point of one limit (see the module docstring).

    Parameters
    ----------
    rhos, harmful : lists
        Every simulated rho and its verdict (probes included).
    b_lo, b_hi : float
        The refined bracket (last harmless, first harmful).
    q : float
        Log step of one grid cell (:func:`nes_repro.simulate.seeded_search.grid_step`).
    flagged : bool
        Interleaving already seen by the bracket search.
    """
    verdicts = _verdicts(rhos, harmful, b_lo, b_hi)
    roundoff = len(verdicts.get(b_lo, set())) > 1 or len(verdicts.get(b_hi, set())) > 1
    bases = sorted(verdicts)
    any_harmful = [r for r in bases if True in verdicts[r]]
    any_harmless = [r for r in bases if False in verdicts[r]]
    first_h = any_harmful[0] if any_harmful else b_hi
    last_s = any_harmless[-1] if any_harmless else b_lo
    only_s_below = [r for r in bases if verdicts[r] == {False} and r < first_h]
    only_h_above = [r for r in bases if verdicts[r] == {True} and r > last_s]
    low = only_s_below[-1] if only_s_below else first_h * math.exp(-q)
    high = only_h_above[0] if only_h_above else last_s * math.exp(q)
    non_monotone = flagged or last_s > first_h
    return LocalCheck((float(min(low, b_lo)), float(max(high, b_hi))), bool(non_monotone), bool(roundoff))


def local_check(
    run,
    seen_r: list[float],
    seen_h: list[bool],
    bracket: tuple[float, float],
    flagged: bool,
    *,
    rtol: float,
    n_dense: int,
    verify: tuple[int, float],
) -> LocalCheck:
    """Dense cells and round-off probes around ``bracket``, the verification scan outside
    them, then the interleaving zone closed.

    Parameters
    ----------
    run : callable
        ``run(rhos) -> harmful`` simulates and appends to ``seen_r`` / ``seen_h``.
    seen_r, seen_h : lists
        Every rho simulated for this limit so far and its verdict.
    bracket : (float, float)
        The refined bracket (last harmless, first harmful).
    flagged : bool
        Interleaving already seen by the bracket search.
    rtol, n_dense, verify
        The search's tolerance, dense cells per side, and ``(n_verify, verify_width)``.
    """
    b_lo, b_hi = bracket
    q = grid_step(rtol)
    run(dense_points(b_lo, b_hi, q, n_dense, seen_r) + probe_points(b_lo, b_hi))
    n_verify, w = verify
    if n_verify > 0:
        pts = np.linspace(b_lo * (1 - w), b_hi * (1 + w), n_verify)
        outside = (pts < b_lo * math.exp(-n_dense * q)) | (pts > b_hi * math.exp(n_dense * q))
        if np.any(outside):
            run(pts[outside])
    while todo := zone_points(seen_r, seen_h, b_lo, b_hi, q, n_dense):
        run(todo)
    return decide_band(seen_r, seen_h, b_lo, b_hi, q, flagged)


def reproducible_band(lo, hi, non_monotone, roundoff, rtol: float) -> tuple[np.ndarray, np.ndarray]:
    """The band ``[lo, hi]`` widened by what another machine may move it, in grid cells
    (``rtol |x|`` each): :data:`CELLS_FLAGGED` for an interleaving zone (``non_monotone``),
    :data:`CELLS_ROUNDOFF` for an end that flips under round-off, :data:`CELLS_PLAIN` else.

    A claim decided on this band is decided on any machine (the reproduction check's
    ``limit_band`` rule, ``config/reproduction.yaml``).
    """
    nm, ro = np.asarray(non_monotone, dtype=bool), np.asarray(roundoff, dtype=bool)
    k = np.where(nm, CELLS_FLAGGED, np.where(ro, CELLS_ROUNDOFF, CELLS_PLAIN)) * float(rtol)
    lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    return lo - k * np.abs(lo), hi + k * np.abs(hi)

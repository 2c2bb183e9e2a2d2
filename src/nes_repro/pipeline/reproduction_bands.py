"""Reproduction check, limit bands: a simulated limit is an interval.

A simulated mitigation limit is published with its band ``lo <= value <= hi`` (the bracket
of its search on a grid of ratio ``1 + rtol``, widened to every harmless/harmful interleaving
found): :func:`band_failures` states when two versions of it agree within one cell of that
grid; a limit flagged on either side (an interleaving zone, or an end whose verdict flips
under round-off) is judged by its zone instead (:func:`zone_failures`);
:func:`follows_lines` judges a column computed from the limit of its row, and
:func:`path_failure` a point of a search path found on one side only.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

__all__ = [
    "BAND_RULES",
    "ROUND_OFF",
    "Follows",
    "LimitBand",
    "band_failures",
    "zone_failures",
    "band_line",
    "band_lines",
    "band_of",
    "follows_lines",
    "path_failure",
    "same_values",
]

#: The tables carry 10 significant digits: ends that touch may differ by this, relatively.
ROUND_OFF = 1e-9


@dataclass(frozen=True)
class LimitBand:
    """A simulated limit and its band; one search-grid cell at ``x`` is ``cell * |x + offset|``.

    ``offset`` maps a column computed from the limit onto one whose relative change is the
    limit's: 100 for a relative error in percent, ``100 (prediction / limit - 1)``.
    """

    name: str
    cell: float
    offset: float
    reason: str
    #: For a flagged limit: how many cells an end of one zone may lie outside the other
    #: (``zone_cells`` for an interleaving zone, ``roundoff_cells`` for an ambiguous end).
    zone_cells: float = 1.0
    #: The column's own tolerance beside its limit's, relative to ``|x + offset|`` (a
    #: relative error also moves with its prediction): every end is widened by it.
    slack: float = 0.0
    roundoff_cells: float = 1.0

    def widened(self, lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The band ``[lo, hi]`` widened by one cell (and the slack) on each side."""
        return self.slack_widened(lo, hi, self.cell)

    def slack_widened(self, lo: np.ndarray, hi: np.ndarray, k: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
        """The band widened by ``k + slack`` times ``|x + offset|`` on each side."""
        k = k + self.slack
        with np.errstate(invalid="ignore"):  # an infinite end stays infinite (inf - inf: NaN)
            return lo - k * np.abs(lo + self.offset), hi + k * np.abs(hi + self.offset)

    def zone_widened(self, lo: np.ndarray, hi: np.ndarray, cells) -> tuple[np.ndarray, np.ndarray]:
        """The zone ``[lo, hi]`` widened by ``cells`` cells on each side."""
        return self.slack_widened(lo, hi, np.asarray(cells) * self.cell)

    def __str__(self) -> str:
        at = "|x|" if self.offset == 0 else f"|x + {self.offset:g}|"
        return f"one cell = {self.cell:g} {at} [{self.name}]"


@dataclass(frozen=True)
class Follows:
    """A column computed from the limit of its row by a map of log-slope at most 1.

    ``|fresh - committed| <= |committed + offset| |limit moved| / |limit| + atol + rtol
    |committed|``: ``x + offset`` changes relatively at most as much as the limit (offset 100
    for a margin in percent over a fixed point, ``100 (Theta / Theta_H - 1)``); ``rtol`` and
    ``atol`` cover the column's own round-off.
    """

    name: str
    offset: float
    rtol: float
    atol: float
    reason: str

    def __str__(self) -> str:
        at = "x" if self.offset == 0 else f"x + {self.offset:g}"
        return f"{at} moves relatively at most as its limit, + rtol={self.rtol:g} [{self.name}]"


def band_of(df: pd.DataFrame, band: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(value, lo, hi)``; a missing end is the value (the design map's limit is its low end,
    a limit answered by the theory has no bracket)."""
    v = df[band["value"]].to_numpy(float)
    lo = df[band["lo"]].to_numpy(float) if band.get("lo") else v.copy()
    hi = df[band["hi"]].to_numpy(float) if band.get("hi") else v.copy()
    return v, np.where(np.isnan(lo), v, lo), np.where(np.isnan(hi), v, hi)


def _le(x: np.ndarray | float, y: np.ndarray | float) -> np.ndarray:
    """``x <= y`` to the tables' 10 significant digits."""
    return x <= y + ROUND_OFF * np.maximum(np.abs(x), np.abs(y))


def _inside(x: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    return _le(lo, x) & _le(x, hi)


#: The conditions of :func:`band_failures`, as the difference line states a failed one.
BAND_RULES = {
    "a": "the fresh value is outside the committed band widened by one cell",
    "b": "the committed value is outside the fresh band widened by one cell",
    "c": "the bands do not overlap",
    "d": "an end of one band is outside the other band widened by one cell",
}


def band_failures(
    committed: tuple[np.ndarray, ...], fresh: tuple[np.ndarray, ...], tol: LimitBand
) -> dict[str, np.ndarray]:
    """Per condition of :data:`BAND_RULES`, the rows where it fails.

    With ``W(band)`` the band widened by one cell on each side: (a) the fresh value lies in
    ``W`` of the committed band, (b) the committed value in ``W`` of the fresh band, (c) the
    two bands overlap (touching counts) and (d) each end of either band lies in ``W`` of
    the other.  A row with the value NaN on both sides passes; NaN on one side fails (a).
    """
    (va, la, ha), (vb, lb, hb) = committed, fresh
    wa, wb = tol.widened(la, ha), tol.widened(lb, hb)
    (sla, sha), (slb, shb) = tol.slack_widened(la, ha), tol.slack_widened(lb, hb)
    with np.errstate(invalid="ignore"):
        ok = {
            "a": _inside(vb, *wa),
            "b": _inside(va, *wb),
            "c": _le(sla, shb) & _le(slb, sha),
            "d": _inside(lb, *wa) & _inside(hb, *wa) & _inside(la, *wb) & _inside(ha, *wb),
        }
    return {k: ~(v | _unchanged(committed, fresh)) for k, v in ok.items()}


def same_values(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Element-wise: equal (an infinity to the same infinity) or NaN on both sides."""
    return (x == y) | (np.isnan(x) & np.isnan(y))


def _unchanged(committed: tuple[np.ndarray, ...], fresh: tuple[np.ndarray, ...]) -> np.ndarray:
    """Rows whose value is NaN on both sides, or whose value and band are the same on both
    sides (an infinite limit included, where the band arithmetic gives NaN)."""
    (va, la, ha), (vb, lb, hb) = committed, fresh
    both_nan = np.isnan(va) & np.isnan(vb)
    return both_nan | (same_values(va, vb) & same_values(la, lb) & same_values(ha, hb))


#: The conditions of :func:`zone_failures` (a limit flagged on either side).
ZONE_RULES = {
    "e": "a value lies outside its own band",
    "z": "an end of one zone is outside the other zone widened by its zone tolerance",
}


def zone_failures(
    committed: tuple[np.ndarray, ...], fresh: tuple[np.ndarray, ...], tol: LimitBand, cells
) -> dict[str, np.ndarray]:
    """Per condition of :data:`ZONE_RULES`, the rows where it fails.

    Where the verdicts interleave, which transition a bisection ends on depends on its path
    and so on round-off; the zone ``[lo, hi]``, closed by clean cells on both sides
    (:mod:`nes_repro.simulate.local_check`), is what reproduces: (e) each value lies in its
    own band, (z) each end of either zone lies in the other zone widened by ``cells``
    cells per row (which implies that the zones overlap).
    """
    (va, la, ha), (vb, lb, hb) = committed, fresh
    wa, wb = tol.zone_widened(la, ha, cells), tol.zone_widened(lb, hb, cells)
    with np.errstate(invalid="ignore"):
        ok = {
            "e": _inside(va, la, ha) & _inside(vb, lb, hb),
            "z": _inside(lb, *wa) & _inside(hb, *wa) & _inside(la, *wb) & _inside(ha, *wb),
        }
    return {k: ~(v | _unchanged(committed, fresh)) for k, v in ok.items()}


def band_line(name: str, s: str, label: str, band: dict, committed: tuple, fresh: tuple, why: str) -> str:
    """One difference line of a limit with its band: file, series, point, both (value, band)."""
    (va, la, ha), (vb, lb, hb) = committed, fresh
    ends = f"[{band.get('lo') or band['value']}, {band.get('hi') or band['value']}]"
    return (
        f"{name}: series {s!r}, point {label}: {band['value']} in {ends} committed {va:.10g} "
        f"[{la:.10g}, {ha:.10g}], fresh {vb:.10g} [{lb:.10g}, {hb:.10g}]: {why}"
    )


def _raised(a: pd.DataFrame, b: pd.DataFrame, cols: list[str]) -> np.ndarray:
    out = np.zeros(len(a), dtype=bool)
    for df in (a, b):
        for col in (c for c in cols if c in df):
            out |= df[col].astype(str).str.lower().eq("true").to_numpy()
    return out


def zone_cells(a: pd.DataFrame, b: pd.DataFrame, band: dict, tol: LimitBand) -> np.ndarray:
    """Per row, the zone tolerance in cells (0 for a limit judged by the band rule):
    ``zone_cells`` where either side raises one of the band's ``flags`` (an interleaving
    zone), else ``roundoff_cells`` where either side raises one of ``roundoff_flags``."""
    zone = _raised(a, b, band.get("flags", []))
    ambiguous = _raised(a, b, band.get("roundoff_flags", []))
    return np.where(zone, tol.zone_cells, np.where(ambiguous, tol.roundoff_cells, 0.0))


def band_lines(
    name: str, s: str, labels: list[str], a: pd.DataFrame, b: pd.DataFrame, band: dict, tol: LimitBand
) -> list[str]:
    """One line per row (of rows matched one to one, named by ``labels``) failing the band
    rule, or the zone rule where either side is flagged."""
    A, B = band_of(a, band), band_of(b, band)
    cells = zone_cells(a, b, band, tol)
    plain, zone = band_failures(A, B, tol), zone_failures(A, B, tol, cells)
    out = []
    for i in range(len(labels)):
        rules, fails, what = (
            (ZONE_RULES, zone, f"zone of a flagged limit, {cells[i]:g} cells")
            if cells[i] > 0
            else (BAND_RULES, plain, "limit band")
        )
        why = "; ".join(f"({k}) {rules[k]}" for k, f in fails.items() if f[i])
        if why:
            row = (tuple(x[i] for x in A), tuple(x[i] for x in B))
            out.append(band_line(name, s, labels[i], band, *row, f"{why} ({what}, {tol})"))
    return out


def follows_lines(
    name: str, s: str, labels: list[str], a: pd.DataFrame, b: pd.DataFrame, col: str, limit: str, tol: Follows
) -> list[str]:
    """A column computed from the row's limit moves, relatively, at most as the limit did."""
    xa, xb = a[col].to_numpy(float), b[col].to_numpy(float)
    ra, rb = a[limit].to_numpy(float), b[limit].to_numpy(float)
    with np.errstate(invalid="ignore", divide="ignore"):
        moved = np.where(ra == rb, 0.0, np.abs(rb - ra) / np.abs(ra))
        allowed = np.abs(xa + tol.offset) * moved + tol.atol + tol.rtol * np.abs(xa)
        ok = (np.abs(xb - xa) <= allowed) | same_values(xa, xb)
        own = np.abs(xb - xa) / np.abs(xa + tol.offset)
    return [
        f"{name}: series {s!r}, point {labels[i]}: {col} committed {xa[i]:.10g}, fresh {xb[i]:.10g}, "
        f"moved by {own[i]:.3g} (relative) while its limit {limit} moved by {moved[i]:.3g} "
        f"(tolerance {tol})"
        for i in np.flatnonzero(~ok)
    ]


def path_failure(point: tuple, x: float, other: tuple, other_x: pd.Series, tol: LimitBand) -> str:
    """Why a point of one search contradicts the other search's points ('' if it does not).

    The limit over the search's abscissa has one maximum (the search maximises it): a point
    whose band, widened by one cell, lies wholly above every band of the other search means
    that search missed a better point; wholly below the lower of the other search's two
    neighbouring points, that the curve has a dip the other search did not see.
    """
    lo, hi = (float(w[0]) for w in tol.widened(point[1], point[2]))
    _, olo, ohi = other
    if not len(olo):
        return "the other search has no point at this placement"
    top = float(np.max(ohi))
    if not _le(lo, top):
        return f"above every point of the other search (its highest band top {top:.10g})"
    ox = other_x.to_numpy(float)
    left, right = np.flatnonzero(ox < x), np.flatnonzero(ox > x)
    if len(left) and len(right):
        floor = float(min(olo[left[-1]], olo[right[0]]))
        if not _le(floor, hi):
            return f"below both neighbouring points of the other search (the lower band bottom {floor:.10g})"
    return ""

"""Point-by-point judgement of a claim, with each measured number's uncertainty band.

A claim is a list of points (one simulated ``mu`` at one ``eps``, one Theta of Fig. 4,
one jump of Fig. 5, ...).  At each point a measured quantity ``q`` with its band
``[q_lo, q_hi]`` (from the limit search's bracket and non-monotone band, or from a
sampling resolution) is tested against the criterion ``above < q < below``:

* ``holds`` when the whole band satisfies the criterion;
* ``fails`` when the whole band violates it;
* ``undecided`` otherwise: the difference does not exceed the numerical uncertainty.

The verdict rule (``config/claims.yaml``, ``verdict_rule``) is the same for every claim:
``reproduced`` when the claim holds at every decided point, ``partly`` when it holds at a
strict majority of the decided points (the exceptions are listed), ``not_reproduced``
otherwise, and ``undecided`` when no point is decided.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any

from nes_repro.claims.report_md import by_printed_margin

__all__ = [
    "Point",
    "judge",
    "categorical",
    "distance_band",
    "verdict_of",
    "verdict_of_counts",
    "worst",
    "summary_line",
    "extremum_index",
    "VERDICTS",
]

VERDICTS = ("reproduced", "partly", "not_reproduced", "undecided")
STATUSES = ("holds", "fails", "undecided")


@dataclass(frozen=True)
class Point:
    """One judged point of a claim.

    Attributes
    ----------
    where : dict
        Coordinates of the point (``{"eps": 0.005, "mu": 0.05}``).
    status : {"holds", "fails", "undecided"}
    value, lo, hi : float
        Measured quantity and its uncertainty band (``nan`` for categorical points).
    criterion : str
        The test, e.g. ``"q < 0"`` or ``"0 < q <= 0.15"``.
    margin : float
        Signed distance from ``value`` to the nearest threshold, positive on the side
        where the claim holds (``nan`` for categorical points).
    detail : dict
        The numbers ``q`` is made of (limits, predictions, distances).
    scale : float
        The largest threshold magnitude of the criterion (``nan`` for categorical points): a
        value far below it is exact to far below what the criterion resolves.
    """

    where: dict
    status: str
    value: float = math.nan
    lo: float = math.nan
    hi: float = math.nan
    criterion: str = ""
    margin: float = math.nan
    detail: dict = field(default_factory=dict)
    scale: float = math.nan

    def to_dict(self) -> dict[str, Any]:
        return {
            "where": self.where,
            "status": self.status,
            "value": self.value,
            "band": [self.lo, self.hi],
            "criterion": self.criterion,
            "margin": self.margin,
            "detail": self.detail,
            "scale": self.scale,
        }


def _fmt(x: float) -> str:
    return f"{x:.4g}"


def judge(
    where: dict,
    value: float,
    lo: float | None = None,
    hi: float | None = None,
    *,
    above: float | None = None,
    below: float | None = None,
    name: str = "q",
    detail: dict | None = None,
) -> Point:
    """Judge ``above < q < below`` for ``q = value`` with band ``[lo, hi]``.

    A missing band means the value is exact to far below the thresholds' scale (the
    caller says why in the registry).  A non-finite value makes the point ``fails``
    (the quantity the claim speaks of does not exist there), recorded in ``detail``.
    """
    lo = value if lo is None else lo
    hi = value if hi is None else hi
    if above is None and below is None:
        raise ValueError("test needs a threshold")
    parts = [] if above is None else [f"{_fmt(above)} <"]
    parts.append(name)
    if below is not None:
        parts.append(f"< {_fmt(below)}")
    crit = " ".join(parts)
    scale = max(abs(x) for x in (above, below) if x is not None)
    detail = dict(detail or {})
    if not all(math.isfinite(x) for x in (value, lo, hi)):
        detail["note"] = "not finite"
        return Point(where, "fails", value, lo, hi, crit, math.nan, detail, scale)
    lo, hi = min(lo, hi, value), max(lo, hi, value)
    inside = (above is None or lo > above) and (below is None or hi < below)
    outside = (above is not None and hi <= above) or (below is not None and lo >= below)
    status = "holds" if inside else "fails" if outside else "undecided"
    margins = [] if above is None else [value - above]
    if below is not None:
        margins.append(below - value)
    return Point(where, status, value, lo, hi, crit, min(margins), detail, scale)


def categorical(where: dict, ok: bool, criterion: str, detail: dict | None = None) -> Point:
    """A point whose test has no numerical band (a regime label, an existence)."""
    return Point(where, "holds" if ok else "fails", criterion=criterion, detail=dict(detail or {}))


def distance_band(x: float, lo: float, hi: float) -> tuple[float, float, float]:
    """Distance from an exact ``x`` to a quantity known to lie in ``[lo, hi]``.

    Returns ``(nominal, smallest, largest)`` where the nominal distance uses the band's
    lower end (the last harmless rho, the limit the sweeps report).
    """
    lo, hi = min(lo, hi), max(lo, hi)
    dmin = 0.0 if lo <= x <= hi else min(abs(x - lo), abs(x - hi))
    dmax = max(abs(x - lo), abs(x - hi))
    return abs(x - lo), dmin, dmax


def verdict_of(points: list[Point]) -> str:
    """The uniform verdict rule (module docstring)."""
    return verdict_of_counts(
        sum(p.status == "holds" for p in points), sum(p.status == "fails" for p in points)
    )


def verdict_of_counts(n_holds: int, n_fails: int) -> str:
    """The verdict rule from the numbers of points that hold and that fail."""
    if n_holds + n_fails == 0:
        return "undecided"
    if n_fails == 0:
        return "reproduced"
    return "partly" if n_holds > n_fails else "not_reproduced"


def _val(v: Any) -> str:
    return f"{v:.4g}" if isinstance(v, float) else str(v)


def _where(w: dict) -> str:
    return ", ".join(f"{k} = {_val(v)}" for k, v in w.items())


def _runs(points: list[Point]) -> list[str]:
    """Consecutive points differing only in their last coordinate, written as one range."""
    out: list[str] = []
    i = 0
    while i < len(points):
        j = i
        keys = list(points[i].where)
        head = {k: points[i].where[k] for k in keys[:-1]}
        while (
            j + 1 < len(points)
            and list(points[j + 1].where) == keys
            and {k: points[j + 1].where[k] for k in keys[:-1]} == head
        ):
            j += 1
        if j - i >= 2:
            last = keys[-1]
            pre = _where(head) + ", " if head else ""
            a, b = points[i].where[last], points[j].where[last]
            out.append(f"{pre}{last} = {_val(a)} ... {_val(b)} ({j - i + 1} points)")
        else:
            out.extend(_where(p.where) for p in points[i : j + 1])
        i = j + 1
    return out


def summary_line(points: list[Point]) -> str:
    """``holds at 13 of 14 decided points; fails at eps = 0.005, mu = 0.05; 1 undecided``.

    Runs of consecutive failing (or undecided) points are written as ranges.
    """
    decided = [p for p in points if p.status != "undecided"]
    n_hold = sum(p.status == "holds" for p in decided)
    out = f"holds at {n_hold} of {len(decided)} decided points"
    for status in ("fails", "undecided"):
        sel = _runs_of(points, status)
        if sel:
            out += (
                f"; {status.replace('fails', 'fails at').replace('undecided', 'undecided at')} "
                + "; ".join(sel)
            )
    return out


def _runs_of(points: list[Point], status: str) -> list[str]:
    # split into maximal blocks of consecutive points with this status
    blocks, cur = [], []
    for p in points:
        if p.status == status:
            cur.append(p)
        elif cur:
            blocks.append(cur)
            cur = []
    if cur:
        blocks.append(cur)
    return [s for blk in blocks for s in _runs(blk)]


def worst(points: list[Point]) -> Point | None:
    """The decided point with the smallest margin (the closest call).

    Margins are compared as the report prints them
    (:func:`nes_repro.claims.report_md.margin_as_printed`); among equal ones the first
    point in the claim's order wins, so that round-off cannot change the point named.
    """
    cand = [p for p in points if p.status != "undecided" and math.isfinite(p.margin)]
    ranked = by_printed_margin([p.to_dict() | {"point": p} for p in cand])
    return ranked[0]["point"] if ranked else None


#: Significant digits at which :func:`extremum_index` compares: round-off (1e-16) and the
#: root solves (xtol 1e-12 to 1e-14) lie far below, any difference the claims speak of far above.
TIE_DIGITS = 9


def extremum_index(values: Iterable[float], *, largest: bool = False, digits: int = TIE_DIGITS) -> int:
    """Index of the smallest (``largest``: the largest) non-NaN value; ties to the first.

    Values are compared rounded to ``digits`` significant digits, so that two values equal
    but for round-off (a flat maximum, a point half-way between two grid points) tie, and
    the first in the grid's order wins on every machine; ``np.argmin`` would pick by the
    last bits.  Raises ``ValueError`` when every value is NaN.
    """
    keys = [
        (-r if largest else r, i)
        for i, v in enumerate(values)
        if not math.isnan(r := float(f"{float(v):.{digits}g}"))
    ]
    if not keys:
        raise ValueError("extremum of no value (all NaN)")
    return min(keys)[1]

"""Reproduction check, reports: a committed ``REPORT.md`` against its fresh rebuild.

Lines are compared one to one.  Each line is split into numbers and the text between them
(:data:`NUMBER`): the text, with the count and places of its numbers, is compared exactly,
so that every verdict word, status (holds / fails / undecided), mark ``(!)`` and
identifier must be the same.  Numbers are compared within :class:`ReportRule`:

* a number inside a match of one of ``counts`` (tallies of claims and points, tex line
  numbers) exactly;
* every other number within one unit of its last significant digit (the report prints
  ``digits`` of them) plus ``rtol`` relative, plus, in a row of a point table (and in the
  line naming that point as the closest decided one), twice the wider of the two printed
  bands of the row for the value, band, margin and inputs (``numbers``) of the point;
* a line containing one of ``exact_lines`` exactly;
* with ``status_moves``, the lines that follow the status of points (a point row, a verdict
  line after its verdict, a claim's tallies and exceptions, its closest decided point) only
  in what names the point and its test, and a point's status only between its decided
  values (holds / fails): a point may move between decided and undecided.

See :mod:`nes_repro.claims.report_md` for the format, and ``config/reproduction.yaml``
for the reasons.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, replace

from nes_repro.pipeline.reproduction_tables import capped

__all__ = ["NUMBER", "ReportRule", "compare_report", "compare_text"]

#: A number of the report: not part of a word (``eps0005``, ``E6``, a hash) or of a dotted
#: name, sign included where it is not a hyphen (``3-6``).
NUMBER = re.compile(r"(?<![\w.])[-+]?(?:\d+(?:\.\d+)?|\.\d+)(?:[eE][-+]?\d+)?(?!\w|\.\d)")
#: Headers of the tables of points (nes_repro.claims.report_md._points_md), with the cells
#: whose numbers move with the point's band (value, band, margin, numbers), and the band's.
POINT_TABLES = {
    "| point | value | band | criterion | margin | status | numbers |": ((1, 2, 4, 6), 2),
    "| point | test | status | detail |": ((), None),  # categorical points: no band
}
#: Per point table: the cells that name the point and its test, and the status cell.
_POINT_CELLS = {
    "| point | value | band | criterion | margin | status | numbers |": ((0, 3), 5),
    "| point | test | status | detail |": ((0, 1), 2),
}
_DECIDED = ("holds", "fails")
_CLOSEST = "- closest decided point: "
_PIPE = re.compile(r"(?<!\\)\|")
_CLAIM_ROW = re.compile(r"^\| \[`([^`]+)`\]")
#: The counts of a claim in a sentence's row: ``(holds / fails / undecided)``.
_PART_COUNTS = re.compile(r"\(\d+ / \d+ / \d+\)")
#: The line before a table of the points with the smallest margins (a claim with many).
_SELECTION = re.compile(r"^\d+ points; the \d+ with the smallest margin:$")


@dataclass(frozen=True)
class ReportRule:
    """How two versions of a report are compared (see the module docstring)."""

    digits: int
    rtol: float
    counts: tuple[re.Pattern[str], ...]
    exact_lines: tuple[str, ...]
    reason: str
    #: Points may move between decided and undecided (never between holds and fails).
    status_moves: bool = False

    def __str__(self) -> str:
        return f"one unit of the last of {self.digits} significant digits + rtol={self.rtol:g} [reports]"


@dataclass(frozen=True)
class _Line:
    """A report line with what its comparison needs to know."""

    text: str
    claim: str | None = None
    point: str | None = None
    banded: tuple[tuple[int, int], ...] = ()  # character spans whose numbers move with the band
    width: float = 0.0  # width of the point's printed band
    header: str | None = None  # the point table of a point row
    selected: bool = False  # a row of a table of the points with the smallest margins


def _cells(text: str) -> list[tuple[int, int]]:
    """Character spans of the cells of a markdown table row (``\\|`` does not split)."""
    bars = [m.start() for m in _PIPE.finditer(text)]
    return list(zip(bars[:-1], bars[1:]))


def _band_width(cell: str) -> float:
    """Width of a printed band ``[lo, hi]`` (0 for ``-``, a point without a value)."""
    nums = [float(m.group()) for m in NUMBER.finditer(cell)]
    return abs(nums[1] - nums[0]) if len(nums) == 2 else 0.0


def _point_row(text: str, claim: str | None, header: str) -> _Line:
    """A row of a table of points: its point (first cell), and its band's width and cells."""
    spans = _cells(text)
    banded, band = POINT_TABLES[header]
    if text.startswith("|---") or len(spans) != header.count("|") - 1:
        return _Line(text, claim)
    where = text[spans[0][0] + 1 : spans[0][1]].strip()
    if band is None:
        return _Line(text, claim, where, header=header)
    width = _band_width(text[spans[band][0] + 1 : spans[band][1]])
    return _Line(text, claim, where, tuple(spans[i] for i in banded), width, header)


def _cell_texts(text: str, which) -> tuple[str, ...]:
    spans = _cells(text)
    return tuple(text[spans[i][0] + 1 : spans[i][1]].strip() for i in which if i < len(spans))


def _status_detail(ln: _Line) -> tuple[tuple[str, ...], str | None] | None:
    """``(stable part, status)`` of a line whose rest follows the decided/undecided status
    of points (None for any other line): a point row (its point and test; its status), a
    verdict line (up to the verdict), a claim's row of the summary table (up to the expected
    verdict), a sentence's row (its verdict and its claims' verdicts), a closest-decided-point
    line and the measured numbers of a threshold claim (an atlas claim listing its undecided
    points: nothing)."""
    if ln.selected:  # which points have the smallest margins is itself a comparison
        return (), None
    if ln.header in _POINT_CELLS:
        stable, status = _POINT_CELLS[ln.header]
        return _cell_texts(ln.text, stable), _cell_texts(ln.text, (status,))[0]
    if ln.text.startswith("- verdict: "):
        return (ln.text.split("; ")[0],), None
    if ln.text.startswith(_CLOSEST):
        return (), None
    if _CLAIM_ROW.match(ln.text) and len(_cells(ln.text)) == 4:
        # a sentence's row: its verdict and its claims' verdicts, their counts aside
        cells = _cell_texts(ln.text, range(4))
        return (*cells[:3], _PART_COUNTS.sub("(#)", cells[3])), None
    if _CLAIM_ROW.match(ln.text):
        return _cell_texts(ln.text, range(4)), None
    if ln.text.startswith("- our numbers: ") and '"undecided_points"' in ln.text:
        return (), None  # a threshold claim's measured numbers are its points by status
    return None


def _parse(text: str) -> list[_Line]:
    """The lines of a report, point rows and closest-point lines with their band width."""
    out: list[_Line] = []
    claim, header, selected = None, None, False
    for ln in text.splitlines():
        if ln.startswith("## "):  # a claim's section, or the closing list of unchecked statements
            claim = ln.split("`")[1] if ln.startswith("## `") else None
        if _SELECTION.match(ln):
            selected = True
        header = ln if ln in POINT_TABLES else header if ln.startswith("|") else None
        selected = selected and (bool(header) or not ln.startswith(("|", "-", "#")))
        if header and ln != header:
            row = _point_row(ln, claim, header)
            out.append(replace(row, selected=selected) if row.header else row)
        elif m := _CLAIM_ROW.match(ln):
            out.append(_Line(ln, m.group(1)))
        else:
            out.append(_Line(ln, claim))
    widths = {(ln.claim, ln.point): ln.width for ln in out if ln.point is not None}
    return [_closest(ln, widths) if ln.text.startswith(_CLOSEST) else ln for ln in out]


def _closest(ln: _Line, widths: dict) -> _Line:
    """The closest-decided-point line: its numbers move with the band of its point's row
    (the widest band of its claim where that row is not printed)."""
    where, sep, _ = ln.text[len(_CLOSEST) :].partition(": ")
    if not sep:
        return ln
    w = widths.get((ln.claim, where))
    if w is None:
        w = max((v for (c, _p), v in widths.items() if c == ln.claim), default=0.0)
    start = len(_CLOSEST) + len(where) + 2
    return _Line(ln.text, ln.claim, where, ((start, len(ln.text)),), w)


def _unit(x: float, digits: int) -> float:
    """One unit of the last of ``digits`` significant digits of ``x``."""
    return 0.0 if x == 0 or not math.isfinite(x) else 10.0 ** (math.floor(math.log10(abs(x))) - digits + 1)


def _count_numbers(text: str, rule: ReportRule) -> set[int]:
    """Indices of the numbers of a line that lie in a count (compared exactly)."""
    spans = [m.span() for p in rule.counts for m in p.finditer(text)]
    return {k for k, m in enumerate(NUMBER.finditer(text)) if any(s <= m.start() < e for s, e in spans)}


def _where(name: str, n: int, ln: _Line) -> str:
    loc = f"{name}: line {n}"
    if ln.claim:
        loc += f", claim {ln.claim}"
    return loc + (f", point {ln.point}" if ln.point else "")


def _excerpt(a: str, b: str) -> tuple[str, str]:
    """Both lines from a little before their first difference (long lines are clipped)."""
    i = next((k for k, (x, y) in enumerate(zip(a, b)) if x != y), min(len(a), len(b)))
    s = max(0, i - 40)

    def clip(t: str) -> str:
        return ("..." if s else "") + t[s : s + 120] + ("..." if len(t) > s + 120 else "")

    return clip(a), clip(b)


def _text_line(name: str, n: int, ln: _Line, a: str, b: str, why: str) -> str:
    ea, eb = _excerpt(a, b)
    return f"{_where(name, n, ln)}: committed {ea!r}, fresh {eb!r} ({why})"


def _numbers_line(name: str, n: int, a: _Line, b: _Line, rule: ReportRule) -> str | None:
    """The numbers of two lines of equal text outside their tolerance, as one line (or None)."""
    exact = _count_numbers(a.text, rule) | _count_numbers(b.text, rule)
    bad = []
    for k, (ma, mb) in enumerate(zip(NUMBER.finditer(a.text), NUMBER.finditer(b.text))):
        x, y = float(ma.group()), float(mb.group())
        if k in exact:
            if ma.group() != mb.group():
                bad.append(f"count {ma.group()} -> {mb.group()} (compared exactly)")
            continue
        m = max(abs(x), abs(y))
        allow = 2 * max(a.width, b.width) if any(s <= ma.start() < e for s, e in a.banded) else 0.0
        tol = _unit(m, rule.digits) + rule.rtol * m + allow
        if not abs(x - y) <= tol * (1 + 1e-12):  # the printed digits, not their binary rounding
            band = f" incl. twice the point's band width {max(a.width, b.width):.3g}" if allow else ""
            bad.append(f"{ma.group()} -> {mb.group()} (tolerance {tol:.3g}{band})")
    if not bad:
        return None
    return f"{_where(name, n, a)}: numbers committed -> fresh: {'; '.join(bad)} ({rule})"


def _status_move(la: _Line, lb: _Line) -> str | None:
    """For two lines that follow point statuses: '' when they differ only by points moving
    between decided and undecided (and what follows from it), the reason when they differ
    otherwise; None for other lines and for a point row whose status did not move (compared
    as any line, its numbers within their band)."""
    da, db = _status_detail(la), _status_detail(lb)
    if da is None or db is None:
        return None
    if da[0] != db[0]:
        return "text differs: compared exactly"
    if da[1] in _DECIDED and db[1] in _DECIDED and da[1] != db[1]:
        return "a decided point changed its status"
    if la.header in _POINT_CELLS and not la.selected and da[1] == db[1]:
        return None  # a point row of the same status: its numbers within their tolerance
    return ""


def compare_report(name: str, committed: str, fresh: str, rule: ReportRule) -> list[str]:
    """One line per differing line of a report (the first few), naming line, claim and point."""
    a, b = _parse(committed), _parse(fresh)
    out = []
    for n in range(1, max(len(a), len(b)) + 1):
        la = a[n - 1] if n <= len(a) else _Line("<no line>")
        lb = b[n - 1] if n <= len(b) else _Line("<no line>")
        if la.text == lb.text:
            continue
        if any(s in la.text or s in lb.text for s in rule.exact_lines):
            out.append(_text_line(name, n, la, la.text, lb.text, "compared exactly"))
        elif rule.status_moves and (why := _status_move(la, lb)) is not None:
            if why:
                out.append(_text_line(name, n, la, la.text, lb.text, why))
        elif NUMBER.sub("#", la.text) != NUMBER.sub("#", lb.text):
            out.append(_text_line(name, n, la, la.text, lb.text, "text differs: compared exactly"))
        elif d := _numbers_line(name, n, la, lb, rule):
            out.append(d)
    return capped(name, out)


def compare_text(
    name: str, committed: str, fresh: str, sides: tuple[str, str] = ("committed", "fresh")
) -> list[str]:
    """Exactly, line by line: one line per differing line (the first few), naming both texts.

    ``sides`` names the two texts in the difference lines (``scripts/compare_results.py``
    compares two runs of one machine, whose reports are identical).
    """
    a, b = committed.splitlines(), fresh.splitlines()
    out = []
    for i in range(max(len(a), len(b))):
        la = a[i] if i < len(a) else "<no line>"
        lb = b[i] if i < len(b) else "<no line>"
        if la != lb:
            out.append(f"{name}: line {i + 1}: {sides[0]} {la!r}, {sides[1]} {lb!r} (text, compared exactly)")
    return capped(name, out)

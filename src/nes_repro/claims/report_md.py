"""``REPORT.md`` from the evaluated claims: tally first, then coverage, table and details.

Every number is printed to 3 significant digits, quantities at round-off level (below
:data:`TINY` in magnitude) as ``~0``, and a judged value under :data:`NEGLIGIBLE` of its
criterion's threshold as a bound (``< 1e-11``; its digits are solver noise): the report is
compared as text with a fresh run, so it prints only what is stable across machines
(``results/claims.json`` keeps full precision).
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from typing import Any

__all__ = ["report_markdown", "coverage_rows", "fmt", "as_printed", "margin_as_printed", "by_printed_margin"]

TINY = 1e-11
TABLE_MAX = 40  # longer point lists get the compact line and the closest points only
LABELS = {
    "reproduced": "reproduced",
    "partly": "partly",
    "not_reproduced": "not reproduced",
    "undecided": "undecided",
}


def fmt(x: Any) -> str:
    """A number as the report prints it (3 significant digits, round-off as ``< 1e-11``)."""
    if isinstance(x, bool) or x is None:
        return "-" if x is None else str(x)
    if isinstance(x, int):
        return str(x)
    if isinstance(x, float):
        if not math.isfinite(x):
            return "-" if math.isnan(x) else ("inf" if x > 0 else "-inf")
        if abs(x) < TINY:  # exact 0 or round-off: which of the two is machine-dependent
            return "~0"
        return f"{x:.3g}"
    if isinstance(x, list):
        return "[" + ", ".join(fmt(v) for v in x) + "]"
    if isinstance(x, dict):
        return "{" + ", ".join(f"{k}: {fmt(v)}" for k, v in x.items()) + "}"
    return str(x)


def _where(w: dict) -> str:
    return ", ".join(f"{k} = {fmt(v)}" for k, v in w.items())


def as_printed(x: float) -> float:
    """``x`` rounded as :func:`fmt` prints it: 3 significant digits, round-off as 0.

    Two numbers that print alike compare equal here, so a choice made on them (the closest
    point) falls to a tie-break that is the same on every machine.
    """
    x = float(x)
    if not math.isfinite(x):
        return x
    return 0.0 if abs(x) < TINY else float(f"{x:.3g}")


def _detail(p: dict) -> str:
    return ", ".join(f"{k} {fmt(v)}" for k, v in p["detail"].items())


def _cell(text: str) -> str:
    """A table cell: a literal | (absolute values in criteria) must not split the column."""
    return text.replace("|", "\\|")


NEGLIGIBLE = 0.01  # a value under 1 % of its criterion's threshold is printed as a bound


def _small(x: Any, scale: Any) -> str | None:
    """``< bound`` for a value far below its threshold's scale: its digits are round-off or
    solver noise, which differ across machines; ``None`` otherwise."""
    if isinstance(x, float) and isinstance(scale, float) and math.isfinite(scale) and scale > 0:
        if math.isfinite(x) and abs(x) < NEGLIGIBLE * scale:
            return f"< {NEGLIGIBLE * scale:.0e}"
    return None


def _num(x: Any, scale: Any) -> str:
    return _small(x, scale) or fmt(x)


def _margin(p: dict) -> str:
    # with the value negligible the margin is the threshold itself, to the value's noise
    if _small(p["value"], p.get("scale")) is not None:
        return f"~{fmt(p['scale'])}"
    return fmt(p["margin"])


def margin_as_printed(p: Mapping[str, Any]) -> float:
    """A point's margin as :func:`_margin` prints it, as a number (see :func:`as_printed`).

    For a negligible value that is the threshold's scale, with the margin's sign (a
    negligible value failing ``0.5 < q`` has margin ~-0.5, not ~0.5).
    """
    if _small(p["value"], p.get("scale")) is not None:
        return math.copysign(as_printed(p["scale"]), float(p["margin"]))
    return as_printed(p["margin"])


def by_printed_margin(pts: Sequence[Mapping[str, Any]]) -> list[Mapping[str, Any]]:
    """Points with a margin, smallest printed margin first; equal ones in the claim's order.

    Margins are compared as printed, not at full precision: two margins that differ by
    round-off only (the same quantity at several eps, say) would otherwise be ordered by
    the machine's last bits, and another machine would name another point.
    """
    ranked = [(margin_as_printed(p), i, p) for i, p in enumerate(pts) if p["margin"] is not None]
    return [p for _, _, p in sorted(ranked, key=lambda t: (math.inf if math.isnan(t[0]) else t[0], t[1]))]


def _point_row(p: dict) -> str:
    lo, hi = p["band"]
    sc = p.get("scale")
    band = "-" if p["value"] is None else f"[{_num(lo, sc)}, {_num(hi, sc)}]"
    cells = [
        _where(p["where"]),
        _num(p["value"], sc),
        band,
        p["criterion"],
        _margin(p),
        p["status"],
        _detail(p),
    ]
    return "| " + " | ".join(_cell(c) for c in cells) + " |"


def _points_md(pts: list[dict]) -> list[str]:
    if pts and any(p["value"] is not None for p in pts):
        show = pts
        lines = []
        if len(pts) > TABLE_MAX:
            show = by_printed_margin(pts)[:8]
            lines = ["", f"{len(pts)} points; the 8 with the smallest margin:"]
        lines += [
            "",
            "| point | value | band | criterion | margin | status | numbers |",
            "|---|---|---|---|---|---|---|",
        ]
        return lines + [_point_row(p) for p in show]
    if pts:
        return ["", "| point | test | status | detail |", "|---|---|---|---|"] + [
            f"| {_cell(_where(p['where']))} | {_cell(p['criterion'])} | {p['status']} | {_cell(_detail(p))} |"
            for p in pts
        ]
    return []


def _claim_md(r: dict) -> list[str]:
    lines = [
        f'<a id="{r["id"]}"></a>',
        "",
        f"## `{r['id']}` ({r['source']})",
        "",
        f"> {r['statement']}",
        "",
        f"- measured by: {r['measure']}",
        f"- criterion: {r['criterion']} ({r['why']})",
        f"- uncertainty band: {r['band']}",
        f"- evidence: {', '.join(f'`{e}`' for e in r['evidence'])}",
    ]
    if r["verdict"] == "not_evaluated":
        lines.append(
            f"- **not evaluated here**: {r['reason']} "
            f"(expected in the shipped configuration: {r['expected_verdict']})"
        )
    else:
        lines.append(f"- verdict: **{r['verdict']}** (expected: {r['expected_verdict']}); {r['summary']}")
    c = r.get("closest")
    if c and c["value"] is not None and _small(c["value"], c.get("scale")) is not None:
        # which of several negligible values is largest is noise: name none of them
        lines.append(f"- closest decided point: every value under 1 % of its threshold ({c['criterion']})")
    elif c and c["value"] is not None:
        lines.append(
            f"- closest decided point: {_where(c['where'])}: {_num(c['value'], c.get('scale'))} against "
            f"{c['criterion']}, margin {_margin(c)} ({c['status']})"
        )
    if r["note"]:
        lines.append(f"- note: {r['note']}")
    if r["figure"]:
        lines.append(f"- figure: [{r['figure']}]({r['figure']})")
    return lines + _points_md(r["points"]) + [""]


def coverage_rows(results: dict[str, Any]) -> list[dict[str, Any]]:
    """Per top-level section: checkable statements = statements with a claim + not checkable.

    A statement is judged by one claim, or by several where the sentence names several eps or
    makes several assertions (the further claims carry ``part_of``).
    """
    rows = []
    claims, unchecked = results["claims"], results["unchecked"]
    for sec in sorted({str(c["section"])[0] for c in claims} | {str(u["section"])[0] for u in unchecked}):
        mine = [c for c in claims if str(c["section"])[0] == sec]
        n_stat = sum(1 for c in mine if not c.get("part_of"))
        n_un = sum(1 for u in unchecked if str(u["section"])[0] == sec)
        rows.append(
            {
                "section": sec,
                "checkable": n_stat + n_un,
                "with_claim": n_stat,
                "claims": len(mine),
                "evaluated": sum(c["verdict"] != "not_evaluated" for c in mine),
                "not_checkable": n_un,
            }
        )
    return rows


def _coverage_md(results: dict[str, Any]) -> list[str]:
    rows = coverage_rows(results)
    tot = {
        k: sum(r[k] for r in rows)
        for k in ("checkable", "with_claim", "claims", "evaluated", "not_checkable")
    }
    lines = [
        "| section | checkable statements | judged by a claim | not checkable | claims | evaluated here |",
        "|---|---|---|---|---|---|",
    ]
    for r in rows + [{"section": "all", **tot}]:
        lines.append(
            f"| {r['section']} | {r['checkable']} | {r['with_claim']} | {r['not_checkable']} "
            f"| {r['claims']} | {r['evaluated']} |"
        )
    return lines


def _config_md(cfg: dict[str, Any]) -> list[str]:
    files = ", ".join(f"`{f}`" for f in cfg["files"]) or "-"
    # named by meaning (profile, files, the keys that differ from the shipped profile), not by a
    # hash: a key that changes no number leaves the report as it is
    head = f"Configuration: **`{cfg['profile']}`** (files merged: {files})"
    if not cfg["changed"]:
        return [head + ", as shipped."]
    lines = [
        head + f"; {len(cfg['changed'])} key(s) differ from the shipped `{cfg['profile']}` configuration:",
        "",
    ]
    for k, v in cfg["changed"].items():
        lines.append(f"- `{k}`: {json.dumps(v['run'])} (shipped: {json.dumps(v['shipped'])})")
    return lines


def _tally_md(claims: list[dict], profile: str) -> list[str]:
    ev = [r for r in claims if r["verdict"] != "not_evaluated"]
    n = {v: sum(r["verdict"] == v for r in ev) for v in LABELS}
    n_not = len(claims) - len(ev)
    tally = ", ".join(f"{n[v]} {LABELS[v]}" for v in LABELS)
    lines = [f"**{len(ev)} claims evaluated: {tally}.**" + (f" {n_not} not evaluated here." if n_not else "")]
    for v in ("partly", "not_reproduced", "undecided"):
        ids = [r["id"] for r in ev if r["verdict"] == v]
        if ids:
            lines += ["", f"- {LABELS[v]}: " + ", ".join(f"[`{i}`](#{i})" for i in ids)]
    if n_not:
        lines += [
            "",
            "- not evaluated here: " + ", ".join(f"[`{r['id']}`](#{r['id']})" for r in claims if r not in ev),
        ]
    n_ok = sum(r["verdict"] == r["expected_verdict"] for r in ev)
    lines += [
        "",
        f"Regression check: {n_ok} of the {len(ev)} evaluated verdicts equal the registry's expectation "
        f"for the shipped `{profile}` configuration (`nes-repro check-claims results/claims.json`).",
    ]
    return lines


def _table_md(claims: list[dict]) -> list[str]:
    lines = [
        "| claim | source | verdict | expected | holds / fails / undecided | exceptions |",
        "|---|---|---|---|---|---|",
    ]
    for r in claims:
        if r["verdict"] == "not_evaluated":
            why = _cell(r["reason"] if len(r["reason"]) <= 90 else r["reason"][:87] + "...")
            lines.append(
                f"| [`{r['id']}`](#{r['id']}) | {r['section']}, l. {r['tex_line']} | not evaluated here "
                f"| {r['expected_verdict']} | - | {why} |"
            )
            continue
        mark = "" if r["verdict"] == r["expected_verdict"] else " (!)"
        k = r["counts"]
        exc = r["summary"].split("; ", 1)[1] if "; " in r["summary"] else ""
        exc = _cell(exc if len(exc) <= 90 else exc[:87] + "...")
        lines.append(
            f"| [`{r['id']}`](#{r['id']}) | {r['section']}, l. {r['tex_line']} | **{r['verdict']}**{mark} "
            f"| {r['expected_verdict']} | {k['holds']} / {k['fails']} / {k['undecided']} | {exc} |"
        )
    return lines


def report_markdown(results: dict[str, Any]) -> str:
    """The text of ``REPORT.md``."""
    claims = results["claims"]
    lines = ["# Reproduction report: Bergeot (2021), JSV 503:116109", ""]
    lines += _tally_md(claims, results["profile"]) + [""] + _config_md(results["config"]) + [""]
    lines += [
        "Every checkable statement of Sections 3-6 of the paper and of its figure captions is a claim of",
        "`config/claims.yaml`, measured by `src/nes_repro/claims/` point by point (each simulated mu,",
        "each eps, each jump ...) with each measured number's uncertainty band, or is listed at the end",
        "as not checkable with the reason. Criteria and the verdict rule were fixed before measuring.",
        "Errata found on the way: [docs/errata.md](docs/errata.md). Numbers are printed to 3 significant",
        "digits, round-off as ~0 and a value under 1 % of its threshold as a bound (`< 1e-09`): what is",
        "stable across machines (full precision in `results/claims.json`).",
        "",
        "**Coverage** (sections of the paper; a statement is judged by one claim or by several):",
        "",
    ]
    lines += _coverage_md(results) + [""]
    lines += [f"**Verdict rule** (the same for every claim): {results['verdict_rule']}", ""]
    lines += _table_md(claims) + [""]
    for r in claims:
        lines += _claim_md(r)
    lines += ["## Statements that cannot be checked", "", "| source | statement | why not |", "|---|---|---|"]
    for u in results["unchecked"]:
        lines.append(
            f"| Section {u['section']}, l. {u['tex_line']} | {_cell(u['statement'])} | {_cell(u['reason'])} |"
        )
    return "\n".join(lines) + "\n"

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
#: nes_repro.claims.sentences.DEPENDS (not imported: sentences -> pointwise -> this module)
DEPENDS = "depends_on_reading"
#: A sentence's verdicts: a claim's, and "depends on the reading" before "undecided".
SENTENCE_LABELS = {k: v for k, v in LABELS.items() if k != "undecided"} | {
    DEPENDS: "depend on the reading",
    "undecided": LABELS["undecided"],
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
    if r.get("kind", "paper") != "paper":
        lines.append("- the project's own question, beside the paper's sentence (an extension)")
    if r.get("part_of"):
        lines.append(f"- part of the sentence judged by [`{r['part_of']}`](#{r['part_of']})")
    if r.get("reading_of"):
        lines.append(f"- the other reading of what [`{r['reading_of']}`](#{r['reading_of']}) judges")
    if r["verdict"] == "not_evaluated":
        lines.append(
            f"- **not evaluated here**: {r['reason']} "
            f"(expected in the shipped configuration: {r['expected_verdict']})"
        )
    else:
        fixed = (
            f", with the formulas as corrected in docs/errata.md ({r['errata']})" if r.get("errata") else ""
        )
        lines.append(
            f"- verdict: **{r['verdict']}**{fixed} (expected: {r['expected_verdict']}); {r['summary']}"
        )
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

    A statement is judged by one claim, or by several where the sentence names several eps,
    makes several assertions or allows two readings (the further claims carry ``part_of``).
    The project's extensions (``kind: extension``) are not statements of the paper and are
    left out.
    """
    rows = []
    claims = [c for c in results["claims"] if c.get("kind", "paper") == "paper"]
    unchecked = results["unchecked"]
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


def _ids(ids: Sequence[str]) -> str:
    return ", ".join(f"[`{i}`](#{i})" for i in ids)


def _sentence_tally(sents: list[dict], n_claims: int) -> list[str]:
    done = [x for x in sents if x["verdict"] != "not_evaluated"]
    n = {v: sum(x["verdict"] == v for x in done) for v in SENTENCE_LABELS}
    tally = ", ".join(f"{n[v]} {SENTENCE_LABELS[v]}" for v in SENTENCE_LABELS)
    n_not = len(sents) - len(done)
    lines = [
        f"**The paper: {len(done)} sentences judged (by {n_claims} claims): {tally}.**"
        + (f" {n_not} not evaluated here." if n_not else "")
    ]
    for v in ("partly", "not_reproduced", "undecided"):
        ids = [x["id"] for x in done if x["verdict"] == v]
        if ids:
            lines += ["", f"- {SENTENCE_LABELS[v]}: " + _ids(ids)]
    dep = [x for x in done if x["verdict"] == DEPENDS]
    if dep:
        lines += ["", f"- {SENTENCE_LABELS[DEPENDS]}: " + "; ".join(_readings(x) for x in dep)]
    return lines


def _readings(x: Mapping[str, Any]) -> str:
    """``id: partly as `a` reads it, not reproduced as `b` does``."""
    one, other = next((a, b) for a, b in zip(x["parts"], x["alternative"]) if a != b)
    first, second = (LABELS[v] for v in x["readings"])
    link = "[`{0}`](#{0})".format
    return f"{link(x['id'])}: {first} as {link(one)} reads it, {second} as {link(other)} does"


def _extension_tally(ext: list[dict]) -> list[str]:
    if not ext:
        return []
    done = [r for r in ext if r["verdict"] != "not_evaluated"]
    n = {v: sum(r["verdict"] == v for r in done) for v in LABELS}
    tally = ", ".join(f"{n[v]} {LABELS[v]}" for v in LABELS if n[v])
    off = [r["id"] for r in done if r["verdict"] != "reproduced"]
    return [
        "",
        f"**The project's extensions** (its own questions beside the paper's sentences, not counted "
        f"above): {len(done)} claims, {tally or 'none evaluated'}" + (f" ({_ids(off)})." if off else "."),
    ]


def _tally_md(results: dict[str, Any]) -> list[str]:
    claims, profile = results["claims"], results["profile"]
    paper = [r for r in claims if r.get("kind", "paper") == "paper" and r["verdict"] != "not_evaluated"]
    lines = _sentence_tally(results["sentences"], len(paper))
    lines += _extension_tally([r for r in claims if r.get("kind", "paper") != "paper"])
    fixed = [r for r in claims if r.get("errata")]
    if fixed:
        lines += [
            "",
            "Verdicts that rest on a formula as corrected in [docs/errata.md](docs/errata.md): "
            + ", ".join(f"[`{r['id']}`](#{r['id']}) ({r['errata']})" for r in fixed)
            + ". Every claim on the wing uses the NES coupling of eq:matex (E1).",
        ]
    ev = [r for r in claims if r["verdict"] != "not_evaluated"]
    if len(ev) < len(claims):
        lines += ["", "- claims not evaluated here: " + _ids([r["id"] for r in claims if r not in ev])]
    n_ok = sum(r["verdict"] == r["expected_verdict"] for r in ev)
    lines += [
        "",
        f"Regression check: {n_ok} of the {len(ev)} evaluated claim verdicts equal the registry's "
        f"expectation for the shipped `{profile}` configuration "
        "(`nes-repro check-claims results/claims.json`).",
    ]
    return lines


def _sentence_table_md(sents: list[dict], by_id: Mapping[str, dict]) -> list[str]:
    def part(i: str) -> str:
        r = by_id[i]
        if r["verdict"] == "not_evaluated":
            return f"`{i}` not evaluated"
        k = r["counts"]
        return f"`{i}` {LABELS[r['verdict']]} ({k['holds']} / {k['fails']} / {k['undecided']})"

    lines = [
        "| sentence | source | verdict | its claims (holds / fails / undecided) |",
        "|---|---|---|---|",
    ]
    for x in sents:
        cells = "; ".join(part(i) for i in x["parts"])
        if x["alternative"]:
            other = [i for i in x["alternative"] if i not in x["parts"]]
            cells += "; other reading: " + "; ".join(part(i) for i in other)
        verdict = f"**{SENTENCE_LABELS.get(x['verdict'], x['verdict'])}**"
        if len(x["readings"]) > 1 and x["verdict"] != DEPENDS:
            verdict += " (either reading)"
        lines.append(
            f"| [`{x['id']}`](#{x['id']}) | {x['section']}, l. {x['tex_line']} | {verdict} | {cells} |"
        )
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
    lines += _tally_md(results) + [""] + _config_md(results["config"]) + [""]
    lines += [
        "Every checkable statement of Sections 3-6 of the paper and of its figure captions is a claim of",
        "`config/claims.yaml`, measured by `src/nes_repro/claims/` point by point (each simulated mu,",
        "each eps, each jump ...) with each measured number's uncertainty band, or is listed at the end",
        "as not checkable with the reason. Criteria and the verdict rule were fixed before measuring.",
        "A sentence judged by several claims (several eps, several assertions, two readings) has one",
        "verdict, the rule over all their points; the project's own questions beside the paper's",
        "sentences (extensions) are tallied apart.",
        "Errata found on the way: [docs/errata.md](docs/errata.md). Numbers are printed to 3 significant",
        "digits, round-off as ~0 and a value under 1 % of its threshold as a bound (`< 1e-09`): what is",
        "stable across machines (full precision in `results/claims.json`).",
        "",
        "**Coverage** (sections of the paper; a statement is judged by one claim or by several):",
        "",
    ]
    lines += _coverage_md(results) + [""]
    lines += [f"**Verdict rule** (the same for every claim): {results['verdict_rule']}", ""]
    lines += ["**The paper's sentences**, each with the claims that judge it:", ""]
    lines += _sentence_table_md(results["sentences"], {r["id"]: r for r in claims}) + [""]
    lines += ["**Every claim**, the paper's first:", ""]
    lines += _table_md([r for r in claims if r.get("kind", "paper") == "paper"]) + [""]
    ext = [r for r in claims if r.get("kind", "paper") != "paper"]
    if ext:
        lines += ["**The project's extensions** (not sentences of the paper):", ""]
        lines += _table_md(ext) + [""]
    for r in claims:
        lines += _claim_md(r)
    lines += ["## Statements that cannot be checked", "", "| source | statement | why not |", "|---|---|---|"]
    for u in results["unchecked"]:
        lines.append(
            f"| Section {u['section']}, l. {u['tex_line']} | {_cell(u['statement'])} | {_cell(u['reason'])} |"
        )
    return "\n".join(lines) + "\n"

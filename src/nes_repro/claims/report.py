"""Evaluate the registry, write ``results/claims.json`` and ``REPORT.md``, and check verdicts."""

from __future__ import annotations

import json
import math
import re
from pathlib import Path
from typing import Any

from nes_repro._atomic import atomic_write_text
from nes_repro.claims.measures import MEASURES_THEORY
from nes_repro.claims.measures_fig6 import MEASURES_FIG6
from nes_repro.claims.measures_figs import MEASURES_FIGS
from nes_repro.claims.pointwise import summary_line, verdict_of, worst
from nes_repro.claims.registry import INPUT_FILES, ClaimInputs, read_claim_records
from nes_repro.model.errors import ParameterError
from nes_repro.pipeline.io import to_jsonable

__all__ = [
    "MEASURES",
    "load_registry",
    "evaluate_claims",
    "write_report",
    "check_verdicts",
]

MEASURES = MEASURES_THEORY | MEASURES_FIG6 | MEASURES_FIGS
PROFILES = ("full", "quick")
_REQUIRED = (
    "id",
    "section",
    "labels",
    "tex_line",
    "statement",
    "measure",
    "evidence",
    "criterion",
    "band",
    "why",
    "verdict_rule",
    "expected_verdict",
)
_UNCHECKED = ("section", "tex_line", "statement", "reason")
_SECTION = re.compile(r"^[345](\.[1-5])?$")
FIGURE_OF = {
    "fig2": "figures/fig02_normal_form.pdf",
    "fig4": "figures/fig04_full_system_regimes.pdf",
    "fig5": "figures/fig05_slow_flow_scaling_law.pdf",
    "fig6": "figures/fig06_mitigation_limits.pdf",
    "fig7": "figures/fig07_theta_vs_rho.pdf",
    "fig8": "figures/fig08_optimal_damping.pdf",
}
TABLE_MAX = 40  # longer point lists get the compact line and the closest points only


def load_registry(path: str | Path) -> dict[str, Any]:
    """Read and validate the claims registry: ``{"verdict_rule", "claims", "unchecked"}``."""
    doc = read_claim_records(path, _REQUIRED, MEASURES, "nes_repro.claims")
    rule = doc.get("verdict_rule")
    if not isinstance(rule, str):
        raise ParameterError(f"{path}: the top-level 'verdict_rule' text is missing")
    for c in doc["claims"]:
        if c["verdict_rule"] != rule:
            raise ParameterError(f"claim {c['id']}: verdict_rule differs from the registry's rule")
        if not _SECTION.match(str(c["section"])):
            raise ParameterError(f"claim {c['id']}: section {c['section']!r} is not one of 3.x, 4.x, 5.x")
        bad = [e for e in c["evidence"] if e not in INPUT_FILES]
        if bad:
            raise ParameterError(f"claim {c['id']}: unknown evidence {bad}")
    for u in doc.get("unchecked", []):
        missing = [k for k in _UNCHECKED if k not in u]
        if missing:
            raise ParameterError(
                f"{path}: unchecked statement {u.get('statement', '')[:40]!r} lacks {missing}"
            )
    return {"verdict_rule": rule, "claims": doc["claims"], "unchecked": doc.get("unchecked", [])}


def _source(c: dict) -> str:
    return f"Section {c['section']}, {c['labels']}, tex line {c['tex_line']}"


def evaluate_claims(registry: dict[str, Any], inputs: ClaimInputs, profile: str = "full") -> dict[str, Any]:
    """Measure every claim and apply the verdict rule (the same for all claims).

    A measuring error (missing intermediate, unexpected data) gives the verdict
    ``not_reproduced`` with the error recorded.
    """
    if profile not in PROFILES:
        raise ParameterError(f"profile {profile!r} not in {PROFILES}")
    out = []
    for c in registry["claims"]:
        try:
            points, extra = MEASURES[c["id"]](inputs)
            verdict = verdict_of(points)
        except (KeyError, ValueError, ParameterError) as err:
            points, extra, verdict = [], {"error": f"{type(err).__name__}: {err}"}, "not_reproduced"
        expected = (
            c.get(f"expected_verdict_{profile}", c["expected_verdict"])
            if profile != "full"
            else c["expected_verdict"]
        )
        w = worst(points)
        counts = {s: sum(p.status == s for p in points) for s in ("holds", "fails", "undecided")}
        out.append(
            {
                "id": c["id"],
                "source": _source(c),
                "section": str(c["section"]),
                "labels": c["labels"],
                "tex_line": c["tex_line"],
                "statement": c["statement"],
                "measure": c["measure"],
                "evidence": [INPUT_FILES[e].replace("{system}_eps{eps}", "*") for e in c["evidence"]],
                "criterion": c["criterion"],
                "band": c["band"],
                "why": c["why"],
                "note": c.get("note", ""),
                "figure": FIGURE_OF.get(c["id"].split("_", 1)[0]),
                "verdict": verdict,
                "expected_verdict": expected,
                "counts": counts,
                "summary": summary_line(points) if points else extra.get("error", "no points"),
                "closest": to_jsonable(w.to_dict()) if w else None,
                "points": to_jsonable([p.to_dict() for p in points]),
                "measured": to_jsonable(extra),
            }
        )
    return {
        "profile": profile,
        "verdict_rule": registry["verdict_rule"],
        "claims": out,
        "unchecked": registry["unchecked"],
    }


def _g(x: Any) -> str:
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "-"
    return f"{x:.4g}" if isinstance(x, float) else str(x)


def _where(w: dict) -> str:
    return ", ".join(f"{k} = {_g(v)}" for k, v in w.items())


def _detail(p: dict) -> str:
    def f(v: Any) -> str:
        return "[" + ", ".join(_g(x) for x in v) + "]" if isinstance(v, list) else _g(v)

    return ", ".join(f"{k} {f(v)}" for k, v in p["detail"].items())


def _point_row(p: dict) -> str:
    lo, hi = p["band"]
    band = "-" if p["value"] is None else f"[{_g(lo)}, {_g(hi)}]"
    cells = [
        _where(p["where"]),
        _g(p["value"]),
        band,
        p["criterion"],
        _g(p["margin"]),
        p["status"],
        _detail(p),
    ]
    return "| " + " | ".join(cells) + " |"


def _claim_md(r: dict) -> list[str]:
    lines = [
        f"## `{r['id']}` ({r['source']})",
        "",
        f"> {r['statement']}",
        "",
        f"- measured by: {r['measure']}",
        f"- criterion: {r['criterion']} ({r['why']})",
        f"- uncertainty band: {r['band']}",
        f"- evidence: {', '.join(f'`{e}`' for e in r['evidence'])}",
        f"- verdict: **{r['verdict']}** (expected: {r['expected_verdict']}); {r['summary']}",
    ]
    c = r["closest"]
    if c and c["value"] is not None:
        lines.append(
            f"- closest decided point: {_where(c['where'])}: {_g(c['value'])} against {c['criterion']}, "
            f"margin {_g(c['margin'])} ({c['status']})"
        )
    if r["note"]:
        lines.append(f"- note: {r['note']}")
    if r["figure"]:
        lines.append(f"- figure: [{r['figure']}]({r['figure']})")
    pts = r["points"]
    if pts and any(p["value"] is not None for p in pts):
        show = (
            pts
            if len(pts) <= TABLE_MAX
            else sorted((p for p in pts if p["margin"] is not None), key=lambda p: p["margin"])[:8]
        )
        if len(pts) > TABLE_MAX:
            lines += ["", f"{len(pts)} points; the 8 with the smallest margin:"]
        lines += [
            "",
            "| point | value | band | criterion | margin | status | numbers |",
            "|---|---|---|---|---|---|---|",
        ]
        lines += [_point_row(p) for p in show]
    elif pts:
        lines += ["", "| point | test | status | detail |", "|---|---|---|---|"]
        lines += [
            f"| {_where(p['where'])} | {p['criterion']} | {p['status']} | `{json.dumps(p['detail'])}` |"
            for p in pts
        ]
    return lines + [""]


def write_report(results: dict[str, Any], json_path: str | Path, md_path: str | Path) -> None:
    """Write ``claims.json`` and the human report ``REPORT.md`` (atomically)."""
    atomic_write_text(Path(json_path), json.dumps(results, indent=1) + "\n")
    claims = results["claims"]
    n_ok = sum(r["verdict"] == r["expected_verdict"] for r in claims)
    n_dec = sum(r["verdict"] != "undecided" for r in claims)
    lines = [
        "# Reproduction report: Bergeot (2021), JSV 503:116109",
        "",
        f"Generated by the pipeline (`{results['profile']}` configuration). Every checkable statement of",
        "Sections 3-5 of the paper is a claim of `config/claims.yaml`, measured by `src/nes_repro/claims/`",
        "point by point (each simulated mu, each eps, each jump ...) with each measured number's",
        "uncertainty band. Criteria and the verdict rule were fixed before measuring. Errata found on",
        "the way: [docs/errata.md](docs/errata.md).",
        "",
        f"**Verdict rule** (the same for every claim): {results['verdict_rule']}",
        "",
        f"**{n_dec} of {len(claims)} claims decided; {n_ok} of {len(claims)} verdicts match the "
        "registry's expectation.**",
        "",
        "| claim | source | verdict | expected | holds / fails / undecided | exceptions |",
        "|---|---|---|---|---|---|",
    ]
    for r in claims:
        mark = "" if r["verdict"] == r["expected_verdict"] else " (!)"
        k = r["counts"]
        exc = r["summary"].split("; ", 1)[1] if "; " in r["summary"] else ""
        exc = exc if len(exc) <= 90 else exc[:87] + "..."
        lines.append(
            f"| `{r['id']}` | {r['section']}, l. {r['tex_line']} | **{r['verdict']}**{mark} "
            f"| {r['expected_verdict']} | {k['holds']} / {k['fails']} / {k['undecided']} | {exc} |"
        )
    lines.append("")
    for r in claims:
        lines += _claim_md(r)
    lines += ["## Statements that cannot be checked", "", "| source | statement | why not |", "|---|---|---|"]
    for u in results["unchecked"]:
        lines.append(f"| Section {u['section']}, l. {u['tex_line']} | {u['statement']} | {u['reason']} |")
    atomic_write_text(Path(md_path), "\n".join(lines) + "\n")


def check_verdicts(json_path: str | Path) -> tuple[int, list[str]]:
    """``(number of claims, mismatches)``: claims whose verdict differs from the expected one."""
    doc = json.loads(Path(json_path).read_text())
    if not isinstance(doc, dict) or "claims" not in doc:
        raise ParameterError(f"{json_path}: not a claims file (no 'claims' list)")
    bad = [
        f"{r['id']}: verdict {r['verdict']!r}, expected {r['expected_verdict']!r} ({r['summary']})"
        for r in doc["claims"]
        if r["verdict"] != r["expected_verdict"]
    ]
    return len(doc["claims"]), bad

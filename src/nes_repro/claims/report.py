"""Evaluate the registry and write ``results/claims.json`` and ``REPORT.md``.

The gate of ``nes-repro check-claims`` that reads them back is :mod:`nes_repro.claims.check`.
"""

from __future__ import annotations

import json
import re
from dataclasses import asdict
from pathlib import Path
from typing import Any

from nes_repro._atomic import atomic_write_text
from nes_repro._json import to_jsonable
from nes_repro.claims.measures import MEASURES_THEORY
from nes_repro.claims.measures_data import MEASURES_DATA
from nes_repro.claims.measures_fig6 import MEASURES_FIG6
from nes_repro.claims.measures_figs import MEASURES_FIGS
from nes_repro.claims.measures_paper import MEASURES_PAPER
from nes_repro.claims.measures_series import MEASURES_SERIES
from nes_repro.claims.measures_slow import MEASURES_SLOW
from nes_repro.claims.pointwise import summary_line, verdict_of, worst
from nes_repro.claims.registry import INPUT_FILES, ClaimInputs, MeasureError, NotEvaluated, read_claim_records
from nes_repro.claims.report_md import report_markdown
from nes_repro.claims.sentences import sentences
from nes_repro.model.errors import ParameterError

__all__ = [
    "MEASURES",
    "NOT_EVALUATED",
    "PROFILES",
    "load_registry",
    "evaluate_claims",
    "write_report",
    "expected_for",
]

MEASURES = (
    MEASURES_THEORY
    | MEASURES_FIG6
    | MEASURES_FIGS
    | MEASURES_PAPER
    | MEASURES_SERIES
    | MEASURES_DATA
    | MEASURES_SLOW
)
PROFILES = ("full", "quick")
NOT_EVALUATED = "not_evaluated"
_REQUIRED = (
    "id",
    "section",
    "labels",
    "tex_line",
    "phrase",
    "statement",
    "measure",
    "evidence",
    "criterion",
    "band",
    "why",
    "verdict_rule",
    "expected_verdict",
)
_UNCHECKED = ("section", "tex_line", "phrase", "statement", "reason")
KINDS = ("paper", "extension")
_ERRATA = re.compile(r"^E\d+(, E\d+)*$")
_SECTION = re.compile(r"^[3456](\.[1-5])?$")
FIGURE_OF = {
    "fig2": "figures/fig02_normal_form.pdf",
    "fig4": "figures/fig04_full_system_regimes.pdf",
    "fig5": "figures/fig05_slow_flow_scaling_law.pdf",
    "fig6": "figures/fig06_mitigation_limits.pdf",
    "fig7": "figures/fig07_theta_vs_rho.pdf",
    "fig8": "figures/fig08_optimal_damping.pdf",
}


def load_registry(path: str | Path) -> dict[str, Any]:
    """Read and validate the claims registry: ``{"verdict_rule", "claims", "unchecked"}``."""
    doc = read_claim_records(path, _REQUIRED, MEASURES, "nes_repro.claims")
    rule = doc.get("verdict_rule")
    if not isinstance(rule, str):
        raise ParameterError(f"{path}: the top-level 'verdict_rule' text is missing")
    by_id = {c["id"]: c for c in doc["claims"]}
    ids = set(by_id)
    for c in doc["claims"]:
        if c["verdict_rule"] != rule:
            raise ParameterError(f"claim {c['id']}: verdict_rule differs from the registry's rule")
        if not _SECTION.match(str(c["section"])):
            raise ParameterError(f"claim {c['id']}: section {c['section']!r} is not one of 3.x, 4.x, 5.x, 6")
        bad = [e for e in c["evidence"] if e not in INPUT_FILES]
        if bad:
            raise ParameterError(f"claim {c['id']}: unknown evidence {bad}")
        if "part_of" in c and (c["part_of"] not in ids or c["part_of"] == c["id"]):
            raise ParameterError(f"claim {c['id']}: part_of {c['part_of']!r} is not another claim")
        _check_kinds(c, by_id)
    for u in doc.get("unchecked", []):
        missing = [k for k in _UNCHECKED if k not in u]
        if missing:
            raise ParameterError(
                f"{path}: unchecked statement {u.get('statement', '')[:40]!r} lacks {missing}"
            )
    return {"verdict_rule": rule, "claims": doc["claims"], "unchecked": doc.get("unchecked", [])}


def _check_kinds(c: dict, by_id: dict[str, dict]) -> None:
    """``kind``, ``reading_of`` and ``errata`` of one claim (module registry rules)."""
    kind = c.get("kind", "paper")
    if kind not in KINDS:
        raise ParameterError(f"claim {c['id']}: kind {kind!r} is not one of {', '.join(KINDS)}")
    parent = by_id.get(c.get("part_of", ""))
    if parent is not None and parent.get("kind", "paper") != kind:
        raise ParameterError(f"claim {c['id']}: part_of {parent['id']!r}, a claim of another kind")
    if not str(c["phrase"]).strip():
        raise ParameterError(f"claim {c['id']}: empty phrase (words of the cited line)")
    if "errata" in c and not _ERRATA.match(str(c["errata"])):
        raise ParameterError(f"claim {c['id']}: errata {c['errata']!r} is not a list like 'E3, E4'")
    other = by_id.get(c.get("reading_of", ""))
    if "reading_of" in c:
        root = c.get("part_of", c["id"])
        if (
            other is None
            or other is c
            or other.get("reading_of")
            or other.get("part_of", other["id"]) != root
        ):
            raise ParameterError(
                f"claim {c['id']}: reading_of {c['reading_of']!r} is not another claim of its sentence"
            )


def _source(c: dict) -> str:
    return f"Section {c['section']}, {c['labels']}, tex line {c['tex_line']}"


def _judged(c: dict, inputs: ClaimInputs) -> tuple[list, dict, str]:
    """``(points, extra, verdict)``; :class:`NotEvaluated` passes through, any other error
    becomes a :class:`MeasureError` naming the claim."""
    try:
        points, extra = MEASURES[c["id"]](inputs)
    except NotEvaluated:
        raise
    except Exception as err:  # noqa: BLE001 - any failure of a measure fails the step, named
        raise MeasureError(f"claim {c['id']}: {type(err).__name__}: {err}") from err
    if not points:
        raise NotEvaluated("no point of this claim in this configuration's data")
    return points, extra, verdict_of(points)


def expected_for(c: dict, profile: str) -> str:
    """The registry's expected verdict of claim ``c`` for a profile: ``expected_verdict``
    (the full configuration's), or ``expected_verdict_<profile>`` where one is recorded."""
    if profile == "full":
        return c["expected_verdict"]
    return c.get(f"expected_verdict_{profile}", c["expected_verdict"])


def _record(c: dict, profile: str) -> dict[str, Any]:
    return {
        "id": c["id"],
        "source": _source(c),
        "section": str(c["section"]),
        "labels": c["labels"],
        "tex_line": c["tex_line"],
        "part_of": c.get("part_of"),
        "kind": c.get("kind", "paper"),
        "reading_of": c.get("reading_of"),
        "errata": c.get("errata"),
        "statement": c["statement"],
        "measure": c["measure"],
        "evidence": [INPUT_FILES[e].replace("{system}_eps{eps}", "*") for e in c["evidence"]],
        "criterion": c["criterion"],
        "band": c["band"],
        "why": c["why"],
        "note": c.get("note", ""),
        "figure": FIGURE_OF.get(c["id"].split("_", 1)[0]),
        "expected_verdict": expected_for(c, profile),
    }


def evaluate_claims(
    registry: dict[str, Any],
    inputs: ClaimInputs,
    profile: str = "full",
    config: dict[str, Any] | None = None,
) -> dict[str, Any]:
    """Measure every claim and apply the verdict rule (the same for all claims).

    A claim whose data the configuration does not hold (:class:`NotEvaluated`) is recorded
    as ``not_evaluated`` with the reason, without a verdict.  A measure that raises anything
    else makes the whole step fail: :class:`MeasureError` lists every such claim.
    ``config`` is the description of the configuration that ran
    (:func:`nes_repro.claims.run_config.describe_config`); its ``profile`` selects the
    expected verdicts.
    """
    if config is not None:
        profile = config["profile"]
    if profile not in PROFILES:
        raise ParameterError(f"profile {profile!r} not in {PROFILES}")
    out, errors = [], []
    for c in registry["claims"]:
        rec = _record(c, profile)
        try:
            points, extra, verdict = _judged(c, inputs)
        except NotEvaluated as why:
            out.append(rec | {"verdict": NOT_EVALUATED, "reason": str(why), "points": [], "counts": {}})
            continue
        except MeasureError as err:
            errors.append(str(err))
            continue
        w = worst(points)
        rec |= {
            "verdict": verdict,
            "counts": {s: sum(p.status == s for p in points) for s in ("holds", "fails", "undecided")},
            "summary": summary_line(points),
            "closest": to_jsonable(w.to_dict()) if w else None,
            "points": to_jsonable([p.to_dict() for p in points]),
            "measured": to_jsonable(extra),
        }
        out.append(rec)
    if errors:
        raise MeasureError(f"{len(errors)} claim measure(s) failed:\n" + "\n".join(errors))
    return {
        "profile": profile,
        "config": config or {"profile": profile, "files": [], "hash": "", "changed": {}},
        "verdict_rule": registry["verdict_rule"],
        "claims": out,
        "sentences": [asdict(x) for x in sentences(out)],
        "unchecked": registry["unchecked"],
    }


def write_report(results: dict[str, Any], json_path: str | Path, md_path: str | Path) -> None:
    """Write ``claims.json`` and the human report ``REPORT.md`` (atomically)."""
    atomic_write_text(Path(json_path), json.dumps(results, indent=1) + "\n")
    atomic_write_text(Path(md_path), report_markdown(results))

import re
from pathlib import Path

import pytest

from nes_repro.claims import report
from nes_repro.claims.paper import find_paper
from nes_repro.model.errors import ParameterError

ROOT = Path(__file__).resolve().parents[1]
TEX, TEX_MISSING = find_paper(ROOT)


@pytest.fixture(scope="module")
def reg():
    return report.load_registry(ROOT / "config/claims.yaml")


def test_registry_is_complete_and_valid(reg):
    ids = [c["id"] for c in reg["claims"]]
    assert set(ids) == set(report.MEASURES)
    assert len(ids) >= 22
    # one verdict rule, written next to every claim
    assert all(c["verdict_rule"] == reg["verdict_rule"] for c in reg["claims"])
    assert "every decided point" in reg["verdict_rule"] and "strict majority" in reg["verdict_rule"]
    # per-eps judgement: the sentence naming eps = 0.005 and 0.02 is two claims
    assert {"fig6_closer_to_full_eps0005", "fig6_closer_to_full_eps002"} <= set(ids)
    assert reg["unchecked"], "statements that cannot be checked are listed with a reason"


def test_changed_verdicts_say_why(reg):
    # every expectation other than 'reproduced' carries its evidence in a note, and the
    # verdicts changed by the pointwise criterion say so
    for c in reg["claims"]:
        if c["expected_verdict"] != "reproduced":
            assert c.get("note"), c["id"]
    for cid in (
        "fig6_zeroth_order_inaccurate",
        "fig6_asymptotic_deteriorates",
        "fig6_closer_to_full_eps0005",
    ):
        note = next(c["note"] for c in reg["claims"] if c["id"] == cid)
        assert "pointwise criterion" in note or "per mu" in note.lower(), cid


def _sections(lines: list[str]) -> list[tuple[int, str]]:
    """(first line, number) of every numbered section and subsection of the LaTeX."""
    out, sec, sub = [], 0, 0
    for i, line in enumerate(lines, start=1):
        if line.startswith("\\section{"):
            sec, sub = sec + 1, 0
            out.append((i, str(sec)))
        elif line.startswith("\\subsection{"):
            sub += 1
            out.append((i, f"{sec}.{sub}"))
    return out


def _section_of(line_no: int, sections: list[tuple[int, str]]) -> str:
    return [num for start, num in sections if start <= line_no][-1]


@pytest.mark.skipif(TEX is None, reason=TEX_MISSING)
def test_sources_point_at_the_sentence(reg):
    lines = TEX.read_text().splitlines()
    sections = _sections(lines)
    # the paper as numbered: 3 zeroth order, 4 scaling law, 5 the wing
    assert [n for _, n in sections if "." not in n] == ["1", "2", "3", "4", "5", "6"]
    assert _section_of(962, sections) == "5.1"  # the wing's Hopf point
    labels = set(re.findall(r"\\label\{([^}]+)\}", TEX.read_text()))
    for c in reg["claims"]:
        assert _section_of(c["tex_line"], sections) == c["section"], c["id"]
        for lab in (x.strip() for x in c["labels"].split(",")):
            assert lab in labels, (c["id"], lab)
    for u in reg["unchecked"]:
        assert _section_of(u["tex_line"], sections) == u["section"], u["statement"]


_STRUCTURE = re.compile(r"^\s*(\\(begin|end|label)\{|\\\[|\\\]|%|$)")


def _has_text(line: str) -> bool:
    """A word of three letters or more outside inline math and LaTeX commands."""
    bare = re.sub(r"\\[A-Za-z]+", " ", re.sub(r"\$[^$]*\$", " ", line))
    return re.search(r"[A-Za-z]{3,}", bare) is not None


@pytest.mark.skipif(TEX is None, reason=TEX_MISSING)
def test_every_cited_line_is_prose(reg):
    # a claim or a "not checkable" entry cites the line of its sentence: a line of text, not
    # an \end{subequations}, a commented line or a display equation near it
    lines = TEX.read_text().splitlines()
    for e in [*reg["claims"], *reg["unchecked"]]:
        line = lines[e["tex_line"] - 1]
        assert not _STRUCTURE.match(line) and _has_text(line), (e.get("id", e["statement"]), line)


def _normal(text: str) -> str:
    return re.sub(r"\s+", " ", text).strip()


@pytest.mark.skipif(TEX is None, reason=TEX_MISSING)
def test_every_cited_line_holds_the_phrase(reg):
    # the line cited is the one that holds the sentence: its key phrase is on it, verbatim
    lines = TEX.read_text().splitlines()
    for e in [*reg["claims"], *reg["unchecked"]]:
        assert _normal(e["phrase"]) in _normal(lines[e["tex_line"] - 1]), (
            e.get("id", e["statement"]),
            e["phrase"],
        )


def test_sentences_hold_one_kind_and_readings_pair_up(reg, tmp_path):
    by_id = {c["id"]: c for c in reg["claims"]}
    for c in reg["claims"]:
        if c.get("part_of"):
            assert by_id[c["part_of"]].get("kind", "paper") == c.get("kind", "paper"), c["id"]
        if c.get("reading_of"):
            other = by_id[c["reading_of"]]
            assert other.get("part_of", other["id"]) == c.get("part_of", c["id"]), c["id"]
    # the errata a verdict rests on are entries of docs/errata.md
    errata = (Path(__file__).resolve().parents[1] / "docs" / "errata.md").read_text()
    for c in reg["claims"]:
        for e in filter(None, str(c.get("errata", "")).split(", ")):
            assert f"## {e}." in errata, (c["id"], e)
    # a part may not be of another kind than its sentence
    two = _GOOD + _GOOD.replace("hopf_point", "hopf_transversal").replace(
        "    why: x", "    part_of: hopf_point\n    kind: extension\n    why: x"
    )
    with pytest.raises(ParameterError, match="another kind"):
        report.load_registry(_write(tmp_path, two))


def _write(tmp_path, body: str) -> Path:
    p = tmp_path / "c.yaml"
    p.write_text("verdict_rule: &rule the rule\nclaims:\n" + body)
    return p


_GOOD = (
    "  - id: hopf_point\n    section: '5.1'\n    labels: eq:airfoilpar\n    tex_line: 962\n    phrase: Hopf\n"
    "    statement: x\n    measure: x\n    evidence: [model]\n    criterion: x\n    band: x\n"
    "    why: x\n    verdict_rule: *rule\n    expected_verdict: reproduced\n"
)


def test_registry_rejects_bad_entries(tmp_path):
    assert report.load_registry(_write(tmp_path, _GOOD))["claims"][0]["id"] == "hopf_point"
    cases = {
        "measuring function": _GOOD.replace("hopf_point", "nope"),
        "lacks": "  - id: hopf_point\n",
        "verdict_rule differs": _GOOD.replace("*rule", "another rule"),
        "not one of": _GOOD.replace("'5.1'", "'7.1'"),
        "part_of": _GOOD.replace("    why: x", "    part_of: hopf_point\n    why: x"),
        "unknown evidence": _GOOD.replace("[model]", "[nothing]"),
        "not in": _GOOD.replace("expected_verdict: reproduced", "expected_verdict: maybe"),
        "'phrase'": _GOOD.replace("    phrase: Hopf\n", ""),
        "kind": _GOOD.replace("    why: x", "    kind: aside\n    why: x"),
        "errata": _GOOD.replace("    why: x", "    errata: E-three\n    why: x"),
        "reading_of": _GOOD.replace("    why: x", "    reading_of: hopf_point\n    why: x"),
    }
    for msg, body in cases.items():
        with pytest.raises(ParameterError, match=msg):
            report.load_registry(_write(tmp_path, body))
    p = tmp_path / "n.yaml"
    p.write_text("claims: []\n")
    with pytest.raises(ParameterError, match="verdict_rule"):
        report.load_registry(p)


def test_coverage_adds_up_and_names_the_statements_checked_nowhere_before(reg):
    from nes_repro.claims.report_md import coverage_rows

    res = {"claims": [c | {"verdict": "reproduced"} for c in reg["claims"]], "unchecked": reg["unchecked"]}
    rows = coverage_rows(res)
    assert [r["section"] for r in rows] == ["3", "4", "5", "6"]
    for r in rows:
        assert r["checkable"] == r["with_claim"] + r["not_checkable"]
    paper = [c for c in reg["claims"] if c.get("kind", "paper") == "paper"]
    assert sum(r["claims"] for r in rows) == len(paper) >= 68
    assert {c["id"] for c in reg["claims"]} - {c["id"] for c in paper} >= {
        "landing_exponent",
        "fig7_monotone",
    }
    lines = {c["tex_line"] for c in reg["claims"]}
    # the normal form's rescaling and branches, s^e_2's derivative, Fig. 4 against the theory
    # and at xi_h = 5, the SMR bound, the series, Fig. 8's premise, the conclusion
    assert {712, 716, 849, 977, 981, 1005, 1007, 1023, 1040} <= lines
    parents = {c["part_of"] for c in reg["claims"] if c.get("part_of")}
    assert parents <= {c["id"] for c in reg["claims"] if not c.get("part_of")}


def test_no_claim_is_true_by_definition(reg):
    ids = {c["id"] for c in reg["claims"]}
    assert not {"fig7_hopf_origin", "fig7_eps_order"} & ids
    reasons = " ".join(u["reason"] for u in reg["unchecked"])
    assert "true by definition" in reasons and "fig7_monotone" in reasons

"""The reproduction check compares REPORT.md word for word and number by number: verdicts,
statuses, marks and counts exactly, other numbers within the printed digits and their band."""

import re
import subprocess
from dataclasses import asdict
from pathlib import Path

import pytest

from nes_repro.claims.sentences import sentences
from nes_repro.pipeline import reproduction
from nes_repro.pipeline.reproduction_reports import NUMBER

ROOT = Path(__file__).resolve().parents[1]
CONFIG = reproduction.load_config(ROOT / "config/reproduction.yaml", ROOT / "config/config.yaml")
RULE = CONFIG["reports"]["rule"]


@pytest.fixture(scope="module")
def report() -> str:
    text = subprocess.run(
        ["git", "-C", str(ROOT), "show", "HEAD:REPORT.md"], capture_output=True, text=True
    ).stdout
    return text or pytest.skip("no REPORT.md committed in this checkout")


def _edit(text: str, old: str, new: str) -> tuple[str, int]:
    """``text`` with the one line containing ``old`` edited, and that line's number."""
    lines = text.splitlines(keepends=True)
    (n,) = [i for i, ln in enumerate(lines) if old in ln]
    lines[n] = lines[n].replace(old, new)
    return "".join(lines), n + 1


def _compare(committed: str, fresh: str) -> list[str]:
    return reproduction.compare_report("REPORT.md", committed, fresh, RULE)


def test_the_committed_report_reproduces_itself(report):
    assert _compare(report, report) == []


def test_a_changed_verdict_word_of_the_committed_report_fails_naming_the_claim(report):
    row = next(ln for ln in report.splitlines() if ln.startswith("| [`") and " | **partly** | " in ln)
    claim = row.split("`")[1]
    fresh, n = _edit(report, row, row.replace("| **partly** |", "| **reproduced** |"))
    (line,) = _compare(report, fresh)
    assert line.startswith(f"REPORT.md: line {n}, claim {claim}: committed '")
    assert (
        "**partly**" in line
        and "**reproduced**" in line
        and line.endswith("(text differs: compared exactly)")
    )


def test_a_sentence_row_follows_its_claims_counts_but_not_their_verdicts(report):
    # a point moving between decided and undecided changes a claim's counts in its sentence's
    # row (allowed, as in the claims table); a claim's or the sentence's verdict may not move
    row = next(
        ln
        for ln in report.splitlines()
        if ln.startswith("| [`") and re.search(r"partly \(\d+ / \d+ / \d+\)", ln)
    )
    h, f, u = map(int, re.search(r"partly \((\d+) / (\d+) / (\d+)\)", row).groups())
    moved, _ = _edit(
        report, row, row.replace(f"partly ({h} / {f} / {u})", f"partly ({h} / {f} / {u + 1})", 1)
    )
    assert _compare(report, moved) == []
    verdict, _ = _edit(
        report, row, row.replace(f"partly ({h} / {f} / {u})", f"reproduced ({h} / {f} / {u})", 1)
    )
    (line,) = _compare(report, verdict)
    assert "text differs: compared exactly" in line


LIMITS = [0.72 * (1 + 2 * mu) for mu in (0.05, 0.1, 0.2, 0.3)]
ROW = "| mu = 0.3 | 0.045 | [0.0439, 0.046] | 0 < error growth | 0.045 | holds | err2 0.08 |"


def test_verdicts_statuses_and_marks_are_words_compared_exactly():
    committed = _synthetic(LIMITS)
    row = "| [`growth`](#growth) | 6, l. 1040 | **reproduced** | reproduced | 4 / 0 / 0 |"
    fresh, n = _edit(committed, row, row.replace("**reproduced**", "**partly** (!)"))
    (line,) = _compare(committed, fresh)
    assert line.startswith(
        f"REPORT.md: line {n}, claim growth: committed '| [`growth`](#growth) | 6, l. 1040"
    )
    fresh, n = _edit(committed, "- verdict: **reproduced**", "- verdict: **not_reproduced**")
    assert _compare(committed, fresh)[0].startswith(f"REPORT.md: line {n}, claim growth: committed '")
    # a decided point may not change its status; it may become undecided (another machine
    # moves a band near its threshold), and its claim's tallies with it
    fresh, n = _edit(committed, ROW, ROW.replace("| holds |", "| fails |"))
    (line,) = _compare(committed, fresh)
    assert line.startswith(f"REPORT.md: line {n}, claim growth, point mu = 0.3: committed '")
    assert line.endswith("(a decided point changed its status)")
    fresh, n = _edit(committed, ROW, ROW.replace("| holds |", "| undecided |"))
    assert _compare(committed, fresh) == []
    fresh, n = _edit(committed, ROW, ROW.replace("| mu = 0.3 |", "| mu = 0.4 |"))
    assert _compare(committed, fresh)[0].endswith("(text differs: compared exactly)")


def test_counts_of_claims_are_exact_tallies_of_points_follow_their_statuses():
    committed = _synthetic(LIMITS)
    fresh, n = _edit(committed, "| 4 / 0 / 0 |", "| 3 / 0 / 1 |")
    assert _compare(committed, fresh) == []
    fresh, _ = _edit(committed, "holds at 4 of 4 decided points", "holds at 3 of 3 decided points")
    assert _compare(committed, fresh) == []
    fresh, n = _edit(committed, "(by 1 claims): 1 reproduced", "(by 1 claims): 2 reproduced")
    assert _compare(committed, fresh)[0].startswith(
        f"REPORT.md: line {n}: numbers committed -> fresh: count 1 -> 2"
    )


def test_numbers_agree_to_their_printed_digits_and_their_band():
    # an analytic value (a band of zero width): the last printed digit may differ, 5 % may not
    committed = _synthetic(LIMITS, cell=0.0)
    row = "| mu = 0.3 | 0.045 | [0.045, 0.045] |"
    fresh, _ = _edit(committed, row, row.replace("| 0.045 | [", "| 0.0451 | ["))
    assert _compare(committed, fresh) == []
    fresh, n = _edit(committed, row, row.replace("| 0.045 | [", "| 0.0473 | ["))
    (line,) = _compare(committed, fresh)
    assert line.startswith(f"REPORT.md: line {n}, claim growth, point mu = 0.3: numbers committed -> fresh: ")
    assert "0.045 -> 0.0473 (tolerance 0.000195)" in line
    # a value computed from simulated limits moves with its band (here 0.0021 wide), not beyond
    committed = _synthetic(LIMITS)
    fresh, _ = _edit(committed, ROW, ROW.replace("| 0.045 | [", "| 0.0485 | ["))
    assert _compare(committed, fresh) == []
    fresh, _ = _edit(committed, ROW, ROW.replace("| 0.045 | [", "| 0.05 | ["))
    assert (
        "0.045 -> 0.05 (tolerance 0.0044 incl. twice the point's band width 0.0021)"
        in _compare(committed, fresh)[0]
    )


def test_the_configuration_line_is_exact_and_missing_lines_are_named():
    committed = _synthetic(LIMITS)
    fresh, n = _edit(committed, "(files merged: `config/config.yaml`)", "(files merged: `config/other.yaml`)")
    (line,) = _compare(committed, fresh)
    assert line.startswith(f"REPORT.md: line {n}: committed '") and line.endswith("compared exactly)")
    lines = committed.splitlines(keepends=True)
    (line,) = _compare(committed, "".join(lines[:-1]))
    assert line.startswith(f"REPORT.md: line {len(lines)}: committed ") and "'<no line>'" in line


def test_numbers_are_not_read_inside_words_or_names():
    text = "claim fig6_closer_to_full_eps0005 (E6, hash `12ab34`), t_eps0.001 -0.433, Sections 3-6: 0.5."
    assert [m.group() for m in NUMBER.finditer(text)] == ["-0.433", "3", "6", "0.5"]


def _synthetic(limits: list[float], cell: float = 1e-3) -> str:
    """A report of one claim, written by the report writer: the growth of the relative error
    of a prediction from one eps to the next, at each mu, judged with the limits' bands."""
    from nes_repro.claims.pointwise import judge, summary_line, verdict_of, worst
    from nes_repro.claims.report_md import report_markdown

    pts = []
    for k, mu in enumerate([0.05, 0.1, 0.2, 0.3]):
        lim1, lim2 = 0.74 * (1 + 2 * mu), limits[k]
        pred1, pred2 = lim1 * (1.02 + 0.005 * k), 0.72 * (1 + 2 * mu) * (1.05 + 0.01 * k)
        e1, e2 = pred1 / lim1 - 1, pred2 / lim2 - 1
        lo = pred2 / (lim2 * (1 + cell)) - 1 - e1
        hi = e2 - (pred1 / (lim1 * (1 + cell)) - 1)
        pts.append(judge({"mu": mu}, e2 - e1, lo, hi, above=0.0, name="error growth", detail={"err2": e2}))
    claim = {
        "id": "growth",
        "source": "Section 6, tex line 1040",
        "section": "6",
        "tex_line": 1040,
        "part_of": None,
        "statement": "the error grows",
        "measure": "m",
        "criterion": "c",
        "why": "w",
        "band": "b",
        "evidence": [],
        "note": "",
        "figure": None,
        "expected_verdict": "reproduced",
        "verdict": verdict_of(pts),
        "counts": {s: sum(p.status == s for p in pts) for s in ("holds", "fails", "undecided")},
        "summary": summary_line(pts),
        "closest": worst(pts).to_dict(),
        "points": [p.to_dict() for p in pts],
    }
    config = {"profile": "full", "files": ["config/config.yaml"], "hash": "0", "changed": {}}
    sents = [asdict(x) for x in sentences([claim])]
    results = {"profile": "full", "config": config, "verdict_rule": "r", "claims": [claim], "unchecked": []}
    results["sentences"] = sents
    return report_markdown(results)


def test_a_limit_one_search_cell_away_reproduces_in_the_report():
    limits = LIMITS
    committed = _synthetic(limits)
    assert ROW in committed  # the row the moves below change
    # the runs disagree at one grid point: the last limit and its bracket one cell higher
    one_cell = _synthetic([*limits[:3], limits[3] * 1.001])
    assert "| mu = 0.3 | 0.0439 | [0.0428, 0.045] |" in one_cell  # 2.4 % (11 printed units) lower
    assert _compare(committed, one_cell) == []
    # ten cells: the error growth moves beyond twice its band
    lines = _compare(committed, _synthetic([*limits[:3], limits[3] * 1.01]))
    assert lines and all(ln.startswith("REPORT.md: line ") and ", claim growth" in ln for ln in lines)
    assert any(", point mu = 0.3: numbers committed -> fresh: 0.045 -> 0.0343 " in ln for ln in lines)


def test_a_categorical_point_of_the_committed_report_is_named(report):
    lines = report.splitlines()
    k = lines.index("| point | test | status | detail |") + 2  # the first row under its separator
    row = lines[k]
    fresh, n = _edit(report, row, row.replace("| holds |", "| fails |"))
    (line,) = _compare(report, fresh)
    point = row.split(" | ")[0].removeprefix("| ")
    assert line.startswith(f"REPORT.md: line {n}, claim ") and f", point {point}: committed '" in line

import math
from dataclasses import asdict

import numpy as np
import pytest

from nes_repro.claims.pointwise import Point, distance_band, judge, summary_line, verdict_of, worst
from nes_repro.claims.sentences import sentences


def test_point_status_follows_the_band():
    assert judge({"mu": 0.1}, 0.5, 0.4, 0.6, below=1.0).status == "holds"
    assert judge({"mu": 0.1}, 0.5, 0.4, 1.2, below=1.0).status == "undecided"
    assert judge({"mu": 0.1}, 1.5, 1.1, 1.6, below=1.0).status == "fails"
    # two-sided criterion
    assert judge({}, 0.1, 0.05, 0.12, above=0.0, below=0.15).status == "holds"
    assert judge({}, 0.1, -0.01, 0.12, above=0.0, below=0.15).status == "undecided"
    assert judge({}, -0.1, -0.2, -0.01, above=0.0, below=0.15).status == "fails"
    # no band: exact value
    p = judge({}, 0.2, above=0.3)
    assert p.status == "fails" and p.margin == pytest.approx(-0.1) and p.criterion == "0.3 < q"


def test_margin_is_positive_on_the_holding_side():
    assert judge({}, 0.026, below=0.03).margin == pytest.approx(0.004)
    assert judge({}, 0.04, above=0.03).margin == pytest.approx(0.01)
    assert judge({}, 0.1, above=0.0, below=0.15).margin == pytest.approx(0.05)


def test_non_finite_value_fails_and_is_recorded():
    p = judge({"mu": 0.5}, math.nan, below=1.0)
    assert p.status == "fails" and p.detail["note"] == "not finite"


def test_needs_a_threshold():
    with pytest.raises(ValueError):
        judge({}, 1.0)


def test_distance_band():
    assert distance_band(1.0, 1.1, 1.2) == pytest.approx((0.1, 0.1, 0.2))
    nom, dmin, dmax = distance_band(1.15, 1.1, 1.2)
    assert dmin == 0.0 and dmax == pytest.approx(0.05) and nom == pytest.approx(0.05)


def _pts(*statuses):
    return [Point({"mu": 0.1 * i}, s) for i, s in enumerate(statuses)]


def test_verdict_rule():
    assert verdict_of(_pts("holds", "holds", "undecided")) == "reproduced"
    assert verdict_of(_pts("holds", "holds", "fails")) == "partly"
    assert verdict_of(_pts("holds", "fails")) == "not_reproduced"  # a tie is not a majority
    assert verdict_of(_pts("fails", "fails", "holds")) == "not_reproduced"
    assert verdict_of(_pts("undecided", "undecided")) == "undecided"
    assert verdict_of([]) == "undecided"


def test_summary_line_names_exceptions_and_compresses_runs():
    pts = [Point({"eps": 0.1, "mu": m}, "fails") for m in (0.05, 0.1, 0.15, 0.2)]
    pts += [Point({"eps": 0.1, "mu": 0.25}, "holds"), Point({"eps": 0.1, "mu": 0.3}, "undecided")]
    line = summary_line(pts)
    assert line.startswith("holds at 1 of 5 decided points")
    assert "fails at eps = 0.1, mu = 0.05 ... 0.2 (4 points)" in line
    assert "undecided at eps = 0.1, mu = 0.3" in line
    two = summary_line(
        [Point({"mu": 0.05}, "fails"), Point({"mu": 0.1}, "fails"), Point({"mu": 0.2}, "holds")]
    )
    assert "fails at mu = 0.05; mu = 0.1" in two


def test_worst_is_the_closest_decided_point():
    pts = [judge({"i": i}, v, below=1.0) for i, v in enumerate((0.2, 0.9, 0.5))]
    pts.append(judge({"i": 9}, 0.99, 0.5, 1.5, below=1.0))  # undecided: not a candidate
    assert worst(pts).where == {"i": 1}


def test_the_closest_point_does_not_depend_on_round_off():
    # the same quantity at several eps, equal but for the last bits: the first point wins,
    # whichever copy round-off makes smallest on this machine
    for noise in ((0.0, -1e-16, 1e-16), (1e-16, 0.0, -1e-16), (0.0, -2e-16, -1e-16)):
        pts = [judge({"eps": e}, 0.3 + n, below=1.0) for e, n in zip((0.1, 0.2, 0.3), noise)]
        assert worst(pts).where == {"eps": 0.1}
    # margins that print alike (0.00708) tie too; a smaller printed margin still wins
    pts = [judge({"i": i}, v, below=1e-5) for i, v in enumerate((2.9201e-06, 2.9249e-06, 2.95e-06))]
    assert worst(pts).where == {"i": 2}
    assert worst(pts[:2]).where == {"i": 0}
    # a negligible value prints its margin as the threshold: negligible ones tie among themselves
    pts = [judge({"i": i}, v, below=1e-3) for i, v in enumerate((3e-12, 1e-13, 2e-12))]
    assert worst(pts).where == {"i": 0}


def test_the_report_lists_the_smallest_printed_margins_in_the_claims_order():
    from nes_repro.claims.report_md import by_printed_margin, margin_as_printed, report_markdown

    pts = [judge({"mu": round(0.01 * i, 2)}, 0.5 + (-1) ** i * 1e-15, below=1.0).to_dict() for i in range(50)]
    assert [p["where"]["mu"] for p in by_printed_margin(pts)[:8]] == [0.01 * i for i in range(8)]
    assert margin_as_printed(pts[1]) == 0.5
    # a negligible value prints its margin as ~threshold; failing `0.5 < q`, it ranks as -0.5
    assert margin_as_printed(judge({}, 1e-9, above=0.5).to_dict()) == -0.5
    rec = {
        "id": "c",
        "source": "s",
        "section": "4.1",
        "tex_line": 1,
        "statement": "x",
        "measure": "m",
        "criterion": "c",
        "why": "w",
        "band": "b",
        "evidence": [],
        "verdict": "reproduced",
        "expected_verdict": "reproduced",
        "summary": "holds at 50 of 50 decided points",
        "counts": {"holds": 50, "fails": 0, "undecided": 0},
        "note": "",
        "figure": None,
        "closest": pts[0],
        "points": pts[::-1],  # any order the measure gives: the report follows it
    }
    config = {"profile": "full", "files": [], "hash": "h", "changed": {}}
    md = report_markdown(
        {
            "profile": "full",
            "config": config,
            "verdict_rule": "r",
            "claims": [rec],
            "sentences": [asdict(x) for x in sentences([rec])],
            "unchecked": [],
        }
    )
    rows = [line for line in md.splitlines() if line.startswith("| mu = ")]
    assert [r.split(" | ")[0] for r in rows] == [f"| mu = {0.01 * i:.3g}" for i in range(49, 41, -1)]


def test_extremum_index_breaks_ties_by_the_grid_order():
    from nes_repro.claims.pointwise import extremum_index

    assert extremum_index([2.0, 3.0, 3.0 + 4e-16, 1.0], largest=True) == 1
    assert extremum_index([2.0, 3.0 + 4e-16, 3.0, 1.0], largest=True) == 1
    assert extremum_index([3.0, 3.0 * (1 + 1e-6)], largest=True) == 1  # a real difference counts
    assert extremum_index(np.abs(np.array([0.1, 0.2, 0.3]) - 0.25)) == 1  # half-way: the first
    assert extremum_index([np.nan, 2.0, 1.0]) == 2 and extremum_index([np.nan, 2.0], largest=True) == 1
    with pytest.raises(ValueError):
        extremum_index([np.nan])

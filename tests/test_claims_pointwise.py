import math

import pytest

from nes_repro.claims.pointwise import Point, distance_band, judge, summary_line, verdict_of, worst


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

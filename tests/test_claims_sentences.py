"""One verdict per sentence: the points of its claims pooled, readings apart, extensions out."""

from nes_repro.claims.pointwise import verdict_of_counts
from nes_repro.claims.sentences import DEPENDS, sentences


def _rec(cid, holds, fails, undecided=0, line=1005, **kw):
    counts = {"holds": holds, "fails": fails, "undecided": undecided}
    verdict = verdict_of_counts(holds, fails)
    return {"id": cid, "section": "5.2", "tex_line": line, "verdict": verdict, "counts": counts} | kw


def test_the_points_of_a_sentence_are_pooled_and_it_counts_once():
    recs = [_rec("a", 10, 0), _rec("b", 1, 3, part_of="a")]
    (s,) = sentences(recs)
    # b alone is not reproduced; the sentence holds at 11 of 14 decided points
    assert (s.id, s.parts, s.verdict, dict(s.counts)) == (
        "a",
        ("a", "b"),
        "partly",
        {"holds": 11, "fails": 3, "undecided": 0},
    )


def test_one_failure_on_every_point_fails_the_sentence():
    (s,) = sentences([_rec("a", 2, 2), _rec("b", 0, 5, part_of="a")])
    assert s.verdict == "not_reproduced"


def test_two_readings_are_given_apart_and_differ_or_agree():
    base = [_rec("a", 5, 0), _rec("b", 5, 1, part_of="a")]
    (agree,) = sentences([*base, _rec("b2", 4, 2, part_of="a", reading_of="b")])
    assert (
        agree.verdict == "partly"
        and agree.readings == ("partly", "partly")
        and agree.alternative == ("a", "b2")
    )
    (differ,) = sentences([*base, _rec("b2", 0, 30, part_of="a", reading_of="b")])
    assert differ.verdict == DEPENDS and differ.readings == ("partly", "not_reproduced")


def test_extensions_are_not_sentences_and_the_order_is_the_papers():
    recs = [
        _rec("late", 1, 0, line=900),
        _rec("ext", 0, 4, kind="extension", line=100),
        _rec("early", 1, 0, line=400),
    ]
    assert [s.id for s in sentences(recs)] == ["early", "late"]


def test_a_sentence_with_no_evaluated_claim_is_not_evaluated():
    rec = _rec("a", 0, 0) | {"verdict": "not_evaluated", "counts": {}}
    (s,) = sentences([rec, _rec("b", 2, 0, part_of="a")])
    assert s.verdict == "reproduced" and s.counts["holds"] == 2
    (s,) = sentences([rec])
    assert s.verdict == "not_evaluated"


def test_the_report_names_the_sentences_verdict_by_the_same_word():
    from nes_repro.claims import report_md

    # restated there (an import would close a cycle): the two must not drift apart
    assert report_md.DEPENDS == DEPENDS and DEPENDS in report_md.SENTENCE_LABELS

"""One verdict per sentence of the paper, from the verdicts of the claims that judge it.

A sentence is judged by one claim, or by several where it names several eps or makes
several assertions: the further claims carry ``part_of`` (the first claim's id).  The
sentence's verdict is the verdict rule (:func:`nes_repro.claims.pointwise.verdict_of_counts`)
applied to the points of all its claims, so that a sentence counts once in the tally
however many claims judge it.

A sentence that allows two readings has one claim per reading: the second carries
``reading_of`` (the claim it is the other reading of).  Its verdict is then given under
each reading; where the two differ the sentence's verdict is :data:`DEPENDS`.

The project's own questions (``kind: extension`` in the registry) are not sentences of the
paper: :func:`sentences` leaves them out, and the report tallies them apart.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from nes_repro.claims.pointwise import verdict_of_counts

__all__ = ["Sentence", "sentences", "DEPENDS", "is_extension"]

#: The verdict of a sentence whose two readings give different verdicts.
DEPENDS = "depends_on_reading"
NOT_EVALUATED = "not_evaluated"


@dataclass(frozen=True)
class Sentence:
    """A sentence of the paper and its verdict.

    Attributes
    ----------
    id : str
        The first claim's id (the one without ``part_of``).
    section : str
    tex_line : int
    parts : tuple of str
        The claims judging it under its first reading, the first claim first.
    alternative : tuple of str
        The claims under its other reading (empty for a sentence with one reading).
    verdict : str
        The verdict rule over the points of ``parts``; :data:`DEPENDS` where the other
        reading gives another verdict; ``not_evaluated`` when no part was evaluated.
    readings : tuple of str
        ``(verdict under the first reading, verdict under the other)``, or the one verdict.
    counts : dict
        Holds / fails / undecided over the points of ``parts``.
    """

    id: str
    section: str
    tex_line: int
    parts: tuple[str, ...]
    alternative: tuple[str, ...]
    verdict: str
    readings: tuple[str, ...]
    counts: Mapping[str, int]


def is_extension(c: Mapping[str, Any]) -> bool:
    """Whether a claim (registry entry or evaluated record) is the project's own question."""
    return c.get("kind", "paper") == "extension"


def _pooled(records: Sequence[Mapping[str, Any]]) -> tuple[str, dict[str, int]]:
    done = [r for r in records if r["verdict"] != NOT_EVALUATED]
    counts = {k: sum(r["counts"].get(k, 0) for r in done) for k in ("holds", "fails", "undecided")}
    if not done:
        return NOT_EVALUATED, counts
    return verdict_of_counts(counts["holds"], counts["fails"]), counts


def sentences(claims: Sequence[Mapping[str, Any]]) -> list[Sentence]:
    """The paper's sentences, in the order of the paper (their lines; on one line, the
    registry's order).

    ``claims`` are evaluated records (``verdict``, ``counts``, ``part_of``, ``reading_of``,
    ``kind``), as :func:`nes_repro.claims.report.evaluate_claims` writes them.
    """
    paper = [c for c in claims if not is_extension(c)]
    out = []
    for first in (c for c in paper if not c.get("part_of")):
        mine = [first] + [c for c in paper if c.get("part_of") == first["id"]]
        other_of = {c["reading_of"]: c for c in mine if c.get("reading_of")}
        parts = [c for c in mine if not c.get("reading_of")]
        verdict, counts = _pooled(parts)
        readings: tuple[str, ...] = (verdict,)
        alternative: tuple[str, ...] = ()
        if other_of:
            alt = [other_of.get(c["id"], c) for c in parts]
            alternative = tuple(c["id"] for c in alt)
            readings = (verdict, _pooled(alt)[0])
            if readings[1] != verdict:
                verdict = DEPENDS
        out.append(
            Sentence(
                first["id"],
                str(first["section"]),
                int(first["tex_line"]),
                tuple(c["id"] for c in parts),
                alternative,
                verdict,
                readings,
                counts,
            )
        )
    return sorted(out, key=lambda x: x.tex_line)

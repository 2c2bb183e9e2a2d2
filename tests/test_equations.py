"""The table of equation numbers matches the paper's LaTeX; every label the code cites has a number."""

import os
import re
from pathlib import Path

import pytest

from nes_repro.theory.equations import (
    EQUATION_NUMBERS,
    eq_number,
    eq_ref,
    number_refs,
    parse_equation_numbers,
)

ROOT = Path(__file__).resolve().parents[1]
PAPER = Path(
    os.environ.get("NES_REPRO_PAPER", ROOT.parent / "shared" / "paper" / "bergeot-2021-nes-scaling-law.tex")
)


@pytest.mark.skipif(not PAPER.is_file(), reason=f"paper LaTeX not found at {PAPER} (set NES_REPRO_PAPER)")
def test_table_is_the_numbering_of_the_source():
    assert parse_equation_numbers(PAPER.read_text()) == EQUATION_NUMBERS


def test_parser_numbers_equations_align_lines_and_groups():
    tex = r"""
\begin{document}
\begin{equation} x \label{eq:one} \end{equation}
% \begin{equation} commented \label{eq:no} \end{equation}
\begin{align} a &= 1 \nonumber\\ b &= 2 \label{eq:two} \\
c &= \begin{pmatrix} 1 \\ 2 \end{pmatrix} \label{eq:three}
\end{align}
\begin{subequations}\label{eq:grp}
\begin{align} d \label{eq:grpa} \\ e \label{eq:grpb} \end{align}
\end{subequations}
\begin{subnumcases}{\label{eq:cases} y=} 1 \label{eq:casesa} \\ 2 \label{eq:casesb} \end{subnumcases}
\begin{figure} \label{fig:x} \end{figure}
"""
    assert parse_equation_numbers(tex) == {
        "eq:one": "1",
        "eq:two": "2",
        "eq:three": "3",
        "eq:grpa": "4a",
        "eq:grpb": "4b",
        "eq:grp": "4",
        "eq:casesa": "5a",
        "eq:casesb": "5b",
        "eq:cases": "5",
    }


def test_every_label_the_code_cites_has_a_number():
    cited = set()
    for path in (ROOT / "src" / "nes_repro").rglob("*.py"):
        if path.name == "equations.py":  # the table itself and its examples
            continue
        cited |= set(re.findall(r"\beq:([A-Za-z0-9&]+)", path.read_text()))
    assert cited and sorted(c for c in cited if eq_number(c) is None) == []


def test_refs_show_number_and_label():
    assert eq_ref("eq:laidNES") == f"eq. ({EQUATION_NUMBERS['eq:laidNES']}) (eq:laidNES)"
    assert eq_number("defNewrhoml") == eq_number("eq:defNewrhoml") == EQUATION_NUMBERS["defNewrhoml"]
    assert (
        number_refs("see eq:rinfty, eq:unknown")
        == f"see eq:rinfty (eq. {eq_number('eq:rinfty')}), eq:unknown"
    )

"""The paper's equation numbers, by LaTeX label: ``eq:laidNES`` is eq. (36).

The code names equations by their LaTeX labels (stable, greppable); a reader of the paper
needs the number.  :data:`EQUATION_NUMBERS` is the table, :func:`eq_ref` the name shown to
a user.  The numbers are those of the LaTeX source (``article`` class, amsmath, one
counter), computed by :func:`parse_equation_numbers`; ``tests/test_equations.py`` checks
the table against the source when it is present.
"""

from __future__ import annotations

import re

__all__ = ["EQUATION_NUMBERS", "eq_number", "eq_ref", "number_refs", "parse_equation_numbers"]

#: ``{label: number}`` of every numbered equation (:func:`parse_equation_numbers` of the source).
EQUATION_NUMBERS: dict[str, str] = {
    "eq:systini": "1",
    "eq:systprotec0a": "2a",
    "eq:systprotec0b": "2b",
    "eq:systprotec0": "2",
    "eq:systprotec4a": "3a",
    "eq:systprotec4b": "3b",
    "eq:systprotec4": "3",
    "eq:u&vba": "4a",
    "eq:u&vbb": "4b",
    "eq:u&vb": "4",
    "eq:systprotecuva": "5a",
    "eq:systprotecuvb": "5b",
    "eq:systprotecuv": "5",
    "eq:SystY": "6",
    "eq:matA": "7",
    "eq:binormtrans": "8",
    "eq:SystQ": "9",
    "eq:systprotecqva": "10a",
    "eq:systprotecqvb": "10b",
    "eq:systprotecqv": "10",
    "eq:updown1": "11",
    "eq:SystQ2": "12",
    "eq:systprotecuvRedf": "13",
    "eq:rhodef": "14",
    "eq:CAX": "15",
    "eq:vTOpsi": "16",
    "eq:SlowFastPart": "17",
    "eq:slowcomplexb": "18b",
    "eq:slowcomplex": "18",
    "eq:parammualp": "19",
    "eq:slowcomplex2": "20",
    "eq:slowReal": "22",
    "eq:slowRealSlowc": "24a",
    "eq:slowRealSlowa": "24b",
    "eq:slowRealSlowb": "24c",
    "eq:slowRealSlow": "24",
    "eq:slowsubsysc": "25a",
    "eq:slowsubsysa": "25b",
    "eq:slowsubsysb": "25c",
    "eq:slowsubsys": "25",
    "eq:fastsubsys": "26",
    "eq:CM00": "27",
    "eq:RealCMa": "28a",
    "eq:RealCM": "28",
    "eq:rNrm": "29",
    "eq:rocond": "30",
    "eq:N2": "31",
    "eq:SysAsAno12": "32",
    "eqPFSFb": "33a",
    "eqPFSF": "33",
    "eq:exPF": "34",
    "eq:rho10": "35",
    "eq:laidNESa": "36a",
    "eq:laidNESb": "36b",
    "eq:laidNES": "36",
    "eq:muopt0": "37",
    "eq:slowRealSlow2a": "38b",
    "eq:slowRealSlow2b": "38c",
    "eq:slowRealSlow2": "38",
    "eq:Jacf": "39",
    "eq:TaylorG": "40",
    "eq:slowVar1": "41",
    "eq:lEVp2": "42",
    "eq:binormtrans2": "43",
    "eq:MotionEq3bis2": "44",
    "eq:aa": "47",
    "eq:slowRealSlow3a": "48a",
    "eq:slowRealSlow3b": "48b",
    "eq:slowRealSlow3": "48",
    "eq:vepsh": "49",
    "eq:eqZ1": "51",
    "eq:q1vAi1": "52",
    "eq:0Aip": "53",
    "eq:0Ai": "54",
    "eq:srAi1": "55",
    "eq:rinfty": "57",
    "defNewrhomlc": "58c",
    "defNewrhoml": "58",
    "eq:drho1": "59",
    "defNewrhomlNu": "60",
    "eq:powerser": "61",
    "eq:MethNaive1a": "62a",
    "eq:MethNaive1b": "62b",
    "eq:MethNaive1": "62",
    "eq:mitlimEps": "64",
    "eq:muoptEpsAs": "65",
    "eq:airfioldim": "66",
    "eq:airfiolnodimc": "67c",
    "eq:airfiolnodim": "67",
    "eq:matex": "68",
    "eq:airfiolnodimc2a": "69c",
    "eq:airfiolnodim2a": "69",
    "eq:airfoilpar": "70",
    "eq:NESpar": "71",
}


def eq_number(label: str) -> str | None:
    """The number of equation ``label`` (with or without the ``eq:`` prefix), or ``None``."""
    for key in (label, label.removeprefix("eq:"), "eq:" + label.removeprefix("eq:")):
        if key in EQUATION_NUMBERS:
            return EQUATION_NUMBERS[key]
    return None


def eq_ref(label: str) -> str:
    """``"eq. (36) (eq:laidNES)"``: the paper's number and the label; the label alone if unknown."""
    n = eq_number(label)
    return f"eq. ({n}) ({label})" if n else label


_LABEL = re.compile(r"\beq:([A-Za-z0-9&]+)")


def number_refs(text: str) -> str:
    """``text`` with each known ``eq:label`` followed by its number: ``eq:laidNES (eq. 36)``."""

    def sub(m: re.Match) -> str:
        n = eq_number(m.group(1))
        return f"{m.group(0)} (eq. {n})" if n else m.group(0)

    return _LABEL.sub(sub, text)


NUMBERED = ("equation", "align", "gather", "multline", "eqnarray")
NESTED = ("split", "array", "pmatrix", "bmatrix", "cases", "aligned", "matrix", "vmatrix")


def strip_comments(tex: str) -> str:
    return re.sub(r"(?<!\\)%.*", "", tex)


def parse_equation_numbers(tex: str) -> dict[str, str]:
    """``{label: number}`` of every numbered equation of the paper's LaTeX source.

    amsmath numbering of the ``article`` class, one counter: ``equation`` and each line of
    ``align`` not marked ``\\nonumber``; ``subequations`` and ``subnumcases`` take one number
    and letter their lines (``36a``), their own label names the whole group (``36``).
    Comments are dropped; labels of figures and sections are not equations.
    """
    tex = strip_comments(tex)
    tex = tex[tex.index("\\begin{document}") :]
    token = re.compile(r"\\(begin|end)\{([a-zA-Z*]+)\}|\\label\{([^}]*)\}|\\\\|\\(nonumber|notag)\b")
    out: dict[str, str] = {}
    n = 0
    stack: list[str] = []
    sub = None  # [main number, letter index] inside subequations / subnumcases
    line = {"labels": [], "nonumber": False}
    pending_sub_labels: list[str] = []

    def number_line():
        nonlocal n
        if line["nonumber"]:  # a label on an unnumbered line gets no number
            line["labels"], line["nonumber"] = [], False
            return
        if sub is not None:
            sub[1] += 1
            num = f"{sub[0]}{chr(ord('a') + sub[1] - 1)}"
        else:
            n += 1
            num = str(n)
        for lab in line["labels"]:
            out[lab] = num
        line["labels"], line["nonumber"] = [], False

    for m in token.finditer(tex):
        kind, env, label, nonum = m.group(1), m.group(2), m.group(3), m.group(4)
        top = stack[-1] if stack else None
        if kind == "begin":
            if env in ("subequations", "subnumcases"):
                n += 1
                sub = [n, 0]
                pending_sub_labels = []
                if env == "subnumcases":
                    stack.append("subnumcases")
                    line["labels"], line["nonumber"] = [], False
                    continue
            if env in NUMBERED:
                line["labels"], line["nonumber"] = [], False
            stack.append(env)
        elif kind == "end":
            if env in NUMBERED and top == env:
                number_line()
            if env == "subnumcases" and top == "subnumcases":
                number_line()
            if env in ("subequations", "subnumcases"):
                for lab in pending_sub_labels:
                    out[lab] = str(sub[0])
                sub = None
            if stack and stack[-1] == env:
                stack.pop()
        elif label is not None:
            if top in NUMBERED or top == "subnumcases":
                head = top == "subnumcases" and sub is not None and sub[1] == 0 and tex[m.start() - 1] == "{"
                if head and not line["labels"]:
                    pending_sub_labels.append(label)  # the {\label{...}} of the cases head
                else:
                    line["labels"].append(label)
            elif top in NESTED:
                # a label inside split/array belongs to the enclosing line
                line["labels"].append(label)
            elif top == "subequations":
                pending_sub_labels.append(label)
        elif nonum is not None:
            if top in NUMBERED or top == "subnumcases" or top in NESTED:
                line["nonumber"] = True
        else:  # \\
            if top in ("align", "gather", "eqnarray", "subnumcases"):
                number_line()
    return out

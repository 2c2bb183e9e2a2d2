"""Shared figure helpers: colours of the paper's captions, table access and deterministic output."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from nes_repro._atomic import atomic_write
from nes_repro._sources import content_hash, drawing_code

__all__ = [
    "BLACK",
    "BLUE",
    "DARK_GREEN",
    "GRAY",
    "GREEN",
    "MAGENTA",
    "NAVY",
    "ORANGE",
    "RED",
    "SOURCE_KEY",
    "coefficient_text",
    "code_files",
    "eq",
    "new_figure",
    "parameter_text",
    "parameters",
    "rows",
    "save_csv",
    "save_pdf",
    "save_png",
    "source_hash",
    "write_outputs",
]

#: Colours named in the captions.
BLUE = "tab:blue"
GREEN = "#00cc00"  # myGreen of the paper's preamble (0, 0.8, 0)
ORANGE = "tab:orange"
MAGENTA = "#ff00ff"  # myMagenta (1, 0, 1)
RED = "tab:red"
GRAY = "0.55"
BLACK = "k"
#: Darker shades for an envelope drawn over its own curve.
DARK_GREEN = "#006400"
NAVY = "navy"

#: Equation numbers of the paper for the labels the figures cite (legends speak in numbers,
#: the tables and docstrings also give the LaTeX label).
EQ = {
    "eq:rhodef": "14",
    "eq:RealCMa": "28a",
    "eq:laidNES": "36",
    "eq:muopt0": "37",
    "eq:slowRealSlow2": "38",
    "eq:slowRealSlow3": "48",
    "eq:srAi1": "55",
    "eq:defNewrhoml": "58",
    "eq:mitlimEps": "64",
    "eq:muoptEpsAs": "65",
    "eq:airfiolnodim": "67",
    "eq:airfiolnodim2a": "69",
    "eq:airfoilpar": "70",
    "eq:NESpar": "71",
}

#: Metadata that make matplotlib's PDF output byte-identical between runs.
PDF_METADATA = {"CreationDate": None, "ModDate": None, "Producer": None, "Creator": "nes-repro"}


#: PNG metadata: no software version, so that a preview depends on its pixels and sources only.
PNG_METADATA = {"Software": None}
#: PNG text key holding :func:`source_hash` of the table and code a preview is drawn from.
SOURCE_KEY = "nes-repro-source"

#: Width of a README preview in pixels (the README's text column).
PREVIEW_WIDTH_PX = 900
#: Widest figure drawn as is in a preview (inches): at 900 px, 112 pixels per inch.
PREVIEW_MAX_INCHES = 8.0


def code_files(name: str, package_dir: str | Path | None = None) -> list[str]:
    """File names, in ``nes_repro/figures/``, of the code that draws figure ``name``.

    The module ``<name>.py``, the modules of ``nes_repro.figures`` it imports, directly or
    not (:func:`nes_repro._sources.drawing_code`), and this module, whose
    :func:`write_outputs` renders every figure's files; :func:`source_hash` hashes them.
    """
    pkg = Path(package_dir) if package_dir is not None else Path(__file__).parent
    return sorted({f.removeprefix("figures/") for f in drawing_code(pkg / f"{name}.py")} | {"_style.py"})


def source_hash(name: str, table_csv: str | Path, package_dir: str | Path | None = None) -> str:
    """SHA-256 of a figure's written table and of the code that draws it (file contents only).

    Parameters
    ----------
    name : str
        Figure name (module name).
    table_csv : path-like
        The table as written (``figures/data/<name>.csv``).
    package_dir : path-like, optional
        The ``nes_repro/figures`` directory whose code is hashed (default: this package),
        so that a committed tree can be checked without importing it.
    """
    pkg = Path(package_dir) if package_dir is not None else Path(__file__).parent
    return content_hash(table_csv, pkg, code_files(name, pkg))


def eq(label: str) -> str:
    """``"eq. 38"`` for ``"eq:slowRealSlow2"``: how a legend names an equation of the paper."""
    return f"eq. {EQ[label]}"


def rows(df: pd.DataFrame, series: str, *columns: str) -> tuple[np.ndarray, ...]:
    """The columns of one series of a figure table, as float arrays in table order.

    Raises
    ------
    KeyError
        If the table has no row of that series: a figure never silently drops a curve.
    """
    sel = df[df["series"] == series]
    if sel.empty:
        raise KeyError(f"figure table has no series {series!r}")
    return tuple(sel[c].to_numpy(dtype=float) for c in columns)


#: How a parameter of a ``parameters`` row is written on a figure.
_SYMBOLS = {
    "eps": r"\epsilon",
    "zeta_h": r"\zeta_h",
    "xi_h": r"\xi_h",
    "xi_x": r"\xi_x",
    "xi_phi": r"\xi_\varphi",
    "m_h": r"m_h",
    "delta": r"\delta",
    "Theta": r"\Theta",
    "rho": r"\rho",
    "mu": r"\mu",
    "alpha": r"\alpha",
}


def parameters(df: pd.DataFrame) -> dict[str, float]:
    """The values of the table's one ``parameters`` row (column ``"name [-]"`` -> ``name``)."""
    row = df[df["series"] == "parameters"]
    if len(row) != 1:
        raise ValueError(f"the table has {len(row)} 'parameters' rows, expected 1")
    return {
        c.removesuffix(" [-]"): float(v) for c, v in row.iloc[0].items() if c.endswith(" [-]") and pd.notna(v)
    }


def coefficient_text(values: dict[str, float]) -> str:
    """``$a=... + ...j$, $b=...$, $\\alpha=...$`` from a ``parameters`` row's ``a_re`` ... ``alpha``."""
    a, b = (complex(values[f"{k}_re"], values[f"{k}_im"]) for k in ("a", "b"))
    return rf"$a={a.real:.4g}{a.imag:+.4g}j$, $b={b.real:.4g}{b.imag:+.4g}j$, " + parameter_text(
        values, "alpha"
    )


def parameter_text(values: dict[str, float], *names: str) -> str:
    """``$\\epsilon=0.01$, $\\zeta_h=0.3$, ...`` for ``names`` (4 significant digits)."""
    return ", ".join(f"${_SYMBOLS.get(k, k)}={values[k]:.4g}$" for k in names)


def new_figure(width: float, height: float) -> Figure:
    """A Figure not registered with pyplot (no global state), constrained layout."""
    return Figure(figsize=(width, height), layout="constrained")


def save_pdf(fig: Figure, path: str) -> None:
    """Write ``fig`` to ``path`` atomically (temp file + rename) with fixed metadata."""
    atomic_write(path, lambda tmp: fig.savefig(tmp, format="pdf", metadata=PDF_METADATA), make_parents=True)


def save_png(fig: Figure, path: str, width_px: int = PREVIEW_WIDTH_PX, source: str | None = None) -> None:
    """Write a README preview of ``fig``: ``width_px`` wide, Agg renderer, fixed metadata.

    The resolution is chosen so that the image is ``width_px`` pixels wide.  A figure
    wider than :data:`PREVIEW_MAX_INCHES` is laid out again at that width for the
    preview (same code, same point sizes), so that its text is at least
    ``width_px / PREVIEW_MAX_INCHES`` pixels per inch; the figure is restored afterwards.
    ``source`` (a :func:`source_hash`) is stored under :data:`SOURCE_KEY`.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    FigureCanvasAgg(fig)  # the Agg canvas, whatever backend pyplot would pick
    size = fig.get_size_inches().copy()
    if size[0] > PREVIEW_MAX_INCHES:
        fig.set_size_inches(size * PREVIEW_MAX_INCHES / size[0])
    dpi = width_px / fig.get_size_inches()[0]
    try:
        atomic_write(
            path,
            lambda tmp: fig.savefig(
                tmp, format="png", dpi=dpi, metadata={**PNG_METADATA, SOURCE_KEY: source}
            ),
            make_parents=True,
        )
    finally:
        fig.set_size_inches(size)


def save_csv(df, path: str) -> None:
    """Write a figure's data table (pandas DataFrame) to ``path`` atomically, without the index.

    Floats are written with 10 significant digits, enough for every plotted value and
    stable from one run to the next.
    """
    atomic_write(path, lambda tmp: df.to_csv(tmp, index=False, float_format="%.10g"), make_parents=True)


def write_outputs(df: pd.DataFrame, fig: Figure, output) -> None:
    """Write a figure's three published files from one table and the Figure drawn from it.

    The preview records the :func:`source_hash` of the written table and the figure's
    code, so that the reproduction check can tell that it was drawn from them.

    Parameters
    ----------
    df : pandas.DataFrame
        The figure's table; written to ``output.csv``.
    fig : matplotlib.figure.Figure
        ``draw(df)``; written to ``output.pdf`` and, as the README preview, ``output.png``.
    output
        Any object with ``pdf``, ``csv`` and ``png`` path attributes (a Snakemake output);
        the figure's name is the stem of ``output.png``.
    """
    save_csv(df, output.csv)
    save_pdf(fig, output.pdf)
    save_png(fig, output.png, source=source_hash(Path(output.png).stem, output.csv))

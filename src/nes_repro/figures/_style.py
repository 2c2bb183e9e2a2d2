"""Shared figure helpers: colours of the paper's captions and deterministic PDF output."""

from __future__ import annotations

from matplotlib.figure import Figure

from nes_repro._atomic import atomic_write

#: Colours named in the captions.
BLUE = "tab:blue"
GREEN = "#00cc00"  # myGreen of the paper's preamble (0, 0.8, 0)
ORANGE = "tab:orange"
MAGENTA = "#ff00ff"  # myMagenta (1, 0, 1)
RED = "tab:red"
GRAY = "0.55"
BLACK = "k"

#: Metadata that make matplotlib's PDF output byte-identical between runs.
PDF_METADATA = {"CreationDate": None, "ModDate": None, "Producer": None, "Creator": "nes-repro"}


def new_figure(width: float, height: float) -> Figure:
    """A Figure not registered with pyplot (no global state), constrained layout."""
    return Figure(figsize=(width, height), layout="constrained")


def save_pdf(fig: Figure, path: str) -> None:
    """Write ``fig`` to ``path`` atomically (temp file + rename) with fixed metadata."""
    atomic_write(path, lambda tmp: fig.savefig(tmp, format="pdf", metadata=PDF_METADATA), make_parents=True)


def save_csv(df, path: str) -> None:
    """Write a figure's data table (pandas DataFrame) to ``path`` atomically, without the index.

    Floats are written with 10 significant digits, enough for every plotted value and
    stable from one run to the next.
    """
    atomic_write(path, lambda tmp: df.to_csv(tmp, index=False, float_format="%.10g"), make_parents=True)

"""Tests of the programmatic Fig. 3 (sketch of the wing section coupled to one NES)."""

import os
import subprocess
import sys

import numpy as np
import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.text import Text

from nes_repro.figures.fig03_wing_sketch import main, make_figure

REQUIRED_LABELS = {
    "$z$",
    r"$\varphi$",
    "$y$",
    "$U$",
    "$e$",
    "$d$",
    "$K_z$",
    "$K_z^{NL}$",
    "$C_z$",
    r"$K_\varphi$",
    r"$K_\varphi^{NL}$",
    r"$C_\varphi$",
    "$K_y^{NL}$",
    "$C_y$",
    "$m_y$",
    "A",
    "B",
    "G",
}


@pytest.fixture(scope="module")
def fig():
    return make_figure()


def _texts(fig):
    return [t for t in fig.findobj(Text) if t.get_text() and t.get_visible()]


def test_make_figure_returns_figure_with_labels(fig):
    assert isinstance(fig, Figure)
    labels = {t.get_text() for t in _texts(fig)}
    assert REQUIRED_LABELS <= labels, REQUIRED_LABELS - labels
    np.testing.assert_allclose(fig.get_size_inches(), (7.0, 4.0))
    (ax,) = fig.axes
    assert not ax.axison
    assert ax.get_aspect() == 1.0


def test_nothing_clipped():
    fig = make_figure()
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    renderer = canvas.get_renderer()
    fig_box = fig.bbox
    for text in _texts(fig):
        box = text.get_window_extent(renderer)
        assert fig_box.x0 <= box.x0 and box.x1 <= fig_box.x1, text.get_text()
        assert fig_box.y0 <= box.y0 and box.y1 <= fig_box.y1, text.get_text()
    (ax,) = fig.axes
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    data = ax.dataLim
    assert x0 <= data.x0 and data.x1 <= x1 and y0 <= data.y0 and data.y1 <= y1


def test_main_writes_pdf(tmp_path):
    out = tmp_path / "fig03.pdf"
    main(str(out))
    data = out.read_bytes()
    assert data.startswith(b"%PDF-")
    assert b"CreationDate" not in data and b"Producer" not in data
    assert b"nes-repro" in data


def test_pdf_is_byte_identical(tmp_path):
    first, second = tmp_path / "a.pdf", tmp_path / "b.pdf"
    main(str(first))
    main(str(second))
    assert first.read_bytes() == second.read_bytes()
    # ... also from a fresh interpreter with another hash seed and a source date
    third = tmp_path / "c.pdf"
    env = {**os.environ, "PYTHONHASHSEED": "12345", "SOURCE_DATE_EPOCH": "0"}
    subprocess.run(
        [sys.executable, "-m", "nes_repro.figures.fig03_wing_sketch", str(third)],
        check=True,
        env=env,
        cwd=tmp_path,
    )
    assert third.read_bytes() == first.read_bytes()

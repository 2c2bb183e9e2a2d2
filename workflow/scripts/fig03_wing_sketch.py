"""Figure script: fig03_wing_sketch.pdf (drawn programmatically, no data)."""

from nes_repro.figures._style import save_pdf
from nes_repro.figures.fig03_wing_sketch import make_figure
from nes_repro.pipeline.config import logged

with logged(snakemake.log[0]):  # noqa: F821
    save_pdf(make_figure(), snakemake.output[0])  # noqa: F821

"""Figure script: the PDF and its table figures/data/<name>.csv (sketch; the table is its geometry)."""

from nes_repro.figures._style import save_csv, save_pdf
from nes_repro.figures.fig03_wing_sketch import make_figure
from nes_repro.figures.tables import TABLES
from nes_repro.pipeline.config import logged

with logged(snakemake.log[0]):  # noqa: F821
    inp = snakemake.input  # noqa: F821
    args = []
    save_pdf(make_figure(*args), snakemake.output.pdf)  # noqa: F821
    save_csv(TABLES["fig03_wing_sketch"](*args), snakemake.output.csv)  # noqa: F821

"""Figure script: the PDF and its table figures/data/<name>.csv (full-order runs and their regimes)."""

from nes_repro.figures._style import save_csv, save_pdf
from nes_repro.figures.fig04_full_system_regimes import make_figure
from nes_repro.figures.tables import TABLES
from nes_repro.pipeline.config import logged
from nes_repro.pipeline.io import read_dataset

with logged(snakemake.log[0]):  # noqa: F821
    inp = snakemake.input  # noqa: F821
    args = [read_dataset(inp.runs)]
    save_pdf(make_figure(*args), snakemake.output.pdf)  # noqa: F821
    save_csv(TABLES["fig04_full_system_regimes"](*args), snakemake.output.csv)  # noqa: F821

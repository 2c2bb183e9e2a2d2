"""Figure script: fig04_full_system_regimes.pdf from results/sims/fig04_regimes.nc."""

from nes_repro.figures._style import save_pdf
from nes_repro.figures.fig04_full_system_regimes import make_figure
from nes_repro.pipeline.config import logged
from nes_repro.pipeline.io import read_dataset

with logged(snakemake.log[0]):  # noqa: F821
    save_pdf(make_figure(read_dataset(snakemake.input.runs)), snakemake.output[0])  # noqa: F821

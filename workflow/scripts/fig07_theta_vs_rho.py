"""Figure script: fig07_theta_vs_rho.pdf from its declared inputs (see workflow/rules/figures.smk)."""

from nes_repro.figures._style import save_pdf
from nes_repro.figures.fig07_theta_vs_rho import make_figure
from nes_repro.pipeline.config import logged
from nes_repro.pipeline.io import read_dataset

with logged(snakemake.log[0]):  # noqa: F821
    fig = make_figure(read_dataset(snakemake.input.tr))  # noqa: F821
    save_pdf(fig, snakemake.output[0])  # noqa: F821

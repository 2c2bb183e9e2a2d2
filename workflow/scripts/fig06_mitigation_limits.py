"""Figure script: fig06_mitigation_limits.pdf from the analytic limits and every sweep chunk."""

from nes_repro.figures._style import save_pdf
from nes_repro.figures.fig06_mitigation_limits import make_figure
from nes_repro.pipeline.config import logged
from nes_repro.pipeline.io import read_dataset

with logged(snakemake.log[0]):  # noqa: F821
    sweeps = [read_dataset(p) for p in snakemake.input.sweeps]  # noqa: F821
    fig = make_figure(read_dataset(snakemake.input.limits), sweeps)  # noqa: F821
    save_pdf(fig, snakemake.output[0])  # noqa: F821

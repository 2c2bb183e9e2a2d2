"""Figure script: fig02_normal_form.pdf from results/sims/normal_form.nc."""

from nes_repro.figures._style import save_pdf
from nes_repro.figures.fig02_normal_form import make_figure
from nes_repro.pipeline.config import logged
from nes_repro.pipeline.io import read_dataset

with logged(snakemake.log[0]):  # noqa: F821
    save_pdf(make_figure(read_dataset(snakemake.input.nf)), snakemake.output[0])  # noqa: F821

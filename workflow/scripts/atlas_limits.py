"""Figure script: the atlas PDF and its data table (figures/data/<name>.csv) from the merged atlas."""

from nes_repro.figures._style import save_csv, save_pdf
from nes_repro.figures.atlas_limits import make_figure, table
from nes_repro.pipeline.config import logged
from nes_repro.pipeline.io import read_dataset

with logged(snakemake.log[0]):  # noqa: F821
    atlas = read_dataset(snakemake.input.atlas)  # noqa: F821
    save_pdf(make_figure(atlas), snakemake.output.pdf)  # noqa: F821
    save_csv(table(atlas), snakemake.output.csv)  # noqa: F821

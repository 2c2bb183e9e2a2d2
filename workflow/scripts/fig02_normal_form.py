"""Figure script (normal form integration and Airy law).

The table first, then the PDF, the CSV and the README preview, all from that table.
"""

from nes_repro.figures import fig02_normal_form as figure
from nes_repro.figures._style import write_outputs
from nes_repro.pipeline.io import read_dataset
from nes_repro.pipeline.job import logged

with logged(snakemake.log[0]):  # noqa: F821
    inp = snakemake.input  # noqa: F821
    df = figure.table(*[read_dataset(inp.nf)])
    write_outputs(df, figure.draw(df), snakemake.output)  # noqa: F821

"""Figure script, for every figure of nes_repro.figures.REGISTRY (the rule's {figure}).

The table first (from the datasets the registry names, in its order), then the PDF, the CSV
and the README preview, all from that table.
"""

from importlib import import_module

from nes_repro.figures import SWEEPS, figure_spec
from nes_repro.figures._style import write_outputs
from nes_repro.pipeline.io import read_dataset
from nes_repro.pipeline.job import logged

with logged(snakemake.log[0]):  # noqa: F821
    spec = figure_spec(snakemake.wildcards.figure)  # noqa: F821
    inp = snakemake.input  # noqa: F821
    datasets = []
    for key, path in spec.inputs:
        files = getattr(inp, key)
        datasets.append([read_dataset(p) for p in files] if path == SWEEPS else read_dataset(files))
    figure = import_module(f"nes_repro.figures.{spec.name}")
    df = figure.table(*datasets)
    write_outputs(df, figure.draw(df), snakemake.output)  # noqa: F821

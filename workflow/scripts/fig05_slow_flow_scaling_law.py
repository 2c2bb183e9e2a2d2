"""Figure script: fig05_slow_flow_scaling_law.pdf (trajectory, Airy law, critical manifold)."""

from nes_repro.figures._style import save_pdf
from nes_repro.figures.fig05_slow_flow_scaling_law import make_figure
from nes_repro.pipeline.config import logged
from nes_repro.pipeline.io import read_dataset

with logged(snakemake.log[0]):  # noqa: F821
    inp = snakemake.input  # noqa: F821
    fig = make_figure(read_dataset(inp.traj), read_dataset(inp.law), read_dataset(inp.cm))
    save_pdf(fig, snakemake.output[0])  # noqa: F821

"""The eps^(2/3) law measured: first-jump position over eps (nes_repro.simulate.jumps)."""

from nes_repro.pipeline.config import reduction_from_config
from nes_repro.pipeline.job import logged, write_with_provenance
from nes_repro.pipeline.sweeps import jump_scaling_dataset

cfg = snakemake.config  # noqa: F821
with logged(snakemake.log[0]) as log:  # noqa: F821
    p = cfg["jump_scaling"]
    red = reduction_from_config(cfg, p["eps"][0], p["zeta_h"])
    ds = jump_scaling_dataset(red, p["rho"], p["eps"], t_end=p["tau_end"], dt=p["dt"])
    log.info("exponent %.4f", ds.attrs["exponent_jump"])
    write_with_provenance(ds, snakemake.output[0], cfg, "jump_scaling", "eq:srAi1, eq:rinfty")  # noqa: F821

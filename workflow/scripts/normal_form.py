"""Fig. 2 data: RK4 integration of the normal form eq:slowRealSlow3 and the Airy law."""

from nes_repro.pipeline.job import logged, rule_config, write_with_provenance
from nes_repro.pipeline.sweeps import normal_form_dataset

cfg = rule_config(snakemake.params.cfg)  # noqa: F821
with logged(snakemake.log[0]):  # noqa: F821
    p = cfg["fig02"]
    ds = normal_form_dataset(p["eps_hat"], p["q0"], p["v0"], p["v_end"], p["dt"])
    write_with_provenance(ds, snakemake.output[0], cfg, "fig02", "eq:slowRealSlow3, eq:q1vAi1")  # noqa: F821

"""Fig. 5 data: slow-flow trajectory (eq:slowRealSlow2) from (s, r) = (0.15, 0.04)."""

from nes_repro.pipeline.config import reduction_from_config
from nes_repro.pipeline.job import logged, rule_config, write_with_provenance
from nes_repro.pipeline.sweeps import slow_flow_trajectory_dataset

cfg = rule_config(snakemake.params.cfg)  # noqa: F821
with logged(snakemake.log[0]):  # noqa: F821
    p = cfg["fig05"]
    red = reduction_from_config(cfg, p["eps"], p["zeta_h"])
    ds = slow_flow_trajectory_dataset(
        red, red.rho(p["theta"]), p["s0"], p["r0"], p["delta0"], p["tau_end"], p["dt"]
    )
    write_with_provenance(ds, snakemake.output[0], cfg, "fig05", "eq:slowRealSlow2")  # noqa: F821

"""Fig. 5 data: Airy scaling law s*(r) near the left fold (eq:srAi1) and r^LF, r^inf."""

from nes_repro.pipeline.analytics import airy_law_dataset
from nes_repro.pipeline.config import reduction_from_config
from nes_repro.pipeline.job import logged, rule_config, write_with_provenance

cfg = rule_config(snakemake.params.cfg)  # noqa: F821
with logged(snakemake.log[0]):  # noqa: F821
    p = cfg["fig05"]
    red = reduction_from_config(cfg, p["eps"], p["zeta_h"])
    ds = airy_law_dataset(red, red.rho(p["theta"]))
    write_with_provenance(ds, snakemake.output[0], cfg, "fig05", "eq:aa, eq:vepsh, eq:srAi1, eq:rinfty")  # noqa: F821

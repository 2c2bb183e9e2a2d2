"""Fig. 7 data: Theta(rho) for each eps (eq:rhodef)."""

from nes_repro.pipeline.analytics import theta_rho_dataset
from nes_repro.pipeline.config import wing_from_config
from nes_repro.pipeline.io import read_dataset
from nes_repro.pipeline.job import logged, rule_config, write_with_provenance

cfg = rule_config(snakemake.params.cfg)  # noqa: F821
with logged(snakemake.log[0]):  # noqa: F821
    m = read_dataset(snakemake.input.model)  # noqa: F821
    p = cfg["fig07"]
    ds = theta_rho_dataset(
        wing_from_config(cfg),
        float(m.omega),
        float(m.sigma_hopf),
        cfg["fig06"]["eps"],
        p["rho_max"],
        p["n_rho"],
    )
    write_with_provenance(ds, snakemake.output[0], cfg, "fig07", "eq:rhodef")  # noqa: F821

"""Fig. 4 data: full-order wing (with primary cubic terms) with and without NES."""

from nes_repro.pipeline.config import nes_from_config, wing_from_config
from nes_repro.pipeline.job import logged, rule_config, write_with_provenance
from nes_repro.pipeline.sweeps import regimes_dataset

cfg = rule_config(snakemake.params.cfg)  # noqa: F821
with logged(snakemake.log[0]) as log:  # noqa: F821
    p = cfg["fig04"]
    primary = wing_from_config(cfg, xi_x=p["xi_x"], xi_phi=p["xi_phi"])
    nes = nes_from_config(cfg, p["eps"], p["zeta_h"], xi_h=p["xi_h"])
    ds = regimes_dataset(primary, nes, p["thetas"], p["t_end"], p["dt"], p["x0"])
    log.info("regimes: %s", list(ds.regime.values))
    write_with_provenance(ds, snakemake.output[0], cfg, "fig04", "eq:airfiolnodim")  # noqa: F821

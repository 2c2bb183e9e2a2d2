"""Critical manifold H(s) (eq:RealCMa): Fig. 1 (mu, alpha from config) or Fig. 5 (the wing)."""

from nes_repro.pipeline.analytics import critical_manifold_dataset
from nes_repro.pipeline.config import reduction_from_config
from nes_repro.pipeline.job import logged, rule_config, write_with_provenance

cfg = rule_config(snakemake.params.cfg)  # noqa: F821
which = snakemake.wildcards.which  # noqa: F821
with logged(snakemake.log[0]):  # noqa: F821
    if which == "fig01":
        p = cfg["fig01"]
        mu, alpha, n = p["mu"], p["alpha"], p["n_s"]
    else:
        p = cfg["fig05"]
        red = reduction_from_config(cfg, p["eps"], p["zeta_h"])
        mu, alpha, n = red.mu, red.alpha, 600
    ds = critical_manifold_dataset(mu, alpha, n)
    write_with_provenance(ds, snakemake.output[0], cfg, which, "eq:RealCMa, eq:rNrm, eq:N2")  # noqa: F821

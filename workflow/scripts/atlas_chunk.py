"""Atlas job: simulated mitigation limits of one (system, eps) on the atlas mu grid."""

from nes_repro.pipeline.atlas import atlas_chunk_dataset, atlas_mu_grid
from nes_repro.pipeline.config import nes_family_from_config
from nes_repro.pipeline.job import logged, rule_config, write_with_provenance
from nes_repro.pipeline.settings import search_settings

cfg = rule_config(snakemake.params.cfg)  # noqa: F821
system = snakemake.wildcards.system  # noqa: F821
eps = float(snakemake.wildcards.eps)  # noqa: F821
with logged(snakemake.log[0]) as log:  # noqa: F821
    p = cfg["atlas"]
    primary, nes_for_mu = nes_family_from_config(cfg, eps)

    mus = atlas_mu_grid(p["mu_min"], p["n_mu"], p["mu_margin"])
    ds = atlas_chunk_dataset(
        system, primary, nes_for_mu, eps, mus, search_settings(cfg["search"], system), False
    )
    log.info(
        "%s eps=%g: limits %s, non-monotone %d, %d simulations, %.1f s",
        system,
        eps,
        ds.rho_limit.values,
        int(ds.non_monotone.sum()),
        int(ds.n_simulations.sum()),
        float(ds.wall_s.sum()),
    )
    write_with_provenance(ds, snakemake.output[0], cfg, "atlas", "eq:slowRealSlow2 / eq:airfiolnodim2a")  # noqa: F821

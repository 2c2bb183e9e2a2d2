"""Fig. 6 dots: numerical mitigation limits over mu (or one contiguous chunk of mu) for one (system, eps)."""

import numpy as np

from nes_repro.pipeline.config import nes_family_from_config
from nes_repro.pipeline.job import logged, rule_config, write_with_provenance
from nes_repro.pipeline.settings import search_settings
from nes_repro.theory.zeroth_order import MU_MAX

cfg = rule_config(snakemake.params.cfg)  # noqa: F821
w = snakemake.wildcards  # noqa: F821
system, eps_tag = w.sweep.split("_eps")  # "{system}_eps{eps}"
eps = float(eps_tag)
with logged(snakemake.log[0]) as log:  # noqa: F821
    from nes_repro.pipeline.sweeps import limit_sweep_dataset

    p = cfg["fig06"]
    settings = search_settings(cfg["search"], system)
    primary, nes_for_mu = nes_family_from_config(cfg, eps)

    mus = np.linspace(p["mu_min_sim"], (1 - p["mu_margin"]) * MU_MAX, p["n_mu_sim"])
    part, n = int(w.get("part", 0)), int(w.get("n", 1))
    mus = np.array_split(mus, n)[part]
    ds = limit_sweep_dataset(system, primary, nes_for_mu, mus, settings, progress=False)
    log.info(
        "%s eps=%g chunk %d/%d limits: %s (%s simulations, %.1f s)",
        system,
        eps,
        part + 1,
        n,
        ds.rho_limit.values,
        int(ds.n_simulations.sum()),
        float(ds.wall_s.sum()),
    )
    write_with_provenance(ds, snakemake.output[0], cfg, "fig06", "eq:slowRealSlow2 / eq:airfiolnodim2a")  # noqa: F821

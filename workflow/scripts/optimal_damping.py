"""Fig. 8 data: mu^opt against eps (eq:muopt0, eq:drho1 + eq:defNewrhomlc, eq:muoptEpsAs)."""

import numpy as np

from nes_repro.pipeline.analytics import optimal_damping_dataset
from nes_repro.pipeline.config import model_coefficients
from nes_repro.pipeline.io import read_dataset
from nes_repro.pipeline.job import logged, rule_config, write_with_provenance

cfg = rule_config(snakemake.params.cfg)  # noqa: F821
with logged(snakemake.log[0]):  # noqa: F821
    a, b, _, alpha = model_coefficients(read_dataset(snakemake.input.model), cfg)  # noqa: F821
    p = cfg["fig08"]
    # half log-spaced (small eps, where mu^opt moves as eps^(2/3)), half linear (Fig. 8 axis)
    n = p["n_eps"]
    eps = np.unique(
        np.concatenate(
            [
                np.geomspace(p["eps_min"], p["eps_max"], n // 2),
                np.linspace(p["eps_min"], p["eps_max"], n - n // 2),
            ]
        )
    )
    ds = optimal_damping_dataset(a, b, alpha, eps, mu_margin=cfg["fig06"]["mu_margin"])
    write_with_provenance(ds, snakemake.output[0], cfg, "fig08", "eq:muopt0, eq:drho1, eq:muoptEpsAs")  # noqa: F821

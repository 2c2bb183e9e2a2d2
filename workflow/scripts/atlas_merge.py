"""Atlas merge: every (system, eps) chunk, the predictions, relative errors and optimal mu."""

from nes_repro.pipeline.atlas import atlas_eps_grid, atlas_mu_grid, merge_atlas
from nes_repro.pipeline.config import model_coefficients
from nes_repro.pipeline.io import read_dataset
from nes_repro.pipeline.job import logged, rule_config, write_with_provenance

cfg = rule_config(snakemake.params.cfg)  # noqa: F821
with logged(snakemake.log[0]) as log:  # noqa: F821
    p = cfg["atlas"]
    a, b, _, alpha = model_coefficients(read_dataset(snakemake.input.model), cfg)  # noqa: F821
    chunks = [read_dataset(f) for f in snakemake.input.chunks]  # noqa: F821
    ds = merge_atlas(
        chunks,
        atlas_eps_grid(p["eps_min"], p["eps_max"], p["n_eps"]),
        atlas_mu_grid(p["mu_min"], p["n_mu"], p["mu_margin"]),
        a,
        b,
        alpha,
        systems=p["systems"],
        mu_margin=p["mu_margin"],
    )
    log.info("atlas: %d non-monotone limits", int(ds.non_monotone.sum()))
    write_with_provenance(ds, snakemake.output[0], cfg, "atlas", "eq:laidNES, eq:defNewrhoml, eq:mitlimEps")  # noqa: F821

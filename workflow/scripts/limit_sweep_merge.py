"""Fig. 6 dots: one (system, eps) sweep from its mu chunks (the dataset one job would write)."""

import xarray as xr

from nes_repro.pipeline.io import read_dataset
from nes_repro.pipeline.job import logged, rule_config, write_with_provenance

cfg = rule_config(snakemake.params.cfg)  # noqa: F821
with logged(snakemake.log[0]) as log:  # noqa: F821
    chunks = [read_dataset(f) for f in snakemake.input.chunks]  # noqa: F821
    for c in chunks[1:]:
        for key in ("system", "eps"):
            if c.attrs[key] != chunks[0].attrs[key]:
                raise ValueError(f"chunks disagree on {key}: {c.attrs[key]!r} != {chunks[0].attrs[key]!r}")
    ds = xr.concat(chunks, dim="mu", combine_attrs="override").sortby("mu")
    keep = ("system", "eps", "search")
    ds.attrs = {k: chunks[0].attrs[k] for k in keep if k in chunks[0].attrs}
    log.info(
        "%s eps=%g: %d chunks, %d mu, %d simulations",
        ds.attrs["system"],
        ds.attrs["eps"],
        len(chunks),
        ds.sizes["mu"],
        int(ds.n_simulations.sum()),
    )
    write_with_provenance(ds, snakemake.output[0], cfg, "fig06", "eq:slowRealSlow2 / eq:airfiolnodim2a")  # noqa: F821

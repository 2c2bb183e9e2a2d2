"""Fig. 6 lines: zeroth-order, solved and asymptotic eps-corrected mitigation limits."""

from nes_repro.pipeline.analytics import analytic_limits_dataset
from nes_repro.pipeline.config import model_coefficients
from nes_repro.pipeline.io import read_dataset
from nes_repro.pipeline.job import logged, rule_config, write_with_provenance

cfg = rule_config(snakemake.params.cfg)  # noqa: F821
with logged(snakemake.log[0]):  # noqa: F821
    a, b, _, alpha = model_coefficients(read_dataset(snakemake.input.model), cfg)  # noqa: F821
    p = cfg["fig06"]
    ds = analytic_limits_dataset(a, b, alpha, p["eps"], p["n_mu_analytic"], p["mu_margin"])
    write_with_provenance(ds, snakemake.output[0], cfg, "fig06", "eq:laidNES, eq:defNewrhoml, eq:mitlimEps")  # noqa: F821

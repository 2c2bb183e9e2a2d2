"""Fig. 6 lines: zeroth-order, solved and asymptotic eps-corrected mitigation limits."""
from nes_repro.analytics import analytic_limits_dataset
from nes_repro.io import read_dataset
from nes_repro.pipeline import logged, write_with_provenance

cfg = snakemake.config  # noqa: F821
with logged(snakemake.log[0]):  # noqa: F821
    m = read_dataset(snakemake.input.model)  # noqa: F821
    a = complex(float(m.a_re), float(m.a_im))
    b = complex(float(m.b_re), float(m.b_im))
    alpha = cfg["nes"]["xi_h"] / float(m.omega) ** 2
    p = cfg["fig06"]
    ds = analytic_limits_dataset(a, b, alpha, p["eps"], p["n_mu_analytic"], p["mu_margin"])
    write_with_provenance(ds, snakemake.output[0], cfg, "fig06", "eq:laidNES, eq:defNewrhoml, eq:mitlimEps")  # noqa: F821

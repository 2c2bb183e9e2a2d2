"""Model set-up: Hopf point, omega, a, b of the wing (a, b do not depend on eps, zeta_h)."""

import numpy as np
import xarray as xr

from nes_repro.pipeline.analytics import reduction_dataset
from nes_repro.pipeline.config import reduction_from_config
from nes_repro.pipeline.job import logged, rule_config, write_with_provenance
from nes_repro.theory.reduction import critical_eigenpair

cfg = rule_config(snakemake.params.cfg)  # noqa: F821
with logged(snakemake.log[0]) as log:  # noqa: F821
    # a, b, omega and the Hopf point do not depend on eps or zeta_h: reduce with nominal
    # values and keep only the eps/zeta-independent quantities
    red = reduction_from_config(cfg, eps=1.0, zeta_h=0.0)
    ds = reduction_dataset(red).drop_vars(["mu", "alpha", "eps"])
    g = cfg["model"]
    theta = np.linspace(g["theta_min"], g["theta_max"], g["n_theta"])
    lam = np.array([critical_eigenpair(red.primary, t)[0] for t in theta])
    ds = ds.assign_coords(theta=xr.Variable(("theta",), theta, {"units": "1", "long_name": "Theta"}))
    ds["lambda1_re"] = xr.Variable(("theta",), lam.real, {"units": "1", "long_name": "Re lambda_1"})
    ds["lambda1_im"] = xr.Variable(("theta",), lam.imag, {"units": "1", "long_name": "Im lambda_1"})
    ds.attrs["note"] = "a, b, omega, sigma_hopf are independent of eps and zeta_h"
    log.info("Theta_Hopf=%.6f omega=%.6f a=%s b=%s", red.sigma_hopf, red.omega, red.a, red.b)
    write_with_provenance(
        ds, snakemake.output[0], cfg, "wing", "eq:rhodef, eq:matA, eq:slowcomplex2, eq:parammualp"
    )  # noqa: F821

"""Data made for the claims only (nes_repro.claims.data, nes_repro.claims.data_slow)."""

import time

from nes_repro.claims.data import (
    fig04_theory_dataset,
    fold_passage_dataset,
    paired_runs_dataset,
    smr_bound_dataset,
)
from nes_repro.claims.data_figures import EQUATIONS, datasets_from_config
from nes_repro.pipeline.config import nes_from_config, reduction_from_config, wing_from_config
from nes_repro.pipeline.io import read_dataset
from nes_repro.pipeline.job import logged, write_with_provenance
from nes_repro.pipeline.sweeps import regimes_dataset

cfg = snakemake.config  # noqa: F821
out = snakemake.output  # noqa: F821
with logged(snakemake.log[0]) as log:  # noqa: F821
    p = cfg["claims_data"]
    fp = p["fold_passage"]
    red = reduction_from_config(cfg, fp["eps"][0], fp["zeta_h"])
    write_with_provenance(
        fold_passage_dataset(red, fp["rho"], fp["eps"], fp["tau_end"], fp["dt"]),
        out.fold_passage,
        cfg,
        "claims_data",
        "eq:srAi1",
    )
    f4 = cfg["fig04"]
    primary = wing_from_config(cfg, xi_x=f4["xi_x"], xi_phi=f4["xi_phi"])
    th = fig04_theory_dataset(
        wing_from_config(cfg),
        lambda xi: nes_from_config(cfg, f4["eps"], f4["zeta_h"], xi_h=xi),
        f4["thetas"],
        p["fig04_xi_h"],
        f4["eps"],
    )
    log.info(
        "Fig. 4 thresholds: %s", {k: [float(x) for x in th[k].values] for k in ("rho_T", "rho_P", "rho_U")}
    )
    write_with_provenance(th, out.fig04_theory, cfg, "claims_data", "eq:rhodef, eq:exPF, defNewrhoml")
    nes5 = nes_from_config(cfg, f4["eps"], f4["zeta_h"], xi_h=cfg["nes"]["xi_h"])
    ds5 = regimes_dataset(primary, nes5, f4["thetas"], f4["t_end"], f4["dt"], f4["x0"])
    log.info("Fig. 4 regimes at xi_h = %g: %s", cfg["nes"]["xi_h"], list(ds5.regime.values))
    write_with_provenance(ds5, out.fig04_nespar, cfg, "claims_data", "eq:airfiolnodim")
    pr = p["paired"]
    ds = paired_runs_dataset(
        wing_from_config(cfg),
        nes_from_config(cfg, pr["eps"], pr["zeta_h"]),
        pr["rho_periodic"],
        pr["rho_relax"],
        pr["tau_end"],
        pr["dt"],
    )
    write_with_provenance(ds, out.paired_runs, cfg, "claims_data", "eq:slowcomplex2, eq:airfiolnodim2a")
    sb = p["smr_bound"]
    ds = smr_bound_dataset(red, sb["eps"], sb["mu"], sb["rho"], sb["tau_end"], sb["dt"])
    log.info("relaxing (mu x rho): %s", ds.relaxing.values.tolist())
    write_with_provenance(ds, out.smr_bound, cfg, "claims_data", "eq:rocond")
    cpu = time.process_time()
    sweeps = [read_dataset(f) for f in snakemake.input.sweeps]  # noqa: F821
    for name, ds in datasets_from_config(cfg, sweeps).items():
        write_with_provenance(ds, out[name], cfg, "claims_data", EQUATIONS[name])
    log.info("claims first listed as not checkable: %.2f CPU s", time.process_time() - cpu)

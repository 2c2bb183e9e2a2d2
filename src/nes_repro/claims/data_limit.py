"""Data for the claims first listed as not checkable, part 2 (rule ``claims_data``): the
full-order regimes just below and just above the full-order limit of Fig. 6 (section 5.2), and
the four datasets of the claims from the pipeline config (:func:`datasets_from_config`).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass

import numpy as np
import xarray as xr

from nes_repro.claims.data_slow import (
    BracketPoints,
    Se2Settings,
    SlowPartsSettings,
    coord,
    eps_terms_dataset,
    nearest_simulated_mu,
    se2_bound_dataset,
    slow_parts_dataset,
)
from nes_repro.model.structure import NES, PrimaryStructure
from nes_repro.pipeline.sweeps import regimes_dataset
from nes_repro.theory.reduction import ModalReduction

__all__ = ["Fig4RunSettings", "limit_regimes_dataset", "EQUATIONS", "datasets_from_config"]


@dataclass(frozen=True)
class Fig4RunSettings:
    """The full-order run protocol of Fig. 4 (config ``fig04``: ``t_end, dt, x0``)."""

    t_end: float
    dt: float
    x0: float


def limit_regimes_dataset(
    primary: PrimaryStructure,
    nes_of: Callable[[float, float], NES],
    reduction_of: Callable[[NES], ModalReduction],
    sweeps: dict[float, xr.Dataset],
    pts: BracketPoints,
    run: Fig4RunSettings,
) -> xr.Dataset:
    """Full-order regimes just below and just above the full-order limit of Fig. 6 (l. 1003).

    ``primary`` carries Fig. 4's cubic stiffnesses; ``nes_of(eps, mu)`` is the NES,
    ``reduction_of(nes)`` its reduction (rho -> Theta, eq:rhodef); the runs and their regimes
    are :func:`nes_repro.pipeline.sweeps.regimes_dataset` (with the no-NES reference run), at
    rho = ``rho_factor`` x the ends of the band of the full-order sweep ``sweeps[eps]``.
    """
    ref = sweeps[pts.eps[0]]
    idx = nearest_simulated_mu(ref.mu.values, pts.mu)
    mus = ref.mu.values[idx].astype(float)
    shape = (len(pts.eps), len(idx), 2)
    rho, theta = np.empty(shape), np.empty(shape)
    regime = np.empty(shape, dtype=object)
    detail = np.empty(shape, dtype=object)
    for i, e in enumerate(pts.eps):
        sw = sweeps[e]
        if not np.allclose(sw.mu.values[idx], mus, rtol=1e-12):
            raise ValueError(f"the full-order sweeps at eps = {pts.eps} do not share their mu grid")
        for j, k in enumerate(idx):
            nes = nes_of(float(e), float(mus[j]))
            red = reduction_of(nes)
            rho[i, j] = pts.rho_factor[0] * float(sw.rho_lo[k]), pts.rho_factor[1] * float(sw.rho_hi[k])
            theta[i, j] = [red.sigma(float(x)) for x in rho[i, j]]
            ds = regimes_dataset(primary, nes, list(theta[i, j]), run.t_end, run.dt, run.x0, n_out=2000)
            regime[i, j], detail[i, j] = ds.regime.values, ds.regime_detail.values
    dims = ("eps", "mu", "side")
    return xr.Dataset(
        {
            "rho": (dims, rho, {"long_name": "generalised bifurcation parameter", "units": "1"}),
            "theta": (dims, theta, {"long_name": "reduced flow speed Theta (eq:rhodef)", "units": "1"}),
            "regime": (dims, regime, {"long_name": "regime (nes_repro.simulate.regimes)"}),
            "regime_detail": (dims, detail, {"long_name": "reason for the regime"}),
        },
        coords={
            "eps": ("eps", *coord(pts.eps, "small parameter eps")),
            "mu": ("mu", *coord(mus, "NES damping mu (simulated mu of the full-order sweep)")),
            "side": (
                "side",
                np.array(["below", "above"], dtype=object),
                {"long_name": "side of the limit band"},
            ),
        },
        attrs={
            "rho_factor": list(pts.rho_factor),
            "primary_cubic": [float(x) for x in primary.cubic] if primary.cubic is not None else [],
            **{k: float(v) for k, v in asdict(run).items()},
        },
    )


#: Paper equations each dataset implements (its ``equation`` attribute).
EQUATIONS = {
    "eps_terms": "eq:slowcomplex, eq:slowcomplexb, eq:slowcomplex2",
    "se2_bound": "eq:slowRealSlow2, eqPFSFb, eq:N2",
    "slow_parts": "eq:slowRealSlow2, eq:CM00",
    "limit_regimes": "eq:airfiolnodim",
}


def datasets_from_config(cfg: dict, sweeps: Sequence[xr.Dataset]) -> dict[str, xr.Dataset]:
    """The four datasets of this module from the pipeline config and the Fig. 6 sweeps.

    ``cfg["claims_data"]`` holds the points, ``cfg["search"]`` the slow-flow protocol,
    ``cfg["fig05"]`` and ``cfg["fig04"]`` the runs of those figures.
    """
    from nes_repro.pipeline.config import nes_from_config, wing_from_config
    from nes_repro.pipeline.settings import search_settings
    from nes_repro.theory.reduction import critical_eigenpair, hopf_point, reduce_system

    c, f4, f5 = cfg["claims_data"], cfg["fig04"], cfg["fig05"]
    linear = wing_from_config(cfg)
    th = hopf_point(linear)
    omega = critical_eigenpair(linear, th)[0].imag

    def reduction_of_mu(mu: float, eps: float = 0.005) -> ModalReduction:
        # a and b do not depend on eps; the slow-flow systems take eps on their own
        return reduce_system(linear, nes_from_config(cfg, eps, mu * omega), th)

    def by_eps(system: str) -> dict[float, xr.Dataset]:
        return {float(s.attrs["eps"]): s for s in sweeps if s.attrs["system"] == system}

    slow = search_settings(cfg["search"], "slow")
    et, se, lr = c["eps_terms"], c["se2_bound"], c["limit_regimes"]
    f5_red = reduction_of_mu(f5["zeta_h"] / omega, f5["eps"])
    cubic = wing_from_config(cfg, xi_x=f4["xi_x"], xi_phi=f4["xi_phi"])
    return {
        "eps_terms": eps_terms_dataset(
            reduction_of_mu,
            by_eps("slow"),
            BracketPoints(tuple(et["eps"]), tuple(et["mu"]), tuple(et["rho_factor"])),
            slow,
        ),
        "se2_bound": se2_bound_dataset(
            reduction_of_mu,
            Se2Settings(se["eps"], tuple(se["mu"]), tuple(se["below"]), tuple(se["above"])),
            slow,
        ),
        "slow_parts": slow_parts_dataset(
            f5_red,
            f5_red.rho(f5["theta"]),
            SlowPartsSettings(
                tuple(c["slow_parts"]["eps"]), f5["s0"], f5["r0"], f5["delta0"], f5["tau_end"], f5["dt"]
            ),
        ),
        "limit_regimes": limit_regimes_dataset(
            cubic,
            lambda e, mu: nes_from_config(cfg, e, mu * omega),
            lambda nes: reduce_system(cubic, nes, th),
            by_eps("full"),
            BracketPoints(tuple(lr["eps"]), tuple(lr["mu"]), tuple(lr["rho_factor"])),
            Fig4RunSettings(f4["t_end"], f4["dt"], f4["x0"]),
        ),
    }

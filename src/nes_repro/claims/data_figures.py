"""Data for the claims first listed as not checkable, part 2 (rule ``claims_data``): the distance
of the slow parts of Fig. 5's trajectory from M_0 over eps, the full-order regimes just below and
just above the full-order limit of Fig. 6 (both section 5.2), and the four datasets of these claims
from the pipeline config (:func:`datasets_from_config`).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass

import numpy as np
import xarray as xr

from nes_repro.claims.data_slow import (
    BracketPoints,
    Se2Settings,
    bracket_rho,
    coord,
    eps_terms_dataset,
    se2_bound_dataset,
    side_coord,
)
from nes_repro.model.structure import NES, PrimaryStructure
from nes_repro.pipeline.sweeps import regimes_dataset
from nes_repro.simulate.integrate import simulate
from nes_repro.simulate.slow_flow import SlowFlowSystem
from nes_repro.theory.reduction import ModalReduction
from nes_repro.theory.zeroth_order import critical_manifold, fold_points, s_down, s_up

__all__ = [
    "SlowPartsSettings",
    "slow_part_distances",
    "slow_parts_dataset",
    "Fig4RunSettings",
    "limit_regimes_dataset",
    "EQUATIONS",
    "datasets_from_config",
]


@dataclass(frozen=True)
class SlowPartsSettings:
    """``claims_data.slow_parts`` with Fig. 5's run (``s0, r0, delta0, tau_end, dt``)."""

    eps: tuple[float, ...]
    s0: float
    r0: float
    delta0: float
    tau_end: float
    dt: float


def slow_part_distances(
    s: np.ndarray, r: np.ndarray, tau: np.ndarray, mu: float, alpha: float
) -> dict[str, tuple[float, int]]:
    """Largest ``|r - H(s)|`` over the slow parts of a trajectory, per attracting branch.

    Slow parts: samples in the middle half of the left branch between s^D and s^LF moving
    right, and of the right branch between s^RF and s^U moving left (the slow directions;
    the jumps cross these windows the other way).  Returns ``{branch: (distance, n_samples)}``.
    """
    fp = fold_points(mu, alpha)
    r = np.abs(r)  # the radial form's r is signed (docs/numerics.md)
    ds = np.gradient(s, tau)
    windows = {
        "left": (s_down(mu, alpha), fp["s_LF"], ds > 0),
        "right": (fp["s_RF"], s_up(mu, alpha), ds < 0),
    }
    out = {}
    for name, (lo, hi, moving) in windows.items():
        sel = moving & (s > lo + 0.25 * (hi - lo)) & (s < lo + 0.75 * (hi - lo))
        d = np.abs(r[sel] - critical_manifold(s[sel], mu, alpha))
        out[name] = (float(np.max(d)) if d.size else math.nan, int(d.size))
    return out


def slow_parts_dataset(red: ModalReduction, rho: float, st: SlowPartsSettings) -> xr.Dataset:
    """Distance of the slow parts of Fig. 5's trajectory from M_0 over eps (LaTeX line 991).

    eq:slowRealSlow2 (radial form) at fixed ``rho`` from Fig. 5's initial state, RK4 step
    ``st.dt`` (fast time) over ``st.tau_end`` (slow time), sampled every 1e-4 in slow time;
    :func:`slow_part_distances` per eps.
    """
    eps = np.asarray(st.eps, dtype=float)
    systems = [SlowFlowSystem(red.a, red.b, red.mu, red.alpha, float(e), rho, "radial") for e in eps]
    y0 = systems[0].initial_state(st.r0, st.s0, st.delta0)
    res = simulate(systems, y0, t_end=st.tau_end, dt=st.dt, sample_dt=[max(st.dt * e, 1e-4) for e in eps])
    d = np.full((eps.size, 2), np.nan)
    n = np.zeros((eps.size, 2), dtype=np.int64)
    for k in range(eps.size):
        run = res.run(k)
        for j, (dist, cnt) in enumerate(
            slow_part_distances(run["s"], run["r"], run["tau"], red.mu, red.alpha).values()
        ):
            d[k, j], n[k, j] = dist, cnt
    return xr.Dataset(
        {
            "distance": (
                ("eps", "branch"),
                d,
                {"long_name": "largest |r - H(s)| over the slow parts (eq:CM00)", "units": "1"},
            ),
            "n_samples": (("eps", "branch"), n, {"long_name": "samples in the slow parts", "units": "1"}),
        },
        coords={
            "eps": ("eps", *coord(eps, "small parameter eps")),
            "branch": (
                "branch",
                np.array(["left", "right"], dtype=object),
                {"long_name": "attracting branch of M_0 (middle half between landing and fold)"},
            ),
        },
        attrs={
            "rho": float(rho),
            "mu": red.mu,
            "alpha": red.alpha,
            **{k: float(v) for k, v in asdict(st).items() if k != "eps"},
        },
    )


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

    Parameters
    ----------
    primary : PrimaryStructure
        The wing with Fig. 4's cubic stiffnesses (a no-mitigation response is then an LCO).
    nes_of : callable
        ``(eps, mu) -> NES`` (eq:NESpar).
    reduction_of : callable
        ``NES -> ModalReduction``: maps rho to Theta (eq:rhodef).
    sweeps : dict
        The full-order limit sweeps of Fig. 6 by eps.
    pts : BracketPoints
        eps, target mu and rho factors (:func:`~nes_repro.claims.data_slow.bracket_rho`).
    run : Fig4RunSettings
        Fig. 4's run protocol.

    Returns
    -------
    xarray.Dataset
        ``rho``, ``theta``, ``regime`` and its reason over ``(eps, mu, side)``, from
        :func:`nes_repro.pipeline.sweeps.regimes_dataset` (with the no-NES reference runs).
    """
    _, mus, rho = bracket_rho(sweeps, pts)
    theta = np.empty_like(rho)
    regime, detail = np.empty(rho.shape, dtype=object), np.empty(rho.shape, dtype=object)
    for i, e in enumerate(pts.eps):
        for j, m in enumerate(mus):
            nes = nes_of(float(e), float(m))
            red = reduction_of(nes)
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
            "side": side_coord(),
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

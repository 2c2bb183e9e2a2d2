"""Data made for the claims only (rule ``claims_data``): what no figure needs.

* the fold passage over eps: ``s`` where the slow-flow trajectory crosses ``r = r^LF`` on its
  first approach to the left fold (the eps^(1/3) half of the scaling law, section 4);
* the regime thresholds the zeroth-order theory gives at the Fig. 4 parameters (section 3.4:
  trivial solution stable, stable fixed point on the left branch, mitigation limit), for the
  caption's xi_h and eq:NESpar's, and the Fig. 4 full-order runs at eq:NESpar's xi_h;
* slow flow against demodulated full-order runs (the averaged a, b of eq:slowcomplex2), in
  the periodic regime and in relaxation oscillations (SMR).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import xarray as xr

from nes_repro.model.rootfind import refine_root
from nes_repro.model.structure import NES, PrimaryStructure
from nes_repro.simulate.integrate import simulate
from nes_repro.simulate.jumps import detect_jumps
from nes_repro.simulate.slow_flow import SlowFlowSystem
from nes_repro.theory.reduction import ModalReduction, reduce_system, rho_of_sigma
from nes_repro.theory.scaling_law import airy_law_s, fold_scaling, rho_eps_U
from nes_repro.theory.zeroth_order import fixed_points, fold_points, rho_S, trivial_solution_stable

__all__ = [
    "fold_passage_dataset",
    "regime_thresholds",
    "fig04_theory_dataset",
    "paired_runs_dataset",
    "smr_bound_dataset",
]


def fold_passage_dataset(
    red: ModalReduction, rho: float, eps_values: Sequence[float], tau_end: float, dt: float
) -> xr.Dataset:
    """``s`` at the first upward crossing of ``r = r^LF`` (linear interpolation), per eps.

    The slow flow eq:slowRealSlow2 (``variant="radial"``) from Fig. 5's initial condition
    ``(s, r) = (0.15, 0.04)``, RK4 step ``dt`` in fast time, 40000 samples over ``tau_end``.
    The Airy law eq:srAi1 evaluated at ``r^LF`` is stored beside it.
    """
    eps_values = np.asarray(eps_values, dtype=float)
    systems = [SlowFlowSystem(red.a, red.b, red.mu, red.alpha, e, rho, "radial") for e in eps_values]
    y0 = systems[0].initial_state(0.04, 0.15)
    res = simulate(
        systems, y0, t_end=tau_end, dt=dt, sample_dt=[max(dt * e, tau_end / 40000) for e in eps_values]
    )
    fp = fold_points(red.mu, red.alpha)
    s_cross, s_law = [], []
    for k, e in enumerate(eps_values):
        run = res.run(k)
        r, s = run["r"], run["s"]
        i = int(np.argmax(r >= fp["r_LF"]))
        w = (fp["r_LF"] - r[i - 1]) / (r[i] - r[i - 1])
        s_cross.append(float(s[i - 1] + w * (s[i] - s[i - 1])))
        s_law.append(float(airy_law_s(fp["r_LF"], fold_scaling(rho, red.a, red.b, red.mu, red.alpha, e))))
    return xr.Dataset(
        {
            "s_cross": (
                "eps",
                np.array(s_cross),
                {"long_name": "s of the trajectory at r = r^LF", "units": "1"},
            ),
            "s_law": ("eps", np.array(s_law), {"long_name": "eq:srAi1 at r = r^LF", "units": "1"}),
        },
        coords={"eps": ("eps", eps_values, {"long_name": "small parameter eps", "units": "1"})},
        attrs={"s_LF": fp["s_LF"], "r_LF": fp["r_LF"], "rho": float(rho), "mu": red.mu, "alpha": red.alpha},
    )


def _rho_trivial(a: complex, b: complex, mu: float, eps: float, rho_max: float) -> float:
    lo, hi = -abs(rho_max) - 1.0, rho_max
    if trivial_solution_stable(hi, a, b, mu, eps):
        return hi
    while hi - lo > 1e-10:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if trivial_solution_stable(mid, a, b, mu, eps) else (lo, mid)
    return lo


def regime_thresholds(red: ModalReduction, eps: float) -> dict[str, float]:
    """The rho thresholds of the four regimes (section 3.4) in the zeroth-order theory.

    ``rho_T``: the trivial solution of eq:slowcomplex2 stops being stable (bisection to
    1e-10); ``rho_P``: the smaller fixed point s^e_1 (stable, eqPFSF) reaches the left fold
    s^LF, the end of the periodic range (Brent, xtol 1e-12); ``rho_U``: the mitigation limit
    rho^U_eps (defNewrhoml).
    """
    a, b, mu, alpha = red.a, red.b, red.mu, red.alpha
    s_lf = fold_points(mu, alpha)["s_LF"]

    def g(x: float) -> float:
        pair = [v for v in fixed_points(x, a, b, mu, alpha) if math.isfinite(v)]
        return min(pair) - s_lf if len(pair) == 2 else math.nan  # s^e_1 < s^e_2, both exist

    grid = np.linspace(min(0.0, rho_S(a, b, mu) - 10.0), rho_S(a, b, mu) * (1 - 1e-9), 2001)
    gv = np.array([g(x) for x in grid])
    ok = np.flatnonzero((gv[:-1] < 0) & (gv[1:] >= 0))
    rho_p = refine_root(g, grid[ok[0]], grid[ok[0] + 1], xtol=1e-12) if ok.size else math.nan
    rho_u = rho_eps_U(a, b, mu, alpha, eps)
    return {"rho_T": _rho_trivial(a, b, mu, eps, rho_u), "rho_P": float(rho_p), "rho_U": float(rho_u)}


def fig04_theory_dataset(
    primary: PrimaryStructure, nes_of_xi, thetas: Sequence[float], xi_values: Sequence[float], eps: float
) -> xr.Dataset:
    """rho of each Fig. 4 Theta and the regime thresholds, for each NES stiffness xi_h."""
    rows = {k: [] for k in ("rho_T", "rho_P", "rho_U")}
    rho_th = []
    for xi in xi_values:
        red = reduce_system(primary, nes_of_xi(xi))
        for k, v in regime_thresholds(red, eps).items():
            rows[k].append(v)
        rho_th.append([rho_of_sigma(primary, float(t), eps, red.omega) for t in thetas])
    v = {k: ("xi_h", np.array(x), {"long_name": k, "units": "1"}) for k, x in rows.items()}
    v["rho_theta"] = (
        ("xi_h", "theta"),
        np.array(rho_th),
        {"long_name": "rho of Theta (eq:rhodef)", "units": "1"},
    )
    return xr.Dataset(
        v,
        coords={
            "xi_h": ("xi_h", np.asarray(xi_values, float)),
            "theta": ("theta", np.asarray(thetas, float)),
        },
        attrs={"eps": float(eps)},
    )


def _paired(primary: PrimaryStructure, nes: NES, rho: float, t_end: float, dt: float):
    from nes_repro.simulate.full_order import full_order_system

    red = reduce_system(primary, nes)
    full = full_order_system(primary, nes, red.sigma(rho), red)
    sdt = 2 * math.pi * nes.eps
    rf = simulate(full, full.initial_state(0.05), t_end=t_end, dt=dt, sample_dt=sdt, bound=10.0).run(0)
    phi1, phi2 = full.slow_flow_phases(rf["y"][:1], rf["t"][:1])
    slow = SlowFlowSystem.from_reduction(red, rho)
    y0 = np.array([phi1[0].real, phi1[0].imag, phi2[0].real, phi2[0].imag])
    rs = simulate(slow, y0, t_end=t_end, dt=dt, sample_dt=sdt, bound=10.0).run(0)
    return red, rf, rs


def paired_runs_dataset(
    primary: PrimaryStructure, nes: NES, rho_periodic: float, rho_relax: float, t_end: float, dt: float
) -> xr.Dataset:
    """Slow flow (eq:slowcomplex2 with the averaged a, b) against the demodulated full order.

    Periodic case: mean ``r`` and ``s`` over ``tau > 2 t_end / 3``. Relaxation case: the
    jumps of both (:func:`nes_repro.simulate.jumps.detect_jumps`): count, mean period,
    mean ``r_jump`` and ``r_land`` after the first. Sampled once per slow period ``2 pi eps``.
    """
    _, rf, rs = _paired(primary, nes, rho_periodic, t_end, dt)
    late_f, late_s = rf["tau"] > 2 * t_end / 3, rs["tau"] > 2 * t_end / 3
    out = {
        "periodic_r": [float(np.mean(rf["r"][late_f])), float(np.mean(rs["r"][late_s]))],
        "periodic_s": [float(np.mean(rf["s_env"][late_f])), float(np.mean(rs["s"][late_s]))],
    }
    red, rf, rs = _paired(primary, nes, rho_relax, t_end, dt)
    ef = detect_jumps(rf["tau"], rf["r"], rf["s_env"], red.mu, red.alpha)
    es = detect_jumps(rs["tau"], rs["r"], rs["s"], red.mu, red.alpha)
    for key, f in (
        ("n_jumps", lambda ev: float(len(ev))),
        ("period", lambda ev: float(np.mean(np.diff([e.tau_jump for e in ev]))) if len(ev) > 2 else math.nan),
        ("r_jump", lambda ev: float(np.mean([e.r_jump for e in ev[1:]])) if len(ev) > 2 else math.nan),
        ("r_land", lambda ev: float(np.mean([e.r_land for e in ev[1:]])) if len(ev) > 2 else math.nan),
    ):
        out[f"relax_{key}"] = [f(ef), f(es)]
    return xr.Dataset(
        {k: ("system", np.array(v), {"long_name": k, "units": "1"}) for k, v in out.items()},
        coords={"system": ("system", np.array(["full", "slow"], dtype=object))},
        attrs={
            "rho_periodic": float(rho_periodic),
            "rho_relax": float(rho_relax),
            "t_end": float(t_end),
            "dt": float(dt),
            "eps": nes.eps,
        },
    )


def smr_bound_dataset(
    red: ModalReduction,
    eps: float,
    mus: Sequence[float],
    rhos: Sequence[float],
    tau_end: float,
    dt: float,
) -> xr.Dataset:
    """Slow flow eq:slowRealSlow2 over (mu, rho): does it relax (sustained large oscillation of r)?

    From ``(s, r) = (0.15, 0.04)``; RK4 step ``dt`` (fast time), bound |state| <= 10.  A run
    ``relaxing`` stays bounded, its mean ``r`` is steady (within 20 %, above 1e-2) from the
    third to the fourth quarter of the run and ``r`` varies by more than 20 % of its mean in
    each (a periodic regime or complete suppression settles, no mitigation escapes).
    """
    mus, rhos = np.asarray(mus, float), np.asarray(rhos, float)
    systems = [SlowFlowSystem(red.a, red.b, m, red.alpha, eps, r, "radial") for m in mus for r in rhos]
    y0 = systems[0].initial_state(0.04, 0.15)
    res = simulate(systems, y0, t_end=tau_end, dt=dt, sample_dt=0.01, bound=10.0, raise_on_nonfinite=False)
    relaxing = np.zeros((mus.size, rhos.size), dtype=bool)
    for k in range(len(systems)):
        run = res.run(k)
        r, tau = run["r"], run["tau"]
        if tau.size == 0 or tau[-1] < tau_end * (1 - 1e-6) or not np.all(np.isfinite(r)):
            continue
        q3 = r[(tau > tau_end / 2) & (tau <= 3 * tau_end / 4)]
        q4 = r[tau > 3 * tau_end / 4]
        m3, m4 = float(np.mean(q3)), float(np.mean(q4))
        sustained = m4 > 1e-2 and abs(m4 / m3 - 1) < 0.2  # neither decaying nor growing
        relaxing.flat[k] = bool(sustained and np.ptp(q3) > 0.2 * m3 and np.ptp(q4) > 0.2 * m4)
    return xr.Dataset(
        {
            "relaxing": (
                ("mu", "rho"),
                relaxing.astype(np.int8),
                {"long_name": "relaxation oscillations (1) or not (0)", "units": "1"},
            )
        },
        coords={"mu": ("mu", mus, {"units": "1"}), "rho": ("rho", rhos, {"units": "1"})},
        attrs={"eps": float(eps), "tau_end": float(tau_end), "dt": float(dt)},
    )

"""Simulation datasets of the pipeline (Fig. 2, 4, 5 runs, Fig. 6 sweeps, jump scaling).

Thin builders over the engine (:mod:`nes_repro.simulate.integrate`, :mod:`nes_repro.simulate.regimes`,
:mod:`nes_repro.simulate.limits`, :mod:`nes_repro.simulate.jumps`) returning self-describing datasets.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import xarray as xr

from nes_repro.model.errors import ParameterError
from nes_repro.model.structure import NES, PrimaryStructure
from nes_repro.pipeline.analytics import data_variable as _v
from nes_repro.pipeline.analytics import normal_form_reference
from nes_repro.simulate.full_order import FullOrderSystem
from nes_repro.simulate.integrate import simulate
from nes_repro.simulate.jumps import detect_jumps, measure_jump_scaling
from nes_repro.simulate.limit_search import LimitSettings
from nes_repro.simulate.limits import mitigation_limit, theory_seed
from nes_repro.simulate.regimes import classify_run
from nes_repro.simulate.slow_flow import NormalFormSystem, SlowFlowSystem
from nes_repro.theory.reduction import ModalReduction, reduce_system

__all__ = [
    "NON_MONOTONE_ATTRS",
    "ROUNDOFF_ATTRS",
    "N_SIMULATIONS_ATTRS",
    "normal_form_dataset",
    "regimes_dataset",
    "slow_flow_trajectory_dataset",
    "limit_sweep_dataset",
    "jump_scaling_dataset",
]

#: Attributes of the integer variables of a limit sweep (the float ones go through ``data_variable``).
NON_MONOTONE_ATTRS = {
    "units": "1",
    "long_name": "1 where the search found the harmless/harmful boundary non-monotone in rho, else 0",
}
ROUNDOFF_ATTRS = {
    "units": "1",
    "long_name": "1 where a round-off probe (a bracket end nudged by 1e-9) had the other verdict, else 0",
}
N_SIMULATIONS_ATTRS = {"units": "1", "long_name": "number of simulations the limit search ran"}


def normal_form_dataset(
    eps_hat: float, q0: float, v0: float, v_end: float, dt: float = 0.01, n_law: int = 800
) -> xr.Dataset:
    """Integrate eq:slowRealSlow3 from ``(q0, v0)`` up to ``v_end`` and the Airy law (Fig. 2).

    The run stops early when ``|q|`` exceeds 50 (the trajectory has left to infinity
    after the singularity).  ``dt`` is the RK4 step in the fast time ``v/eps_hat``.
    """
    if not v_end > v0:
        raise ParameterError(f"v_end={v_end} must exceed v0={v0}")
    sys_ = NormalFormSystem(eps_hat)
    res = simulate(
        sys_,
        sys_.initial_state(q0, v0),
        t_end=v_end - v0,
        dt=dt,
        sample_dt=(v_end - v0) / 4000,
        bound=50.0,
        time="slow",
    )
    run = res.run(0)
    q, v = run["y"][:, 0], run["y"][:, 1]
    v_sing = normal_form_reference(eps_hat, [])["v_sing"]
    v_law = np.linspace(v0, v_sing, n_law)[:-1]  # up to the first singularity of q_a*
    law = normal_form_reference(eps_hat, v_law)
    return xr.Dataset(
        {
            "q": _v(q, ("v",), "1", "q_a, RK4 integration", "eq:slowRealSlow3"),
            "q_star": _v(law["q_star"], ("v_law",), "1", "q_a*(v), Airy law", "eq:q1vAi1"),
        },
        coords={"v": _v(v, ("v",), "1", "v"), "v_law": _v(v_law, ("v_law",), "1", "v")},
        attrs={
            "eps_hat": eps_hat,
            "q0": q0,
            "v0": v0,
            "dt": dt,
            "v_zero": law["v_zero"],
            "v_sing": law["v_sing"],
            "status": int(res.status[0]),
        },
    )


def regimes_dataset(
    primary: PrimaryStructure,
    nes: NES,
    thetas: Sequence[float],
    t_end: float,
    dt: float,
    x0: float,
    n_out: int = 6000,
) -> xr.Dataset:
    """Full-order runs with and without the NES and their regimes (Fig. 4).

    Each run starts from heave ``x(0) = x0`` (rescaled), everything else at rest, and is
    integrated over ``t_end`` (wing time) with RK4 step ``dt``; the no-NES run sets the
    LCO reference amplitude for the ``no_mitigation`` test (docs/regimes.md).
    """
    red = reduce_system(primary, nes)
    thetas = [float(t) for t in thetas]
    y0 = np.zeros(2 * primary.n_dof + 2)
    y0[0] = x0
    with_nes = [FullOrderSystem.from_model(primary, nes, t, red, with_nes=True) for t in thetas]
    bare = [FullOrderSystem.from_model(primary, nes, t, red, with_nes=False) for t in thetas]
    sdt = t_end / n_out
    r_nes = simulate(with_nes, y0, t_end=t_end, dt=dt, sample_dt=sdt, time="fast")
    r_bare = simulate(bare, y0, t_end=t_end, dt=dt, sample_dt=sdt, time="fast")
    regimes, details = [], []
    n = min(int(r_nes.n_valid.min()), int(r_bare.n_valid.min()))
    x_nes = np.full((len(thetas), n), np.nan)
    x_bare = np.full_like(x_nes, np.nan)
    for b in range(len(thetas)):
        rb = r_bare.run(b)
        win = rb["tau"] >= 0.75 * rb["tau"][-1]
        ref = float(np.mean(rb["r_env"][win]))
        reg = classify_run(r_nes, b, reference_amplitude=ref)
        regimes.append(reg.regime)
        details.append(reg.reason)
        x_nes[b] = r_nes.run(b)["y"][:n, 0]
        x_bare[b] = rb["y"][:n, 0]
    t = r_nes.run(0)["t"][:n]
    return xr.Dataset(
        {
            "x_nes": _v(x_nes, ("theta", "t"), "1", "heave x with NES", "eq:airfiolnodim"),
            "x_bare": _v(x_bare, ("theta", "t"), "1", "heave x without NES", "eq:airfiolnodim"),
            "regime": xr.Variable(
                ("theta",),
                np.array(regimes, dtype=object),
                attrs={"long_name": "detected regime (nes_repro.simulate.regimes)"},
            ),
            "regime_detail": xr.Variable(
                ("theta",),
                np.array(details, dtype=object),
                attrs={"long_name": "reason for the detected regime (nes_repro.simulate.regimes)"},
            ),
        },
        coords={
            "theta": _v(thetas, ("theta",), "1", "reduced flow speed Theta"),
            "t": _v(t, ("t",), "1", "dimensionless wing time"),
        },
        attrs={
            "eps": nes.eps,
            "zeta_h": nes.damping,
            "xi_h": nes.stiffness,
            "m_h": nes.mass,
            # the primary's cubic stiffnesses (the wing's xi_x, xi_phi), none for a linear one
            "xi_primary": np.asarray(primary.cubic if primary.cubic is not None else [], dtype=float),
            "dt": dt,
            "t_end": t_end,
            "x0": x0,
        },
    )


def slow_flow_trajectory_dataset(
    red: ModalReduction,
    rho: float,
    s0: float,
    r0: float,
    delta0: float,
    tau_end: float,
    dt: float,
    variant: str = "radial",
    n_out: int = 20000,
) -> xr.Dataset:
    """eq:slowRealSlow2 from ``(s, r, Delta) = (s0, r0, delta0)`` and its jumps (Fig. 5).

    Attributes record the first landing on the left branch, the first jump and the
    first landing on the right branch (``r_land_first``), from
    :func:`nes_repro.simulate.jumps.detect_jumps`.
    """
    sf = SlowFlowSystem.from_reduction(red, rho, variant=variant)
    res = simulate(
        sf, sf.initial_state(r0, s0, delta0), t_end=tau_end, dt=dt, sample_dt=tau_end / n_out, time="slow"
    )
    run = res.run(0)
    tau, r, s = run["tau"], np.abs(run["r"]), run["s"]
    jumps = detect_jumps(tau, r, s, red.mu, red.alpha)
    if not jumps:
        raise ParameterError(f"no relaxation jump within tau_end={tau_end} at rho={rho}")
    first = jumps[0]
    # first landing on the left branch: s stops decreasing after the initial fast epoch
    i_land = int(np.argmax(np.diff(s) > 0)) if np.any(np.diff(s) > 0) else 0
    return xr.Dataset(
        {
            "r": _v(r, ("tau",), "1", "|phi1|", "eq:slowRealSlow2"),
            "s": _v(s, ("tau",), "1", "|phi2|", "eq:slowRealSlow2"),
            "jump_kind": xr.Variable(
                ("jump",),
                np.array(["left_to_right"] * len(jumps), dtype=object),
                attrs={"long_name": "direction of the jump between the branches of the critical manifold"},
            ),
            "r_jump": _v([j.r_jump for j in jumps], ("jump",), "1", "r where s crosses s^LF"),
            "r_land": _v([j.r_land for j in jumps], ("jump",), "1", "r on reaching the right branch"),
            "tau_jump": _v([j.tau_jump for j in jumps], ("jump",), "1", "slow time of the jump"),
        },
        coords={"tau": _v(tau, ("tau",), "1", "slow time tau = eps T")},
        attrs={
            "rho": rho,
            "mu": red.mu,
            "alpha": red.alpha,
            "eps": red.eps,
            # the physical operating point: the parameter at rho (eq:rhodef) and the NES damping
            "parameter_name": red.primary.parameter_name,
            "sigma": red.sigma(rho),
            "eta_h": red.nes.damping,
            "variant": variant,
            "dt": dt,
            "s0": s0,
            "r0": r0,
            "delta0": delta0,
            "tau_first_landing_left": float(tau[i_land]),
            "tau_first_jump": first.tau_jump,
            "r_land_first": first.r_land,
            "tau_cycle_end": float(jumps[1].tau_jump if len(jumps) > 1 else tau[-1]),
        },
    )


def limit_sweep_dataset(
    system: str,
    primary: PrimaryStructure,
    nes_for_mu,
    mus: Sequence[float],
    settings: LimitSettings,
    progress: bool | None = None,
) -> xr.Dataset:
    """Numerical mitigation limits over mu for one (system, eps) chunk (Fig. 6 dots).

    Parameters
    ----------
    system : {"slow", "full"}
    primary : PrimaryStructure
    nes_for_mu : callable
        ``mu -> (NES, ModalReduction)``.
    mus : sequence of float
    settings : LimitSettings

    Notes
    -----
    With ``settings.seeded`` each search starts from the previous mu's limit times the
    ratio of the theory's ``rho^U_eps`` at the two mu (the first from ``rho^U_eps``
    alone); the search grid is fixed (:mod:`nes_repro.simulate.seeded_search`), so for a
    monotone transition the limits do not depend on the seeds, hence not on how the mu
    values are split into jobs.
    """
    rows = []
    prev = None  # (limit, theory) of the previous mu: seeds the next search
    for m in mus:
        nes, red = nes_for_mu(float(m))
        theory = theory_seed(red) if settings.seeded else None
        seed = theory
        if prev is not None and math.isfinite(prev[0]):
            # the previous limit, carried along the theory's trend when both exist
            seed = prev[0] * theory / prev[1] if theory is not None and prev[1] is not None else prev[0]
        res = mitigation_limit(system, primary, nes, settings, reduction=red, progress=progress, seed=seed)
        rows.append(res)
        prev = (res.rho_limit, theory)
    mus = np.asarray(mus, dtype=float)
    f = lambda name: np.array([getattr(r, name) for r in rows], dtype=float)  # noqa: E731
    band = np.array([r.band for r in rows], dtype=float).reshape(-1, 2)
    lo, hi = band[:, 0], band[:, 1]
    return xr.Dataset(
        {
            "rho_limit": _v(f("rho_limit"), ("mu",), "1", "last harmless rho"),
            "rho_harmful": _v(f("rho_harmful"), ("mu",), "1", "first harmful rho"),
            "rho_lo": _v(lo, ("mu",), "1", "lower end of the harmless/harmful band"),
            "rho_hi": _v(hi, ("mu",), "1", "upper end of the harmless/harmful band"),
            # the published name of the variable (the wing's Theta), read by the atlas and figures
            "theta_limit": _v(f("sigma_limit"), ("mu",), "1", "Theta at the limit"),
            "non_monotone": xr.Variable(
                ("mu",), np.array([r.non_monotone for r in rows], dtype="i1"), attrs=NON_MONOTONE_ATTRS
            ),
            "roundoff_sensitive": xr.Variable(
                ("mu",), np.array([r.roundoff_sensitive for r in rows], dtype="i1"), attrs=ROUNDOFF_ATTRS
            ),
            "n_simulations": xr.Variable(
                ("mu",), np.array([r.n_simulations for r in rows], dtype="i8"), attrs=N_SIMULATIONS_ATTRS
            ),
            "wall_s": _v(f("wall_s"), ("mu",), "s", "wall time of the search"),
        },
        coords={"mu": _v(mus, ("mu",), "1", "NES damping mu", "eq:parammualp")},
        attrs={
            "system": system,
            "eps": float(rows[0].eps) if rows else math.nan,
            "search": {k: getattr(settings, k) for k in settings.__dataclass_fields__},
        },
    )


def jump_scaling_dataset(
    red: ModalReduction, rho: float, eps_values: Sequence[float], **kwargs
) -> xr.Dataset:
    """First-jump positions over eps and the fitted exponents (the eps^(2/3) law)."""
    js = measure_jump_scaling(red.a, red.b, red.mu, red.alpha, rho, eps_values, **kwargs)
    return xr.Dataset(
        {
            "r_jump": _v(js.r_jump, ("eps",), "1", "r where s crosses s^LF"),
            "r_mid": _v(js.r_mid, ("eps",), "1", "r at mid-jump"),
            "r_land": _v(js.r_land, ("eps",), "1", "r on reaching the right branch"),
            "r0_pred": _v(js.r0_pred, ("eps",), "1", "r^0 (Airy law)", "eq:rinfty"),
            "rinf_pred": _v(js.rinf_pred, ("eps",), "1", "r^inf (Airy law)", "eq:rinfty"),
        },
        coords={"eps": _v(js.eps, ("eps",), "1", "small parameter eps")},
        attrs={
            "r_LF": js.r_LF,
            "rho": rho,
            "mu": red.mu,
            "alpha": red.alpha,
            "exponent_jump": js.fit_jump.exponent,
            "exponent_mid": js.fit_mid.exponent,
            "variant": js.variant,
            "dt": js.dt,
        },
    )

"""Full-order validation of a design: the simulated mitigation limit next to the predicted one."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from nes_repro.model.errors import ParameterError
from nes_repro.model.structure import NES, PrimaryStructure
from nes_repro.model.structure_spec import check_mu_range
from nes_repro.theory.reduction import ModalReduction, reduce_system
from nes_repro.theory.scaling_law import rho_eps_U

__all__ = [
    "auto_validation_mu",
    "VALIDATION_KEYS",
    "VALIDATION_TOLERANCE",
]

#: Keys added by ``validate=True``.
VALIDATION_KEYS = (
    "rho_limit_sim",
    "sigma_limit_sim",
    "rho_limit_sim_bracket",
    "sigma_limit_sim_bracket",
    "validation",
)


# --------------------------------------------------------------------------------------
# Full-order validation
# --------------------------------------------------------------------------------------


#: Relative deviation ``|rho_sim - rho_pred| / rho_pred`` below which the simulation
#: confirms the predicted limit.
VALIDATION_TOLERANCE = 0.05


def _f(x: Any) -> float | None:
    """JSON-safe float (``None`` for nan/inf/None)."""
    if x is None:
        return None
    x = float(x)
    return x if math.isfinite(x) else None


def _sigma(red: ModalReduction, rho: float | None, warnings: list[str]) -> float | None:
    if rho is None or not math.isfinite(rho):
        return None
    try:
        return red.sigma(rho)
    except ParameterError as err:
        msg = str(err)
        if msg not in warnings:
            warnings.append(msg)
        return None


def auto_validation_mu(lo: float, hi: float, mu_design: float, n: int = 4) -> list[float]:
    """``n`` values of mu spread over ``[lo, hi]`` for the simulated points of the plot.

    Interior points of ``linspace(lo, hi, n + 2)``, dropping any within ``(hi - lo)/20``
    of ``mu_design`` (which is always simulated).
    """
    pts = np.linspace(lo, hi, n + 2)[1:-1]
    return [float(m) for m in pts if abs(m - mu_design) > (hi - lo) / 20.0]


def _simulated_limit(
    primary: PrimaryStructure, red: ModalReduction, mu: float, nes0: NES, settings: Any
) -> dict[str, Any]:
    from nes_repro.simulate.limits import mitigation_limit

    nes = NES(
        eps=nes0.eps,
        mass=nes0.mass,
        damping=mu * red.omega,
        stiffness=nes0.stiffness,
        A=nes0.A,
        B_tilde=nes0.B_tilde,
    )
    red_mu = reduce_system(primary, nes, red.sigma_hopf)
    res = mitigation_limit("full", primary, nes, settings, red_mu, progress=False)
    warnings: list[str] = []
    rho_l, rho_h = res.rho_limit, res.rho_harmful
    s_l = _sigma(red_mu, rho_l, warnings) if math.isfinite(rho_l) else None
    s_h = _sigma(red_mu, rho_h, warnings) if math.isfinite(rho_h) else None
    rho_pred = rho_eps_U(red_mu.a, red_mu.b, mu, red_mu.alpha, red_mu.eps)
    return {
        "mu": mu,
        "rho": _f(rho_l),
        "rho_bracket": [_f(rho_l), _f(rho_h)],
        "sigma": _f(s_l),
        "sigma_bracket": [_f(s_l), _f(s_h)],
        "rho_predicted": _f(rho_pred),
        "non_monotone": bool(res.non_monotone),
        "band": [_f(x) for x in res.band],
        "n_simulations": int(res.n_simulations),
        "wall_s": float(res.wall_s),
        "message": "; ".join([m for m in [res.message, *warnings] if m]),
        "settings": res.to_dict()["settings"],
    }


def _validate(
    primary: PrimaryStructure,
    red: ModalReduction,
    out: dict[str, Any],
    nes_opt: NES,
    extra_mu: Sequence[float] | None,
    options: dict[str, Any],
) -> dict[str, Any]:
    """Full-order mitigation limits at ``mu_design`` (and ``extra_mu``), side by side."""
    from nes_repro.simulate.limit_search import LimitSettings

    opts = dict(options)
    tol = float(opts.pop("tolerance", VALIDATION_TOLERANCE))
    try:
        settings = LimitSettings(**opts)
    except TypeError as err:
        raise ParameterError(f"validation_options: {err}") from None
    mu_d = out["mu_design"]
    lo, hi = out["mu_range"]
    if extra_mu is None:
        extra_mu = auto_validation_mu(lo, hi, mu_d)
    for m in extra_mu:
        check_mu_range((m / 2, m), "validate_mu")  # 0 < m < 1/sqrt(3)
    main = _simulated_limit(primary, red, mu_d, nes_opt, settings)
    points = [main] + [_simulated_limit(primary, red, float(m), nes_opt, settings) for m in extra_mu]
    points.sort(key=lambda p: p["mu"])
    rho_p = out["rho_eps_U_max"]
    rho_s = main["rho"]
    notes = []
    if out["optimum"] != "interior":
        notes.append(f"no interior optimum: validated at the boundary-adjacent mu={mu_d:.6g}")
    if main["non_monotone"]:
        notes.append(
            "harmless and harmful values of rho interleave (band "
            f"{main['band']}): the limit is the first transition"
        )
    if rho_s is None:
        verdict, dev, mdev = "inconclusive", None, None
        notes.append("the full-order search found no harmless -> harmful transition: " + main["message"])
    else:
        dev = (rho_s - rho_p) / rho_p
        side = (
            "conservative: the NES does better than predicted"
            if dev >= 0
            else "non-conservative: the NES does worse than predicted"
        )
        verdict = (
            f"confirmed (|deviation| = {abs(dev):.1%} <= {tol:.0%})"
            if abs(dev) <= tol
            else f"refuted (deviation {dev:+.1%}, {side})"
        )
        mdev = None
        if main["sigma"] is not None and out["sigma_margin"]:
            mdev = (main["sigma"] - out["sigma_hopf"]) / out["sigma_margin"] - 1.0
    sim_pts = [p for p in points if p["rho"] is not None]
    best = max(sim_pts, key=lambda p: p["rho"]) if sim_pts else None
    if best is not None and best["mu"] != mu_d and rho_s is not None and best["rho"] > rho_s:
        notes.append(
            f"among the simulated points the best is mu={best['mu']:.4g} "
            f"(rho={best['rho']:.4g} > {rho_s:.4g} at mu_design)"
        )
    val = {
        "mu": mu_d,
        "rho_predicted": rho_p,
        "rho_simulated": rho_s,
        "relative_deviation": _f(dev),
        "sigma_predicted": out["sigma_limit"],
        "sigma_simulated": main["sigma"],
        "sigma_margin_predicted": out["sigma_margin"],
        "sigma_margin_simulated": (None if main["sigma"] is None else main["sigma"] - out["sigma_hopf"]),
        "margin_relative_deviation": _f(mdev),
        "tolerance": tol,
        "verdict": verdict,
        "conservative": None if dev is None else bool(dev >= 0),
        "non_monotone": main["non_monotone"],
        "notes": notes,
        "best_simulated": None
        if best is None
        else {"mu": best["mu"], "rho": best["rho"], "sigma": best["sigma"]},
        "points": points,
        "system": "full-order (linear primary + NES, eq:systprotec4), nes_repro.simulate.limits",
    }
    return {
        "rho_limit_sim": rho_s,
        "sigma_limit_sim": main["sigma"],
        "rho_limit_sim_bracket": main["rho_bracket"],
        "sigma_limit_sim_bracket": main["sigma_bracket"],
        "validation": val,
    }

"""NES design for any unstable structure: ``nes-repro design``.

Given a linear primary structure that loses stability through a Hopf bifurcation
(:class:`~nes_repro.model.PrimaryStructure`, e.g. from a structure file,
:mod:`nes_repro.structure_io`) and the attachment ``A``, ``B~`` of a purely cubic NES,
:func:`design`

1. finds the Hopf point ``sigma_Hopf``, ``omega`` and the slow-flow coefficients ``a``,
   ``b`` (:func:`~nes_repro.reduction.reduce_system`; the reduction does not depend on
   the NES damping or stiffness);
2. computes the mitigation limit against ``mu = eta_h / omega`` at zeroth order
   (eq:laidNES: ``rho^U_0`` below ``mu*``, ``rho^S`` above) and with the eps-correction of
   the scaling law (eq:defNewrhoml), in rho units and in units of the physical parameter
   ``sigma`` (eq:rhodef inverted along the eigenvalue curve);
3. maximises both over ``mu`` (``mu^opt_0``, ``mu^opt_eps``) and reports the optimal NES
   damping, its physical value and the sigma margin over the bare structure's Hopf point;
4. optionally (``validate=True``) runs the full-order mitigation-limit search of
   :mod:`nes_repro.limits` at the optimum and reports the simulated limit next to the
   predicted one.

The mitigation limit in rho units does not depend on the NES stiffness ``k_h``: the slow
flow is invariant under ``phi -> phi / sqrt(alpha)``, so ``xi_h`` only sets the amplitude of
the mitigated regimes (``s, r ~ 1 / sqrt(alpha)``), and it enters the full-order runs.

Every failure that would otherwise give a wrong number raises :class:`DesignError` (a
:class:`~nes_repro.model.ParameterError`, so the command line exits with status 2 and one
line): the first instability is not a Hopf bifurcation or involves two modes, the NES
does not see the unstable mode, or no mu gives a mitigation limit beyond the Hopf point.
An optimum at the end of the mu range (no interior maximum, e.g. ``mu^opt >= 1/sqrt(3)``)
is not an error: ``mu_eps_opt`` is then ``None``, ``optimum == "boundary"``, a warning says
so, and the boundary-adjacent ``mu_design`` is the value reported and validated.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import tempfile
from typing import Any, Callable, Sequence

import numpy as np
from scipy.optimize import minimize_scalar

from .model import NES, ParameterError, PrimaryStructure, check_positive
from .predict import predict
from .reduction import ModalReduction, growth_rate, hopf_point, reduce_system
from .scaling import mu_eps_opt_asymptotic, rho_eps_U
from .slowflow import (
    MU_MAX,
    mitigation_limit_zeroth_order,
    mu0_opt,
    mu_star,
    rho0_U,
    rho_S,
)
from .structure_io import StructureSpec, check_mu_range, load_structure

__all__ = [
    "DesignError",
    "DEFAULT_MU_RANGE",
    "DESIGN_KEYS",
    "design",
    "design_structure",
    "write_design_pdf",
    "write_design_json",
    "add_design_parser",
    "auto_validation_mu",
    "VALIDATION_KEYS",
    "VALIDATION_TOLERANCE",
]

#: Default search interval of mu: the one of :func:`nes_repro.scaling.mu_eps_opt`,
#: strictly inside ``(0, 1/sqrt 3)`` where the fold points exist (eq:rocond).
DEFAULT_MU_RANGE = (1e-3, MU_MAX * (1.0 - 1e-3))

#: Keys always present in the result of :func:`design` (values may be ``None``).
DESIGN_KEYS = (
    "system", "parameter_name", "n_dof", "eps", "m_h", "xi_h", "alpha",
    "sigma_hopf", "theta_hopf", "omega", "growth_slope", "a_re", "a_im", "b_re", "b_im",
    "mu_range", "mu_star", "mu0_opt", "mu0_opt_closed_form", "rho0_U_max", "sigma0_limit",
    "mu_eps_opt", "mu_eps_opt_asym", "optimum", "mu_design", "rho_eps_U_max",
    "sigma_limit", "sigma_margin", "sigma_margin_percent", "zeta_h", "c_h_tilde",
    "m_h_tilde", "k_h_tilde", "at_optimum", "curve", "validated", "warnings",
)

#: Keys added by ``validate=True``.
VALIDATION_KEYS = (
    "rho_limit_sim", "sigma_limit_sim", "rho_limit_sim_bracket", "sigma_limit_sim_bracket",
    "validation",
)


class DesignError(ParameterError):
    """The structure or the NES admits no meaningful design; the message says why."""


def _f(x: Any) -> float | None:
    """JSON-safe float (``None`` for nan/inf/None)."""
    if x is None:
        return None
    x = float(x)
    return x if math.isfinite(x) else None


def _maximise(
    f: Callable[[float], float], lo: float, hi: float, n_grid: int
) -> tuple[float, float, str, np.ndarray, np.ndarray]:
    """Maximise ``f`` on ``[lo, hi]``: grid search, then bounded Brent refinement.

    ``f`` may be ``nan`` where it is undefined; the maximum is searched on the finite
    values.

    Returns
    -------
    x, f(x), where, grid, values
        ``where`` is ``"interior"``, ``"upper"`` / ``"lower"`` (maximum at an end of the
        interval, ``f`` still increasing towards it), ``"upper_domain"`` /
        ``"lower_domain"`` (maximum next to values of mu where ``f`` is undefined) or
        ``"none"`` (``f`` undefined on the whole grid).
    """
    grid = np.linspace(lo, hi, n_grid)
    vals = np.array([f(x) for x in grid], dtype=float)
    fin = np.isfinite(vals)
    if not np.any(fin):
        return math.nan, math.nan, "none", grid, vals
    k = int(np.nanargmax(vals))
    h = 1e-7 * (hi - lo)
    if k == n_grid - 1 and not f(hi - h) > vals[k]:
        return hi, float(vals[k]), "upper", grid, vals
    if k == 0 and not f(lo + h) > vals[k]:
        return lo, float(vals[k]), "lower", grid, vals
    if k < n_grid - 1 and not fin[k + 1]:
        return float(grid[k]), float(vals[k]), "upper_domain", grid, vals
    if k > 0 and not fin[k - 1]:
        return float(grid[k]), float(vals[k]), "lower_domain", grid, vals
    a_, b_ = grid[max(k - 1, 0)], grid[min(k + 1, n_grid - 1)]
    res = minimize_scalar(lambda x: -f(x), bounds=(a_, b_), method="bounded",
                          options={"xatol": 1e-10})
    x = float(res.x)
    fx = f(x)
    if not fx >= vals[k]:
        x, fx = float(grid[k]), float(vals[k])
    return x, float(fx), "interior", grid, vals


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


def _boundary_message(where: str, x: float, lo: float, hi: float, order: str,
                      default: bool, a_re: float) -> str:
    rng = f"[{lo:.6g}, {hi:.6g}]"
    if where == "upper":
        if default:
            return (
                f"{order}: no interior optimum: the mitigation limit still increases at "
                f"mu={hi:.6g}, next to 1/sqrt(3)={MU_MAX:.6f} (mu^opt would need "
                "mu >= 1/sqrt(3), where the critical manifold has no folds, eq:rocond); "
                "the boundary-adjacent mu is used"
            )
        return (f"{order}: maximum at the upper end mu={hi:.6g} of the mu range {rng}; "
                "widen the range")
    if where == "lower":
        if default:
            return (
                f"{order}: no interior optimum: the mitigation limit decreases with mu from "
                f"mu={lo:.6g} on; the NES acts through its added mass (a_R={a_re:.4g}) and "
                "its damping only reduces the limit; the boundary-adjacent mu is used"
            )
        return (f"{order}: maximum at the lower end mu={lo:.6g} of the mu range {rng}; "
                "widen the range")
    side = "above" if where == "upper_domain" else "below"
    return (
        f"{order}: maximum at mu={x:.6g}, next to values of mu ({side}) where "
        "eq:defNewrhoml has no root (f^LF <= 0: the slow flow does not reach the fold); "
        "no interior optimum of the eps-corrected limit"
    )


def design(
    primary: PrimaryStructure,
    A: Sequence[float] | np.ndarray,
    B_tilde: Sequence[float] | np.ndarray,
    eps: float,
    m_h: float = 1.0,
    xi_h: float = 1.0,
    mu_range: tuple[float, float] | None = None,
    validate: bool = False,
    n_mu: int = 61,
    validate_mu: Sequence[float] | None = None,
    validation_options: dict[str, Any] | None = None,
) -> dict[str, Any]:
    """Optimal NES for ``primary`` and its predicted (and optionally simulated) limit.

    Parameters
    ----------
    primary : PrimaryStructure
        Linear primary structure; ``primary.sigma_range`` is scanned for the Hopf point.
    A, B_tilde : (N,) array_like
        NES influence vectors (``w = h - A x``; NES force ``B~ (...)`` on the primary).
    eps : float
        Small parameter, ``m~_h = eps m_h``.
    m_h : float
        Rescaled NES mass.
    xi_h : float
        NES cubic stiffness ``k_h`` (does not change the limit in rho; used for
        ``alpha = k_h / omega^2`` and the simulations).
    mu_range : (float, float), optional
        Search interval of ``mu``, inside ``(0, 1/sqrt 3)``; default
        :data:`DEFAULT_MU_RANGE`.
    validate : bool
        Run the full-order mitigation-limit search at ``mu_design`` (and ``validate_mu``).
    n_mu : int
        Number of grid points of the limit curves.
    validate_mu : sequence of float, optional
        Additional values of mu to simulate (points on the curve); default
        :func:`auto_validation_mu` (4 values spread over the range); ``()`` for none.
    validation_options : dict, optional
        Fields of :class:`nes_repro.limits.LimitSettings` for the full-order search, and
        ``tolerance`` (default :data:`VALIDATION_TOLERANCE`) of the verdict.

    Returns
    -------
    dict
        JSON-ready; keys :data:`DESIGN_KEYS` (+ :data:`VALIDATION_KEYS` when validated).
        ``at_optimum`` holds the :func:`~nes_repro.predict.predict` output at the optimum
        (fold point, Airy-law constants, ...); ``curve`` the limit curves against mu.

    Raises
    ------
    DesignError
        First instability not a Hopf bifurcation, two unstable modes, NES not coupled to
        the unstable mode, or no mitigation for any mu in the range.
    ParameterError
        For invalid inputs (naming the parameter).
    """
    eps = check_positive("eps", eps)
    m_h = check_positive("m_h", m_h)
    xi_h = check_positive("xi_h", xi_h)
    if not (isinstance(n_mu, int) and n_mu >= 5):
        raise ParameterError(f"n_mu must be an integer >= 5, got {n_mu!r}")
    default_range = mu_range is None
    lo, hi = DEFAULT_MU_RANGE if default_range else check_mu_range(mu_range, "mu_range")
    warnings: list[str] = []
    name = primary.name
    pname = primary.parameter_name

    # 1. Hopf point and reduction (independent of the NES damping and stiffness)
    try:
        sigma_h = hopf_point(primary)
    except ParameterError as err:
        raise DesignError(f"{name}: {err}") from None
    nes0 = NES(eps=eps, mass=m_h, damping=0.0, stiffness=xi_h, A=A, B_tilde=B_tilde)
    red = reduce_system(primary, nes0, sigma_h)
    omega = red.omega
    a, b = red.a, red.b
    alpha = xi_h / omega**2
    n = primary.n_dof
    rU = red.r1[:n]
    seen = abs(nes0.A @ rU) / (np.linalg.norm(nes0.A) * np.linalg.norm(rU))
    if seen < 1e-8:
        raise DesignError(
            f"{name}: the NES does not see the unstable mode: A r1 = 0 (|A r1|/(|A||r1|)="
            f"{seen:.2g}), it is attached at a node of the mode; move it (change A)"
        )
    hd = 1e-6 * max(1.0, abs(sigma_h))
    slope = (growth_rate(primary, sigma_h + hd) - growth_rate(primary, sigma_h - hd)) / (2 * hd)

    # 2. limit curves against mu
    def rho_eps(mu: float) -> float:
        return rho_eps_U(a, b, mu, alpha, eps)

    mu_opt, rho_max, where, grid, rho_eps_grid = _maximise(rho_eps, lo, hi, n_mu)
    rho0_grid = np.array([mitigation_limit_zeroth_order(a, b, m) for m in grid])
    mu0, rho0_max, where0, _, _ = _maximise(lambda m: rho0_U(a, b, m), lo, hi, 400)
    mu0_cf = mu0_opt(a, b)
    if not rho0_max > 0:
        raise DesignError(
            f"{name}: no mitigation: the best zeroth-order limit rho^U_0={rho0_max:.4g} "
            f"(at mu={mu0:.4g}) is not beyond the Hopf point (rho <= 0); with a_R="
            f"{a.real + 0.0:.4g} the NES cannot delay the instability. Attach it elsewhere "
            "(A, B~)"
        )
    if where0 != "interior":
        warnings.append(_boundary_message(where0, mu0, lo, hi, "zeroth order",
                                          default_range, a.real))
    elif not math.isfinite(mu0_cf):
        warnings.append(
            "the closed form eq:muopt0 is undefined for this b "
            f"(b = {_complex_str(b.real, b.imag)}; it needs b_I > 0); mu0_opt is the "
            "numeric maximiser of rho^U_0"
        )
    elif abs(mu0_cf - mu0) > 1e-6:
        warnings.append(
            f"closed form eq:muopt0 gives mu={mu0_cf:.8g}, the numeric maximiser of "
            f"rho^U_0 is {mu0:.8g}; the numeric value is used"
        )
    if where == "none":
        raise DesignError(
            f"{name}: eq:defNewrhoml has no root for any mu in [{lo:.6g}, {hi:.6g}] "
            "(f^LF <= 0 below the zeroth-order limit: the eps-corrected scaling law does not "
            f"apply); zeroth order alone gives rho^U_0={rho0_max:.4g} at mu={mu0:.4g}"
        )
    if where != "interior":
        warnings.append(_boundary_message(where, mu_opt, lo, hi, "eps-corrected",
                                          default_range, a.real))
    if not rho_max > 0:
        raise DesignError(
            f"{name}: no mitigation: the best eps-corrected limit rho^U_eps={rho_max:.4g} "
            f"(at mu={mu_opt:.4g}) is not beyond the Hopf point (rho <= 0); a_R="
            f"{a.real:.4g}. Attach the NES elsewhere (A, B~) or reduce m_h"
        )
    mu_design = float(mu_opt)
    ms = mu_star(a, b)

    # 3. physical values at the design point
    nes_opt = NES(eps=eps, mass=m_h, damping=mu_design * omega, stiffness=xi_h, A=A,
                  B_tilde=B_tilde)
    red_opt = reduce_system(primary, nes_opt, sigma_h)
    sig_lim = _sigma(red, rho_max, warnings)
    sig0_lim = _sigma(red, rho0_max, warnings) if math.isfinite(rho0_max) else None
    pred = predict(primary, nes_opt, rho=rho_max, reduction=red_opt, with_optimum=False)
    at_opt = {k: pred.get(k) for k in (
        "mu", "rho", "sigma", "s_LF", "r_LF", "s_U", "rho_S", "rho0_U", "rho0_star",
        "a1", "a2", "f_LF", "Kinf", "r_inf", "eps_hat", "rho_eps_U", "rho_eps_U_asym",
    )}
    for w in pred.get("warnings", []):
        warnings.append(f"at the optimum: {w}")
    try:
        mu_asym = mu_eps_opt_asymptotic(a, b, alpha, eps) if where0 == "interior" else None
    except ParameterError:
        mu_asym = None
    sigma_curve0 = [_f(_sigma(red, r, warnings)) if math.isfinite(r) else None
                    for r in rho0_grid]
    sigma_curve = [_f(_sigma(red, r, warnings)) if math.isfinite(r) else None
                   for r in rho_eps_grid]
    margin = None if sig_lim is None else sig_lim - sigma_h
    out: dict[str, Any] = {
        "system": name,
        "parameter_name": pname,
        "n_dof": n,
        "eps": eps, "m_h": m_h, "xi_h": xi_h, "alpha": alpha,
        "sigma_hopf": sigma_h, "theta_hopf": sigma_h,
        "omega": omega,
        "growth_slope": slope,
        "a_re": a.real, "a_im": a.imag, "b_re": b.real, "b_im": b.imag,
        "mu_range": [lo, hi],
        "mu_star": _f(ms),
        "mu0_opt": _f(mu0) if where0 == "interior" else None,
        "mu0_opt_closed_form": _f(mu0_cf),
        "rho0_U_max": _f(rho0_max),
        "sigma0_limit": _f(sig0_lim),
        "mu_eps_opt": mu_design if where == "interior" else None,
        "mu_eps_opt_asym": _f(mu_asym),
        "optimum": "interior" if where == "interior" else "boundary",
        "mu_design": mu_design,
        "rho_eps_U_max": rho_max,
        "sigma_limit": _f(sig_lim),
        "sigma_margin": _f(margin),
        "sigma_margin_percent": (
            _f(100.0 * margin / abs(sigma_h)) if margin is not None and sigma_h != 0 else None
        ),
        "zeta_h": mu_design * omega,
        "c_h_tilde": eps * m_h * mu_design * omega,
        "m_h_tilde": eps * m_h,
        "k_h_tilde": m_h * xi_h,
        "at_optimum": at_opt,
        "curve": {
            "mu": [float(x) for x in grid],
            "rho0": [_f(x) for x in rho0_grid],
            "rho_eps": [_f(x) for x in rho_eps_grid],
            "sigma0": sigma_curve0,
            "sigma_eps": sigma_curve,
            "rho_S": [_f(rho_S(a, b, m)) for m in grid],
        },
        "validated": False,
        "warnings": warnings,
    }
    if validate:
        out.update(_validate(primary, red, out, nes_opt,
                             None if validate_mu is None else list(validate_mu),
                             validation_options or {}))
        out["validated"] = True
    return out


def design_structure(spec: StructureSpec, eps: float, *, m_h: float | None = None,
                     xi_h: float | None = None, mu_range: tuple[float, float] | None = None,
                     validate: bool = False, **kwargs: Any) -> dict[str, Any]:
    """:func:`design` for a :class:`~nes_repro.structure_io.StructureSpec`.

    ``m_h``, ``xi_h`` and ``mu_range`` default to the values of the structure file.
    """
    out = design(
        spec.primary, spec.A, spec.B_tilde, eps,
        m_h=spec.m_h if m_h is None else m_h,
        xi_h=spec.xi_h if xi_h is None else xi_h,
        mu_range=spec.mu_range if mu_range is None else mu_range,
        validate=validate, **kwargs,
    )
    out["source"] = spec.source
    return out


# --------------------------------------------------------------------------------------
# Full-order validation
# --------------------------------------------------------------------------------------


#: Relative deviation ``|rho_sim - rho_pred| / rho_pred`` below which the simulation
#: confirms the predicted limit.
VALIDATION_TOLERANCE = 0.05


def auto_validation_mu(lo: float, hi: float, mu_design: float, n: int = 4) -> list[float]:
    """``n`` values of mu spread over ``[lo, hi]`` for the simulated points of the plot.

    Interior points of ``linspace(lo, hi, n + 2)``, dropping any within ``(hi - lo)/20``
    of ``mu_design`` (which is always simulated).
    """
    pts = np.linspace(lo, hi, n + 2)[1:-1]
    return [float(m) for m in pts if abs(m - mu_design) > (hi - lo) / 20.0]


def _simulated_limit(primary: PrimaryStructure, red: ModalReduction, mu: float,
                     nes0: NES, settings: Any) -> dict[str, Any]:
    from .limits import mitigation_limit

    nes = NES(eps=nes0.eps, mass=nes0.mass, damping=mu * red.omega,
              stiffness=nes0.stiffness, A=nes0.A, B_tilde=nes0.B_tilde)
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


def _validate(primary: PrimaryStructure, red: ModalReduction, out: dict[str, Any],
              nes_opt: NES, extra_mu: Sequence[float] | None,
              options: dict[str, Any]) -> dict[str, Any]:
    """Full-order mitigation limits at ``mu_design`` (and ``extra_mu``), side by side."""
    from .limits import LimitSettings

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
    points = [main] + [_simulated_limit(primary, red, float(m), nes_opt, settings)
                       for m in extra_mu]
    points.sort(key=lambda p: p["mu"])
    rho_p = out["rho_eps_U_max"]
    rho_s = main["rho"]
    notes = []
    if out["optimum"] != "interior":
        notes.append(f"no interior optimum: validated at the boundary-adjacent mu={mu_d:.6g}")
    if main["non_monotone"]:
        notes.append("harmless and harmful values of rho interleave (band "
                     f"{main['band']}): the limit is the first transition")
    if rho_s is None:
        verdict, dev, mdev = "inconclusive", None, None
        notes.append("the full-order search found no harmless -> harmful transition: "
                     + main["message"])
    else:
        dev = (rho_s - rho_p) / rho_p
        side = ("conservative: the NES does better than predicted" if dev >= 0 else
                "non-conservative: the NES does worse than predicted")
        verdict = (f"confirmed (|deviation| = {abs(dev):.1%} <= {tol:.0%})" if abs(dev) <= tol
                   else f"refuted (deviation {dev:+.1%}, {side})")
        mdev = None
        if main["sigma"] is not None and out["sigma_margin"]:
            mdev = (main["sigma"] - out["sigma_hopf"]) / out["sigma_margin"] - 1.0
    sim_pts = [p for p in points if p["rho"] is not None]
    best = max(sim_pts, key=lambda p: p["rho"]) if sim_pts else None
    if best is not None and best["mu"] != mu_d and rho_s is not None and best["rho"] > rho_s:
        notes.append(f"among the simulated points the best is mu={best['mu']:.4g} "
                     f"(rho={best['rho']:.4g} > {rho_s:.4g} at mu_design)")
    val = {
        "mu": mu_d,
        "rho_predicted": rho_p,
        "rho_simulated": rho_s,
        "relative_deviation": _f(dev),
        "sigma_predicted": out["sigma_limit"],
        "sigma_simulated": main["sigma"],
        "sigma_margin_predicted": out["sigma_margin"],
        "sigma_margin_simulated": (None if main["sigma"] is None
                                   else main["sigma"] - out["sigma_hopf"]),
        "margin_relative_deviation": _f(mdev),
        "tolerance": tol,
        "verdict": verdict,
        "conservative": None if dev is None else bool(dev >= 0),
        "non_monotone": main["non_monotone"],
        "notes": notes,
        "best_simulated": None if best is None else {"mu": best["mu"], "rho": best["rho"],
                                                     "sigma": best["sigma"]},
        "points": points,
        "system": "full-order (linear primary + NES, eq:systprotec4), nes_repro.limits",
    }
    return {
        "rho_limit_sim": rho_s,
        "sigma_limit_sim": main["sigma"],
        "rho_limit_sim_bracket": main["rho_bracket"],
        "sigma_limit_sim_bracket": main["sigma_bracket"],
        "validation": val,
    }


# --------------------------------------------------------------------------------------
# Output: PDF and JSON
# --------------------------------------------------------------------------------------

#: Metadata that make the PDF byte-identical between runs.
PDF_METADATA = {"CreationDate": None, "ModDate": None, "Producer": None,
                "Creator": "nes-repro design"}


def _atomic_write(path: str, write: Callable[[str], None]) -> None:
    directory = os.path.dirname(os.path.abspath(path))
    os.makedirs(directory, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=directory, suffix=os.path.splitext(path)[1])
    os.close(fd)
    try:
        write(tmp)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def write_design_json(result: dict[str, Any], path: str) -> None:
    """Write ``result`` as indented JSON (atomically)."""
    def w(tmp: str) -> None:
        with open(tmp, "w", encoding="utf-8") as fh:
            json.dump(result, fh, indent=2)
            fh.write("\n")

    _atomic_write(path, w)


def _fmt(x: Any, spec: str = ".6g") -> str:
    return "n/a" if x is None else format(x, spec)


def _complex_str(re_: float, im: float) -> str:
    """``a_re +a_im j`` with round-off zeros shown as 0 (no ``-0.000000``)."""
    scale = max(abs(re_), abs(im), 1e-300)
    re_ = 0.0 if abs(re_) < 1e-12 * scale else re_
    im = 0.0 if abs(im) < 1e-12 * scale else im
    return f"{re_:.6f} {im:+.6f} j"


def write_design_pdf(result: dict[str, Any], path: str) -> None:
    """One-page PDF: mitigation limit against mu (rho and sigma units) and a summary.

    Zeroth-order limit (eq:laidNES), eps-corrected limit (eq:defNewrhoml), the optima and,
    when validated, the simulated limits with their brackets.  Deterministic output.
    """
    from matplotlib.figure import Figure

    r = result
    p = r["parameter_name"]
    c = r["curve"]
    mu = np.array(c["mu"], dtype=float)

    def arr(key: str) -> np.ndarray:
        return np.array([np.nan if v is None else v for v in c[key]], dtype=float)

    fig = Figure(figsize=(11.69, 8.27), layout="constrained")
    gs = fig.add_gridspec(2, 2, height_ratios=[3.1, 1.2])
    ax_r = fig.add_subplot(gs[0, 0])
    ax_s = fig.add_subplot(gs[0, 1])
    ax_t = fig.add_subplot(gs[1, :])
    ax_t.axis("off")
    fig.suptitle(
        f"NES design for '{r['system']}' ({r['n_dof']} DOF), eps = {r['eps']:g}, "
        f"m_h = {r['m_h']:g}, xi_h = {r['xi_h']:g}", fontsize=13,
    )
    val = r.get("validation") or {}
    pts = val.get("points", [])
    for ax, k0, ke, unit, ref in (
        (ax_r, "rho0", "rho_eps", r"$\rho$", 0.0),
        (ax_s, "sigma0", "sigma_eps", f"{p}", r["sigma_hopf"]),
    ):
        ax.axhline(ref, color="0.55", lw=0.9, ls=":",
                   label=f"bare structure: Hopf point ({p} = {r['sigma_hopf']:.5g})")
        ax.plot(mu, arr(k0), color="tab:blue", ls="--", lw=1.6,
                label="zeroth order (eq:laidNES)")
        ax.plot(mu, arr(ke), color="tab:red", lw=2.0,
                label=rf"$\epsilon$-corrected (eq:defNewrhoml)")
        key_y = "rho" if ax is ax_r else "sigma"
        if r.get("mu0_opt") is not None:
            y0 = r["rho0_U_max"] if ax is ax_r else r["sigma0_limit"]
            if y0 is not None:
                ax.plot([r["mu0_opt"]], [y0], "o", color="tab:blue", ms=6, mfc="white",
                        label=rf"$\mu^{{opt}}_0$ = {r['mu0_opt']:.4f}")
        yd = r["rho_eps_U_max"] if ax is ax_r else r["sigma_limit"]
        if yd is not None:
            lab = (rf"$\mu^{{opt}}_\epsilon$ = {r['mu_design']:.4f}" if r["optimum"] == "interior"
                   else rf"boundary $\mu$ = {r['mu_design']:.4f} (no interior optimum)")
            ax.plot([r["mu_design"]], [yd], "o", color="tab:red", ms=7, label=lab)
        first = True
        for pt in pts:
            y = pt.get(key_y)
            lo_, hi_ = pt.get(key_y + "_bracket") or (None, None)
            if y is None:
                continue
            yerr = None
            if lo_ is not None and hi_ is not None:
                yerr = [[max(y - lo_, 0.0)], [max(hi_ - y, 0.0)]]
            ax.errorbar([pt["mu"]], [y], yerr=yerr, fmt="s", color="k", ms=6, capsize=3,
                        label="full-order simulation" if first else None, zorder=5)
            first = False
        if r.get("mu_star") is not None:
            ax.axvline(r["mu_star"], color="0.3", lw=0.8, ls="-.")
            ax.annotate(r"$\mu^*$", (r["mu_star"], 0.97), xycoords=("data", "axes fraction"),
                        xytext=(3, 0), textcoords="offset points", fontsize=10)
        ax.axvline(MU_MAX, color="0.3", lw=0.8)
        ax.annotate(r"$1/\sqrt{3}$", (MU_MAX, 0.90), xycoords=("data", "axes fraction"),
                    xytext=(-30, 0), textcoords="offset points", fontsize=10, va="top")
        ax.set_xlim(0.0, MU_MAX * 1.01)
        ax.set_xlabel(r"NES damping $\mu = \eta_h / \omega$")
        ax.set_ylabel(f"mitigation limit ({unit})" if ax is ax_r else
                      f"mitigation limit ({p})")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="lower right")
    ax_r.set_title(r"generalised bifurcation parameter $\rho = \lambda_R / (\epsilon\omega)$",
                   fontsize=10)
    ax_s.set_title(f"physical parameter {p}", fontsize=10)

    col1 = [
        "bare structure",
        f"  {p}_Hopf   = {r['sigma_hopf']:.6f}",
        f"  omega      = {r['omega']:.6f}",
        f"  dRe(l)/d{p} = {r['growth_slope']:.4g}",
        f"  a = {_complex_str(r['a_re'], r['a_im'])}",
        f"  b = {_complex_str(r['b_re'], r['b_im'])}",
    ]
    col2 = [
        "mitigation limit",
        f"  zeroth order: mu0_opt = {_fmt(r['mu0_opt'], '.5f')}",
        f"    rho0 = {_fmt(r['rho0_U_max'], '.4f')},  {p} = {_fmt(r['sigma0_limit'], '.5f')}",
        (f"  eps-corrected: mu_eps_opt = {r['mu_design']:.5f}" if r["optimum"] == "interior"
         else f"  eps-corrected: boundary mu = {r['mu_design']:.5f}"),
        f"    rho_eps = {r['rho_eps_U_max']:.4f},  {p} = {_fmt(r['sigma_limit'], '.5f')}",
        f"    margin over Hopf: {_fmt(r['sigma_margin'], '.5f')}"
        f" ({_fmt(r['sigma_margin_percent'], '.3g')} %)",
    ]
    if r.get("validated"):
        col2.append(
            f"  simulated: rho = {_fmt(r.get('rho_limit_sim'), '.4f')},  {p} = "
            f"{_fmt(r.get('sigma_limit_sim'), '.5f')}"
        )
        col2.append(f"    {val.get('verdict', '')}")
    else:
        col2.append("  simulated: not run (use --validate)")
    col3 = [
        "optimal NES (rescaled / unscaled)",
        f"  eta_h = zeta_h = mu omega = {r['zeta_h']:.5f}",
        f"  c~_h = eps m_h eta_h = {r['c_h_tilde']:.4g}",
        f"  m~_h = eps m_h = {r['m_h_tilde']:.4g}",
        f"  k_h = {r['xi_h']:.4g},  k~_h = m_h k_h = {r['k_h_tilde']:.4g}",
        f"  alpha = k_h/omega^2 = {r['alpha']:.4g}",
        f"  mu* = {_fmt(r['mu_star'], '.4f')}",
    ]
    for x, col in ((0.0, col1), (0.30, col2), (0.66, col3)):
        ax_t.text(x, 1.0, "\n".join(col), family="monospace", fontsize=9, va="top",
                  transform=ax_t.transAxes, linespacing=1.35)
    notes = list(r.get("warnings", []))[:3]
    if notes:
        import textwrap

        lines = []
        for w in notes:
            lines += textwrap.wrap("note: " + w, 170)
        ax_t.text(0.0, 0.0, "\n".join(lines[:6]), fontsize=7.5, va="bottom", color="0.25",
                  transform=ax_t.transAxes)

    def w(tmp: str) -> None:
        fig.savefig(tmp, format="pdf", metadata={**PDF_METADATA,
                                                 "Title": f"NES design: {r['system']}"})

    _atomic_write(path, w)


# --------------------------------------------------------------------------------------
# Command line
# --------------------------------------------------------------------------------------


def _print_summary(r: dict[str, Any]) -> None:
    p = r["parameter_name"]
    rows = [
        (f"{p}_Hopf", r["sigma_hopf"]), ("omega", r["omega"]),
        ("a", _complex_str(r["a_re"], r["a_im"])), ("b", _complex_str(r["b_re"], r["b_im"])),
        ("mu_star", r["mu_star"]), ("mu0_opt", r["mu0_opt"]), ("rho0_U_max", r["rho0_U_max"]),
        (f"{p}0_limit", r["sigma0_limit"]), ("mu_eps_opt", r["mu_eps_opt"]),
        ("optimum", r["optimum"]), ("mu_design", r["mu_design"]),
        ("rho_eps_U_max", r["rho_eps_U_max"]), (f"{p}_limit", r["sigma_limit"]),
        (f"{p}_margin", r["sigma_margin"]), ("margin_percent", r["sigma_margin_percent"]),
        ("zeta_h", r["zeta_h"]), ("c_h_tilde", r["c_h_tilde"]),
    ]
    if r.get("validated"):
        rows += [("rho_limit_sim", r.get("rho_limit_sim")),
                 (f"{p}_limit_sim", r.get("sigma_limit_sim")),
                 ("verdict", (r.get("validation") or {}).get("verdict"))]
    for k, v in rows:
        if isinstance(v, float):
            v = f"{v:.10g}"
        print(f"{k:>16} = {v}")
    for w in r["warnings"]:
        print(f"warning: {w}")


def _cmd_design(args: argparse.Namespace) -> int:
    from .cli import require

    require("--eps", args.eps, positive=True)
    require("--xi-h", args.xi_h, positive=True)
    require("--mh", args.mh, positive=True)
    mu_range = None
    if args.mu_range is not None:
        mu_range = check_mu_range(args.mu_range, "--mu-range")
    spec = load_structure(args.system)
    result = design_structure(spec, args.eps, m_h=args.mh, xi_h=args.xi_h,
                              mu_range=mu_range, validate=args.validate)
    stem = f"design_{spec.name}"
    json_path = os.path.join(args.out, stem + ".json")
    pdf_path = os.path.join(args.out, stem + ".pdf")
    result["outputs"] = {"json": json_path, "pdf": pdf_path}
    write_design_json(result, json_path)
    write_design_pdf(result, pdf_path)
    if args.json:
        print(json.dumps(result, indent=2))
    else:
        _print_summary(result)
        print(f"wrote {pdf_path} and {json_path}")
    return 0


def add_design_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Register ``nes-repro design`` on an argparse subparsers object."""
    from .cli import _num

    p = subparsers.add_parser(
        "design",
        help="optimal NES for a structure file (Hopf point, a, b, mu_opt, limits)",
        description="Design the NES of a structure file: Hopf point, slow-flow "
                    "coefficients, zeroth-order and eps-corrected mitigation limits against "
                    "mu, optimal NES damping; --validate adds full-order simulations.",
    )
    p.add_argument("--system", required=True, metavar="FILE",
                   help="structure YAML (see docs/design.md, config/systems/)")
    p.add_argument("--eps", required=True, type=_num, metavar="E", help="small parameter")
    p.add_argument("--mu-range", nargs=2, type=_num, metavar=("LO", "HI"), default=None,
                   help="search interval of mu inside (0, 1/sqrt(3))")
    p.add_argument("--xi-h", type=_num, default=None,
                   help="NES cubic stiffness k_h (default: the file's nes.xi_h)")
    p.add_argument("--mh", type=_num, default=None,
                   help="rescaled NES mass m_h (default: the file's nes.m_h)")
    p.add_argument("--validate", action="store_true",
                   help="full-order simulations of the mitigation limit at the optimum")
    p.add_argument("--json", action="store_true", help="print the JSON result")
    p.add_argument("--out", default=os.path.join("results", "design"), metavar="DIR",
                   help="output directory of design_<name>.pdf/.json (default results/design)")
    p.set_defaults(func=_cmd_design)
    return p

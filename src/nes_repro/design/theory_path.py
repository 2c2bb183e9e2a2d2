"""The theory's design: Hopf point, reduction, limit curves against mu and their optima.

The optima are found by a one-dimensional maximiser over mu (grid search, then bounded
Brent), whose maximum at an end of the mu range is reported with its reason.  This is the
fast path of :func:`nes_repro.design.optimise.design` (steps 1-3 of its
docstring): no simulation, a few hundred evaluations of eq:laidNES and eq:defNewrhoml.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from nes_repro.design.report import complex_str
from nes_repro.design.result import TheoryPart
from nes_repro.design.validate import json_float, limit_sigma
from nes_repro.model.brent import bounded_minimum
from nes_repro.model.errors import ParameterError
from nes_repro.model.structure import NES, PrimaryStructure, check_light_nes
from nes_repro.model.structure_spec import is_lagrangian
from nes_repro.theory.coefficient_drift import (
    CoefficientCurves,
    coefficient_curves,
    with_frozen_coefficients,
    with_mu,
)
from nes_repro.theory.mechanism import MODE_SEPARATION_MIN, check_mechanism, other_modes_separation
from nes_repro.theory.predict import predict
from nes_repro.theory.reduction import ModalReduction, growth_rate, hopf_point, reduce_system
from nes_repro.theory.roots import solve_rho_eps_U
from nes_repro.theory.scaling_law import mu_eps_opt_asymptotic, rho_eps_U
from nes_repro.theory.zeroth_order import (
    MU_MAX,
    mitigation_limit_zeroth_order,
    mu0_opt,
    mu_star,
    rho0_U,
    rho_S,
)

__all__ = ["DesignError", "TheoryCurves", "reduce_for_design", "theory_curves", "theory_result"]

#: Keys of the :func:`~nes_repro.theory.predict.predict` output kept as ``at_optimum``.
AT_OPTIMUM_KEYS = (
    "mu",
    "rho",
    "sigma",
    "s_LF",
    "r_LF",
    "s_U",
    "rho_S",
    "rho0_U",
    "rho0_star",
    "a1",
    "a2",
    "f_LF",
    "Kinf",
    "r_inf",
    "eps_hat",
    "rho_eps_U",
    "rho_eps_U_asym",
    "rho_f0",
    "rho0_limit",
    "rho0_U_branch",
    "paper_mechanism",
    "paper_mechanism_reason",
)


class DesignError(ParameterError):
    """The structure or the NES admits no meaningful design; the message says why."""


@dataclass(frozen=True)
class TheoryCurves:
    """The theory's limit curves against mu on ``[lo, hi]`` and their maxima."""

    grid: np.ndarray
    rho_eps: np.ndarray
    rho0: np.ndarray
    mechanism: tuple[bool, ...]
    mu_opt: float
    rho_max: float
    where: str
    mu0: float
    rho0_max: float
    where0: str
    mu0_cf: float
    eps_law: bool


def reduce_for_design(
    primary: PrimaryStructure,
    A: Sequence[float] | np.ndarray,
    B_tilde: Sequence[float] | np.ndarray,
    eps: float,
    m_h: float,
    xi_h: float,
) -> tuple[ModalReduction, float]:
    """Hopf point and the single-mode reduction (NES damping 0: ``a, b`` do not depend on it).

    Returns ``(reduction, growth slope d Re lambda_1 / d sigma at the Hopf point)``.
    """
    name = primary.name
    try:
        sigma_h = hopf_point(primary)
    except ParameterError as err:
        raise DesignError(f"{name}: {err}") from None
    check_light_nes(primary, A, eps, m_h)
    nes0 = NES(eps=eps, mass=m_h, damping=0.0, stiffness=xi_h, A=A, B_tilde=B_tilde)
    red = reduce_system(primary, nes0, sigma_h)
    rU = red.r1[: primary.n_dof]
    seen = abs(nes0.A @ rU) / (np.linalg.norm(nes0.A) * np.linalg.norm(rU))
    if seen < 1e-8:
        raise DesignError(
            f"{name}: the NES does not see the unstable mode: A r1 = 0 (|A r1|/(|A||r1|)="
            f"{seen:.2g}), it is attached at a node of the mode; move it (change A)"
        )
    hd = 1e-6 * max(1.0, abs(sigma_h))
    slope = (growth_rate(primary, sigma_h + hd) - growth_rate(primary, sigma_h - hd)) / (2 * hd)
    return red, float(slope)


def _mechanism_on_grid(red: ModalReduction, grid: np.ndarray, rho: np.ndarray) -> tuple[bool, ...]:
    """:func:`~nes_repro.theory.mechanism.check_reduction`'s flag at each mu of the grid.

    The single-mode premise is checked once, up to the largest limit on the grid (the
    widest parameter range any mu uses): the eigenvalues do not depend on mu.  The
    coefficient drift is solved for each mu where every other condition holds, to a
    relative tolerance of 1e-6 in sigma (the flag compares it with a 5 % threshold), on
    coefficients interpolated along sigma (:func:`~nes_repro.theory.coefficient_drift.coefficient_curves`,
    computed where the interpolants do not converge).
    """
    fin = rho[np.isfinite(rho)]
    top = float(np.max(fin)) if fin.size else None
    premise = other_modes_separation(red, top)[0] >= MODE_SEPARATION_MIN
    curves = _drift_curves(red, top) if premise else None
    flags = []
    for mu, r in zip(grid, rho):
        rp = float(r) if math.isfinite(r) else None
        chk = check_mechanism(red.a, red.b, float(mu), red.alpha, red.eps, rho_pred=rp)
        ok = premise and chk.applies
        if ok:
            ok = with_frozen_coefficients(chk, with_mu(red, float(mu)), 1e-6, curves).applies
        flags.append(bool(ok))
    return tuple(flags)


def _drift_curves(red: ModalReduction, top: float | None) -> CoefficientCurves | None:
    """The coefficients along sigma up to three times the largest limit's distance (one set for
    every mu: a few dozen eigen-solves instead of some twenty per mu)."""
    if top is None or not top > 0:
        return None
    try:
        s_top = red.sigma(top)
    except ParameterError:
        return None
    return coefficient_curves(red, red.sigma_hopf + 3.0 * (s_top - red.sigma_hopf))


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
    res = bounded_minimum(lambda x: -f(x), a_, b_, xatol=1e-10)
    x = float(res.x)
    fx = f(x)
    if not fx >= vals[k]:
        x, fx = float(grid[k]), float(vals[k])
    return x, float(fx), "interior", grid, vals


def _boundary_message(
    where: str, x: float, lo: float, hi: float, order: str, default: bool, a_re: float
) -> str:
    rng = f"[{lo:.6g}, {hi:.6g}]"
    if where == "upper":
        if default:
            return (
                f"{order}: no interior optimum: the mitigation limit still increases at "
                f"mu={hi:.6g}, next to 1/sqrt(3)={MU_MAX:.6f} (mu^opt would need "
                "mu >= 1/sqrt(3), where the critical manifold has no folds, eq:rocond); "
                "the boundary-adjacent mu is used"
            )
        return f"{order}: maximum at the upper end mu={hi:.6g} of the mu range {rng}; widen the range"
    if where == "lower":
        if default:
            return (
                f"{order}: no interior optimum: the mitigation limit decreases with mu from "
                f"mu={lo:.6g} on; the NES acts through its added mass (a_R={a_re:.4g}) and "
                "its damping only reduces the limit; the boundary-adjacent mu is used"
            )
        return f"{order}: maximum at the lower end mu={lo:.6g} of the mu range {rng}; widen the range"
    side = "above" if where == "upper_domain" else "below"
    return (
        f"{order}: maximum at mu={x:.6g}, next to values of mu ({side}) where "
        "eq:defNewrhoml has no root (f^LF <= 0: the slow flow does not reach the fold); "
        "no interior optimum of the eps-corrected limit"
    )


def theory_curves(
    red: ModalReduction, lo: float, hi: float, n_mu: int, default_range: bool, warnings: list[str]
) -> TheoryCurves:
    """Zeroth-order and eps-corrected limits on a mu grid, their maxima, the mechanism flag."""
    a, b, alpha, eps = red.a, red.b, red.alpha, red.eps
    name = red.primary.name
    mu_opt, rho_max, where, grid, rho_eps_grid = _maximise(
        lambda m: rho_eps_U(a, b, m, alpha, eps), lo, hi, n_mu
    )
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
        warnings.append(_boundary_message(where0, mu0, lo, hi, "zeroth order", default_range, a.real))
    elif not math.isfinite(mu0_cf):
        warnings.append(
            "mu0_opt is the numeric maximiser of rho^U_0 (the paper's closed form eq:muopt0 needs "
            f"b_I > 0, here b = {complex_str(b.real, b.imag)}); nothing to change in the design"
        )
    elif abs(mu0_cf - mu0) > 1e-6:
        warnings.append(
            f"closed form eq:muopt0 gives mu={mu0_cf:.8g}, the numeric maximiser of "
            f"rho^U_0 is {mu0:.8g}; the numeric value is used"
        )
    eps_law = where != "none"
    if not eps_law:
        # not an input error: the eps-corrected law has no root for this structure; the
        # design falls back on the zeroth-order optimum and says why
        why = solve_rho_eps_U(a, b, float(mu0), alpha, eps).reason
        warnings.append(
            f"rho_eps_U_max, sigma_limit, mu_eps_opt: eq:defNewrhoml has no root for any mu in "
            f"[{lo:.6g}, {hi:.6g}] (at mu={mu0:.4g}: {why}); the design point is the "
            f"zeroth-order optimum, rho^U_0={rho0_max:.4g} at mu={mu0:.4g}"
        )
        mu_opt, rho_max = float(mu0), math.nan
    elif where != "interior":
        warnings.append(_boundary_message(where, mu_opt, lo, hi, "eps-corrected", default_range, a.real))
    if eps_law and not rho_max > 0:
        raise DesignError(
            f"{name}: no mitigation: the best eps-corrected limit rho^U_eps={rho_max:.4g} "
            f"(at mu={mu_opt:.4g}) is not beyond the Hopf point (rho <= 0); a_R="
            f"{a.real:.4g}. Attach the NES elsewhere (A, B~) or reduce m_h"
        )
    mech = _mechanism_on_grid(red, grid, rho_eps_grid if eps_law else rho0_grid)
    return TheoryCurves(
        grid,
        rho_eps_grid,
        rho0_grid,
        mech,
        float(mu_opt),
        float(rho_max),
        where,
        float(mu0),
        float(rho0_max),
        where0,
        float(mu0_cf),
        eps_law,
    )


def _at_optimum(
    primary: PrimaryStructure, red: ModalReduction, nes_opt: NES, tc: TheoryCurves, warnings: list[str]
) -> dict[str, Any]:
    """The :func:`~nes_repro.theory.predict.predict` quantities at the theory's design point."""
    red_opt = reduce_system(primary, nes_opt, red.sigma_hopf)
    rho = tc.rho_max if tc.eps_law else None
    pred = predict(primary, nes_opt, rho=rho, reduction=red_opt, with_optimum=False)
    for w in pred.warnings:
        if "eq:muopt0 has no real value" in w:  # said once above, in the design's words
            continue
        if tc.eps_law or "no operating point" not in w:
            warnings.append(f"at the optimum: {w}")
    return {k: getattr(pred, k) for k in AT_OPTIMUM_KEYS}


def _curve_dict(
    red: ModalReduction, tc: TheoryCurves, warnings: list[str], tick: Callable[[], None] | None = None
) -> dict[str, Any]:
    """The theory's curves over mu; ``tick()`` after each mu (the inversions of eq:rhodef are
    the dear part for a structure with many DOF)."""
    a, b = red.a, red.b
    sigma0, sigma_eps = [], []
    for r0, re in zip(tc.rho0, tc.rho_eps):
        sigma0.append(json_float(limit_sigma(red, r0, warnings)) if math.isfinite(r0) else None)
        sigma_eps.append(json_float(limit_sigma(red, re, warnings)) if math.isfinite(re) else None)
        if tick is not None:
            tick()
    return {
        "mu": [float(x) for x in tc.grid],
        "rho0": [json_float(x) for x in tc.rho0],
        "rho_eps": [json_float(x) for x in tc.rho_eps],
        "sigma0": sigma0,
        "sigma_eps": sigma_eps,
        "rho_S": [json_float(rho_S(a, b, m)) for m in tc.grid],
        "paper_mechanism": list(tc.mechanism),
    }


def theory_result(
    primary: PrimaryStructure,
    A: Any,
    B_tilde: Any,
    red: ModalReduction,
    slope: float,
    tc: TheoryCurves,
    mu_range: tuple[float, float],
    warnings: list[str],
    tick: Callable[[], None] | None = None,
) -> TheoryPart:
    """The theory part of a design result; ``tick()`` after each mu of its curves.

    Its warnings are appended to ``warnings``.
    """
    eps, m_h, xi_h = red.eps, red.nes.mass, red.nes.stiffness
    omega, a, b, sigma_h = red.omega, red.a, red.b, red.sigma_hopf
    mu_d = tc.mu_opt
    nes_opt = NES(eps=eps, mass=m_h, damping=mu_d * omega, stiffness=xi_h, A=A, B_tilde=B_tilde)
    sig_lim = limit_sigma(red, tc.rho_max, warnings) if tc.eps_law else None
    sig0_lim = limit_sigma(red, tc.rho0_max, warnings) if math.isfinite(tc.rho0_max) else None
    at_opt = _at_optimum(primary, red, nes_opt, tc, warnings)
    try:
        mu_asym = mu_eps_opt_asymptotic(a, b, red.alpha, eps) if tc.where0 == "interior" else None
    except ParameterError:
        mu_asym = None
    margin = None if sig_lim is None else sig_lim - sigma_h
    lagrangian = is_lagrangian(A, B_tilde)
    if not lagrangian:
        warnings.append(
            "non-Lagrangian attachment: B~ != A^T (the NES force acts elsewhere than where its "
            "displacement is measured); a and b, and so every limit, follow the declared B~"
        )
    return TheoryPart(
        system=primary.name,
        parameter_name=primary.parameter_name,
        parameter_range=[float(v) for v in primary.sigma_range],
        n_dof=primary.n_dof,
        eps=eps,
        m_h=m_h,
        xi_h=xi_h,
        alpha=red.alpha,
        coupling="lagrangian" if lagrangian else "non-lagrangian",
        sigma_hopf=sigma_h,
        omega=omega,
        growth_slope=slope,
        a_re=a.real,
        a_im=a.imag,
        b_re=b.real,
        b_im=b.imag,
        mu_range=list(mu_range),
        mu_star=json_float(mu_star(a, b)),
        mu0_opt=json_float(tc.mu0) if tc.where0 == "interior" else None,
        mu0_opt_closed_form=json_float(tc.mu0_cf),
        rho0_U_max=json_float(tc.rho0_max),
        sigma0_limit=json_float(sig0_lim),
        mu_eps_opt=mu_d if tc.where == "interior" else None,
        mu_eps_opt_asym=json_float(mu_asym),
        optimum="interior" if tc.where == "interior" else ("boundary" if tc.eps_law else "zeroth_order"),
        mu_theory=mu_d,
        rho_eps_U_max=json_float(tc.rho_max),
        sigma_limit=json_float(sig_lim),
        sigma_margin=json_float(margin),
        sigma_margin_percent=(
            json_float(100.0 * margin / abs(sigma_h)) if margin is not None and sigma_h != 0 else None
        ),
        at_optimum=at_opt,
        curve=_curve_dict(red, tc, warnings, tick),
    )

"""Mitigation limit of one operating point: search range from the reduction, then the search.

:func:`mitigation_limit` sizes the rho range from the eigenvalue curve
(:func:`reachable_rho_max`, :func:`default_range`) and runs
:func:`nes_repro.simulate.limit_search.search_limit` with the engine oracle.
"""

from __future__ import annotations

import math
import time
from dataclasses import replace

import numpy as np

from nes_repro.model.errors import ParameterError
from nes_repro.model.structure import NES, PrimaryStructure
from nes_repro.simulate.limit_search import (
    FullOrderOracle,
    LimitResult,
    LimitSettings,
    SlowFlowOracle,
    search_limit,
)
from nes_repro.simulate.oracles import Oracle
from nes_repro.theory.reduction import ModalReduction, growth_rate, reduce_system
from nes_repro.theory.scaling_law import rho_eps_U
from nes_repro.theory.zeroth_order import mitigation_limit_zeroth_order

__all__ = [
    "default_range",
    "reachable_rho_max",
    "mitigation_limit",
    "theory_seed",
]


def reachable_rho_max(red: ModalReduction, n_grid: int = 161) -> tuple[float, float]:
    """Largest rho reached along the eigenvalue curve past the Hopf point.

    ``rho(sigma) = Re lambda_1(sigma) / (eps omega)`` is not monotone over the whole
    range (for the wing it peaks near Theta = 1.9 and then decreases), so the full-order
    search must stay below its first maximum.  The curve is sampled on
    ``[sigma_Hopf, sigma_Hopf + 4 span]`` (the range searched by
    :func:`nes_repro.theory.reduction.sigma_of_rho`) and the first local maximum refined by
    bounded scalar minimisation.

    Returns
    -------
    (rho_max, sigma_at_max) : tuple of float
    """
    from nes_repro.model.brent import bounded_minimum

    lo, hi = red.primary.sigma_range
    span = max(hi - lo, 1.0)
    grid = red.sigma_hopf + np.linspace(0.0, 4.0 * span, n_grid)[1:]
    scale = 1.0 / (red.eps * red.omega)
    rates = []
    for g in grid:
        try:
            rates.append(growth_rate(red.primary, g))
        except ParameterError:  # the critical pair has left the oscillatory regime here:
            break  # the curve ends at the last oscillatory point
    if len(rates) < 3:
        raise ParameterError(
            f"{red.primary.parameter_name}: the critical mode stops oscillating just past the Hopf point "
            f"({red.primary.parameter_name}={grid[len(rates)]:.6g}); no mitigation limit to search"
        )
    grid = grid[: len(rates)]
    vals = np.array(rates) * scale
    dec = np.flatnonzero(np.diff(vals) < 0)
    if dec.size == 0:
        return float(vals[-1]), float(grid[-1])
    k = int(dec[0])  # first local maximum of the sampled curve, refined in its cell
    a, b = grid[max(k - 1, 0)], grid[min(k + 1, grid.size - 1)]
    res = bounded_minimum(lambda g: -growth_rate(red.primary, g), a, b, xatol=1e-8)
    return float(-res.fun * scale), float(res.x)


def default_range(red: ModalReduction, settings: LimitSettings) -> tuple[float, float]:
    """Scan range: settings' ``rho_min/rho_max`` or ``[0.05, 1.5] x rho*_0``."""
    ref = mitigation_limit_zeroth_order(red.a, red.b, red.mu)
    if not (math.isfinite(ref) and ref > 0):
        ref = 1.0
    lo = settings.rho_min if settings.rho_min is not None else 0.05 * ref
    hi = settings.rho_max if settings.rho_max is not None else 1.5 * ref
    if not lo < hi:
        raise ParameterError(f"scan range [{lo}, {hi}] is empty")
    return lo, hi


def theory_seed(red: ModalReduction) -> float | None:
    """Seed of a limit search: ``rho^U_eps`` (eq:defNewrhoml) of the reduction.

    ``None`` where the law has no root for this structure (e.g. no bracket before
    ``f^LF`` vanishes) or fails to evaluate: the search then scans.
    """
    try:
        v = rho_eps_U(red.a, red.b, red.mu, red.alpha, red.eps)
    except (ParameterError, ArithmeticError):  # NumericalError is an ArithmeticError
        return None
    return float(v) if v is not None and math.isfinite(v) and v > 0 else None


def mitigation_limit(
    system: str,
    primary: PrimaryStructure,
    nes: NES,
    settings: LimitSettings | None = None,
    reduction: ModalReduction | None = None,
    progress: bool | None = None,
    oracle: Oracle | None = None,
    seed: float | None = None,
) -> LimitResult:
    """Numerical mitigation limit of the slow flow or the full-order system.

    Parameters
    ----------
    system : {"slow", "full"}
        ``"slow"``: slow flow (``settings.variant``) with the reduction's ``a, b``;
        ``"full"``: the rescaled linear primary + NES (eq:airfiolnodim2a).  It also says
        which system a given ``oracle`` integrates: the full order's scan is capped below
        the largest rho its eigenvalue curve reaches.
    primary, nes : model objects
        ``nes.eps`` and ``nes.damping`` fix eps and mu.
    settings : LimitSettings, optional
        Default ``LimitSettings.for_system(system)`` (the step of :data:`DEFAULT_DT`).
    reduction : ModalReduction, optional
    progress : bool, optional
        Progress bar (default: only on a terminal).
    oracle : optional
        Replace the engine oracle: any callable ``oracle(rhos) -> bool array`` (True =
        harmful) on the same system; its ``system`` attribute, if any, labels the result
        (``benchmarks/scipy_baseline.py`` holds ``ScipyFullOrderOracle``, the full order on
        scipy's ``solve_ivp``).
    seed : float, optional
        Guess of the limit for the seeded search (``settings.seeded``); default
        :func:`theory_seed` (``rho^U_eps``).  A sweep passes its neighbour's limit.

    Returns
    -------
    LimitResult
    """
    if system not in ("slow", "full"):
        raise ParameterError(f"system must be 'slow' or 'full', got {system!r}")
    settings = LimitSettings.for_system(system) if settings is None else settings
    red = reduction if reduction is not None else reduce_system(primary, nes)
    if oracle is None:
        oracle = (
            SlowFlowOracle(red, settings)
            if system == "slow"
            else FullOrderOracle(primary, nes, red, settings)
        )
    lo, hi = default_range(red, settings)
    note = ""
    if system == "full":
        rmax, smax = reachable_rho_max(red)
        if hi > 0.99 * rmax:
            hi = 0.99 * rmax
            note = (
                f"scan capped at 0.99 x the largest reachable rho={rmax:.6g} "
                f"({red.primary.parameter_name}={smax:.4g})"
            )
            if not lo < hi:
                raise ParameterError(f"scan range empty after capping at rho={hi:.6g}")
    t0 = time.perf_counter()
    if settings.seeded and seed is None:
        seed = theory_seed(red)
    out = search_limit(
        oracle,
        lo,
        hi,
        replace(settings, max_extend=0) if note else settings,
        progress=progress,
        seed=seed,
    )
    if note:
        out = replace(out, message="; ".join(m for m in (note, out.message) if m))
    wall = time.perf_counter() - t0
    rho_lim = out.rho_limit
    try:
        sigma = red.sigma(rho_lim) if math.isfinite(rho_lim) else math.nan
    except ParameterError:  # the limit lies where the eigenvalue curve does not reach
        sigma = math.nan
    return LimitResult(
        rho_limit=rho_lim,
        rho_harmful=out.rho_harmful,
        sigma_limit=sigma,
        parameter_name=red.primary.parameter_name,
        tolerance=settings.rtol * abs(rho_lim) if math.isfinite(rho_lim) else math.nan,
        non_monotone=out.non_monotone,
        band=out.band,
        n_simulations=out.n_simulations,
        wall_s=wall,
        scan_rho=out.scan_rho,
        scan_harmful=out.scan_harmful,
        system=getattr(oracle, "system", system),
        eps=red.eps,
        mu=red.mu,
        settings=settings,
        message=out.message,
        roundoff_sensitive=out.roundoff_sensitive,
    )

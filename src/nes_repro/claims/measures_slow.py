"""Claims first listed as not checkable: the O(eps) terms of eq:slowcomplexb, the fixed
points of the eps > 0 slow flow, s^e_2 stopping the growth, the slow parts of Fig. 5 near
M_0, and the regimes on either side of the full-order limit (config/claims.yaml, last block).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence

import numpy as np
from scipy.optimize import fsolve

from nes_repro.claims.pointwise import Point, categorical, distance_band, judge
from nes_repro.claims.registry import ClaimInputs
from nes_repro.simulate.jumps import fit_power_law
from nes_repro.simulate.slow_flow import SlowFlowSystem, slow_flow_polar_rhs
from nes_repro.theory.zeroth_order import critical_manifold, critical_manifold_phase, fixed_points, rho_S

__all__ = ["MEASURES_SLOW", "slow_flow_fixed_point", "exponent_point"]

#: eps of the fixed-point claim (a factor 8), and its (mu, rho / rho^S) points
FIXED_POINT_EPS = (0.0025, 0.005, 0.01, 0.02)
FIXED_POINT_MU = (0.15, 0.3, 0.45)
FIXED_POINT_RHO = (0.3, 0.7)


def _undecided(where: dict, criterion: str, detail: dict) -> Point:
    return Point(where, "undecided", criterion=criterion, detail=detail)


def _step_consistent(where: dict, outcomes: Sequence[bool], criterion: str, detail: dict) -> Point:
    """Categorical point decided only when the outcome is the same at every step."""
    if len(set(outcomes)) > 1:
        return _undecided(where, criterion, detail | {"note": "the outcome changes with the step"})
    return categorical(where, bool(outcomes[0]), criterion, detail)


def exponent_point(where: dict, eps: np.ndarray, y: np.ndarray, p0: float, tol: float, what: str) -> Point:
    """``|p - p0| < tol`` for the power-law exponent of ``y(eps)``; band: its local exponents."""
    if not (np.all(np.isfinite(y)) and np.all(y > 0)):
        return judge(where, math.nan, below=tol, name=f"|p - {p0:g}|", detail={what: [float(v) for v in y]})
    p = fit_power_law(eps, y).exponent
    local = np.diff(np.log(y)) / np.diff(np.log(eps))
    _, dmin, dmax = distance_band(p0, float(min(local.min(), p)), float(max(local.max(), p)))
    detail = {"exponent": p, "local_exponents": [float(v) for v in local], what: [float(v) for v in y]}
    return judge(where, abs(p - p0), dmin, dmax, below=tol, name=f"|p - {p0:g}|", detail=detail)


def eps_terms_same_regime(d: ClaimInputs):
    ds = d["eps_terms"]
    pts = []
    crit = "same regime with the O(eps) terms kept and dropped"
    for e in ds.eps.values:
        for m in ds.mu.values:
            for side in ds.side.values:
                reg = ds.regime.sel(eps=e, mu=m, side=side)
                where = {"eps": float(e), "mu": round(float(m), 4), "side": str(side)}
                labels = {str(f): [str(x) for x in reg.sel(flow=f).values] for f in ds.flow.values}
                detail = {"rho": float(ds.rho.sel(eps=e, mu=m, side=side)), **labels}
                if any(len(set(v)) > 1 for v in labels.values()):
                    pts.append(_undecided(where, crit, detail | {"note": "a label changes with the step"}))
                else:
                    pts.append(categorical(where, labels["dropped"][0] == labels["kept"][0], crit, detail))
    return pts, {"steps": [float(x) for x in ds.step.values]}


def slow_flow_fixed_point(sys: SlowFlowSystem, s0: float) -> tuple[np.ndarray, np.ndarray]:
    """A nonzero fixed point ``(r, s, Delta)`` of eq:slowReal (eps-bracket kept, errata E5).

    Newton (scipy ``fsolve``, xtol 1e-13) from the zeroth-order point on M_0 at ``s0``
    (``r = H(s0)``, ``Delta`` on M_0); returns the root (nan unless the residual is below
    1e-12: fsolve may report that xtol 1e-13 was not reached at a root accurate to round-off)
    and that starting point.
    """
    start = np.array(
        [
            float(critical_manifold(s0, sys.mu, sys.alpha)),
            s0,
            float(critical_manifold_phase(s0, sys.mu, sys.alpha)),
        ]
    )

    def field(y: np.ndarray) -> np.ndarray:
        # r' carries a factor eps: divided out, the three equations are O(1)
        return slow_flow_polar_rhs(0.0, y, sys) * np.array([1.0 / sys.eps, 1.0, 1.0])

    with warnings.catch_warnings():  # 'not making good progress' at a converged root
        warnings.simplefilter("ignore", RuntimeWarning)
        root = fsolve(field, start, xtol=1e-13)
    if not np.max(np.abs(field(root))) < 1e-12:
        return np.full(3, np.nan), start
    return root, start


def fixed_points_near_M0(d: ClaimInputs):
    a, b = d.ab()
    alpha = d.alpha()
    eps = np.array(FIXED_POINT_EPS)
    pts = []
    for m in FIXED_POINT_MU:
        for frac in FIXED_POINT_RHO:
            rho = frac * rho_S(a, b, m)
            for i, s0 in enumerate(fixed_points(rho, a, b, m, alpha), start=1):
                dist = []
                for e in eps:
                    root, start = slow_flow_fixed_point(SlowFlowSystem(a, b, m, alpha, float(e), rho), s0)
                    dist.append(float(np.hypot(root[0] - start[0], root[1] - start[1])))
                where = {"mu": m, "rho/rho^S": frac, "fixed point": f"s^e_{i}"}
                pts.append(exponent_point(where, eps, np.array(dist), 1.0, 0.2, "distance"))
    return pts, {"eps": list(FIXED_POINT_EPS)}


def se2_stops_growth(d: ClaimInputs):
    ds = d["se2_bound"]
    pts = []
    for m in ds.mu.values:
        for k in ds.point.values:
            p = ds.sel(mu=m, point=k)
            cond = bool(p.condition)
            if cond:
                crit = "bounded, largest late s below s^e_2"
                ok = [
                    not bool(p.reached_bound.sel(step=st))
                    and float(p.s_max_late.sel(step=st)) < float(p.s_e2)
                    for st in ds.step.values
                ]
            else:
                crit = "reaches the amplitude bound"
                ok = [bool(p.reached_bound.sel(step=st)) for st in ds.step.values]
            detail = {
                "rho": float(p.rho),
                "s_e2": float(p.s_e2),
                "s_U": float(p.s_U),
                "s_max_late": [float(x) for x in p.s_max_late.values],
                "reached_bound": [int(x) for x in p.reached_bound.values],
            }
            where = {"mu": round(float(m), 4), "rho": round(float(p.rho), 4), "s^e_2 > s^U": cond}
            pts.append(_step_consistent(where, ok, crit, detail))
    return pts, {"eps": float(ds.attrs["eps"])}


def slow_parts_near_M0(d: ClaimInputs):
    ds = d["slow_parts"]
    eps = ds.eps.values.astype(float)
    pts = [
        exponent_point({"branch": str(br)}, eps, ds.distance.sel(branch=br).values, 1.0, 0.2, "distance")
        for br in ds.branch.values
    ]
    return pts, {"eps": [float(e) for e in eps], "rho": float(ds.attrs["rho"])}


def limit_is_smr_to_no_mitigation(d: ClaimInputs):
    ds = d["limit_regimes"]
    pts = []
    for e in ds.eps.values:
        for m in ds.mu.values:
            reg = [str(x) for x in ds.regime.sel(eps=e, mu=m).values]
            detail = {
                "regimes": reg,
                "rho": [float(x) for x in ds.rho.sel(eps=e, mu=m).values],
                "theta": [float(x) for x in ds.theta.sel(eps=e, mu=m).values],
            }
            where = {"eps": float(e), "mu": round(float(m), 4)}
            pts.append(
                categorical(where, reg == ["smr", "no_mitigation"], "smr below, no_mitigation above", detail)
            )
    return pts, {"rho_factor": list(ds.attrs["rho_factor"])}


MEASURES_SLOW = {
    f.__name__: f
    for f in (
        eps_terms_same_regime,
        fixed_points_near_M0,
        se2_stops_growth,
        slow_parts_near_M0,
        limit_is_smr_to_no_mitigation,
    )
}

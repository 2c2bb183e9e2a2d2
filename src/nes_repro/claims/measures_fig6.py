"""Fig. 6 claims (Section 5.2 of the paper): theory against the simulated limits, point by point.

Every simulated limit enters with its band ``[lo, hi]`` (:meth:`ClaimInputs.band`); the
theoretical limits are evaluated at the simulated ``mu`` (:meth:`ClaimInputs.predictions`)
and are exact on that scale.  Each function returns the judged points and a dict of
supporting numbers.
"""

from __future__ import annotations

import itertools
import math

import numpy as np

from nes_repro.claims.pointwise import Point, distance_band, extremum_index, judge
from nes_repro.claims.registry import ClaimInputs, NotEvaluated

__all__ = ["MEASURES_FIG6"]

SYSTEMS = ("slow", "full")


def _corners(f, *intervals) -> tuple[float, float]:
    """Range of ``f`` over the box of ``intervals`` from its corners (f monotone in each)."""
    vals = [f(*c) for c in itertools.product(*intervals)]
    return float(np.nanmin(vals)), float(np.nanmax(vals))


def _rel_err(pred: float, lim: float, lo: float, hi: float) -> tuple[float, float, float]:
    """``|pred - sim| / sim`` for a limit known to lie in ``[lo, hi]``: nominal, min, max."""
    nom, dmin, dmax = distance_band(pred, lo, hi)
    return nom / lim, dmin / hi, dmax / lo


def _w(**kw) -> dict:
    return {k: (round(float(v), 6) if isinstance(v, (float, np.floating)) else v) for k, v in kw.items()}


def _rel_error_points(d: ClaimInputs, eps: float, which: str, **thr) -> list[Point]:
    pts = []
    for system in SYSTEMS:
        mu, lim, lo, hi = d.band(system, eps)
        pred = d.predictions(eps, mu)[which]
        for i, m in enumerate(mu):
            q, qlo, qhi = _rel_err(pred[i], lim[i], lo[i], hi[i])
            det = {"prediction": pred[i], "limit": lim[i], "band": [lo[i], hi[i]]}
            pts.append(judge(_w(system=system, mu=m), q, qlo, qhi, name="rel. error", detail=det, **thr))
    return pts


def fig6_zeroth_order_inaccurate(d: ClaimInputs):
    return _rel_error_points(d, 0.001, "zeroth", above=0.03), {"eps": 0.001}


def fig6_solved_very_good_eps0001(d: ClaimInputs):
    return _rel_error_points(d, 0.001, "solved", below=0.03), {"eps": 0.001}


def _closer_to_full(d: ClaimInputs, eps: float):
    mu, lf, flo, fhi = d.band("full", eps)
    mus, ls, slo, shi = d.band("slow", eps)
    if not np.allclose(mu, mus):
        raise ValueError(f"slow and full sweeps at eps = {eps:g} have different mu")
    pred = d.predictions(eps, mu)["solved"]
    pts = []
    for i, m in enumerate(mu):
        df, dfmin, dfmax = distance_band(pred[i], flo[i], fhi[i])
        ds, dsmin, dsmax = distance_band(pred[i], slo[i], shi[i])
        det = {
            "prediction": pred[i],
            "full": [flo[i], fhi[i]],
            "slow": [slo[i], shi[i]],
            "d_full": df,
            "d_slow": ds,
        }
        pts.append(
            judge(
                _w(mu=m), df - ds, dfmin - dsmax, dfmax - dsmin, below=0.0, name="d_full - d_slow", detail=det
            )
        )
    return pts, {"eps": eps}


def fig6_closer_to_full_eps0005(d: ClaimInputs):
    return _closer_to_full(d, 0.005)


def fig6_closer_to_full_eps002(d: ClaimInputs):
    return _closer_to_full(d, 0.02)


def _paired(d: ClaimInputs, eps: float):
    mu, lf, flo, fhi = d.band("full", eps)
    mus, ls, slo, shi = d.band("slow", eps)
    if not np.allclose(mu, mus):
        raise ValueError(f"slow and full sweeps at eps = {eps:g} have different mu")
    return mu, (lf, flo, fhi), (ls, slo, shi)


def _fig6_eps(d: ClaimInputs) -> list[float]:
    return d.fig6_eps("slow", "full")


def fig6_full_below_slow(d: ClaimInputs):
    pts = []
    for eps in _fig6_eps(d):
        mu, (lf, flo, fhi), (ls, slo, shi) = _paired(d, eps)
        for i, m in enumerate(mu):
            det = {"full": [flo[i], fhi[i]], "slow": [slo[i], shi[i]]}
            pts.append(
                judge(
                    _w(eps=eps, mu=m),
                    lf[i] - ls[i],
                    flo[i] - shi[i],
                    fhi[i] - slo[i],
                    below=0.0,
                    name="full - slow",
                    detail=det,
                )
            )
    return pts, {}


def fig6_full_slightly_below_slow(d: ClaimInputs):
    pts = []
    for eps in _fig6_eps(d):
        mu, (lf, flo, fhi), (ls, slo, shi) = _paired(d, eps)
        for i, m in enumerate(mu):
            lo, hi = _corners(lambda f, s: (s - f) / s, (flo[i], fhi[i]), (slo[i], shi[i]))
            det = {"full": [flo[i], fhi[i]], "slow": [slo[i], shi[i]]}
            q = (ls[i] - lf[i]) / ls[i]
            pts.append(judge(_w(eps=eps, mu=m), q, lo, hi, below=0.15, name="(slow - full)/slow", detail=det))
    return pts, {}


def fig6_below_slow_as_eps_grows(d: ClaimInputs):
    pts = []
    for eps in (0.005, 0.02):
        mu, ls, slo, shi = d.band("slow", eps)
        pred = d.predictions(eps, mu)["solved"]
        for i, m in enumerate(mu):
            det = {"prediction": pred[i], "slow": [slo[i], shi[i]]}
            pts.append(
                judge(
                    _w(eps=eps, mu=m),
                    pred[i] - ls[i],
                    pred[i] - shi[i],
                    pred[i] - slo[i],
                    below=0.0,
                    name="pred - slow",
                    detail=det,
                )
            )
    return pts, {}


def _error_growth(d: ClaimInputs, steps, systems=("slow",), grows: bool = True):
    """Change of ``|rho^U_eps - sim| / sim`` over each eps step, judged ``> 0`` (the error
    grows) or, with ``grows=False``, ``< 0`` (it shrinks)."""
    side = {"above": 0.0} if grows else {"below": 0.0}
    pts = []
    for system, (e1, e2) in itertools.product(systems, steps):
        mu, l1, lo1, hi1 = d.band(system, e1)
        mu2, l2, lo2, hi2 = d.band(system, e2)
        if not np.allclose(mu, mu2):
            raise ValueError(f"{system} sweeps at eps = {e1:g} and {e2:g} have different mu")
        p1, p2 = d.predictions(e1, mu)["solved"], d.predictions(e2, mu)["solved"]
        for i, m in enumerate(mu):
            a = _rel_err(p1[i], l1[i], lo1[i], hi1[i])
            b = _rel_err(p2[i], l2[i], lo2[i], hi2[i])
            det = {f"rel_err_eps{e1:g}": a[0], f"rel_err_eps{e2:g}": b[0]}
            w = _w(system=system, eps=f"{e1:g}->{e2:g}", mu=m)
            pts.append(
                judge(w, b[0] - a[0], b[1] - a[2], b[2] - a[1], name="error growth", detail=det, **side)
            )
    return pts


def fig6_depreciates_with_eps(d: ClaimInputs):
    # the sentence names no reference: the error grows against both simulated systems
    return _error_growth(d, ((0.001, 0.005), (0.005, 0.02)), ("slow", "full")), {}


def fig6_eps01_depreciates_again(d: ClaimInputs):
    return _error_growth(d, ((0.02, 0.1),), systems=SYSTEMS), {}


def fig6_closer_to_full_absolute(d: ClaimInputs):
    """The other reading of "getting closer": the distance to the full-order limits shrinks."""
    return _error_growth(d, ((0.001, 0.005), (0.005, 0.02)), ("full",), grows=False), {}


def fig6_closer_to_full_as_eps_grows(d: ClaimInputs):
    """Position ``t = (slow - pred)/(slow - full)`` of the prediction between the two limits."""
    pts = []
    for e1, e2 in ((0.001, 0.005), (0.005, 0.02)):
        ts = []
        for e in (e1, e2):
            mu, (lf, flo, fhi), (ls, slo, shi) = _paired(d, e)
            p = d.predictions(e, mu)["solved"]
            t = [
                ((ls[i] - p[i]) / (ls[i] - lf[i]),)
                + _corners(lambda f, s, p=p[i]: (s - p) / (s - f), (flo[i], fhi[i]), (slo[i], shi[i]))
                for i in range(mu.size)
            ]
            ts.append(t)
        for i, m in enumerate(mu):
            (t1, lo1, hi1), (t2, lo2, hi2) = ts[0][i], ts[1][i]
            det = {f"t_eps{e1:g}": t1, f"t_eps{e2:g}": t2}
            pts.append(
                judge(
                    _w(eps=f"{e1:g}->{e2:g}", mu=m),
                    t2 - t1,
                    lo2 - hi1,
                    hi2 - lo1,
                    above=0.0,
                    name="t growth",
                    detail=det,
                )
            )
    return pts, {"t": "(slow - pred)/(slow - full): 0 on the slow-flow limit, 1 on the full-order one"}


def fig6_eps01_qualitative(d: ClaimInputs):
    pts = []
    for system in SYSTEMS:
        mu, lim, lo, hi = d.band(system, 0.1)
        pred = d.predictions(0.1, mu)["solved"]
        for i in range(mu.size - 1):
            sgn = float(np.sign(pred[i + 1] - pred[i]))
            q = sgn * (lim[i + 1] - lim[i])
            qa, qb = sgn * (lo[i + 1] - hi[i]), sgn * (hi[i + 1] - lo[i])
            det = {"pred_slope_sign": sgn, "sim": [lim[i], lim[i + 1]]}
            w = _w(system=system, mu=f"{mu[i]:.4f}->{mu[i + 1]:.4f}")
            pts.append(judge(w, q, qa, qb, above=0.0, name="sign(d pred) * d sim", detail=det))
    return pts, {}


def _analytic(d: ClaimInputs, eps: float):
    lim = d["limits"]
    k = int(np.argmin(np.abs(lim.eps.values - eps)))
    if not np.isclose(lim.eps.values[k], eps):
        raise NotEvaluated(f"eps = {eps:g} is not in this configuration's analytic grid (fig06.eps)")
    return lim.mu.values, lim.rho_eps_U.values[k], lim.rho_eps_U_asym.values[k]


def fig6_no_interior_max_eps01(d: ClaimInputs):
    mu, y, _ = _analytic(d, 0.1)
    pts = [
        judge(_w(mu=f"{mu[i]:.4f}->{mu[i + 1]:.4f}"), y[i + 1] - y[i], above=0.0, name="d rho^U_eps")
        for i in range(mu.size - 1)
    ]
    return pts, {"argmax_mu": float(mu[extremum_index(y, largest=True)]), "mu_max_grid": float(mu[-1])}


def fig6_interior_max_smaller_eps(d: ClaimInputs):
    pts = []
    for eps in (0.001, 0.005, 0.02):
        mu, y, _ = _analytic(d, eps)
        k = extremum_index(y, largest=True)
        # a local maximum inside the grid: both ends lower than the maximum
        q = float(min(y[k] - y[0], y[k] - y[-1]))
        pts.append(judge(_w(eps=eps), q, above=0.0, name="max - max(ends)", detail={"argmax_mu": mu[k]}))
    return pts, {}


def fig6_asymptotic_deteriorates(d: ClaimInputs):
    pts = []
    for eps, thr in ((0.001, {"below": 0.03}), (0.1, {"above": 0.5})):
        mu, sol, asy = _analytic(d, eps)
        sel = mu <= 0.45  # clear of mu* (series divergent) and of the fold merger (K^inf diverges)
        for m, s_, a_ in zip(mu[sel], sol[sel], asy[sel]):
            pts.append(judge(_w(eps=eps, mu=m), abs(a_ - s_) / abs(s_), name="|asym - solved|/solved", **thr))
    return pts, {}


def fig6_limit_is_rho_eps_U(d: ClaimInputs):
    lim = d["limits"]
    pts = []
    for k, eps in enumerate(lim.eps.values):
        gap = (lim.rho_S.values - lim.rho_eps_U.values[k]) / np.abs(lim.rho_S.values)
        # a mu without rho^U_eps (no root of eq:defNewrhoml) is a mu where the statement is
        # not shown: the minimum is nan there and the point fails, it is not skipped
        missing = lim.mu.values[np.isnan(gap)]
        det = {"closest_mu": lim.mu.values[extremum_index(gap)] if missing.size < gap.size else math.nan}
        if missing.size:
            det["mu_without_rho_eps_U"] = [float(m) for m in missing]
        pts.append(
            judge(
                _w(eps=float(eps)),
                float(np.min(gap)),
                above=1e-8,
                name="min (rho^S - rho^U_eps)/rho^S",
                detail=det,
            )
        )
    return pts, {"n_mu": int(lim.mu.size)}


MEASURES_FIG6 = {
    f.__name__: f
    for f in (
        fig6_zeroth_order_inaccurate,
        fig6_solved_very_good_eps0001,
        fig6_closer_to_full_eps0005,
        fig6_closer_to_full_eps002,
        fig6_full_below_slow,
        fig6_full_slightly_below_slow,
        fig6_below_slow_as_eps_grows,
        fig6_depreciates_with_eps,
        fig6_closer_to_full_as_eps_grows,
        fig6_closer_to_full_absolute,
        fig6_eps01_depreciates_again,
        fig6_eps01_qualitative,
        fig6_no_interior_max_eps01,
        fig6_interior_max_smaller_eps,
        fig6_asymptotic_deteriorates,
        fig6_limit_is_rho_eps_U,
    )
}

"""Claims on Figs. 2, 4, 5, 7 and 8 and on the jump-scaling runs (Sections 4 and 5.2).

Each function returns the judged points (:mod:`nes_repro.claims.pointwise`) and a dict of
supporting numbers.  Sampled trajectories are judged on their output samples; where a
sample spacing limits a measured position it is the position's band.
"""

from __future__ import annotations

import math

import numpy as np

from nes_repro.claims.pointwise import categorical, judge
from nes_repro.claims.registry import ClaimInputs, NotEvaluated
from nes_repro.theory.centre_manifold import airy_zeros
from nes_repro.theory.scaling_law import airy_law_qa
from nes_repro.theory.zeroth_order import MU_MAX, fold_points

__all__ = ["MEASURES_FIGS"]


def _r(x: float) -> float:
    return round(float(x), 6)


def _fit(x: np.ndarray, y: np.ndarray) -> tuple[float, float]:
    """Log-log slope and its standard error."""
    coef, cov = np.polyfit(np.log(x), np.log(y), 1, cov=True)
    return float(coef[0]), float(math.sqrt(cov[0, 0]))


# ----------------------------------------------------------------------------- Fig. 2


def fig2_numerical_matches_airy(d: ClaimInputs):
    nf = d["normal_form"]
    eh, v, q = float(nf.eps_hat), nf.v.values, nf.q.values
    v_sing = airy_zeros()[1] * eh ** (2 / 3)
    # after the initial transient (decay rate ~ 2 sqrt(-v)/eps_hat, e^-14 by v0 + 0.1) and
    # up to halfway between the first zero and the singularity
    lo, hi = float(nf.v0) + 0.1, 0.5 * (float(nf.v_zero) + v_sing)
    idx = np.flatnonzero((v >= lo) & (v <= hi))
    idx = idx[np.linspace(0, idx.size - 1, 25).astype(int)]
    law = airy_law_qa(v[idx], eh)
    pts = []
    for i, qs in zip(idx, law):
        err = abs(q[i] - qs) / max(abs(qs), eh ** (1 / 3))
        pts.append(judge({"v": _r(v[i])}, err, below=1e-3, name="|q - q*| / max(|q*|, eps_hat^(1/3))"))
    return pts, {"v_range": [lo, hi], "dt": float(nf.dt)}


def fig2_first_zero(d: ClaimInputs):
    nf = d["normal_form"]
    eh, v, q = float(nf.eps_hat), nf.v.values, nf.q.values
    k = np.flatnonzero((q[:-1] < 0) & (q[1:] >= 0))
    if not k.size:
        return [categorical({"quantity": "zero of q"}, False, "q crosses 0")], {}
    i = int(k[0])
    dv = float(v[i + 1] - v[i])
    slope = (q[i + 1] - q[i]) / dv
    vc = v[i] - q[i] / slope
    # linear interpolation between samples misplaces the zero by <= dv^2 |q''| / (8 |q'|)
    curv = abs(q[i + 2] - 2 * q[i + 1] + q[i]) / dv**2 if i + 2 < q.size else 0.0
    want = 1.01879 * eh ** (2 / 3)
    band = dv**2 * curv / (8 * abs(slope)) / want
    err = abs(vc - want) / want
    det = {"v_cross": vc, "paper": want, "sample_dv": dv}
    pt = judge(
        {"quantity": "zero of q"},
        err,
        max(err - band, 0),
        err + band,
        below=1e-3,
        name="rel. error",
        detail=det,
    )
    return [pt], {}


def fig2_singularity(d: ClaimInputs):
    nf = d["normal_form"]
    eh, v = float(nf.eps_hat), nf.v.values
    want = 2.33810 * eh ** (2 / 3)
    escaped = int(nf.status) != 0  # the run stopped on |q| > 50
    # |q| = 50 is reached eps_hat/50 before the pole (q ~ eps_hat/(v_sing - v)); the
    # crossing of |q| = 50 lies between the last two samples: that is the band
    q = (want - float(v[-1])) / want if escaped else math.nan
    q_hi = (want - float(v[-2])) / want
    det = {"v_escape": float(v[-1]), "paper": want, "status": int(nf.status)}
    pt = judge(
        {"quantity": "escape"},
        q,
        q,
        q_hi,
        above=0.0,
        below=0.01,
        name="(v_sing - v_escape)/v_sing",
        detail=det,
    )
    return [pt], {}


# ----------------------------------------------------------------------------- Fig. 4


def fig4_regimes(d: ClaimInputs):
    ds = d["fig04"]
    want = {0.94: "complete_suppression", 0.945: "periodic", 0.97: "smr", 0.98: "no_mitigation"}
    pts = []
    for th, reg in zip(ds.theta.values, ds.regime.values):
        exp = want.get(round(float(th), 4))
        if exp is None:  # a Theta the paper says nothing about
            continue
        pts.append(
            categorical(
                {"theta": _r(th)},
                str(reg) == exp,
                f"regime = {exp}",
                {"detected": str(reg)},
            )
        )
    missing = sorted(set(want) - {round(float(t), 4) for t in ds.theta.values})
    if missing:
        raise NotEvaluated(
            f"Theta = {', '.join(f'{t:g}' for t in missing)} not simulated in this configuration "
            "(fig04.thetas)"
        )
    return pts, {}


# ----------------------------------------------------------------------------- Fig. 5


def fig5_relaxation_oscillations(d: ClaimInputs):
    ds = d["fig05"]
    kinds = [str(k) for k in np.atleast_1d(ds.jump_kind.values)] if "jump_kind" in ds else []
    pts = [
        categorical({"jump": i + 1}, k == "left_to_right", "left -> right jump") for i, k in enumerate(kinds)
    ]
    pts.append(judge({"quantity": "number of jumps"}, float(len(kinds)), above=2.5, name="n jumps"))
    return pts, {"tau_end": float(ds.tau.values[-1])}


def _right_to_left_parts(tau, s, after: float, rate: float = 5.0):
    """(start, end) indices of the fast parts after ``after`` with s falling faster than ``rate``."""
    fast = ((np.gradient(s, tau) < -rate) & (tau > after)).astype(int)
    e = np.diff(fast)
    return list(zip(np.flatnonzero(e == 1) + 1, np.flatnonzero(e == -1) + 1))


def fig5_first_fast_part(d: ClaimInputs):
    """Every fast part of the Fig. 5 run is almost horizontal; the first ends on the left branch."""
    tr = d["fig05"]
    tau, r, s = tr.tau.values, tr.r.values, tr.s.values
    k = int(np.searchsorted(tau, float(tr.attrs["tau_first_landing_left"])))
    s_lf = fold_points(float(tr.mu), float(tr.alpha))["s_LF"]
    det = {"r0": float(r[0]), "r_land": float(r[k]), "s0": float(s[0]), "s_land": float(s[k])}
    name = "|r_end - r_start| / r_start"
    pts = [
        judge(
            {"fast part": "initial condition -> left branch"},
            abs(r[k] - r[0]) / r[0],
            below=0.1,
            name=name,
            detail=det,
        ),
        judge(
            {"fast part": "initial condition -> left branch", "test": "lands left"},
            s_lf - float(s[k]),
            above=0.0,
            name="s^LF - s_land",
        ),
    ]
    for i, (rj, rl) in enumerate(zip(np.atleast_1d(tr.r_jump.values), np.atleast_1d(tr.r_land.values))):
        pts.append(judge({"fast part": f"left -> right {i + 1}"}, abs(rl - rj) / rj, below=0.1, name=name))
    for n, (i, j) in enumerate(_right_to_left_parts(tau, s, float(tr.attrs["tau_first_jump"]))):
        det = {"s_start": float(s[i]), "s_end": float(s[j])}
        pts.append(
            judge(
                {"fast part": f"right -> left {n + 1}"},
                abs(r[j] - r[i]) / r[i],
                below=0.1,
                name=name,
                detail=det,
            )
        )
    return pts, {"tau_land": float(tau[k])}


def fig5_airy_agreement(d: ClaimInputs):
    tr, law = d["fig05"], d["law05"]
    sLF, rLF, r0 = float(law.s_LF), float(law.r_LF), float(law.r0)
    tau = tr.tau.values
    sel = (tau >= float(tr.attrs["tau_first_landing_left"])) & (tau <= float(tr.attrs["tau_first_jump"]))
    r, s = tr.r.values[sel], tr.s.values[sel]
    keep = np.concatenate([[True], np.diff(r) > 0])  # the approach: r increases
    r, s = r[keep], s[keep]
    grid = np.linspace(rLF - 0.03, r0, 30)
    grid = grid[(grid >= r.min()) & (grid <= r.max())]
    s_traj = np.interp(grid, r, s)
    s_law = np.interp(grid, law.r.values, law.s_star.values)
    pts = [
        judge({"r": _r(g)}, abs(a - b) / sLF, below=0.05, name="|s - s*| / s^LF")
        for g, a, b in zip(grid, s_traj, s_law)
    ]
    return pts, {"r_range": [rLF - 0.03, r0], "n_points": int(grid.size)}


def fig5_rinf_better_than_rLF(d: ClaimInputs):
    tr, law = d["fig05"], d["law05"]
    rinf, rLF = float(law.r_inf), float(law.r_LF)
    pts = []
    for i, rl in enumerate(np.atleast_1d(tr.r_land.values)):
        det = {"r_land": rl, "r_inf": rinf, "r_LF": rLF}
        pts.append(
            judge(
                {"jump": i + 1},
                abs(rl - rinf) - abs(rl - rLF),
                below=0.0,
                name="|r_land - r^inf| - |r_land - r^LF|",
                detail=det,
            )
        )
    return pts, {}


def _landings(d: ClaimInputs):
    """(where, r_land, r_inf, r_LF) for the Fig. 5 jumps and the jump-scaling runs."""
    out = []
    tr, law = d["fig05"], d["law05"]
    for i, rl in enumerate(np.atleast_1d(tr.r_land.values)):
        out.append(
            ({"run": "fig5", "eps": float(tr.eps), "jump": i + 1}, rl, float(law.r_inf), float(law.r_LF))
        )
    js = d["jump_scaling"]
    for e, rl, ri in zip(js.eps.values, js.r_land.values, js.rinf_pred.values):
        out.append(({"run": "jump_scaling", "eps": float(e)}, rl, ri, float(js.r_LF)))
    return out


def landing_after_rinf(d: ClaimInputs):
    pts = []
    for where, rl, ri, rlf in _landings(d):
        det = {"r_land": rl, "r_inf": ri}
        pts.append(
            judge(
                where, (rl - ri) / (ri - rlf), above=0.0, name="(r_land - r^inf)/(r^inf - r^LF)", detail=det
            )
        )
    return pts, {}


def r0_crossing(d: ClaimInputs):
    js = d["jump_scaling"]
    rlf = float(js.r_LF)
    pts = []
    for e, rj, r0 in zip(js.eps.values, js.r_jump.values, js.r0_pred.values):
        det = {"r_cross": rj, "r0": r0}
        pts.append(
            judge(
                {"eps": float(e)},
                abs(rj - r0) / (r0 - rlf),
                below=0.05,
                name="|r_cross - r^0|/(r^0 - r^LF)",
                detail=det,
            )
        )
    return pts, {"r_LF": rlf}


def eps23_exponent(d: ClaimInputs):
    js = d["jump_scaling"]
    p, se = _fit(js.eps.values, js.r_jump.values - float(js.r_LF))
    det = {"exponent": p, "stderr": se, "attr_exponent_jump": float(js.attrs["exponent_jump"])}
    pt = judge(
        {"quantity": "exponent"},
        abs(p - 2 / 3),
        max(abs(p - 2 / 3) - 2 * se, 0),
        abs(p - 2 / 3) + 2 * se,
        below=0.05,
        name="|p - 2/3|",
        detail=det,
    )
    return [pt], {"eps_range": [float(js.eps.min()), float(js.eps.max())]}


# ----------------------------------------------------------------------------- Fig. 7


def fig7_monotone(d: ClaimInputs):
    tr = d["theta_rho"]
    pts = [
        judge({"eps": float(e)}, float(np.min(np.diff(tr.sigma.values[i]))), above=0.0, name="min d Theta")
        for i, e in enumerate(tr.eps.values)
    ]
    return pts, {"rho_max": float(tr.rho.values[-1])}


def fig8_asymptotic_qualitative(d: ClaimInputs):
    od = d["optimal_damping"]
    sel = od.eps.values <= 0.04
    eps, num, asy = od.eps.values[sel], od.mu_eps_opt.values[sel], od.mu_eps_opt_asym.values[sel]
    pts = [
        judge({"test": "close", "eps": _r(e)}, abs(a - n), below=0.05, name="|asym - numeric|")
        for e, n, a in zip(eps, num, asy)
    ]
    for i in range(eps.size - 1):
        w = f"{eps[i]:.4g}->{eps[i + 1]:.4g}"
        pts.append(
            judge({"test": "numeric grows", "eps": w}, num[i + 1] - num[i], above=0.0, name="d mu_opt")
        )
        pts.append(
            judge({"test": "asym grows", "eps": w}, asy[i + 1] - asy[i], above=0.0, name="d mu_opt_asym")
        )
    return pts, {"mu0_opt": float(od.mu0_opt)}


def fig8_numeric_to_bound(d: ClaimInputs):
    od = d["optimal_damping"]
    sel = od.eps.values >= 0.06
    eps, num, asy = od.eps.values[sel], od.mu_eps_opt.values[sel], od.mu_eps_opt_asym.values[sel]
    pts = [
        judge(
            {"test": "numeric at 1/sqrt 3", "eps": _r(e)},
            abs(n - MU_MAX),
            below=2e-3,
            name="|mu_opt - 1/sqrt 3|",
        )
        for e, n in zip(eps, num)
    ]
    for i in range(eps.size - 1):
        w = f"{eps[i]:.4g}->{eps[i + 1]:.4g}"
        pts.append(
            judge({"test": "asym grows", "eps": w}, asy[i + 1] - asy[i], above=0.0, name="d mu_opt_asym")
        )
    pts.append(
        judge(
            {"test": "asym beyond 1/sqrt 3", "eps": _r(eps[-1])},
            asy[-1] - MU_MAX,
            above=0.0,
            name="mu_opt_asym - 1/sqrt 3",
        )
    )
    return pts, {}


def fig8_eps23(d: ClaimInputs):
    od = d["optimal_damping"]
    sel = od.eps.values <= 1e-3
    p, se = _fit(od.eps.values[sel], od.mu_eps_opt.values[sel] - float(od.mu0_opt))
    q = abs(p - 2 / 3)
    return [
        judge(
            {"quantity": "exponent"},
            q,
            max(q - 2 * se, 0),
            q + 2 * se,
            below=0.1,
            name="|p - 2/3|",
            detail={"exponent": p, "stderr": se},
        )
    ], {"n_eps": int(sel.sum())}


MEASURES_FIGS = {
    f.__name__: f
    for f in (
        fig2_numerical_matches_airy,
        fig2_first_zero,
        fig2_singularity,
        fig4_regimes,
        fig5_relaxation_oscillations,
        fig5_first_fast_part,
        fig5_airy_agreement,
        fig5_rinf_better_than_rLF,
        landing_after_rinf,
        r0_crossing,
        eps23_exponent,
        fig7_monotone,
        fig8_asymptotic_qualitative,
        fig8_numeric_to_bound,
        fig8_eps23,
    )
}

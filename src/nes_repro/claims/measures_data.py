"""Claims measured on the runs: the scaling law's exponents and constants, Fig. 4's
sequence of regimes, the slow flow against the full order, Fig. 8's premise, the conclusion.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.stats import t as student_t

from nes_repro.claims.pointwise import categorical, extremum_index, judge
from nes_repro.claims.registry import ClaimInputs, NotEvaluated
from nes_repro.simulate.jumps import fit_power_law
from nes_repro.theory.scaling_law import fold_scaling, mu_eps_opt
from nes_repro.theory.zeroth_order import MU_MAX

__all__ = ["MEASURES_DATA"]

STATED = {0.94: "complete_suppression", 0.945: "periodic", 0.97: "smr", 0.98: "no_mitigation"}


def _law_fit(eps: np.ndarray, y: np.ndarray, p0: float, tol: float, what: str):
    """Fit y = C eps^p (95 % Student-t interval of p, log residuals), judged |p - p0| <= tol."""
    decades = math.log10(eps.max() / eps.min())
    if eps.size < 6 or decades < 1.5:
        raise NotEvaluated(
            f"the {what} fit needs >= 6 eps over >= 1.5 decades (has {eps.size} over {decades:.2f})"
        )
    fit = fit_power_law(eps, y)
    half = float(student_t.ppf(0.975, eps.size - 2)) * fit.exponent_stderr
    lx, ly = np.log(eps), np.log(y)
    res = ly - (fit.exponent * lx + math.log(fit.prefactor))
    det = {
        "exponent": fit.exponent,
        "ci95": [fit.exponent - half, fit.exponent + half],
        "log_residuals": [float(x) for x in res],
    }
    dev = abs(fit.exponent - p0)
    pt = judge(
        {"quantity": "exponent", "n_eps": int(eps.size)},
        dev,
        max(dev - half, 0.0),
        dev + half,
        below=tol,
        name=f"|p - {p0:.4g}|",
        detail=det,
    )
    return [pt], {
        "eps_range": [float(eps.min()), float(eps.max())],
        "decades": decades,
        "prefactor": fit.prefactor,
    }


def eps13_exponent(d: ClaimInputs):
    fp = d["fold_passage"]
    return _law_fit(fp.eps.values, float(fp.attrs["s_LF"]) - fp.s_cross.values, 1 / 3, 0.05, "s^LF - s(r^LF)")


def landing_exponent(d: ClaimInputs):
    js = d["jump_scaling"]
    return _law_fit(js.eps.values, js.r_land.values - float(js.r_LF), 2 / 3, 0.05, "r_land - r^LF")


def K0_measured(d: ClaimInputs):
    """K^0 of ``r^0 = r^LF + K^0 eps^(2/3)`` (the unlabelled equation before eq:rinfty) measured on
    the jump-scaling runs, ``(r_jump - r^LF) / eps^(2/3)``."""
    js = d["jump_scaling"]
    eps = js.eps.values
    k = (js.r_jump.values - float(js.r_LF)) / eps ** (2 / 3)
    half = float(student_t.ppf(0.975, k.size - 1)) * float(np.std(k, ddof=1)) / math.sqrt(k.size)
    k_th = fold_scaling(float(js.rho), *d.ab(), float(js.mu), float(js.alpha), float(eps[0])).K0
    km = float(np.mean(k))
    det = {"measured": km, "ci95": [km - half, km + half], "theory": k_th, "per_eps": [float(x) for x in k]}
    pt = judge(
        {"constant": "K0"},
        km / k_th - 1,
        (km - half) / k_th - 1,
        (km + half) / k_th - 1,
        above=-0.05,
        below=0.05,
        name="K0 measured / theory - 1",
        detail=det,
    )
    return [pt], {"eps": [float(x) for x in eps]}


def _predicted(rho: float, th: dict[str, float]) -> str:
    if rho < th["rho_T"]:
        return "complete_suppression"
    if rho < th["rho_P"]:
        return "periodic"
    return "smr" if rho < th["rho_U"] else "no_mitigation"


def _sequence_points(ds, xi: float, label: str):
    k = int(np.argmin(np.abs(ds.xi_h.values - xi)))
    if not math.isclose(float(ds.xi_h.values[k]), xi):
        raise NotEvaluated(f"xi_h = {xi:g} not in claims_data.fig04_xi_h")
    th = {n: float(ds[n].values[k]) for n in ("rho_T", "rho_P", "rho_U")}
    pts = [
        categorical(
            {"xi_h": xi, "test": "rho_T < rho_P < rho_U"},
            th["rho_T"] < th["rho_P"] < th["rho_U"],
            "ordered thresholds",
            th,
        )
    ]
    for t, rho in zip(ds.theta.values, ds.rho_theta.values[k]):
        want = STATED.get(round(float(t), 4))
        if want is not None:
            got = _predicted(float(rho), th)
            pts.append(
                categorical(
                    {"xi_h": xi, label: float(t)},
                    got == want,
                    f"predicted = {want}",
                    {"rho": float(rho), "predicted": got},
                )
            )
    return pts


def fig4_sequence_predicted(d: ClaimInputs):
    return _sequence_points(d["fig04_theory"], 4.0, "theta"), {}


def fig4_sequence_nespar(d: ClaimInputs):
    ds = d["fig04_nespar"]
    pts = _sequence_points(d["fig04_theory"], float(ds.attrs["xi_h"]), "theta (theory)")
    for t, reg in zip(ds.theta.values, ds.regime.values):
        want = STATED.get(round(float(t), 4))
        if want is not None:
            pts.append(
                categorical(
                    {"xi_h": float(ds.attrs["xi_h"]), "theta (simulated)": float(t)},
                    str(reg) == want,
                    f"regime = {want}",
                    {"detected": str(reg)},
                )
            )
    return pts, {}


def fig4_no_nes_lco(d: ClaimInputs):
    """Without NES the wing settles on a limit cycle: steady, grown amplitude over the last half."""
    ds = d["fig04"]
    x0 = float(ds.attrs["x0"])
    pts = []
    n = ds.t.size
    for t, x in zip(ds.theta.values, ds.x_bare.values):
        a3, a4 = float(np.max(np.abs(x[n // 2 : 3 * n // 4]))), float(np.max(np.abs(x[3 * n // 4 :])))
        det = {"amplitude_3rd_quarter": a3, "amplitude_4th_quarter": a4, "x0": x0}
        pts.append(
            judge(
                {"theta": float(t), "test": "steady"},
                abs(a4 / a3 - 1),
                below=0.02,
                name="|A4/A3 - 1|",
                detail=det,
            )
        )
        pts.append(judge({"theta": float(t), "test": "grown"}, a4 / x0, above=10.0, name="A4 / x0"))
    return pts, {}


def _by_system(pr, var: str) -> tuple[float, float]:
    """``(full, slow)`` of a paired-runs variable, read by its ``system`` label."""
    return float(pr[var].sel(system="full")), float(pr[var].sel(system="slow"))


def averaged_ab_demodulated(d: ClaimInputs):
    pr = d["paired_runs"]
    pts = []
    for var in ("periodic_r", "periodic_s"):
        full, slow = _by_system(pr, var)
        pts.append(
            judge(
                {"envelope": var.split("_")[1]},
                abs(full / slow - 1),
                below=0.03,
                name="|full / slow - 1|",
                detail={"full": full, "slow": slow},
            )
        )
    return pts, {"rho": float(pr.attrs["rho_periodic"]), "eps": float(pr.attrs["eps"])}


def smr_is_relaxation(d: ClaimInputs):
    pr = d["paired_runs"]
    nf, ns = _by_system(pr, "relax_n_jumps")
    pts = [judge({"quantity": "jumps of the full order"}, nf, above=2.5, name="n jumps")]
    for var in ("relax_period", "relax_r_jump", "relax_r_land"):
        full, slow = _by_system(pr, var)
        pts.append(
            judge(
                {"quantity": var.removeprefix("relax_")},
                abs(full / slow - 1),
                below=0.07,
                name="|full / slow - 1|",
                detail={"full": full, "slow": slow},
            )
        )
    return pts, {"rho": float(pr.attrs["rho_relax"]), "n_jumps_slow": ns}


def fig8_premise_optimum(d: ClaimInputs):
    """The argmax over mu of the full-order limits against mu^opt_eps (the solved law's)."""
    a, b = d.ab()
    pts = []
    for eps in d.fig6_eps("full"):
        mu, lim, lo, hi = d.band("full", eps)
        k = extremum_index(lim, largest=True)  # a flat top: the first mu, on any machine
        # the argmax is known to the grid: any mu whose band reaches the top limit's band
        cand = mu[hi >= lo[k]]
        h = float(np.max(np.diff(mu)))
        m_opt = mu_eps_opt(a, b, d.alpha(), eps)
        q = abs(m_opt - mu[k])
        qlo = max(float(np.min(np.abs(cand - m_opt))) - h / 2, 0.0)
        qhi = float(np.max(np.abs(cand - m_opt))) + h / 2
        pts.append(
            judge(
                {"eps": eps},
                q,
                qlo,
                qhi,
                below=0.05,
                name="|mu^opt_eps - argmax sim|",
                detail={"mu_opt_eps": m_opt, "argmax_sim": float(mu[k]), "grid_step": h},
            )
        )
    return pts, {}


def ccl_zeroth_limit_depreciates(d: ClaimInputs):
    """The zeroth order's error against the full-order limit grows from each eps to the next."""
    eps_all = d.fig6_eps("full")
    pts = []
    for e1, e2 in zip(eps_all[:-1], eps_all[1:]):
        mu, l1, lo1, hi1 = d.band("full", e1)
        _, l2, lo2, hi2 = d.band("full", e2)
        z = d.predictions(e1, mu)["zeroth"]
        for i, m in enumerate(mu):
            err = [abs(z[i] - x) / x for x in (l1[i], lo1[i], hi1[i], l2[i], lo2[i], hi2[i])]
            q = err[3] - err[0]
            qa, qb = min(err[4:]) - max(err[1:3]), max(err[4:]) - min(err[1:3])
            pts.append(
                judge(
                    {"eps": f"{e1:g}->{e2:g}", "mu": round(float(m), 6)},
                    q,
                    qa,
                    qb,
                    above=0.0,
                    name="error growth",
                    detail={"err1": err[0], "err2": err[3]},
                )
            )
    return pts, {}


def ccl_zeroth_trajectory_depreciates(d: ClaimInputs):
    """The zeroth order's jump ordinate r^LF misses the measured jump and landing more at larger eps."""
    js = d["jump_scaling"]
    rlf, eps = float(js.r_LF), js.eps.values
    pts = []
    for var in ("r_jump", "r_land"):
        off = (js[var].values - rlf) / rlf
        for i in range(eps.size - 1):
            pts.append(
                judge(
                    {"point": var, "eps": f"{eps[i]:g}->{eps[i + 1]:g}"},
                    off[i + 1] - off[i],
                    above=0.0,
                    name="growth of |r - r^LF| / r^LF",
                    detail={"offset_1": off[i], "offset_2": off[i + 1]},
                )
            )
    return pts, {}


def smr_limit_value(d: ClaimInputs):
    """Relaxation oscillations need the folds: none for mu > 1/sqrt(3), some for mu below."""
    ds = d["smr_bound"]
    pts = []
    for i, mu in enumerate(ds.mu.values):
        osc = [bool(x) for x in ds.relaxing.values[i]]
        if mu < MU_MAX:
            pts.append(categorical({"mu": float(mu)}, any(osc), "relaxation oscillations at some rho"))
        else:
            pts.append(
                categorical(
                    {"mu": float(mu)},
                    not any(osc),
                    "no relaxation oscillation at any rho",
                    {"rho_relaxing": [float(r) for r, o in zip(ds.rho.values, osc) if o]},
                )
            )
    return pts, {}


MEASURES_DATA = {
    f.__name__: f
    for f in (
        eps13_exponent,
        landing_exponent,
        K0_measured,
        fig4_sequence_predicted,
        fig4_sequence_nespar,
        fig4_no_nes_lco,
        averaged_ab_demodulated,
        smr_is_relaxation,
        fig8_premise_optimum,
        ccl_zeroth_limit_depreciates,
        ccl_zeroth_trajectory_depreciates,
        smr_limit_value,
    )
}

"""One measuring function per claim id of ``config/claims.yaml``.

Each function takes the :class:`~nes_repro.claims.registry.ClaimInputs` and returns the
measured numbers and a verdict (``reproduced``, ``partly`` or ``not_reproduced``).
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from nes_repro.claims.registry import ClaimInputs, _verdict
from nes_repro.theory.centre_manifold import airy_zeros, fold_jacobian
from nes_repro.theory.zeroth_order import MU_MAX, rho0_U, rho0_U_numeric, rho_S

__all__ = [
    "MEASURES",
]


# ----------------------------------------------------------------------------- measures


def hopf_point(d: ClaimInputs) -> tuple[dict, str]:
    th = float(d["model"].sigma_hopf)
    return {"theta_hopf": th, "paper": 0.933}, _verdict([abs(th - 0.933) <= 5e-4])


def fold_jacobian_eigenvalues(d: ClaimInputs) -> tuple[dict, str]:
    alpha = 5.0 / float(d["model"].omega) ** 2
    mus = np.linspace(0.01, MU_MAX * (1 - 1e-3), 25)
    dev = 0.0
    for m in mus:
        ev = np.sort(np.linalg.eigvals(fold_jacobian(m, alpha)).real)
        dev = max(dev, abs(ev[0] + m), abs(ev[1]))
    return {"max_deviation": dev, "n_mu": mus.size}, _verdict([dev <= 1e-10])


def airy_zeros_claim(d: ClaimInputs) -> tuple[dict, str]:
    zp, z = airy_zeros()
    return (
        {"Ai_prime_zero": zp, "Ai_zero": z, "paper": [1.01879, 2.33810]},
        _verdict([abs(zp - 1.01879) <= 1e-5, abs(z - 2.33810) <= 1e-5]),
    )


def mu_star_below_bound(d: ClaimInputs) -> tuple[dict, str]:
    a, b = d.ab()
    ms = float(d["limits"].mu_star)
    ok = math.isfinite(ms) and 0 < ms < MU_MAX
    res = abs(rho0_U(a, b, ms) - rho_S(a, b, ms)) if ok else math.nan
    return {"mu_star": ms, "residual": res, "bound": MU_MAX}, _verdict([ok and res <= 1e-6])


def zeroth_order_alpha_independent(d: ClaimInputs) -> tuple[dict, str]:
    a, b = d.ab()
    spread = 0.0
    for m in np.linspace(0.05, 0.45, 5):
        vals = [rho0_U_numeric(a, b, m, al) for al in (1.0, 7.27, 40.0)]
        spread = max(spread, (max(vals) - min(vals)) / abs(np.mean(vals)))
    return {"max_relative_spread": spread}, _verdict([spread <= 1e-9])


def fig4_regimes(d: ClaimInputs) -> tuple[dict, str]:
    ds = d["fig04"]
    got = [str(x) for x in ds.regime.values]
    want = ["complete_suppression", "periodic", "smr", "no_mitigation"]
    thetas = [float(t) for t in ds.theta.values]
    if thetas != [0.94, 0.945, 0.97, 0.98]:
        return {"theta": thetas, "regimes": got, "note": "config differs from Fig. 4"}, "not_reproduced"
    return {"theta": thetas, "regimes": got, "expected": want}, _verdict([g == w for g, w in zip(got, want)])


def fig5_relaxation_oscillations(d: ClaimInputs) -> tuple[dict, str]:
    ds = d["fig05"]
    kinds = [str(k) for k in np.atleast_1d(ds.jump_kind.values)] if "jump_kind" in ds else []
    n = len(kinds)
    return {"n_left_to_right_jumps": n}, _verdict([n >= 3 and all(k == "left_to_right" for k in kinds)])


def fig5_airy_agreement(d: ClaimInputs) -> tuple[dict, str]:
    tr, law = d["fig05"], d["law05"]
    sLF, rLF, r0 = float(law.s_LF), float(law.r_LF), float(law.r0)
    tau = tr.tau.values
    t_jump = float(tr.attrs["tau_first_jump"])
    t_land = float(tr.attrs["tau_first_landing_left"])
    sel = (tau >= t_land) & (tau <= t_jump)
    r, s = tr.r.values[sel], tr.s.values[sel]
    # on the approach r increases monotonically; keep the increasing part
    keep = np.concatenate([[True], np.diff(r) > 0])
    r, s = r[keep], s[keep]
    grid = np.linspace(rLF - 0.03, r0, 60)
    grid = grid[(grid >= r.min()) & (grid <= r.max())]
    s_traj = np.interp(grid, r, s)
    s_law = np.interp(grid, law.r.values, law.s_star.values)
    err = float(np.max(np.abs(s_traj - s_law)))
    return (
        {
            "max_abs_ds": err,
            "threshold": 0.05 * sLF,
            "r_range": [float(grid.min()), float(grid.max())],
            "n_points": int(grid.size),
        },
        _verdict([grid.size >= 20 and err <= 0.05 * sLF]),
    )


def fig5_rinf_better_than_rLF(d: ClaimInputs) -> tuple[dict, str]:
    tr, law = d["fig05"], d["law05"]
    r_land = float(tr.attrs["r_land_first"])
    e_inf = abs(r_land - float(law.r_inf))
    e_lf = abs(r_land - float(law.r_LF))
    return (
        {
            "r_land": r_land,
            "r_inf": float(law.r_inf),
            "r_LF": float(law.r_LF),
            "err_rinf": e_inf,
            "err_rLF": e_lf,
        },
        _verdict([e_inf < e_lf]),
    )


def _solved_at(d: ClaimInputs, eps: float, mu: np.ndarray) -> np.ndarray:
    lim = d["limits"]
    k = int(np.argmin(np.abs(lim.eps.values - eps)))
    return np.interp(mu, lim.mu.values, lim.rho_eps_U.values[k])


def fig6_zeroth_order_inaccurate(d: ClaimInputs) -> tuple[dict, str]:
    sw = d.sweep("full", 0.001)
    if sw is None:
        return {"note": "no full-order sweep at eps = 0.001"}, "not_reproduced"
    mu, sim = sw.mu.values, sw.rho_limit.values
    lim = d["limits"]
    zero = np.interp(mu, lim.mu.values, lim.rho0_star.values)
    e0 = float(np.nanmean(np.abs(zero - sim) / sim))
    e1 = float(np.nanmean(np.abs(_solved_at(d, 0.001, mu) - sim) / sim))
    return {"mean_rel_err_zeroth": e0, "mean_rel_err_solved": e1}, _verdict([e0 >= 0.03 and e0 >= 2 * e1])


def fig6_solved_very_good_eps0001(d: ClaimInputs) -> tuple[dict, str]:
    out, flags = {}, []
    for system in ("slow", "full"):
        sw = d.sweep(system, 0.001)
        if sw is None:
            flags.append(False)
            continue
        mu, sim = sw.mu.values, sw.rho_limit.values
        err = np.abs(_solved_at(d, 0.001, mu) - sim) / sim
        out[f"max_rel_err_{system}"] = float(np.nanmax(err))
        flags.append(bool(np.all(err <= 0.03)))
    return out, _verdict(flags)


def fig6_closer_to_full_mid_eps(d: ClaimInputs) -> tuple[dict, str]:
    out, flags = {}, []
    for eps in (0.005, 0.02):
        sf, ss = d.sweep("full", eps), d.sweep("slow", eps)
        if sf is None or ss is None:
            flags.append(False)
            continue
        mu = sf.mu.values
        pred = _solved_at(d, eps, mu)
        df = float(np.nanmean(np.abs(pred - sf.rho_limit.values)))
        ds_ = float(np.nanmean(np.abs(pred - np.interp(mu, ss.mu.values, ss.rho_limit.values))))
        out[f"eps{eps:g}"] = {"mean_dist_full": df, "mean_dist_slow": ds_}
        flags.append(df < ds_)
    return out, _verdict(flags)


def fig6_no_interior_max_eps01(d: ClaimInputs) -> tuple[dict, str]:
    lim = d["limits"]
    k = int(np.argmin(np.abs(lim.eps.values - 0.1)))
    y = lim.rho_eps_U.values[k]
    n = y.size
    tail = y[int(0.9 * n) :]
    argmax = int(np.nanargmax(y))
    return (
        {"argmax_mu": float(lim.mu.values[argmax]), "mu_max_grid": float(lim.mu.values[-1])},
        _verdict([argmax == n - 1 and bool(np.all(np.diff(tail) > 0))]),
    )


def fig6_asymptotic_deteriorates(d: ClaimInputs) -> tuple[dict, str]:
    lim = d["limits"]
    mask = lim.mu.values <= 0.45  # clear of mu* and of the fold merger at 1/sqrt(3)
    out = {}
    for eps in (0.001, 0.1):
        k = int(np.argmin(np.abs(lim.eps.values - eps)))
        sol, asy = lim.rho_eps_U.values[k][mask], lim.rho_eps_U_asym.values[k][mask]
        out[f"max_rel_dev_eps{eps:g}"] = float(np.nanmax(np.abs(asy - sol) / np.abs(sol)))
    return out, _verdict([out["max_rel_dev_eps0.001"] <= 0.03, out["max_rel_dev_eps0.1"] >= 0.5])


def fig6_full_below_slow(d: ClaimInputs) -> tuple[dict, str]:
    below, gaps = [], []
    for sf in d["sweeps"]:
        if sf.attrs["system"] != "full":
            continue
        ss = d.sweep("slow", float(sf.attrs["eps"]))
        if ss is None:
            continue
        slow = np.interp(sf.mu.values, ss.mu.values, ss.rho_limit.values)
        full = sf.rho_limit.values
        below.extend((full < slow).tolist())
        gaps.extend(((slow - full) / slow).tolist())
    if not below:
        return {"note": "no paired sweeps"}, "not_reproduced"
    frac = float(np.mean(below))
    med = float(np.nanmedian(gaps))
    return {"fraction_full_below": frac, "median_rel_gap": med, "n_points": len(below)}, _verdict(
        [frac >= 0.7, 0 < med <= 0.15]
    )


def fig8_asymptotic_qualitative(d: ClaimInputs) -> tuple[dict, str]:
    od = d["optimal_damping"]
    sel = od.eps.values <= 0.04
    num, asy = od.mu_eps_opt.values[sel], od.mu_eps_opt_asym.values[sel]
    m0 = float(od.mu0_opt)
    dev = float(np.max(np.abs(asy - num)))
    inc = bool(num[-1] > m0 and asy[-1] > m0 and np.all(np.diff(asy) > 0))
    return {"max_abs_dev": dev, "mu0_opt": m0}, _verdict([inc, dev <= 0.05])


def fig8_numeric_to_bound(d: ClaimInputs) -> tuple[dict, str]:
    od = d["optimal_damping"]
    sel = od.eps.values >= 0.06
    num, asy = od.mu_eps_opt.values[sel], od.mu_eps_opt_asym.values[sel]
    dev = float(np.max(np.abs(num - MU_MAX)))
    grows = bool(np.all(np.diff(asy) > 0) and asy[-1] > MU_MAX)
    return {"max_dev_from_bound": dev, "asym_at_eps_max": float(asy[-1])}, _verdict([dev <= 2e-3, grows])


def eps23_exponent(d: ClaimInputs) -> tuple[dict, str]:
    js = d["jump_scaling"]
    p = float(js.attrs["exponent_jump"])
    return {"exponent": p, "eps_range": [float(js.eps.min()), float(js.eps.max())]}, _verdict(
        [abs(p - 2 / 3) <= 0.05]
    )


MEASURES: dict[str, Callable[[ClaimInputs], tuple[dict, str]]] = {
    "hopf_point": hopf_point,
    "fold_jacobian_eigenvalues": fold_jacobian_eigenvalues,
    "airy_zeros": airy_zeros_claim,
    "mu_star_below_bound": mu_star_below_bound,
    "zeroth_order_alpha_independent": zeroth_order_alpha_independent,
    "fig4_regimes": fig4_regimes,
    "fig5_relaxation_oscillations": fig5_relaxation_oscillations,
    "fig5_airy_agreement": fig5_airy_agreement,
    "fig5_rinf_better_than_rLF": fig5_rinf_better_than_rLF,
    "fig6_zeroth_order_inaccurate": fig6_zeroth_order_inaccurate,
    "fig6_solved_very_good_eps0001": fig6_solved_very_good_eps0001,
    "fig6_closer_to_full_mid_eps": fig6_closer_to_full_mid_eps,
    "fig6_no_interior_max_eps01": fig6_no_interior_max_eps01,
    "fig6_asymptotic_deteriorates": fig6_asymptotic_deteriorates,
    "fig6_full_below_slow": fig6_full_below_slow,
    "fig8_asymptotic_qualitative": fig8_asymptotic_qualitative,
    "fig8_numeric_to_bound": fig8_numeric_to_bound,
    "eps23_exponent": eps23_exponent,
}

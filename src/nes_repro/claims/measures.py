"""Claims on the theory of Sections 3 and 4 and on the wing's linear model (Section 5.1).

Each function takes the :class:`~nes_repro.claims.registry.ClaimInputs` and returns the
judged points (:mod:`nes_repro.claims.pointwise`) and a dict of supporting numbers.  The
quantities here are closed forms against independent numerics (root finding, finite
differences, eigenvalues): their error is round-off or a stated solver tolerance, far
below every threshold, so they carry no band.
"""

from __future__ import annotations

import math

import numpy as np

from nes_repro.claims.pointwise import categorical, judge
from nes_repro.claims.registry import ClaimInputs
from nes_repro.model.rootfind import refine_root
from nes_repro.theory.centre_manifold import (
    airy_zeros,
    centre_manifold_coefficients_numeric,
    centre_manifold_coefficients_printed,
    fast_rhs,
    fold_jacobian,
)
from nes_repro.theory.scaling_law import rho_eps_U, rho_eps_U_asymptotic
from nes_repro.theory.zeroth_order import (
    MU_MAX,
    critical_manifold,
    critical_manifold_derivative,
    critical_manifold_phase,
    f_on_manifold,
    fixed_points,
    fold_points,
    mu0_opt,
    mu0_opt_numeric,
    rho0_U,
    rho0_U_numeric,
    rho_S,
    trivial_solution_stable,
)

__all__ = ["MEASURES_THEORY"]

MUS = tuple(np.linspace(0.05, 0.55, 11))  # inside (0, 1/sqrt 3), clear of the fold merger


def _r(x: float) -> float:
    return round(float(x), 6)


def hopf_point(d: ClaimInputs):
    th = float(d["model"].sigma_hopf)
    return [judge({"system": "wing"}, abs(th - 0.933), below=5e-4, name="|Theta_Hopf - 0.933|")], {
        "theta_hopf": th
    }


def hopf_transversal(d: ClaimInputs):
    m = d["model"]
    th0 = float(m.sigma_hopf)
    pts = []
    for th, lr in zip(m.theta.values, m.lambda1_re.values):
        if abs(th - th0) <= 0.1 and abs(th - th0) > 1e-9:
            q = math.copysign(1.0, th - th0) * lr
            pts.append(judge({"theta": _r(th)}, q, above=0.0, name="sign(Theta - Theta_Hopf) Re lambda_1"))
    return pts, {"theta_hopf": th0}


def fold_jacobian_eigenvalues(d: ClaimInputs):
    alpha = d.alpha()
    pts = []
    for m in np.linspace(0.01, MU_MAX * (1 - 1e-3), 25):
        ev = np.sort(np.linalg.eigvals(fold_jacobian(m, alpha)).real)
        dev = max(abs(ev[0] + m), abs(ev[1]))
        pts.append(judge({"mu": _r(m)}, dev, below=1e-10, name="max |lambda - {0, -mu}|"))
    return pts, {"alpha": alpha}


def airy_zeros_claim(d: ClaimInputs):
    zp, z = airy_zeros()
    return [
        judge(
            {"zero": "Ai'"},
            abs(zp - 1.01879),
            below=1e-5,
            name="|computed - 1.01879|",
            detail={"computed": zp},
        ),
        judge(
            {"zero": "Ai"}, abs(z - 2.33810), below=1e-5, name="|computed - 2.33810|", detail={"computed": z}
        ),
    ], {}


def _extrema(mu: float, alpha: float) -> list[tuple[float, float]]:
    """Zeros of H' on (0, 2 s_max] with the sign of H'' there: (s, H'')."""
    s_max = 2.0 / math.sqrt(alpha)
    grid = np.linspace(1e-6, s_max, 4001)
    dh = critical_manifold_derivative(grid, mu, alpha)
    out = []
    for i in np.flatnonzero(np.sign(dh[:-1]) != np.sign(dh[1:])):
        s = refine_root(
            lambda x: float(critical_manifold_derivative(x, mu, alpha)),
            grid[i],
            grid[i + 1],
            xtol=1e-15,
            sign_hint=(dh[i], dh[i + 1]),
        )
        h = 1e-6 * s
        d2 = float(
            critical_manifold_derivative(s + h, mu, alpha) - critical_manifold_derivative(s - h, mu, alpha)
        )
        out.append((s, d2))
    return out


def folds_eq_rNrm(d: ClaimInputs):
    pts = []
    for alpha in (5.0, d.alpha()):
        for m in MUS:
            fp = fold_points(m, alpha)
            ext = _extrema(m, alpha)
            ok = len(ext) == 2 and ext[0][1] < 0 < ext[1][1]  # a maximum, then a minimum
            dev = (
                max(abs(ext[0][0] - fp["s_LF"]), abs(ext[1][0] - fp["s_RF"])) / fp["s_LF"] if ok else math.nan
            )
            det = {"n_extrema": len(ext), "max_then_min": ok}
            pts.append(
                judge({"alpha": _r(alpha), "mu": _r(m)}, dev, below=1e-9, name="rel. deviation", detail=det)
            )
    return pts, {}


def no_extrema_beyond_bound(d: ClaimInputs):
    pts = []
    alpha = d.alpha()
    for m in (MU_MAX * 1.001, 0.6, 0.7, 0.8, 1.0, 1.5):
        grid = np.linspace(1e-6, 2.0 / math.sqrt(alpha), 4001)
        q = float(np.min(critical_manifold_derivative(grid, m, alpha)))
        pts.append(judge({"mu": _r(m)}, q, above=0.0, name="min_s d_sH"))
    return pts, {"alpha": alpha}


def _fast_jacobian(r: float, s: float, D: float, mu: float, alpha: float, h: float = 1e-7) -> np.ndarray:
    def g(x, y):
        return np.array(fast_rhs(r, x, y, mu, alpha), dtype=float)

    return np.column_stack([(g(s + h, D) - g(s - h, D)) / (2 * h), (g(s, D + h) - g(s, D - h)) / (2 * h)])


def attracting_where_H_increasing(d: ClaimInputs):
    alpha = d.alpha()
    pts = []
    for m in MUS:
        fp = fold_points(m, alpha)
        mism, n = 0, 0
        for s in np.linspace(0.02 * fp["s_LF"], 1.5 * fp["s_U"], 300):
            dh = float(critical_manifold_derivative(s, m, alpha))
            if abs(dh) < 1e-3:  # at the folds the test is degenerate
                continue
            r, D = float(critical_manifold(s, m, alpha)), float(critical_manifold_phase(s, m, alpha))
            attracting = bool(np.all(np.linalg.eigvals(_fast_jacobian(r, s, D, m, alpha)).real < 0))
            mism += attracting != (dh > 0)
            n += 1
        pts.append(
            categorical(
                {"mu": _r(m)}, mism == 0, "attracting iff d_sH > 0", {"samples": n, "mismatches": mism}
            )
        )
    return pts, {"alpha": alpha}


def projections_eq_N2(d: ClaimInputs):
    """eq:N2 as printed against the roots of its defining equations H(s) = r^RF, H(s) = r^LF."""
    alpha = d.alpha()
    pts = []
    for m in MUS:
        fp = fold_points(m, alpha)
        S = math.sqrt(1 - 3 * m**2)
        c = 2 * math.sqrt(2) / (3 * math.sqrt(alpha))
        s_d, s_u = c * math.sqrt(1 - S), c * math.sqrt(1 + S)  # eq:N2, tex lines 500-503

        def h_minus(x, level, m=m):
            return float(critical_manifold(x, m, alpha)) - level

        num_d = refine_root(h_minus, 1e-9, fp["s_LF"], args=(fp["r_RF"],), xtol=1e-15)
        num_u = refine_root(h_minus, fp["s_RF"], 4.0 / math.sqrt(alpha), args=(fp["r_LF"],), xtol=1e-15)
        order = num_d < fp["s_LF"] < fp["s_RF"] < num_u
        dev = max(abs(s_d - num_d), abs(s_u - num_u)) / fp["s_LF"]
        det = {"s_D": s_d, "s_U": s_u, "root_D": num_d, "root_U": num_u}
        pts.append(
            judge(
                {"mu": _r(m)}, dev if order else math.nan, below=1e-9, name="rel. |eq:N2 - root|", detail=det
            )
        )
    return pts, {"alpha": alpha}


def _roots_f(rho, a, b, m, alpha) -> list[float]:
    grid = np.linspace(1e-4, 3.0 / math.sqrt(alpha), 6001)
    v = f_on_manifold(grid, rho, a, b, m, alpha) / grid
    idx = np.flatnonzero(np.sign(v[:-1]) != np.sign(v[1:]))
    f = lambda x: float(f_on_manifold(x, rho, a, b, m, alpha)) / x  # noqa: E731
    return [refine_root(f, grid[i], grid[i + 1], xtol=1e-15, sign_hint=(v[i], v[i + 1])) for i in idx]


def fixed_points_closed_form(d: ClaimInputs):
    a, b = d.ab()
    alpha = d.alpha()
    pts = []
    for m in MUS:
        rs = rho_S(a, b, m)
        for frac in (0.02, 0.2, 0.5):
            rho = rs - frac * (1 + abs(rs))
            closed = [x for x in fixed_points(rho, a, b, m, alpha) if math.isfinite(x)]
            num = _roots_f(rho, a, b, m, alpha)
            ok = len(num) == len(closed) == 2
            dev = max(abs(x - y) / y for x, y in zip(num, closed)) if ok else math.nan
            det = {"numeric": num, "closed_form": closed}
            pts.append(
                judge({"mu": _r(m), "rho": _r(rho)}, dev, below=1e-9, name="rel. deviation", detail=det)
            )
    return pts, {}


def rho_S_existence(d: ClaimInputs):
    a, b = d.ab()
    alpha = d.alpha()
    pts = []
    for m in MUS:
        rs = rho_S(a, b, m)
        below = len(_roots_f(rs - 1e-3 * (1 + abs(rs)), a, b, m, alpha))
        above = len(_roots_f(rs + 1e-3 * (1 + abs(rs)), a, b, m, alpha))
        det = {"roots_below_rho_S": below, "roots_above_rho_S": above}
        pts.append(categorical({"mu": _r(m)}, below == 2 and above == 0, "2 roots below rho^S, 0 above", det))
    return pts, {}


def rho10_closed_form(d: ClaimInputs):
    a, b = d.ab()
    ms = float(d["limits"].mu_star)
    pts = []
    for m in np.linspace(0.05, 0.95 * ms, 10):
        num = rho0_U_numeric(a, b, m, d.alpha())
        dev = abs(rho0_U(a, b, m) - num) / abs(num)
        pts.append(judge({"mu": _r(m)}, dev, below=1e-8, name="rel. deviation", detail={"numeric": num}))
    return pts, {"mu_star": ms}


def mu_star_below_bound(d: ClaimInputs):
    a, b = d.ab()
    ms = float(d["limits"].mu_star)
    res = abs(rho0_U(a, b, ms) - rho_S(a, b, ms)) if math.isfinite(ms) else math.nan
    return [
        judge({"quantity": "mu*"}, ms, above=0.0, below=MU_MAX, name="mu*"),
        judge({"quantity": "residual"}, res, below=1e-6, name="|rho^U_0 - rho^S| at mu*"),
    ], {"bound": MU_MAX}


def zeroth_order_alpha_independent(d: ClaimInputs):
    a, b = d.ab()
    pts = []
    for m in np.linspace(0.05, 0.45, 5):
        vals = [rho0_U_numeric(a, b, m, al) for al in (1.0, 7.27, 40.0)]
        spread = (max(vals) - min(vals)) / abs(np.mean(vals))
        pts.append(judge({"mu": _r(m)}, spread, below=1e-9, name="relative spread over alpha"))
    return pts, {"alpha": [1.0, 7.27, 40.0]}


def muopt0_closed_form(d: ClaimInputs):
    a, b = d.ab()
    closed, num = mu0_opt(a, b), mu0_opt_numeric(a, b)
    ms = float(d["limits"].mu_star)
    return [
        judge({"quantity": "mu0_opt"}, abs(closed - num), below=1e-6, name="|eq:muopt0 - argmax rho^U_0|"),
        judge({"quantity": "mu0_opt < mu*"}, ms - closed, above=0.0, name="mu* - mu0_opt"),
    ], {"closed_form": closed, "numeric": num, "mu_star": ms}


def aa_closed_form(d: ClaimInputs):
    alpha = d.alpha()
    pts = []
    for m in MUS:
        pr = np.array(centre_manifold_coefficients_printed(m, alpha))
        # second-difference derivatives: Richardson-extrapolate steps h, h/2; the band is
        # the size of the correction (the error estimate of the h/2 result)
        n1, n2 = (np.array(centre_manifold_coefficients_numeric(m, alpha, h=h)[:2]) for h in (1e-4, 5e-5))
        rich = (4 * n2 - n1) / 3
        dev = float(np.max(np.abs(pr - rich) / np.abs(rich)))
        err = float(np.max(np.abs(rich - n2) / np.abs(rich)))
        det = {"a1_a2_printed": pr.tolist(), "a1_a2_numeric": rich.tolist()}
        pts.append(
            judge(
                {"mu": _r(m)},
                dev,
                max(dev - err, 0.0),
                dev + err,
                below=1e-4,
                name="rel. deviation",
                detail=det,
            )
        )
    return pts, {"normalisation": "r_a = (., 1), docs/errata.md E8", "h": [1e-4, 5e-5]}


def _below_mu_star(d: ClaimInputs) -> list[float]:
    # rho^U_0 is the zeroth-order limit only below mu*; at mu* the series diverges
    ms = float(d["limits"].mu_star)
    return [m for m in MUS if m < ms - 0.05]


def rho_eps_eps23(d: ClaimInputs):
    a, b = d.ab()
    alpha = d.alpha()
    eps = np.array([1e-7, 1e-6, 1e-5])
    pts = []
    for m in _below_mu_star(d):
        r0 = rho0_U(a, b, m)
        dev = np.array([abs(rho_eps_U(a, b, m, alpha, e) - r0) for e in eps])
        p = float(np.polyfit(np.log(eps), np.log(dev), 1)[0])
        pts.append(
            judge({"mu": _r(m)}, abs(p - 2 / 3), below=0.05, name="|exponent - 2/3|", detail={"exponent": p})
        )
    return pts, {"eps": eps.tolist()}


def mitlimEps_first_order(d: ClaimInputs):
    a, b = d.ab()
    alpha = d.alpha()
    pts = []
    for m in _below_mu_star(d):
        r0 = rho0_U(a, b, m)
        sol, asy = rho_eps_U(a, b, m, alpha, 1e-6), rho_eps_U_asymptotic(a, b, m, alpha, 1e-6)
        q = abs(asy - sol) / abs(sol - r0)
        pts.append(judge({"mu": _r(m)}, q, below=0.05, name="|asym - solved| / |solved - rho^U_0|"))
    return pts, {"eps": 1e-6}


def _rho_trivial(a: complex, b: complex, mu: float, eps: float, rho_max: float) -> float:
    """Largest rho at which the trivial solution is stable (complete suppression), bisected."""
    if trivial_solution_stable(rho_max, a, b, mu, eps):
        return rho_max
    lo, hi = -abs(rho_max) - 1.0, rho_max
    while hi - lo > 1e-10:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if trivial_solution_stable(mid, a, b, mu, eps) else (lo, mid)
    return lo


def complete_suppression_negligible(d: ClaimInputs):
    a, b = d.ab()
    pts = []
    for eps in d.fig6_eps("full"):
        mu, lim, lo, hi = d.band("full", eps)
        for i, m in enumerate(mu):
            rt = _rho_trivial(a, b, m, eps, lim[i])
            det = {"rho_trivial_unstable": rt, "limit": lim[i]}
            pts.append(
                judge(
                    {"eps": eps, "mu": _r(m)},
                    rt / lim[i],
                    rt / hi[i],
                    rt / lo[i],
                    below=0.1,
                    name="rho_T / limit",
                    detail=det,
                )
            )
    return pts, {}


MEASURES_THEORY = {
    "hopf_point": hopf_point,
    "hopf_transversal": hopf_transversal,
    "fold_jacobian_eigenvalues": fold_jacobian_eigenvalues,
    "airy_zeros": airy_zeros_claim,
    "folds_eq_rNrm": folds_eq_rNrm,
    "no_extrema_beyond_bound": no_extrema_beyond_bound,
    "attracting_where_H_increasing": attracting_where_H_increasing,
    "projections_eq_N2": projections_eq_N2,
    "fixed_points_closed_form": fixed_points_closed_form,
    "rho_S_existence": rho_S_existence,
    "rho10_closed_form": rho10_closed_form,
    "mu_star_below_bound": mu_star_below_bound,
    "zeroth_order_alpha_independent": zeroth_order_alpha_independent,
    "muopt0_closed_form": muopt0_closed_form,
    "aa_closed_form": aa_closed_form,
    "rho_eps_eps23": rho_eps_eps23,
    "mitlimEps_first_order": mitlimEps_first_order,
    "complete_suppression_negligible": complete_suppression_negligible,
}

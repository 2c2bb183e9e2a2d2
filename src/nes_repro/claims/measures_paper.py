"""Claims on the paper's own algebra (Sections 3 and 4), from the model's alpha.

Each printed formula is evaluated as printed (the expected side) and compared with an
independent computation from the equations it is derived from: root finding, finite
differences, a numerical integration.  Errors are round-off or stated solver tolerances.
"""

from __future__ import annotations

import cmath
import math

import numpy as np
from scipy.integrate import solve_ivp
from scipy.special import airy

from nes_repro.claims.pointwise import categorical, judge
from nes_repro.claims.registry import ClaimInputs
from nes_repro.model.rootfind import refine_root
from nes_repro.theory.centre_manifold import centre_manifold_coefficients, fold_jacobian_printed
from nes_repro.theory.scaling_law import fold_scaling
from nes_repro.theory.zeroth_order import critical_manifold, fixed_points, fold_points, rho_S

__all__ = ["MEASURES_PAPER"]

MUS = (0.1, 0.2, 0.3, 0.4, 0.5)


def _r(x: float) -> float:
    return round(float(x), 6)


def _g_printed(r, s, D, mu, alpha, eps=0.0, a=0j, b=0j):
    """f, g~1, g~2 of eq:slowReal as printed (tex lines 396-400)."""
    f = None
    g1 = -0.5 * (mu * s + r * math.cos(D))
    g2 = 0.375 * alpha * s**2 - 0.5 + r / (2 * s) * math.sin(D)
    g2 += eps * (a.imag + b.imag * math.cos(D) / r + b.real * math.sin(D) / r)
    return f, g1, g2


def polar_form_f_g(d: ClaimInputs):
    """eq:slowcomplex2 converted to polar coordinates against the printed f, g~1, g~2.

    The derived phase rate ``Delta'`` is split into its ``eps = 0`` part (``phi1' = 0``) and
    its ``O(eps)`` part, each compared with the printed one on its own, so that either can fail.
    """
    a, b = d.ab()
    alpha, eps = d.alpha(), 0.01
    rng = np.random.default_rng(12345)
    worst = {"f": 0.0, "g~1": 0.0, "g~2 (eps = 0 part)": 0.0, "g~2 (O(eps) bracket)": 0.0}
    for _ in range(200):
        r, s = rng.uniform(0.05, 0.6, 2)
        th1, D = rng.uniform(-math.pi, math.pi, 2)
        mu, rho = rng.uniform(0.05, 0.55), rng.uniform(-1.0, 3.0)
        p1, p2 = r * cmath.exp(1j * th1), s * cmath.exp(1j * (th1 + D))
        d1 = -eps * ((a - rho) * p1 + b * p2)
        d2 = -0.5 * p1 - 0.5 * (mu + 1j) * p2 - 1j * 0.375 * alpha * p2 * abs(p2) ** 2
        e1, e2 = d1 * cmath.exp(-1j * th1), d2 * cmath.exp(-1j * (th1 + D))
        rdot, sdot = e1.real, e2.real
        # the derived phase rate, split: its eps = 0 part (d1 = 0) and its O(eps) part
        D_0, d_eps = e2.imag / s, -e1.imag / r
        f = (rho - a.real) * r - (b.real * math.cos(D) - b.imag * math.sin(D)) * s
        _, g1, g2_0 = _g_printed(r, s, D, mu, alpha)
        _, _, g2_e = _g_printed(r, s, D, mu, alpha, eps, a, b)
        worst["f"] = max(worst["f"], abs(rdot - eps * f) / (eps * (abs(f) + 1e-3)))
        worst["g~1"] = max(worst["g~1"], abs(sdot - g1) / (abs(g1) + 1e-3))
        worst["g~2 (eps = 0 part)"] = max(worst["g~2 (eps = 0 part)"], abs(D_0 - g2_0) / (abs(g2_0) + 1e-3))
        worst["g~2 (O(eps) bracket)"] = max(
            worst["g~2 (O(eps) bracket)"], abs(d_eps - (g2_e - g2_0)) / (abs(d_eps) + eps * 1e-3)
        )
    pts = [judge({"term": k}, v, below=1e-9, name="max rel. deviation") for k, v in worst.items()]
    return pts, {"eps": eps, "n_states": 200}


def critical_manifold_eq_RealCM(d: ClaimInputs):
    """r = H(s) and tan Delta of eq:RealCM solve g~1 = g~2 = 0 (eps = 0)."""
    alpha = d.alpha()
    pts = []
    for mu in MUS:
        worst = 0.0
        for s in np.linspace(0.02, 2.0 / math.sqrt(alpha), 60):
            X = 3 * alpha * s**2 / 4
            r = s * math.sqrt(mu**2 + (1 - X) ** 2)
            D0 = math.atan((3 * alpha * s**2 - 4) / (4 * mu))
            res = min(max(abs(g) for g in _g_printed(r, s, D, mu, alpha)[1:]) for D in (D0, D0 + math.pi))
            worst = max(worst, res / r)
        pts.append(judge({"mu": mu}, worst, below=1e-12, name="max |g~1|, |g~2| / r on eq:RealCM"))
    return pts, {"alpha": alpha}


def _fold_fd_jacobian(mu: float, alpha: float, h: float = 1e-6) -> np.ndarray:
    fp = fold_points(mu, alpha)
    r, s, D = fp["r_LF"], fp["s_LF"], fp["Delta_LF"]
    J = np.empty((2, 2))
    for j, (ds, dD) in enumerate(((h, 0.0), (0.0, h))):
        gp = np.array(_g_printed(r, s + ds, D + dD, mu, alpha)[1:])
        gm = np.array(_g_printed(r, s - ds, D - dD, mu, alpha)[1:])
        J[:, j] = (gp - gm) / (2 * h)
    return J


def fold_jacobian_entries(d: ClaimInputs):
    """The printed entries of eq:Jacf against centred differences (h = 1e-6) of g~1, g~2."""
    alpha = d.alpha()
    pts = []
    for mu in MUS:
        Jp, Jn = fold_jacobian_printed(mu, alpha), _fold_fd_jacobian(mu, alpha)
        dev = float(np.max(np.abs(Jp - Jn)) / np.max(np.abs(Jn)))
        pts.append(judge({"mu": mu}, dev, below=1e-7, name="max |printed - numeric| / max |J|"))
    return pts, {"alpha": alpha, "h": 1e-6}


def _K_printed(z: float, a1: float, a2: float, f_lf: float) -> float:
    return z * (a1 / a2) * (f_lf * a2 / a1**2) ** (2.0 / 3.0)


def _K_relation(d: ClaimInputs, which: str):
    """r^0 (s* = s^LF) and r^inf (s* -> infinity) located on eq:srAi1 itself, against eq:rinfty.

    The zero of Ai' (r^0) or of Ai (r^inf) at the argument -eps_hat^(-2/3) (a2/a1)(r - r^LF)
    of eq:srAi1 is found by Brent (xtol 1e-15) in u = r - r^LF.
    """
    a, b = d.ab()
    alpha, rho = d.alpha(), 1.8
    k = 1 if which == "K0" else 0  # scipy.special.airy -> (Ai, Ai', Bi, Bi')
    z, (x_lo, x_hi) = (1.01879, (0.5, 1.5)) if which == "K0" else (2.33810, (2.0, 2.6))
    pts = []
    for mu in (0.15, 0.25, 0.35):
        for eps in (1e-4, 1e-3, 1e-2):
            fs = fold_scaling(rho, a, b, mu, alpha, eps)
            scale = fs.eps_hat ** (2 / 3) * fs.a1 / fs.a2  # u per unit of the Airy argument

            def g(u, fs=fs):
                return airy(-(fs.eps_hat ** (-2 / 3)) * fs.a2 / fs.a1 * u)[1 if k else 0]

            u = refine_root(g, x_lo * scale, x_hi * scale, xtol=1e-15 * scale)
            k_num, k_pr = u / eps ** (2 / 3), _K_printed(z, fs.a1, fs.a2, fs.f_LF)
            pts.append(
                judge(
                    {"mu": mu, "eps": eps},
                    abs(k_num / k_pr - 1),
                    below=1e-5,
                    name=f"|{which} from eq:srAi1 / printed - 1|",
                    detail={"numeric": k_num, "printed": k_pr},
                )
            )
    return pts, {"rho": rho}


def K0_relation(d: ClaimInputs):
    return _K_relation(d, "K0")


def Kinf_relation(d: ClaimInputs):
    return _K_relation(d, "Kinf")


def _first_zero_u(eps: float, a1: float, a2: float, f_lf: float) -> float:
    """First upward zero of q_a for eps q_a' = a1 q_a^2 + a2 u, u' = f^LF (slow time).

    Integrated in the original variables (LSODA, rtol 1e-10, atol 1e-13) from the attracting
    branch q_a = -sqrt(-a2 u / a1), 10 eps^(2/3)-units of u before the fold (the start's
    offset from the Airy solution, 1/(4 10^1.5) relative, decays before the zero).
    """
    u0 = -10.0 * (eps * f_lf) ** (2 / 3) * abs(a1) ** (1 / 3) / abs(a2) ** (2 / 3) * np.sign(a1 / a2)
    q0 = -math.sqrt(-a2 * u0 / a1)

    def rhs(t, y):
        return [(a1 * y[0] ** 2 + a2 * y[1]) / eps, f_lf]

    def zero(t, y):
        return y[0]

    zero.terminal, zero.direction = True, 1.0
    sol = solve_ivp(
        rhs, (0.0, 3.0 * abs(u0) / f_lf), [q0, u0], method="LSODA", rtol=1e-10, atol=1e-13, events=zero
    )
    return float(sol.y_events[0][0][1])


def normal_form_rescaling(d: ClaimInputs):
    """eq:vepsh: the first zero of q_a, integrated in u, sits at v = 1.01879 eps_hat^(2/3)."""
    a, b = d.ab()
    alpha = d.alpha()
    pts = []
    for mu in (0.15, 0.25, 0.35, 0.45):
        fs = fold_scaling(1.8, a, b, mu, alpha, 1e-3)
        for eps in (1e-4, 1e-3, 1e-2):
            u = _first_zero_u(eps, fs.a1, fs.a2, fs.f_LF)
            eps_hat = eps * fs.f_LF * fs.a2 / fs.a1**2  # eq:vepsh as printed
            v_pred = 1.01879 * eps_hat ** (2 / 3)
            pts.append(
                judge(
                    {"mu": mu, "eps": eps},
                    abs(fs.a2 / fs.a1 * u / v_pred - 1),
                    below=1e-3,
                    name="|(a2/a1) u_zero / (1.01879 eps_hat^(2/3)) - 1|",
                    detail={"a1": fs.a1, "a2": fs.a2, "f_LF": fs.f_LF},
                )
            )
    return pts, {"rho": 1.8}


def normal_form_branches(d: ClaimInputs):
    """The attracting/repelling branches of eq:slowRealSlow3 are the images of M_0's."""
    alpha = d.alpha()
    pts = []
    for mu in MUS:
        fp = fold_points(mu, alpha)
        a1, a2, r_a = centre_manifold_coefficients(mu, alpha)
        for side, ds in (("left (attracting)", -1e-3), ("middle (repelling)", 1e-3)):
            s = fp["s_LF"] + ds
            x = ds / float(r_a[0])  # tangent space: s - s^LF = r_a1 q_a
            y = a2 / a1 * (float(critical_manifold(s, mu, alpha)) - fp["r_LF"])
            want = -1.0 if ds < 0 else 1.0  # M_0,a: x = -sqrt(-y); M_0,r: x = +sqrt(-y)
            ok = y < 0 and math.copysign(1.0, x) == want
            pts.append(
                categorical(
                    {"mu": mu, "branch": side},
                    ok,
                    f"x = {'-' if want < 0 else '+'}sqrt(-y)",
                    {"x": x, "y": y},
                )
            )
    return pts, {"alpha": alpha}


def normal_form_parabola(d: ClaimInputs):
    """'locally the critical manifold is approximated by a parabolic function'.

    The curvature of M_0 at the fold, (H(s) - r^LF)/(s - s^LF)^2 as s -> s^LF
    (symmetric in ds = +-5e-4, error O(ds^2)), against the normal form's -a1/(a2 r_a1^2).
    """
    alpha = d.alpha()
    pts = []
    for mu in MUS:
        fp = fold_points(mu, alpha)
        a1, a2, r_a = centre_manifold_coefficients(mu, alpha)

        def c(h, fp=fp, mu=mu):
            return (float(critical_manifold(fp["s_LF"] + h, mu, alpha)) - fp["r_LF"]) / h**2

        curv = 0.5 * (c(5e-4) + c(-5e-4))  # the cubic term cancels: error O(ds^2)
        pred = -a1 / (a2 * float(r_a[0]) ** 2)
        pts.append(
            judge(
                {"mu": mu},
                abs(curv / pred - 1),
                below=1e-4,
                name="|curvature / (-a1/(a2 r_a1^2)) - 1|",
                detail={"curvature": curv, "normal_form": pred},
            )
        )
    return pts, {"alpha": alpha}


def se2_infinite_derivative(d: ClaimInputs):
    """ds^e_2/drho ~ (rho^S - rho)^p with p = -1/2 (an infinite derivative at rho^S)."""
    a, b = d.ab()
    alpha = d.alpha()
    pts = []
    for mu in MUS:
        rs = rho_S(a, b, mu)
        deltas = np.abs(rs) * np.logspace(-2, -6, 5)
        slopes = []
        for dl in deltas:
            h = dl / 10
            hi = max(fixed_points(rs - dl + h, a, b, mu, alpha))
            lo = max(fixed_points(rs - dl - h, a, b, mu, alpha))
            slopes.append(abs(hi - lo) / (2 * h))
        p = float(np.polyfit(np.log(deltas), np.log(slopes), 1)[0])
        pts.append(
            judge(
                {"mu": mu},
                abs(p + 0.5),
                below=0.05,
                name="|p + 1/2|",
                detail={"exponent": p, "slope_at_1e-6": slopes[-1]},
            )
        )
    return pts, {"offsets": "1e-2 ... 1e-6 of |rho^S|"}


MEASURES_PAPER = {
    f.__name__: f
    for f in (
        polar_form_f_g,
        critical_manifold_eq_RealCM,
        fold_jacobian_entries,
        K0_relation,
        Kinf_relation,
        normal_form_rescaling,
        normal_form_branches,
        normal_form_parabola,
        se2_infinite_derivative,
    )
}

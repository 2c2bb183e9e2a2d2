"""Claims on Section 4.3 (eq:drho1, the series eq:powerser) and on the conclusion.

The solved eq:defNewrhoml (root tolerance 1e-12) is the reference of every comparison.
"""

from __future__ import annotations

import numpy as np

from nes_repro.claims.pointwise import judge
from nes_repro.claims.registry import ClaimInputs
from nes_repro.model.brent import bounded_minimum
from nes_repro.model.rootfind import refine_root
from nes_repro.theory.scaling_law import fold_scaling, rho_eps_U, rho_eps_U_asymptotic
from nes_repro.theory.zeroth_order import critical_manifold, fixed_points, fold_points, rho0_U

__all__ = ["MEASURES_SERIES"]


def _parts(a, b, alpha, eps):
    """f1 = H(s^e_2(rho)), f2 = H(s^LF), f3 = K^inf(rho) eps^(2/3) of eq:drho1."""
    e23 = eps ** (2 / 3)

    def f1(r, m):
        return float(critical_manifold(max(fixed_points(r, a, b, m, alpha)), m, alpha))

    def f2(m):
        return fold_points(m, alpha)["r_LF"]

    def f3(r, m):
        return fold_scaling(r, a, b, m, alpha, eps).Kinf * e23

    return f1, f2, f3


def _drho1(a, b, alpha, eps, mu, h=1e-6):
    """eq:drho1 as printed (numerator, denominator) and the implicit-derivative denominator."""
    rho = rho_eps_U(a, b, mu, alpha, eps)
    f1, f2, f3 = _parts(a, b, alpha, eps)
    dm = lambda f: (f(rho, mu + h) - f(rho, mu - h)) / (2 * h)  # noqa: E731
    dr = lambda f: (f(rho + h, mu) - f(rho - h, mu)) / (2 * h)  # noqa: E731
    num = (f2(mu + h) - f2(mu - h)) / (2 * h) + dm(f3) - dm(f1)
    return num, dm(f1) - dm(f3), dr(f1) - dr(f3)


def drho1_printed(d: ClaimInputs):
    """eq:drho1 as printed against a centred difference of the solved rho^U_eps(mu)."""
    a, b = d.ab()
    alpha = d.alpha()
    pts = []
    for eps in (0.001, 0.005, 0.02):
        for mu in (0.1, 0.2, 0.3):
            num, den_printed, _ = _drho1(a, b, alpha, eps, mu)
            h = 1e-5
            fd = (rho_eps_U(a, b, mu + h, alpha, eps) - rho_eps_U(a, b, mu - h, alpha, eps)) / (2 * h)
            q = abs(num / den_printed - fd) / abs(fd)
            pts.append(
                judge(
                    {"eps": eps, "mu": mu},
                    q,
                    below=1e-3,
                    name="|eq:drho1 - d rho/d mu| / |d rho/d mu|",
                    detail={"printed": num / den_printed, "centred_difference": fd},
                )
            )
    return pts, {"h": 1e-6}


def drho1_zero_gives_optimum(d: ClaimInputs):
    """The zero of eq:drho1's numerator against the maximiser of the solved rho^U_eps(mu)."""
    a, b = d.ab()
    alpha = d.alpha()
    pts = []
    for eps in (0.001, 0.005, 0.02):
        best = bounded_minimum(lambda m, e=eps: -rho_eps_U(a, b, m, alpha, e), 0.2, 0.55, xatol=1e-8)
        grid = np.linspace(0.2, 0.55, 36)
        nums = np.array([_drho1(a, b, alpha, eps, m)[0] for m in grid])
        k = int(np.flatnonzero(np.sign(nums[:-1]) != np.sign(nums[1:]))[0])
        root = refine_root(
            lambda m, e=eps: _drho1(a, b, alpha, e, m)[0],
            grid[k],
            grid[k + 1],
            xtol=1e-9,
            sign_hint=(nums[k], nums[k + 1]),
        )
        pts.append(
            judge(
                {"eps": eps},
                abs(root - best.x),
                below=1e-4,
                name="|zero of eq:drho1 - argmax rho^U_eps|",
                detail={"zero": root, "argmax": float(best.x)},
            )
        )
    return pts, {}


def series_next_term(d: ClaimInputs):
    """eq:powerser's second-order term nu^2 rho_2 against the first, nu rho_1, at eps = 0.1.

    rho_2 = (rho^U_eps - rho^U_0 - nu rho_1)/nu^2 at eps = 1e-5 (checked against 1e-4: the
    spread is the band), rho_1 from eq:mitlimEps.  Judged where eq:mitlimEps misses the
    solved limit by more than 50 % at eps = 0.1 (fig6_asymptotic_deteriorates).
    """
    a, b = d.ab()
    alpha = d.alpha()
    pts = []
    nu = 0.1 ** (2 / 3)
    for mu in np.round(np.linspace(0.05, 0.45, 9), 6):
        r0 = rho0_U(a, b, mu)
        r1 = (rho_eps_U_asymptotic(a, b, mu, alpha, 1e-6) - r0) / 1e-4
        r2s = []
        for e in (1e-5, 1e-4):
            n = e ** (2 / 3)
            r2s.append((rho_eps_U(a, b, mu, alpha, e) - r0 - n * r1) / n**2)
        err = abs(rho_eps_U_asymptotic(a, b, mu, alpha, 0.1) - rho_eps_U(a, b, mu, alpha, 0.1)) / abs(
            rho_eps_U(a, b, mu, alpha, 0.1)
        )
        if err <= 0.5:
            continue
        q = [abs(nu * x / r1) for x in r2s]
        pts.append(
            judge(
                {"mu": float(mu)},
                q[0],
                min(q),
                max(q),
                above=0.5,
                name="|nu rho_2| / |rho_1| at eps = 0.1",
                detail={"rho_1": r1, "rho_2": r2s[0], "asym_error": err},
            )
        )
    return pts, {"nu": nu}


MEASURES_SERIES = {f.__name__: f for f in (drho1_printed, drho1_zero_gives_optimum, series_next_term)}

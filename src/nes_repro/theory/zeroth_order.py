"""Zeroth-order analysis of the slow flow (section 3).

All functions take the slow-flow coefficients ``a``, ``b`` (complex, convention of
eq:slowReal), the NES parameters ``mu``, ``alpha`` (eq:parammualp) and, where needed, the
generalised bifurcation parameter ``rho``.  Closed forms follow the paper; each one has a
numeric counterpart that the tests compare it with.
"""

from __future__ import annotations

import math

import numpy as np

from nes_repro.model.brent import bounded_minimum
from nes_repro.model.errors import ParameterError
from nes_repro.model.rootfind import refine_root
from nes_repro.model.structure import MU_MAX

__all__ = [
    "MU_MAX",
    "check_mu",
    "critical_manifold",
    "critical_manifold_derivative",
    "critical_manifold_phase",
    "is_attracting",
    "left_fold",
    "right_fold",
    "fold_points",
    "s_down",
    "s_up",
    "fixed_points",
    "fixed_point_stability",
    "f_on_manifold",
    "rho_S",
    "rho0_U",
    "rho0_U_numeric",
    "mu_star",
    "mu_star_numeric",
    "mu_star_closed_form",
    "mitigation_limit_zeroth_order",
    "mu0_opt",
    "mu0_opt_numeric",
    "trivial_solution_stable",
]

#: Upper bound of mu for the existence of fold points (eq:rocond).


def check_mu(mu: float) -> float:
    """Raise :class:`ParameterError` unless ``0 < mu < 1/sqrt(3)`` (eq:rocond)."""
    mu = float(mu)
    if not (math.isfinite(mu) and 0.0 < mu < MU_MAX):
        raise ParameterError(
            f"mu={mu!r} is outside (0, 1/sqrt(3)={MU_MAX:.6f}): the critical manifold "
            "has no fold points (eq:rocond)"
        )
    return mu


def critical_manifold(s, mu: float, alpha: float):
    """``r = H(s) = s sqrt(mu^2 + (1 - 3 alpha s^2/4)^2)`` (eq:RealCMa)."""
    s = np.asarray(s, dtype=float)
    return s * np.sqrt(mu**2 + (1.0 - 0.75 * alpha * s**2) ** 2)


def critical_manifold_derivative(s, mu: float, alpha: float):
    """``d_s H(s)``.

    With ``X = 3 alpha s^2/4``: ``d_s H = (mu^2 + (1-X)(1-3X)) / sqrt(mu^2 + (1-X)^2)``.
    """
    s = np.asarray(s, dtype=float)
    X = 0.75 * alpha * s**2
    return (mu**2 + (1.0 - X) * (1.0 - 3.0 * X)) / np.sqrt(mu**2 + (1.0 - X) ** 2)


def critical_manifold_phase(s, mu: float, alpha: float):
    """``Delta(s)`` on the critical manifold.

    From ``g~1 = g~2 = 0``: ``r cos Delta = -mu s`` and ``r sin Delta = s (1 - 3 alpha s^2/4)``,
    so ``tan Delta = (3 alpha s^2 - 4)/(4 mu)`` (eq:RealCM) with the quadrant fixed by
    ``cos Delta < 0``.
    """
    s = np.asarray(s, dtype=float)
    return np.arctan2(1.0 - 0.75 * alpha * s**2, -mu * np.ones_like(s))


def is_attracting(s, mu: float, alpha: float):
    """True where the critical manifold attracts the fast subsystem.

    The fast-subsystem Jacobian on the manifold has trace ``-mu`` and determinant
    ``(H H')/(2 s)``, so a branch is attracting where ``d_s H > 0`` (the printed
    "attracting if d_s H < 0" of section 3.2 is an erratum).
    """
    return critical_manifold_derivative(s, mu, alpha) > 0


def left_fold(mu: float, alpha: float) -> float:
    """``s^LF = 2/(3 sqrt(alpha)) sqrt(2 - sqrt(1 - 3 mu^2))`` (eq:rNrm), local max of H."""
    check_mu(mu)
    return 2.0 / (3.0 * math.sqrt(alpha)) * math.sqrt(2.0 - math.sqrt(1.0 - 3.0 * mu**2))


def right_fold(mu: float, alpha: float) -> float:
    """``s^RF = 2/(3 sqrt(alpha)) sqrt(2 + sqrt(1 - 3 mu^2))`` (eq:rNrm), local min of H."""
    check_mu(mu)
    return 2.0 / (3.0 * math.sqrt(alpha)) * math.sqrt(2.0 + math.sqrt(1.0 - 3.0 * mu**2))


def fold_points(mu: float, alpha: float) -> dict[str, float]:
    """Fold points and their projections: ``s_LF, r_LF, s_RF, r_RF, s_D, s_U, Delta_LF``."""
    sLF, sRF = left_fold(mu, alpha), right_fold(mu, alpha)
    return {
        "s_LF": sLF,
        "r_LF": float(critical_manifold(sLF, mu, alpha)),
        "Delta_LF": float(critical_manifold_phase(sLF, mu, alpha)),
        "s_RF": sRF,
        "r_RF": float(critical_manifold(sRF, mu, alpha)),
        "s_D": s_down(mu, alpha),
        "s_U": s_up(mu, alpha),
    }


def s_down(mu: float, alpha: float) -> float:
    """``s^D``: ``H(s^D) = H(s^RF)`` on the left branch (eq:N2)."""
    check_mu(mu)
    return 2 * math.sqrt(2) / (3 * math.sqrt(alpha)) * math.sqrt(1 - math.sqrt(1 - 3 * mu**2))


def s_up(mu: float, alpha: float) -> float:
    """``s^U``: ``H(s^U) = H(s^LF)`` on the right branch (eq:N2)."""
    check_mu(mu)
    return 2 * math.sqrt(2) / (3 * math.sqrt(alpha)) * math.sqrt(1 + math.sqrt(1 - 3 * mu**2))


def f_on_manifold(s, rho: float, a: complex, b: complex, mu: float, alpha: float):
    """``f(H(s), s, Delta(s))``: the slow vector field restricted to the manifold.

    ``f = (rho - a_R) r - (b_R cos Delta - b_I sin Delta) s`` (eq:slowReal).
    """
    s = np.asarray(s, dtype=float)
    r = critical_manifold(s, mu, alpha)
    d = critical_manifold_phase(s, mu, alpha)
    return (rho - a.real) * r - (b.real * np.cos(d) - b.imag * np.sin(d)) * s


def fixed_points(rho: float, a: complex, b: complex, mu: float, alpha: float) -> tuple[float, float]:
    """Nontrivial fixed points ``(s^e_1, s^e_2)``, ``s^e_1 < s^e_2``, of the slow subsystem (eq:eqPFSF).

    The two closed forms of eq:eqPFSF give ``s^2``; the slots are assigned by the value of
    ``s^2``, smaller first, as the paper orders them (``s^e_1 < s^e_2``).  A root with
    ``s^2 <= 0`` is ``nan`` in its slot: where only one root has ``s^2 > 0`` it is the larger
    one, ``(nan, s^e_2)`` (the same point as :func:`nes_repro.theory.roots.largest_fixed_point`).
    Returns ``(nan, nan)`` where the roots are complex (beyond ``rho^S``, eq:exPF) and at
    ``rho = a_R`` exactly, where eq:eqPFSF is singular.
    """
    c = a.real - rho
    disc = b.imag**2 - 4.0 * mu * c * (mu * a.real - b.real - mu * rho)
    if disc < 0 or c == 0:
        return math.nan, math.nan
    q = 2.0 / (3.0 * alpha * c)
    lower, higher = sorted(q * (2 * a.real - b.imag - 2 * rho + sg * math.sqrt(disc)) for sg in (1.0, -1.0))
    return (
        math.sqrt(lower) if lower > 0 else math.nan,
        math.sqrt(higher) if higher > 0 else math.nan,
    )


def fixed_point_stability(
    s: float, rho: float, a: complex, b: complex, mu: float, alpha: float, h: float = 1e-6
) -> str:
    """Stability of a regular fixed point of ``H'(s) s' = f_s(s)`` (eq:SysAsAno12).

    ``"stable"`` where ``d_s (f_s / H')`` < 0, ``"unstable"`` otherwise; computed by a
    centred finite difference of relative step ``h``.
    """

    def F(x):
        return f_on_manifold(x, rho, a, b, mu, alpha) / critical_manifold_derivative(x, mu, alpha)

    d = (F(s * (1 + h)) - F(s * (1 - h))) / (2 * s * h)
    return "stable" if d < 0 else "unstable"


def rho_S(a: complex, b: complex, mu: float) -> float:
    """``rho^S``: the fixed points ``s^e_{1,2}`` merge and vanish (eq:exPF)."""
    if mu <= 0:
        raise ParameterError(f"mu must be > 0, got {mu!r}")
    return (2 * mu * a.real + abs(b) - b.real) / (2 * mu)


def rho0_U(a: complex, b: complex, mu: float) -> float:
    """``rho^U_0``: solution of ``s^e_2 = s^U`` (eq:rho10)."""
    check_mu(mu)
    S = math.sqrt(1.0 - 3.0 * mu**2)
    bR, bI = b.real, b.imag
    d = (mu**2 + 1.0) ** 2
    return a.real + (2 * S * bI + bI - (2 * S + 7) * mu**2 * bI) / d + (3 * mu**2 - 4 * S - 5) * mu * bR / d


def rho0_U_numeric(a: complex, b: complex, mu: float, alpha: float, n_scan: int = 400) -> float:
    """``rho^U_0`` by root finding on ``s^e_2(rho) = s^U`` (Brent, bracket from a scan).

    The scan runs over ``rho`` in ``[rho^S - 20 (1 + |rho^S|), rho^S)`` (not below the
    lower end of existence of the fixed points); a bracket whose
    Brent limit does not solve the equation (a jump of ``s^e_2``) is skipped.  Returns ``nan``
    when ``s^e_2 > s^U`` on the whole range (``mu > mu*``: the limit is then ``rho^S``).
    """
    sU = s_up(mu, alpha)
    rS = rho_S(a, b, mu)

    def F(rho: float) -> float:
        s2 = fixed_points(rho, a, b, mu, alpha)[1]
        return s2 - sU if math.isfinite(s2) else math.nan

    # the fixed points are real on [rho_low, rho^S] (the discriminant of eq:eqPFSF)
    r_low = a.real - (b.real + abs(b)) / (2.0 * mu)
    lo = max(rS - 20.0 * (1.0 + abs(rS)), r_low + 1e-12 * (1.0 + abs(r_low)))
    grid = np.linspace(lo, rS - 1e-9 * (1.0 + abs(rS)), n_scan)
    vals = np.array([F(x) for x in grid])
    for i in range(n_scan - 1, 0, -1):  # the crossing closest to rho^S
        if np.isfinite(vals[i]) and np.isfinite(vals[i - 1]) and vals[i] * vals[i - 1] <= 0:
            x = refine_root(F, grid[i - 1], grid[i], xtol=1e-13, sign_hint=(vals[i - 1], vals[i]))
            # a jump of s^e_2 (at rho = a_R a root passes through infinity) is not a root
            if abs(F(x)) <= 1e-8 * sU:
                return x
    return math.nan


def trivial_solution_stable(rho: float, a: complex, b: complex, mu: float, eps: float) -> bool:
    """Linear stability of ``phi1 = phi2 = 0`` of eq:slowcomplex2 (complete suppression)."""
    J = np.array([[-eps * (a - rho), -eps * b], [-0.5, -0.5 * (mu + 1j)]], dtype=complex)
    return bool(np.all(np.linalg.eigvals(J).real < 0))


def _touch_or_cross(a: complex, b: complex, grid: np.ndarray) -> np.ndarray:
    return np.array([rho0_U(a, b, m) - rho_S(a, b, m) for m in grid])


def mu_star(a: complex, b: complex) -> float:
    """``mu*``: ``rho^U_0(mu) = rho^S(mu)`` (section 3.5), closed form.

    See :func:`nes_repro.theory.roots.solve_mu_star` (derivation, existence condition
    ``b_I / (|b| - b_R) > -1/sqrt(3)``, the reason when it does not exist).  ``nan`` when
    there is no mu* in ``(0, 1/sqrt 3)``.
    """
    return mu_star_closed_form(b)[0]


def mu_star_closed_form(b: complex) -> tuple[float, str | None]:
    """``(mu*, reason)``: ``mu* = (2 sqrt(1 + k^2) - k) / (3 k^2 + 4)``, ``k = b_I / (|b| - b_R)``.

    At ``rho^S`` the fixed points are the double root ``Y_d = -k mu`` of the quadratic in
    ``Y = 1 - 3 alpha s^2/4``; ``rho^U_0 = rho^S`` iff ``Y_U = (1 - 2 S)/3 = Y_d``
    (``S = sqrt(1 - 3 mu^2)``), i.e. ``(3k^2 + 4) mu^2 + 2 k mu - 1 = 0`` with ``1 + 3 k mu >= 0``.
    In ``(0, 1/sqrt 3)`` iff ``k > -1/sqrt(3)``; ``mu* < 1/2`` for ``b_I > 0``, ``> 1/2`` for
    ``b_I < 0``.  ``(nan, reason)`` when there is no such mu.
    """
    den = abs(b) - b.real
    if not den > 1e-14 * max(abs(b), 1e-300):
        return math.nan, (
            f"b={b.real:.4g}{b.imag:+.4g}j is real and positive: rho^S = a_R for every mu, "
            "rho^U_0 = rho^S has no isolated solution"
        )
    k = b.imag / den
    if not k > -1.0 / math.sqrt(3.0):
        return math.nan, (
            f"b_I/(|b| - b_R)={k:.4g} <= -1/sqrt(3): rho^U_0 < rho^S for every mu in "
            "(0, 1/sqrt(3)) (mu* would be >= 1/sqrt(3)); the zeroth-order limit is rho^U_0 "
            "throughout"
        )
    m = (2.0 * math.sqrt(1.0 + k * k) - k) / (3.0 * k * k + 4.0)
    if not 0.0 < m < MU_MAX:
        return math.nan, f"mu*={m:.6g} is not inside (0, 1/sqrt(3))"
    return m, None


def mu_star_numeric(a: complex, b: complex, n_grid: int = 2000, margin: float = 1e-9) -> float:
    """``mu*`` numerically, independent of the closed form (for the tests).

    The two curves touch rather than cross (``rho^U_0 <= rho^S`` wherever ``s^e_2``
    exists, with equality at a single mu), so the difference does not change sign; mu* is
    located as the maximiser of ``rho^U_0 - rho^S`` (a double root), refined by bounded
    scalar minimisation.  Returns ``nan`` if the maximum is not within ``1e-6`` of zero.
    """
    grid = np.linspace(1e-4, MU_MAX - 1e-9, n_grid)
    diff = _touch_or_cross(a, b, grid)
    k = int(np.argmax(diff))
    lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, n_grid - 1)]
    res = bounded_minimum(lambda m: -(rho0_U(a, b, m) - rho_S(a, b, m)), lo, hi, xatol=1e-12)
    m = float(res.x)
    if abs(rho0_U(a, b, m) - rho_S(a, b, m)) > 1e-6 * max(1.0, abs(rho_S(a, b, m))):
        sign_changes = np.flatnonzero(np.diff(np.sign(diff)))
        if sign_changes.size:
            i = sign_changes[0]
            return refine_root(
                lambda x: rho0_U(a, b, x) - rho_S(a, b, x),
                grid[i],
                grid[i + 1],
                sign_hint=(diff[i], diff[i + 1]),
            )
        return math.nan
    return m


def mitigation_limit_zeroth_order(a: complex, b: complex, mu: float) -> float:
    """``rho^*_0`` (eq:laidNES): ``rho^U_0`` if ``mu < mu*``, else ``rho^S``."""
    check_mu(mu)
    ms = mu_star(a, b)
    if math.isfinite(ms) and mu > ms:
        return rho_S(a, b, mu)
    return min(rho0_U(a, b, mu), rho_S(a, b, mu))


def mu0_opt(a: complex, b: complex) -> float:
    """Closed-form optimal damping ``mu^opt_0`` (eq:muopt0), maximiser of ``rho^U_0``."""
    bR, bI = b.real, b.imag
    mod2 = bR**2 + bI**2
    B = 3 * bR**2 + 4 * bI**2
    c = np.cbrt(mod2**2 * bR**2)
    P = B * c - 3 * bR**2 * mod2
    if P <= 0:
        return math.nan
    sqP = math.sqrt(P)
    inner = -B * c - 2 * B * bR**2 + 2 * bI**2 * bR**2 - (2 * bI * bR * mod2 * (8 * bI**2 + 9 * bR**2) / sqP)
    if inner < 0:
        return math.nan
    return -(bR * bI + sqP - math.sqrt(inner)) / B


def mu0_opt_numeric(a: complex, b: complex) -> float:
    """``mu^opt_0`` by bounded numeric maximisation of ``rho^U_0(mu)`` on (0, 1/sqrt 3)."""
    grid = np.linspace(1e-4, MU_MAX - 1e-9, 4000)
    vals = np.array([rho0_U(a, b, m) for m in grid])
    k = int(np.argmax(vals))
    lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, grid.size - 1)]
    res = bounded_minimum(lambda m: -rho0_U(a, b, m), lo, hi, xatol=1e-12)
    return float(res.x)

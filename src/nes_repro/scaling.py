"""Centre-manifold reduction at the left fold, the Airy scaling law and the
eps-corrected mitigation limit (section 5).

Conventions: the fast variables are ``t = (s, Delta)``; ``g1, g2`` are the right-hand
sides of eq:slowRealSlow2 (``eps s' = g1``, ``eps Delta' = g2``).  The right null vector
``r_a`` of the fold Jacobian is normalised as in the paper, ``r_a = (2 J_12 / mu, 1)``
(Delta component 1; the choice that reproduces the printed eq:aa), and ``l_a`` by
``l_a^T r_a = 1``.  Physical results (``K^0``, ``K^inf``, ``r^inf``, ``s*(r)``) only depend
on the product ``a1 a2`` and are independent of this choice.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy.optimize import brentq, minimize_scalar
from scipy.special import ai_zeros, airy

from .model import ParameterError
from .slowflow import (
    MU_MAX,
    check_mu,
    critical_manifold,
    critical_manifold_derivative,
    fixed_points,
    fold_points,
    mu0_opt,
    rho0_U,
    rho_S,
)

__all__ = [
    "airy_zeros",
    "fast_rhs",
    "fold_jacobian",
    "fold_jacobian_printed",
    "centre_manifold_coefficients",
    "centre_manifold_coefficients_printed",
    "centre_manifold_coefficients_numeric",
    "FoldScaling",
    "fold_scaling",
    "airy_law_qa",
    "airy_law_s",
    "rho_eps_U",
    "rho_eps_U_asymptotic",
    "mu_eps_opt",
    "mu_eps_opt_asymptotic",
    "drho_dmu",
]


@lru_cache(maxsize=1)
def airy_zeros() -> tuple[float, float]:
    """First zeros of ``Ai'`` and ``Ai`` in absolute value, from scipy.

    Returns
    -------
    (z_Aip, z_Ai) : tuple of float
        ``|a'_1|`` and ``|a_1|`` (the paper's 1.01879 and 2.33810, eq:0Aip, eq:0Ai).
    """
    a, ap, _, _ = ai_zeros(1)
    return float(-ap[0]), float(-a[0])


def fast_rhs(r, s, Delta, mu: float, alpha: float):
    """``(g1, g2)`` of eq:slowRealSlow2, the fast subsystem at ``eps = 0``."""
    g1 = -0.5 * (mu * s + r * np.cos(Delta))
    g2 = 0.375 * alpha * s**2 - 0.5 + r * np.sin(Delta) / (2.0 * s)
    return g1, g2


def _fold_state(mu: float, alpha: float) -> tuple[float, float, float]:
    fp = fold_points(mu, alpha)
    return fp["r_LF"], fp["s_LF"], fp["Delta_LF"]


def _derivatives(r: float, s: float, D: float, mu: float, alpha: float):
    """Analytic first and second derivatives of (g1, g2) in (s, Delta) and d/dr."""
    J = np.array(
        [
            [-mu / 2, r * math.sin(D) / 2],
            [0.75 * alpha * s - r * math.sin(D) / (2 * s**2), r * math.cos(D) / (2 * s)],
        ]
    )
    H1 = np.array([[0.0, 0.0], [0.0, r * math.cos(D) / 2]])
    H2 = np.array(
        [
            [0.75 * alpha + r * math.sin(D) / s**3, -r * math.cos(D) / (2 * s**2)],
            [-r * math.cos(D) / (2 * s**2), -r * math.sin(D) / (2 * s)],
        ]
    )
    gr = np.array([-math.cos(D) / 2, math.sin(D) / (2 * s)])
    return J, H1, H2, gr


def fold_jacobian(mu: float, alpha: float) -> np.ndarray:
    """Jacobian ``J_g`` of ``(g1, g2)`` w.r.t. ``(s, Delta)`` at the left fold (eq:Jacf).

    Computed from the analytic derivatives of :func:`fast_rhs`; its eigenvalues are
    ``0`` and ``-mu``.
    """
    check_mu(mu)
    r, s, D = _fold_state(mu, alpha)
    return _derivatives(r, s, D, mu, alpha)[0]


def fold_jacobian_printed(mu: float, alpha: float) -> np.ndarray:
    """eq:Jacf exactly as printed (for comparison with :func:`fold_jacobian`)."""
    check_mu(mu)
    S = math.sqrt(1 - 3 * mu**2)
    q = math.sqrt((2 - S) / alpha)
    return np.array([[-mu / 2, (S + 1) * q / 9], [-3 * (S - 1) / (4 * q), -mu / 2]])


def _null_vectors(J: np.ndarray, mu: float) -> tuple[np.ndarray, np.ndarray]:
    # Paper's normalisation r_a = (., 1) (the Delta component is 1; this reproduces the
    # printed eq:aa): J r_a = 0 gives r_a1 = 2 J12 / mu.
    r_a = np.array([2.0 * J[0, 1] / mu, 1.0])
    # Left null vector, l^T J = 0: (J11, -J01) is orthogonal to both columns when det J = 0.
    l_a = np.array([J[1, 1], -J[0, 1]])
    l_a = l_a / (l_a @ r_a)
    return r_a, l_a


def centre_manifold_coefficients(mu: float, alpha: float) -> tuple[float, float, np.ndarray]:
    """``a1``, ``a2`` of ``G1 ~ a1 q_a^2 + a2 u`` and the null vector ``r_a`` (eq:aa).

    Tangent-space approximation ``q_b = 0``: ``a1 = l_a^T (r_a^T Hess g_i r_a)_i / 2``,
    ``a2 = l_a^T d_r g``, with the analytic derivatives of :func:`fast_rhs`.

    Returns
    -------
    a1, a2 : float
    r_a : (2,) array
        Right null vector, normalised with second (Delta) component 1.
    """
    check_mu(mu)
    r, s, D = _fold_state(mu, alpha)
    J, H1, H2, gr = _derivatives(r, s, D, mu, alpha)
    r_a, l_a = _null_vectors(J, mu)
    quad = np.array([r_a @ H1 @ r_a, r_a @ H2 @ r_a]) / 2.0
    return float(l_a @ quad), float(l_a @ gr), r_a


def centre_manifold_coefficients_printed(mu: float, alpha: float) -> tuple[float, float]:
    """eq:aa exactly as printed."""
    check_mu(mu)
    S = math.sqrt(1 - 3 * mu**2)
    a1 = (3 * (S - 1) * mu**2 + S + 1) / (18 * mu**2)
    a2 = 3 * alpha * math.sqrt((2 - S) / alpha) / (4 * math.sqrt(2) * math.sqrt(3 * mu**2 + S + 1))
    return a1, a2


def centre_manifold_coefficients_numeric(
    mu: float, alpha: float, h: float = 1e-4, r_a_second: float = 1.0
) -> tuple[float, float, np.ndarray]:
    """Independent numeric tangent-space reduction at the left fold.

    The fold is located by maximising ``H`` numerically, the Jacobian by centred
    differences of :func:`fast_rhs`, its eigenvectors by ``numpy.linalg.eig`` (null
    vector scaled to second component ``r_a_second``), and
    ``a1 = l_a^T d^2 g(t_LF + q r_a)/dq^2 / 2``, ``a2 = l_a^T d g / d r`` by centred
    differences of step ``h``.
    """
    res = minimize_scalar(
        lambda x: -float(critical_manifold(x, mu, alpha)),
        bounds=(1e-6, 2.0 / math.sqrt(3 * alpha)),
        method="bounded",
        options={"xatol": 1e-13},
    )
    s0 = float(res.x)
    r0 = float(critical_manifold(s0, mu, alpha))
    D0 = math.atan2(1 - 0.75 * alpha * s0**2, -mu)

    def g(r, s, D):
        return np.array(fast_rhs(r, s, D, mu, alpha), dtype=float)

    J = np.column_stack(
        [
            (g(r0, s0 + h, D0) - g(r0, s0 - h, D0)) / (2 * h),
            (g(r0, s0, D0 + h) - g(r0, s0, D0 - h)) / (2 * h),
        ]
    )
    lam, R = np.linalg.eig(J)
    k = int(np.argmin(np.abs(lam)))
    scale = r_a_second / np.real(R[1, k])
    r_a = np.real(R[:, k]) * scale
    l_a = np.linalg.inv(np.real(R))[k, :] / scale
    t0 = np.array([s0, D0])

    def gq(q):
        t = t0 + q * r_a
        return g(r0, t[0], t[1])

    d2 = (gq(h) - 2 * gq(0.0) + gq(-h)) / h**2
    dr = (g(r0 + h, s0, D0) - g(r0 - h, s0, D0)) / (2 * h)
    return float(l_a @ d2 / 2), float(l_a @ dr), r_a


@dataclass(frozen=True)
class FoldScaling:
    """Scaling-law quantities at the left fold for one ``(rho, mu, alpha, eps)``.

    Attributes
    ----------
    s_LF, r_LF, Delta_LF : float
        Left fold point (eq:rNrm).
    a1, a2 : float
        Centre-manifold coefficients (eq:aa), ``r_a = (., 1)``.
    r_a : tuple of float
        Right null vector of the fold Jacobian.
    f_LF : float
        ``f(r^LF, s^LF, Delta^LF)``; depends on rho.
    eps_hat : float
        ``eps f^LF a2 / a1^2`` (eq:vepsh).
    K0, Kinf : float
        ``r^0 = r^LF + K^0 eps^(2/3)``, ``r^inf = r^LF + K^inf eps^(2/3)`` (eq:rinfty).
    r0, r_inf : float
    """

    rho: float
    mu: float
    alpha: float
    eps: float
    s_LF: float
    r_LF: float
    Delta_LF: float
    a1: float
    a2: float
    r_a: tuple[float, float]
    f_LF: float
    eps_hat: float
    K0: float
    Kinf: float
    r0: float
    r_inf: float


def _f(r, s, D, rho, a: complex, b: complex):
    return (rho - a.real) * r - (b.real * np.cos(D) - b.imag * np.sin(D)) * s


def _K(f_LF: float, a1: float, a2: float, z: float) -> float:
    if f_LF <= 0:
        return math.nan
    return z * (a1 / a2) * (f_LF * a2 / a1**2) ** (2.0 / 3.0)


def fold_scaling(
    rho: float, a: complex, b: complex, mu: float, alpha: float, eps: float
) -> FoldScaling:
    """Centre-manifold and Airy-law quantities at the left fold.

    ``K`` values are ``nan`` when ``f^LF <= 0`` (the slow flow does not reach the fold
    from below: a stable fixed point on the left branch or a folded singularity).

    References
    ----------
    eq:Jacf, eq:aa, eq:vepsh, eq:0Aip, eq:0Ai, eq:rinfty.
    """
    check_mu(mu)
    if not (eps > 0 and math.isfinite(eps)):
        raise ParameterError(f"eps must be > 0, got {eps!r}")
    r_LF, s_LF, D_LF = _fold_state(mu, alpha)
    a1, a2, r_a = centre_manifold_coefficients(mu, alpha)
    f_LF = float(_f(r_LF, s_LF, D_LF, rho, a, b))
    z_aip, z_ai = airy_zeros()
    K0 = _K(f_LF, a1, a2, z_aip)
    Kinf = _K(f_LF, a1, a2, z_ai)
    e23 = eps ** (2.0 / 3.0)
    return FoldScaling(
        rho=float(rho), mu=float(mu), alpha=float(alpha), eps=float(eps),
        s_LF=s_LF, r_LF=r_LF, Delta_LF=D_LF, a1=a1, a2=a2,
        r_a=(float(r_a[0]), float(r_a[1])), f_LF=f_LF,
        eps_hat=eps * f_LF * a2 / a1**2,
        K0=K0, Kinf=Kinf, r0=r_LF + K0 * e23, r_inf=r_LF + Kinf * e23,
    )


def airy_law_qa(v, eps_hat: float):
    """``q_a*(v) = eps_hat^(1/3) Ai'(-eps_hat^(-2/3) v) / Ai(-eps_hat^(-2/3) v)`` (eq:q1vAi1).

    Exact solution of eq:slowRealSlow3 tending to the attracting branch ``-sqrt(-v)``
    as ``v -> -inf``; singular at ``v = 2.33811 eps_hat^(2/3)``.  Values past the first
    singularity are ``nan``.
    """
    if not eps_hat > 0:
        raise ParameterError(f"eps_hat must be > 0, got {eps_hat!r}")
    v = np.asarray(v, dtype=float)
    x = -(eps_hat ** (-2.0 / 3.0)) * v
    ai, aip, _, _ = airy(x)
    out = eps_hat ** (1.0 / 3.0) * aip / ai
    _, z_ai = airy_zeros()
    return np.where(v < z_ai * eps_hat ** (2.0 / 3.0), out, np.nan)


def airy_law_s(r, fs: FoldScaling):
    """``s*(r)`` near the left fold (eq:srAi1)."""
    v = fs.a2 / fs.a1 * (np.asarray(r, dtype=float) - fs.r_LF)
    return fs.s_LF + fs.r_a[0] * airy_law_qa(v, fs.eps_hat)


def _s_e2(rho: float, a: complex, b: complex, mu: float, alpha: float) -> float:
    return fixed_points(rho, a, b, mu, alpha)[1]


def rho_eps_U(
    a: complex, b: complex, mu: float, alpha: float, eps: float, xtol: float = 1e-12
) -> float:
    """``rho^U_eps``: root of ``H(s^e_2(rho)) = r^LF + K^inf(rho) eps^(2/3)`` (eq:defNewrhoml).

    rho appears on both sides (through ``f^LF`` in ``K^inf``).  The residual is negative at
    ``rho^U_0`` (or just below ``rho^S`` when ``mu > mu*``) and grows as rho decreases
    (``s^e_2`` moves up the right branch); the bracket is grown downward from there in
    steps of ``0.02 (1 + |rho^U_0|)`` and refined with Brent's method.

    Returns ``nan`` (no limit) when no bracket exists before ``f^LF`` vanishes.
    """
    check_mu(mu)
    fp = fold_points(mu, alpha)
    rS = rho_S(a, b, mu)
    e23 = eps ** (2.0 / 3.0)

    def F(rho: float) -> float:
        s2 = _s_e2(rho, a, b, mu, alpha)
        fs = fold_scaling(rho, a, b, mu, alpha, eps)
        if not (math.isfinite(s2) and math.isfinite(fs.Kinf)):
            return math.nan
        return float(critical_manifold(s2, mu, alpha)) - fp["r_LF"] - fs.Kinf * e23

    hi = min(rho0_U(a, b, mu), rS - 1e-10 * max(1.0, abs(rS)))
    F_hi = F(hi)
    if not math.isfinite(F_hi) or F_hi > 0:
        # just below rho^S the merged fixed point can sit low on the right branch
        hi = rS - 1e-10 * max(1.0, abs(rS))
        F_hi = F(hi)
    if not math.isfinite(F_hi):
        return math.nan
    if F_hi > 0:
        return float(hi)
    step = 0.02 * (1.0 + abs(hi))
    lo = hi
    for _ in range(2000):
        lo_new = lo - step
        F_lo = F(lo_new)
        if not math.isfinite(F_lo):
            return math.nan
        if F_lo > 0:
            return float(brentq(F, lo_new, lo, xtol=xtol))
        lo = lo_new
    return math.nan


def rho_eps_U_asymptotic(
    a: complex, b: complex, mu: float, alpha: float, eps: float, h: float = 1e-6
) -> float:
    """First-order expansion in ``nu = eps^(2/3)`` of ``rho^U_eps`` (eq:mitlimEps).

    ``rho^U_0 + eps^(2/3) K^inf(rho^U_0) / (H'(s^e_2) d_rho s^e_2)`` at ``rho = rho^U_0``;
    ``d_rho s^e_2`` by a centred difference of step ``h``.
    """
    check_mu(mu)
    r0 = rho0_U(a, b, mu)
    s2 = _s_e2(r0, a, b, mu, alpha)
    ds = (_s_e2(r0 + h, a, b, mu, alpha) - _s_e2(r0 - h, a, b, mu, alpha)) / (2 * h)
    fs = fold_scaling(r0, a, b, mu, alpha, eps)
    dH = float(critical_manifold_derivative(s2, mu, alpha))
    return r0 + eps ** (2.0 / 3.0) * fs.Kinf / (dH * ds)


def _rho1(a, b, mu, alpha):
    # the O(nu) coefficient of eq:mitlimEps
    return (rho_eps_U_asymptotic(a, b, mu, alpha, 1.0) - rho0_U(a, b, mu))


def mu_eps_opt(
    a: complex, b: complex, alpha: float, eps: float, mu_margin: float = 1e-3,
    n_grid: int = 60,
) -> float:
    """Numeric optimal damping ``mu^opt_eps``: maximiser of ``rho^U_eps(mu)``.

    Grid search on ``(mu_margin, MU_MAX (1 - mu_margin))`` then bounded refinement.
    When the maximum is at an end of the grid (no interior maximum: the upper end for
    large eps, the lower end for an attachment that makes rho^U_eps decrease with mu) the
    returned value is that end of the grid; callers compare it with the ends.
    """
    hi_mu = MU_MAX * (1 - mu_margin)
    grid = np.linspace(mu_margin, hi_mu, n_grid)
    vals = np.array([rho_eps_U(a, b, m, alpha, eps) for m in grid])
    if not np.any(np.isfinite(vals)):
        return math.nan
    k = int(np.nanargmax(vals))
    if k in (0, n_grid - 1):
        return float(grid[k])
    lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, n_grid - 1)]
    res = minimize_scalar(
        lambda m: -rho_eps_U(a, b, m, alpha, eps), bounds=(lo, hi), method="bounded",
        options={"xatol": 1e-9},
    )
    return float(res.x)


def mu_eps_opt_asymptotic(
    a: complex, b: complex, alpha: float, eps: float, h: float = 1e-4
) -> float:
    """Asymptotic optimal damping (eq:muoptEpsAs, with the sign derived here).

    Maximising ``rho^U_0(mu) + nu rho_1(mu)`` with ``mu = mu^opt_0 + nu mu_1`` gives
    ``mu_1 = -rho_1'(mu^opt_0) / rho^U_0''(mu^opt_0)``; the printed formula has ``+``
    (docs/errata.md).  Derivatives by centred differences of step ``h``.
    """
    m0 = mu0_opt(a, b)
    d1 = (_rho1(a, b, m0 + h, alpha) - _rho1(a, b, m0 - h, alpha)) / (2 * h)
    d2 = (rho0_U(a, b, m0 + h) - 2 * rho0_U(a, b, m0) + rho0_U(a, b, m0 - h)) / h**2
    return m0 - eps ** (2.0 / 3.0) * d1 / d2


def drho_dmu(
    a: complex, b: complex, mu: float, alpha: float, eps: float, h: float = 1e-6
) -> float:
    """Slope ``d rho^U_eps / d mu`` by implicit differentiation of eq:defNewrhoml.

    With ``F(rho, mu) = f1(rho, mu) - f2(mu) - f3(rho, mu)`` (``f1 = H(s^e_2)``,
    ``f2 = H(s^LF)``, ``f3 = K^inf eps^(2/3)``), ``d rho/d mu = -F_mu / F_rho``, i.e.
    ``(d_mu f2 + d_mu f3 - d_mu f1) / (d_rho f1 - d_rho f3)``.  The printed eq:drho1 has
    ``d_mu`` in the denominator (docs/errata.md).  Partial derivatives by centred
    differences of step ``h``.
    """
    rho = rho_eps_U(a, b, mu, alpha, eps)
    e23 = eps ** (2.0 / 3.0)

    def f1(r, m):
        return float(critical_manifold(_s_e2(r, a, b, m, alpha), m, alpha))

    def f2(m):
        return fold_points(m, alpha)["r_LF"]

    def f3(r, m):
        return fold_scaling(r, a, b, m, alpha, eps).Kinf * e23

    d = lambda g: (g(+h) - g(-h)) / (2 * h)  # noqa: E731
    f1_mu = d(lambda x: f1(rho, mu + x))
    f3_mu = d(lambda x: f3(rho, mu + x))
    f2_mu = d(lambda x: f2(mu + x))
    f1_rho = d(lambda x: f1(rho + x, mu))
    f3_rho = d(lambda x: f3(rho + x, mu))
    return (f2_mu + f3_mu - f1_mu) / (f1_rho - f3_rho)

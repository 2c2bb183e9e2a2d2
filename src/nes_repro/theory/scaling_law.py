"""Centre-manifold reduction at the left fold, the Airy scaling law and the
eps-corrected mitigation limit (section 4).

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

import numpy as np

from nes_repro.model.brent import bounded_minimum
from nes_repro.model.errors import NumericalError, ParameterError
from nes_repro.model.rootfind import refine_root
from nes_repro.theory.centre_manifold import (
    airy_zeros,
    centre_manifold_coefficients,
    left_fold_state,
)
from nes_repro.theory.roots import solve_mu0_opt, solve_rho_eps_U
from nes_repro.theory.zeroth_order import (
    MU_MAX,
    check_mu,
    critical_manifold,
    critical_manifold_derivative,
    fixed_points,
    fold_points,
    rho0_U,
)

__all__ = [
    "FoldScaling",
    "fold_scaling",
    "airy_law_qa",
    "airy_law_s",
    "rho_eps_U",
    "rho_eps_U_asymptotic",
    "mu_eps_opt",
    "mu_eps_opt_branch",
    "local_maxima",
    "mu_eps_opt_asymptotic",
    "drho_dmu",
]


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


def fold_scaling(rho: float, a: complex, b: complex, mu: float, alpha: float, eps: float) -> FoldScaling:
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
    r_LF, s_LF, D_LF = left_fold_state(mu, alpha)
    a1, a2, r_a = centre_manifold_coefficients(mu, alpha)
    f_LF = float(_f(r_LF, s_LF, D_LF, rho, a, b))
    z_aip, z_ai = airy_zeros()
    K0 = _K(f_LF, a1, a2, z_aip)
    Kinf = _K(f_LF, a1, a2, z_ai)
    e23 = eps ** (2.0 / 3.0)
    return FoldScaling(
        rho=float(rho),
        mu=float(mu),
        alpha=float(alpha),
        eps=float(eps),
        s_LF=s_LF,
        r_LF=r_LF,
        Delta_LF=D_LF,
        a1=a1,
        a2=a2,
        r_a=(float(r_a[0]), float(r_a[1])),
        f_LF=f_LF,
        eps_hat=eps * f_LF * a2 / a1**2,
        K0=K0,
        Kinf=Kinf,
        r0=r_LF + K0 * e23,
        r_inf=r_LF + Kinf * e23,
    )


def airy_law_qa(v, eps_hat: float):
    """``q_a*(v) = eps_hat^(1/3) Ai'(-eps_hat^(-2/3) v) / Ai(-eps_hat^(-2/3) v)`` (eq:q1vAi1).

    Exact solution of eq:slowRealSlow3 tending to the attracting branch ``-sqrt(-v)``
    as ``v -> -inf``; singular at ``v = 2.33811 eps_hat^(2/3)``.  Values past the first
    singularity are ``nan``.
    """
    if not eps_hat > 0:
        raise ParameterError(f"eps_hat must be > 0, got {eps_hat!r}")
    from scipy.special import airy  # imported here: most jobs never draw the law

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


def rho_eps_U(a: complex, b: complex, mu: float, alpha: float, eps: float, xtol: float = 1e-12) -> float:
    """``rho^U_eps``: root of ``H(s^e_2(rho)) = r^LF + K^inf(rho) eps^(2/3)`` (eq:defNewrhoml).

    rho appears on both sides (through ``f^LF`` in ``K^inf``).  The bracket is built from
    the special points of the slow flow (``f^LF = 0``, ``a_R``, ``rho^U_0``, ``rho^S``) with a
    dense sign scan, the root refined by Brent's method and checked by substitution:
    :func:`nes_repro.theory.roots.solve_rho_eps_U`, which also gives the reason when there
    is no root.  Just below ``rho^S`` when ``s^e_2`` stays above the landing point up to
    ``rho^S`` (the fixed points vanish first, eq:exPF).

    Returns ``nan`` when eq:defNewrhoml has no root on the domain.
    """
    check_mu(mu)
    if not (eps > 0 and math.isfinite(eps)):
        raise ParameterError(f"eps must be > 0, got {eps!r}")
    return solve_rho_eps_U(a, b, mu, alpha, eps, xtol=xtol).value


def _d1(f, x: float, h: float) -> float:
    # fourth-order centred first derivative: truncation h^4, round-off 1e-16 / h
    return (f(x - 2 * h) - 8 * f(x - h) + 8 * f(x + h) - f(x + 2 * h)) / (12 * h)


def _d2(f, x: float, h: float) -> float:
    # fourth-order centred second derivative: truncation h^4, round-off 1e-16 / h^2
    return (-f(x - 2 * h) + 16 * f(x - h) - 30 * f(x) + 16 * f(x + h) - f(x + 2 * h)) / (12 * h * h)


def rho_eps_U_asymptotic(
    a: complex, b: complex, mu: float, alpha: float, eps: float, h: float = 1e-5
) -> float:
    """First-order expansion in ``nu = eps^(2/3)`` of ``rho^U_eps`` (eq:mitlimEps).

    ``rho^U_0 + eps^(2/3) K^inf(rho^U_0) / (H'(s^e_2) d_rho s^e_2)`` at ``rho = rho^U_0``;
    ``d_rho s^e_2`` by a fourth-order centred difference of step ``h min(1, rho^U_0)``: on the
    wing (``rho^U_0 = 2.3``, step ``h``) the series moves by at most 3e-10 (relative) under a
    1e-15 change of ``a`` and ``b`` and by 1e-10 when ``h`` is halved (a larger step meets the
    curvature of ``s^e_2`` near mu*).  The step shrinks with ``rho^U_0``, which scales with
    ``a`` and ``b`` (a light NES on a heavy structure has ``rho^U_0 ~ 1e-6``): a fixed step
    would straddle ``rho = 0`` there.
    """
    check_mu(mu)
    r0 = rho0_U(a, b, mu)
    s2 = _s_e2(r0, a, b, mu, alpha)
    ds = _d1(lambda r: _s_e2(r, a, b, mu, alpha), r0, h * min(1.0, abs(r0)))
    fs = fold_scaling(r0, a, b, mu, alpha, eps)
    dH = float(critical_manifold_derivative(s2, mu, alpha))
    return r0 + eps ** (2.0 / 3.0) * fs.Kinf / (dH * ds)


def _rho1(a, b, mu, alpha):
    # the O(nu) coefficient of eq:mitlimEps
    return rho_eps_U_asymptotic(a, b, mu, alpha, 1.0) - rho0_U(a, b, mu)


def mu_eps_opt(
    a: complex,
    b: complex,
    alpha: float,
    eps: float,
    mu_margin: float = 1e-3,
    n_grid: int = 60,
    refine_ends: bool = False,
) -> float:
    """Numeric optimal damping ``mu^opt_eps``: maximiser of ``rho^U_eps(mu)``.

    Grid search on ``(mu_margin, MU_MAX (1 - mu_margin))`` then bounded refinement.
    When the maximum is at an end of the grid (no interior maximum: the upper end for
    large eps, the lower end for an attachment that makes rho^U_eps decrease with mu) the
    returned value is exactly that end of the grid (callers compare it with the ends).
    With ``refine_ends`` the end cell is refined too and a higher interior value inside it
    is returned instead (for the wing at eps = 0.057 and 0.071 the maximiser is 0.5749 and
    0.5763, inside the last cell; the default keeps the grid end so that Fig. 8 and its
    claims are those of the paper's replication as published in this repository).
    """
    return mu_eps_opt_branch(a, b, alpha, eps, mu_margin, n_grid, refine_ends)[0]


def mu_eps_opt_branch(
    a: complex,
    b: complex,
    alpha: float,
    eps: float,
    mu_margin: float = 1e-3,
    n_grid: int = 60,
    refine_ends: bool = False,
) -> tuple[float, int, int]:
    """:func:`mu_eps_opt` with the local maximum it is: ``(mu, branch, n_maxima)``.

    ``n_maxima`` counts the local maxima of ``rho^U_eps(mu)`` on the search grid (an end
    counts when it is above its neighbour) and ``branch`` is the rank, from low mu, of the
    one that holds the global maximum: where ``branch`` changes between two eps the
    optimum jumps from one maximum to another (Fig. 8); ``-1`` where there is none.
    """
    hi_mu = MU_MAX * (1 - mu_margin)
    grid = np.linspace(mu_margin, hi_mu, n_grid)
    vals = np.array([rho_eps_U(a, b, m, alpha, eps) for m in grid])
    if not np.any(np.isfinite(vals)):
        return math.nan, -1, 0
    k = int(np.nanargmax(vals))
    peaks = local_maxima(vals)
    branch, n_max = int(np.searchsorted(peaks, k)), int(peaks.size)
    return _refined_maximiser(a, b, alpha, eps, grid, vals, k, refine_ends), branch, n_max


def local_maxima(vals: np.ndarray) -> np.ndarray:
    """Indices of the local maxima of ``vals`` (NaN excluded; an end counts above its neighbour)."""
    v = np.where(np.isfinite(vals), vals, -np.inf)
    left = np.concatenate([[-np.inf], v[:-1]])
    right = np.concatenate([v[1:], [-np.inf]])
    return np.flatnonzero((v >= left) & (v >= right) & np.isfinite(vals))


def _refined_maximiser(a, b, alpha, eps, grid, vals, k: int, refine_ends: bool) -> float:
    """The grid maximiser ``grid[k]`` refined (:func:`mu_eps_opt`)."""
    n_grid = len(grid)
    if k in (0, n_grid - 1) and not refine_ends:
        return float(grid[k])
    if k in (0, n_grid - 1):
        # a maximum can hide in the last grid cell: accept it only if it beats the end
        j = 1 if k == 0 else n_grid - 2
        a_, b_ = sorted((grid[j], grid[k]))
        x = _maximiser(a, b, alpha, eps, a_, b_)
        inside = min(x - a_, b_ - x) > 1e-6 * (b_ - a_)
        if inside and rho_eps_U(a, b, x, alpha, eps) > vals[k] + 1e-12 * (1 + abs(vals[k])):
            return x
        return float(grid[k])
    return _maximiser(a, b, alpha, eps, grid[max(k - 1, 0)], grid[min(k + 1, n_grid - 1)])


#: Step of the centred differences of the slope at the maximiser: truncation (h^2) and
#: round-off (1e-16 / h) are both ~1e-11 there.
_SLOPE_STEP = 1e-5


def _maximiser(a: complex, b: complex, alpha: float, eps: float, lo: float, hi: float) -> float:
    """Maximiser of ``rho^U_eps(mu)`` on ``[lo, hi]``, as the root of ``d rho / d mu``.

    A bounded minimiser stops where the function is flat to round-off, so its answer is
    known only to ``sqrt(1e-16)`` of the scale and moves with the BLAS kernel; the root of
    the slope (:func:`drho_dmu`, implicit differentiation of eq:defNewrhoml) is known to
    about 1e-11. Where the slope does not change sign from + to - on the cell (no interior
    maximum there, or the slope is undefined), the bounded minimiser's answer is returned.
    """

    def slope(m: float) -> float:
        return float(drho_dmu(a, b, m, alpha, eps, h=_SLOPE_STEP))

    with np.errstate(all="ignore"):
        s_lo, s_hi = slope(lo), slope(hi)
    if s_lo > 0 > s_hi:
        try:
            return refine_root(slope, lo, hi, xtol=1e-13)
        except NumericalError:
            pass
    res = bounded_minimum(lambda m: -rho_eps_U(a, b, m, alpha, eps), lo, hi, xatol=1e-9)
    return float(res.x)


def _mu0(a: complex, b: complex) -> float:
    # eq:muopt0 where it is the maximiser (b_I > 0), else the root of the stationary equation
    return solve_mu0_opt(a, b).value


def mu_eps_opt_asymptotic(a: complex, b: complex, alpha: float, eps: float, h: float = 1e-3) -> float:
    """Asymptotic optimal damping (eq:muoptEpsAs, with the sign derived here).

    Maximising ``rho^U_0(mu) + nu rho_1(mu)`` with ``mu = mu^opt_0 + nu mu_1`` gives
    ``mu_1 = -rho_1'(mu^opt_0) / rho^U_0''(mu^opt_0)``; the printed formula has ``+``
    (docs/errata.md).  Derivatives by fourth-order centred differences of step ``h``
    (truncation ~h^4, round-off amplified by ``1 / h`` through ``rho_1``): on the wing the
    answer moves by up to 1.6e-8 (relative, eps up to 0.2) under a 1e-15 change of ``a``
    and ``b``, and by up to 2.4e-8 when ``h`` is halved.  ``mu^opt_0`` is
    eq:muopt0 where it is the maximiser, else the numeric root of the stationary equation
    (:func:`nes_repro.theory.roots.solve_mu0_opt`; eq:muopt0 is not real for ``b_I <= 0``);
    ``nan`` when ``rho^U_0(mu)`` has no interior maximum.
    """
    m0 = _mu0(a, b)
    if not (math.isfinite(m0) and 2 * h < m0 < MU_MAX - 2 * h):
        return math.nan
    d1 = _d1(lambda m: _rho1(a, b, m, alpha), m0, h)
    d2 = _d2(lambda m: rho0_U(a, b, m), m0, h)
    return m0 - eps ** (2.0 / 3.0) * d1 / d2


def drho_dmu(a: complex, b: complex, mu: float, alpha: float, eps: float, h: float = 1e-6) -> float:
    """Slope ``d rho^U_eps / d mu`` by implicit differentiation of eq:defNewrhoml.

    With ``F(rho, mu) = f1(rho, mu) - f2(mu) - f3(rho, mu)`` (``f1 = H(s^e_2)``,
    ``f2 = H(s^LF)``, ``f3 = K^inf eps^(2/3)``), ``d rho/d mu = -F_mu / F_rho``, i.e.
    ``(d_mu f2 + d_mu f3 - d_mu f1) / (d_rho f1 - d_rho f3)``.  The printed eq:drho1 has
    ``d_mu`` in the denominator (docs/errata.md).  Partial derivatives by centred
    differences of step ``h``.
    """
    rho = rho_eps_U(a, b, mu, alpha, eps)
    if rho is None or not math.isfinite(rho):
        return math.nan  # no limit at this mu: no slope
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

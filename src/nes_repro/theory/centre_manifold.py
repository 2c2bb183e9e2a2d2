"""The fold point of the critical manifold: Jacobian eq:Jacf and centre-manifold coefficients eq:aa.

At the left fold the fast subsystem has the eigenvalues ``0`` and ``-mu``; the centre
manifold through it, ``r - r^LF = a1 q_a^2 + ...`` in the paper's normalisation
``r_a = (., 1)``, gives the coefficients ``a1``, ``a2`` of the normal form eq:slowRealSlow3.
Only the product ``a1 a2`` is physical (docs/errata.md E8).
"""

from __future__ import annotations

import math

import numpy as np

from nes_repro.model.brent import bounded_minimum
from nes_repro.theory.zeroth_order import check_mu, critical_manifold, fold_points

__all__ = [
    "airy_zeros",
    "left_fold_state",
    "fast_rhs",
    "fold_jacobian",
    "fold_jacobian_printed",
    "centre_manifold_coefficients",
    "centre_manifold_coefficients_printed",
    "centre_manifold_coefficients_numeric",
]


#: ``|a'_1|``, ``|a_1|``: the first zeros of ``Ai'`` and ``Ai`` in absolute value, to double
#: precision (Abramowitz & Stegun, table 10.13). Constants rather than a call of
#: ``scipy.special.ai_zeros`` so that a job does not import scipy.special for two numbers;
#: tests/test_scaling.py checks them against it to the last bit.
AIRY_ZEROS = (1.0187929716474715, 2.3381074104597674)


def airy_zeros() -> tuple[float, float]:
    """First zeros of ``Ai'`` and ``Ai`` in absolute value.

    Returns
    -------
    (z_Aip, z_Ai) : tuple of float
        ``|a'_1|`` and ``|a_1|`` (the paper's 1.01879 and 2.33810, eq:0Aip, eq:0Ai).
    """
    return AIRY_ZEROS


def fast_rhs(r, s, Delta, mu: float, alpha: float):
    """``(g1, g2)`` of eq:slowRealSlow2, the fast subsystem at ``eps = 0``."""
    g1 = -0.5 * (mu * s + r * np.cos(Delta))
    g2 = 0.375 * alpha * s**2 - 0.5 + r * np.sin(Delta) / (2.0 * s)
    return g1, g2


def left_fold_state(mu: float, alpha: float) -> tuple[float, float, float]:
    """The state ``(r^LF, s^LF, Delta^LF)`` of the critical manifold at its left fold.

    ``s^LF`` of eq:rNrm, ``r^LF = H(s^LF)`` (eq:RealCMa) and the phase ``Delta^LF`` of
    eq:RealCM: the point where the Jacobian eq:Jacf and the centre manifold (eq:aa) are taken.

    Parameters
    ----------
    mu, alpha : float
        NES damping and stiffness of the slow flow (eq:parammualp), ``0 < mu < 1/sqrt(3)``.

    Returns
    -------
    (float, float, float)
        ``r_LF, s_LF, Delta_LF`` of :func:`~nes_repro.theory.zeroth_order.fold_points`.
    """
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
    r, s, D = left_fold_state(mu, alpha)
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
    r, s, D = left_fold_state(mu, alpha)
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
    res = bounded_minimum(
        lambda x: -float(critical_manifold(x, mu, alpha)), 1e-6, 2.0 / math.sqrt(3 * alpha), xatol=1e-13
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

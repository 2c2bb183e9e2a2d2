"""Hopf point, biorthogonal modes and the slow-flow coefficients ``a`` and ``b``.

Derivation (section 2.2 and 3.1, redone, see docs/derivation.md and docs/errata.md):
with ``v = x + eps B h`` and ``y = (v, v')``, eq:SystY reads
``y' = D y + eps (D1 y + D2 w + D3 w')``.  Keeping the critical pair
``q1 = l1^T y`` (``L^T R = I``) and rescaling time ``T = omega t`` gives

    dq1/dT = (eps rho + j) q1 + (eps/omega) l1^T (D1 (r1 q1 + cc) + D2 w) + eps l1^T D3 dw/dT,
    d2w/dT2 + mu dw/dT + alpha w^3 - kappa q1 - conj(kappa q1) = 0,

with ``kappa = (A K r1^U + A C r1^D)/omega^2``.  Averaging with ``q1 = phi~1 e^{jT}``,
``psi = dw/dT + j w = phi2 e^{jT}`` and ``phi1 = -2 kappa phi~1`` yields eq:slowcomplex2 in
the sign convention fixed by the printed real form eq:slowReal, with::

    a = -l1^T D1 r1 / omega,
    b = kappa (-j l1^T D2 / omega + l1^T D3).

The printed definitions (without the ``1/omega`` factors) are in :func:`printed_a_b`.
"""

from __future__ import annotations

import contextlib
import math
from collections import OrderedDict
from dataclasses import dataclass

import numpy as np

from nes_repro._interrupt import raise_if_stopped
from nes_repro.model.errors import ParameterError, check_positive
from nes_repro.model.rootfind import refine_root
from nes_repro.model.structure import (
    NES,
    PrimaryStructure,
    coupling_vector,
    mass_normalised_matrices,
    state_matrix,
)

__all__ = [
    "critical_eigenpair",
    "hopf_point",
    "coupling_matrices",
    "ModalReduction",
    "reduce_system",
    "printed_a_b",
    "rho_of_sigma",
    "sigma_of_rho",
    "growth_rate",
]


def critical_eigenpair(primary: PrimaryStructure, sigma: float) -> tuple[complex, np.ndarray, np.ndarray]:
    """Critical eigenvalue and biorthogonal right/left eigenvectors of ``D(sigma)``.

    The critical eigenvalue ``lambda_1`` is the one with the largest real part among
    those with ``Im > 0``.  Left eigenvectors are normalised with the plain transpose,
    ``L^T R = I`` (``L^T = R^-1``), so ``l1^T r1 = 1``.

    Parameters
    ----------
    primary : PrimaryStructure
    sigma : float
        Bifurcation parameter.

    Returns
    -------
    lambda1 : complex
    r1, l1 : (2N,) complex arrays
    """
    lam, R, i = _critical_eig(primary, sigma)
    Lt = np.linalg.inv(R)
    return complex(lam[i]), R[:, i].copy(), Lt[i, :].copy()


#: Eigen-decompositions memoised per primary structure (oldest dropped first). The theory
#: asks for the same sigma again and again (each inversion rho -> sigma repeats Brent's
#: iterates): on the wing's design map 80 000 requests hold 13 000 distinct sigma.
EIG_MEMO_SIZE = 8192


def _critical_eig(primary: PrimaryStructure, sigma: float) -> tuple[np.ndarray, np.ndarray, int]:
    # the memo returns the very arrays of the first solve (read-only): the same bits
    memo = primary.__dict__.setdefault("_critical_eig_memo", OrderedDict())
    key = float(sigma)
    found = memo.get(key)
    if found is not None:
        return found
    raise_if_stopped()  # the theory's unit of work: a long design stops here on a signal
    lam, R = np.linalg.eig(state_matrix(primary, sigma))
    upper = np.flatnonzero(lam.imag > 1e-12)
    if upper.size == 0:
        raise ParameterError(f"{primary.parameter_name}={sigma}: the state matrix has no oscillatory mode")
    lam.setflags(write=False)
    R.setflags(write=False)
    if len(memo) >= EIG_MEMO_SIZE:
        with contextlib.suppress(KeyError):  # atomic pops: threads may share a structure
            memo.popitem(last=False)
    memo[key] = found = (lam, R, int(upper[np.argmax(lam.real[upper])]))
    return found


def growth_rate(primary: PrimaryStructure, sigma: float) -> float:
    """``Re lambda_1(sigma)``, the real part of the critical eigenvalue.

    The same eigen-decomposition as :func:`critical_eigenpair` (so the same number to the
    last bit), without the left eigenvectors, which root finding over sigma does not need.
    """
    lam, _, i = _critical_eig(primary, sigma)
    return float(lam[i].real)


def _unstable_pairs(primary: PrimaryStructure, sigma: float) -> int:
    lam = np.linalg.eigvals(state_matrix(primary, sigma))
    return int(np.sum((lam.real > 0) & (lam.imag > 1e-12)))


#: ``Re lambda`` within this fraction of ``max |lambda|`` (at least 1) is zero: round-off of an
#: undamped structure's eigenvalues, far below any physical damping (a damping ratio of 1e-9).
NEUTRAL_RTOL = 1e-9


def hopf_point(primary: PrimaryStructure, n_scan: int = 401, xtol: float = 1e-13) -> float:
    """First Hopf point ``sigma_Hopf`` of the primary structure: ``Re lambda_1 = 0``.

    ``Re lambda_1(sigma)`` is scanned on ``primary.sigma_range`` and the first sign change
    from negative to positive is refined with Brent's method.

    Raises
    ------
    ParameterError
        If the structure is unstable at the start of the range, never loses stability,
        loses it through a real eigenvalue (not a Hopf bifurcation), or through two
        oscillatory modes at once.
    """
    lo, hi = primary.sigma_range
    grid = np.linspace(lo, hi, n_scan)
    name = primary.parameter_name

    def max_real(s: float) -> float:
        return float(np.max(np.linalg.eigvals(state_matrix(primary, s)).real))

    def signed(s: float) -> tuple[float, float]:
        # 0 where Re lambda is zero within round-off of the eigenvalues' size: an undamped
        # structure is neutral, not unstable, and its round-off must not place a Hopf point
        ev = np.linalg.eigvals(state_matrix(primary, s))
        re = float(np.max(ev.real))
        return (0.0 if abs(re) <= NEUTRAL_RTOL * max(1.0, float(np.max(np.abs(ev)))) else re), re

    vals = [signed(s) for s in grid]
    g = np.array([v[0] for v in vals])
    if g[0] > 0:
        raise ParameterError(f"the primary structure is already unstable at {name}={lo}")
    if g[0] == 0:
        raise ParameterError(
            f"the primary structure is neutrally stable at {name}={lo} (max Re lambda = {vals[0][1]:.3g}, "
            "zero within round-off: no damping?); its loss of stability is then not a Hopf "
            "bifurcation of a damped structure: give it damping, or start the range where it is damped"
        )
    idx = np.flatnonzero(g > 0)
    if idx.size == 0 and g[-1] == 0 and g[-2] < 0:
        root = float(grid[-1])  # the crossing is the end of the range, within round-off
    elif idx.size == 0:
        raise ParameterError(f"no instability found for {name} in [{lo}, {hi}]")
    else:
        k = idx[0]
        j = k - 1
        if g[j] == 0:  # g[0] < 0, so j >= 1
            if g[j - 1] == 0:
                raise ParameterError(
                    f"the primary structure is neutrally stable on {name} around {grid[j]:.6g} before "
                    "it loses stability: not a Hopf bifurcation of a damped structure"
                )
            j -= 1  # a grid point on the crossing itself
        root = refine_root(max_real, grid[j], grid[k], xtol=xtol, sign_hint=(vals[j][1], vals[k][1]))
    lam = np.linalg.eigvals(state_matrix(primary, root + 1e-7 * max(1.0, abs(root))))
    crossing = lam[lam.real > 0]
    if crossing.size and np.all(np.abs(crossing.imag) < 1e-9):
        raise ParameterError(
            f"the first instability at {name}={root:.6g} is a real eigenvalue "
            "(divergence), not a Hopf bifurcation"
        )
    if _unstable_pairs(primary, root + 1e-7 * max(1.0, abs(root))) > 1:
        raise ParameterError(
            f"two oscillatory modes become unstable together at {name}={root:.6g}; "
            "the single-mode reduction does not apply"
        )
    return float(root)


def coupling_matrices(
    primary: PrimaryStructure, nes: NES, sigma: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``D1``, ``D2``, ``D3`` of eq:matA (eq:SystY has ``D1 w`` where ``D2 w`` is meant).

    Returns
    -------
    D1 : (2N, 2N) array  ``[[0, 0], [K B A, C B A]]``
    D2 : (2N,) array     ``[0, K B]``
    D3 : (2N,) array     ``[0, C B]``
    """
    C, K = mass_normalised_matrices(primary, sigma)
    B = coupling_vector(primary, nes)
    n = primary.n_dof
    BA = np.outer(B, nes.A)
    D1 = np.block([[np.zeros((n, n)), np.zeros((n, n))], [K @ BA, C @ BA]])
    D2 = np.concatenate([np.zeros(n), K @ B])
    D3 = np.concatenate([np.zeros(n), C @ B])
    return D1, D2, D3


@dataclass(frozen=True, eq=False)
class ModalReduction:
    """Everything the slow flow needs from the primary structure and the NES.

    Attributes
    ----------
    sigma_hopf : float
        Hopf point of the primary structure (``Theta_Hopf`` for the wing).
    omega : float
        ``Im lambda_1`` at the Hopf point.
    r1, l1 : (2N,) complex arrays
        Biorthogonal eigenvectors at the Hopf point, ``l1^T r1 = 1``.
    kappa : complex
        ``(A K r1^U + A C r1^D) / omega^2``; ``phi1 = -2 kappa phi~1``.
    a, b : complex
        Slow-flow coefficients of eq:slowcomplex2 in the convention of eq:slowReal.
    mu, alpha : float
        ``eta_h/omega`` and ``k_h/omega^2`` (eq:parammualp).
    eps : float
    """

    primary: PrimaryStructure
    nes: NES
    sigma_hopf: float
    omega: float
    r1: np.ndarray
    l1: np.ndarray
    kappa: complex
    a: complex
    b: complex
    mu: float
    alpha: float
    eps: float

    def rho(self, sigma: float) -> float:
        """Generalised bifurcation parameter ``rho(sigma)`` (eq:rhodef)."""
        return rho_of_sigma(self.primary, sigma, self.nes.eps, self.omega)

    def sigma(self, rho: float) -> float:
        """Inverse of :meth:`rho`."""
        return sigma_of_rho(self.primary, rho, self.nes.eps, self.omega, self.sigma_hopf)


def reduce_system(primary: PrimaryStructure, nes: NES, sigma_hopf: float | None = None) -> ModalReduction:
    """Biorthogonal single-mode reduction at the Hopf point and the coefficients a, b.

    Parameters
    ----------
    primary : PrimaryStructure
    nes : NES
    sigma_hopf : float, optional
        Precomputed Hopf point (computed by :func:`hopf_point` if omitted).

    Returns
    -------
    ModalReduction

    References
    ----------
    eq:SystQ2, eq:systprotecuvRedf, eq:slowcomplex, eq:slowcomplex2, eq:parammualp.
    The ``1/omega`` factors differ from the printed formulas: see docs/errata.md.
    """
    if sigma_hopf is None:
        sigma_hopf = hopf_point(primary)
    lam, r1, l1 = critical_eigenpair(primary, sigma_hopf)
    omega = lam.imag
    n = primary.n_dof
    C, K = mass_normalised_matrices(primary, sigma_hopf)
    D1, D2, D3 = coupling_matrices(primary, nes, sigma_hopf)
    kappa = (nes.A @ K @ r1[:n] + nes.A @ C @ r1[n:]) / omega**2
    a = -(l1 @ D1 @ r1) / omega
    b = kappa * (-1j * (l1 @ D2) / omega + (l1 @ D3))
    return ModalReduction(
        primary=primary,
        nes=nes,
        sigma_hopf=float(sigma_hopf),
        omega=float(omega),
        r1=r1,
        l1=l1,
        kappa=complex(kappa),
        a=complex(a),
        b=complex(b),
        mu=nes.damping / omega,
        alpha=nes.stiffness / omega**2,
        eps=nes.eps,
    )


def printed_a_b(red: ModalReduction) -> tuple[complex, complex]:
    """``a`` and ``b`` exactly as printed after eq:slowcomplex2 (no ``1/omega`` factors).

    Kept only to document the erratum; the validated values are ``red.a``, ``red.b``.
    """
    D1, D2, D3 = coupling_matrices(red.primary, red.nes, red.sigma_hopf)
    n = red.primary.n_dof
    C, K = mass_normalised_matrices(red.primary, red.sigma_hopf)
    A = red.nes.A
    a = -(red.l1 @ D1 @ red.r1)
    b = (-1j * (red.l1 @ D2) + red.l1 @ D3) * (A @ K @ red.r1[:n] + A @ C @ red.r1[n:]) / red.omega**2
    return complex(a), complex(b)


def rho_of_sigma(primary: PrimaryStructure, sigma: float, eps: float, omega: float) -> float:
    """``rho = Re lambda_1(sigma) / (eps omega)`` (eq:rhodef)."""
    check_positive("eps", eps)
    return growth_rate(primary, sigma) / (eps * omega)


def sigma_of_rho(
    primary: PrimaryStructure,
    rho: float,
    eps: float,
    omega: float,
    sigma_hopf: float,
    xtol: float = 1e-13,
) -> float:
    """Inverse of :func:`rho_of_sigma` on the branch that starts at the Hopf point.

    The bracket is grown geometrically from ``sigma_hopf`` along the eigenvalue curve
    (``Re lambda_1`` is increasing past the Hopf point), never guessed.

    Raises
    ------
    ParameterError
        If ``rho`` is not reached inside ``primary.sigma_range`` extended by a factor 4.
    """
    rho = float(rho)
    if not math.isfinite(rho):
        raise ParameterError(f"rho must be finite, got {rho!r}")
    target = rho * eps * omega

    def g(s: float) -> float:
        return growth_rate(primary, s) - target

    if rho == 0:
        return sigma_hopf
    lo, hi = primary.sigma_range
    span = max(hi - lo, 1.0)
    direction = 1.0 if rho > 0 else -1.0
    step = 1e-4 * span
    a_ = sigma_hopf
    ga = g(a_)
    limit = 4 * span
    while True:
        b_ = sigma_hopf + direction * min(step, limit)
        gb = g(b_)
        if ga * gb <= 0:
            return refine_root(g, min(a_, b_), max(a_, b_), xtol=xtol)
        if step >= limit:  # the last bracket ends at the limit itself, as the cap of the
            break  # limit searches does (simulate.limits.reachable_rho_max)
        a_, ga = b_, gb  # each point of the growing bracket is evaluated once
        step *= 1.6
    raise ParameterError(
        f"rho={rho} is not reached by {primary.parameter_name} near the Hopf point (eps={eps})"
    )

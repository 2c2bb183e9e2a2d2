"""The O(eps) terms of eq:slowcomplexb that eq:slowcomplex2 drops (footnote of section 3.1).

Derivation (redone; the printed bracket's ``phi~1`` term has a stray ``1/2``, docs/errata.md
E16).  With ``w = h - A x`` and ``v = x + eps B h``,
``x = v - eps (B A v + B w) + O(eps^2)``; the NES equation ``h'' = -eta w' - k w^3`` and
``A x'' = -A C x' - A K x - eps A B h''`` give, in the fast time ``T = omega t`` and with
``v = r^U q1 + cc``, ``dv/dt = r^D q1 + cc``::

    w_TT + mu w_T + alpha w^3 - kappa q1 - cc
        = -eps [(mu AB + ACB/omega) w_T + alpha AB w^3 + (AKB/omega^2) w + kappa_e q1 + cc]

with the scalars ``AB = A.B``, ``ACB = A.C.B``, ``AKB = A.K.B`` (at the Hopf point) and
``kappa_e = (ACB (A.r^D) + AKB (A.r^U))/omega^2``.  Averaging with ``psi = w_T + j w =
phi2 e^{jT}``, ``q1 = phi~1 e^{jT}`` and ``phi1 = -2 kappa phi~1`` (docs/errata.md E4)::

    dphi2/dT = -(g/2) phi1 - (mu_e + j nu) phi2/2 + j (3/8) alpha (1 + eps AB) |phi2|^2 phi2
    g = 1 - eps kappa_e/kappa,  nu = 1 - eps AKB/omega^2,  mu_e = mu (1 + eps AB) + eps ACB/omega

(the first equation of eq:slowcomplex, for phi~1, is unchanged).  The time ``T' = nu T`` and the variable
``phi1' = (g/nu) phi1`` turn this exactly into eq:slowcomplex2 with the coefficients of
:meth:`FirstOrderTerms.effective`, so the slow flow that keeps the O(eps) terms is integrated
by the same kernel as eq:slowcomplex2.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from nes_repro.model.structure import coupling_vector, mass_normalised_matrices
from nes_repro.theory.reduction import ModalReduction

__all__ = ["FirstOrderTerms", "EffectiveSlowFlow", "first_order_terms", "phi2_rate"]


@dataclass(frozen=True)
class EffectiveSlowFlow:
    """Coefficients of eq:slowcomplex2 equivalent to the slow flow with the O(eps) terms.

    ``time_factor`` is ``nu`` (``T' = nu T``) and ``phi1_factor`` is ``g/nu``
    (``phi1' = (g/nu) phi1``): the amplitude ``r`` of eq:slowcomplex is
    ``|phi1'| / |phi1_factor|``.
    """

    a: complex
    b: complex
    mu: float
    alpha: float
    eps: float
    time_factor: float
    phi1_factor: complex


@dataclass(frozen=True)
class FirstOrderTerms:
    """The scalars of the O(eps) bracket of eq:slowcomplexb (module docstring)."""

    AB: float
    ACB: float
    AKB: float
    kappa: complex
    kappa_e: complex
    omega: float

    def coefficients(self, mu: float, eps: float) -> tuple[complex, float, float, float]:
        """``(g, nu, mu_e, 1 + eps AB)``: the factors of the corrected phi2 equation."""
        g = 1.0 - eps * self.kappa_e / self.kappa
        nu = 1.0 - eps * self.AKB / self.omega**2
        mu_e = mu * (1.0 + eps * self.AB) + eps * self.ACB / self.omega
        return complex(g), float(nu), float(mu_e), float(1.0 + eps * self.AB)

    def effective(self, a: complex, b: complex, mu: float, alpha: float, eps: float) -> EffectiveSlowFlow:
        """eq:slowcomplex2's coefficients after ``T' = nu T``, ``phi1' = (g/nu) phi1``.

        ``a`` is unchanged; ``b -> g b/nu``, ``mu -> mu_e/nu``, ``alpha -> alpha (1 + eps AB)/nu``,
        ``eps -> eps/nu`` (rho keeps its meaning: the factor ``eps (a - rho)`` is rescaled whole).
        """
        g, nu, mu_e, cubic = self.coefficients(mu, eps)
        return EffectiveSlowFlow(
            a=complex(a),
            b=complex(g * b / nu),
            mu=mu_e / nu,
            alpha=alpha * cubic / nu,
            eps=eps / nu,
            time_factor=nu,
            phi1_factor=g / nu,
        )


def first_order_terms(red: ModalReduction) -> FirstOrderTerms:
    """The scalars ``AB``, ``ACB``, ``AKB``, ``kappa_e`` of a reduction, at its Hopf point."""
    C, K = mass_normalised_matrices(red.primary, red.sigma_hopf)
    B = coupling_vector(red.primary, red.nes)
    A = np.asarray(red.nes.A, dtype=float)
    n = red.primary.n_dof
    ACB, AKB = float(A @ C @ B), float(A @ K @ B)
    kappa_e = (ACB * (A @ red.r1[n:]) + AKB * (A @ red.r1[:n])) / red.omega**2
    return FirstOrderTerms(float(A @ B), ACB, AKB, red.kappa, complex(kappa_e), red.omega)


def phi2_rate(
    terms: FirstOrderTerms, mu: float, alpha: float, eps: float, phi1: complex, phi2: complex
) -> complex:
    """``dphi2/dT`` of eq:slowcomplexb with its O(eps) terms (fast time ``T``)."""
    g, nu, mu_e, cubic = terms.coefficients(mu, eps)
    return complex(
        -0.5 * g * phi1 - 0.5 * (mu_e + 1j * nu) * phi2 + 0.375j * alpha * cubic * abs(phi2) ** 2 * phi2
    )

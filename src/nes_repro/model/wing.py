"""The paper's 2-DOF aircraft wing (section 5, eq:airfiolnodim) and its NES attachment.

One instance of the generic :class:`~nes_repro.model.structure.PrimaryStructure`; the
coupling convention of the pitch equation is discussed in docs/errata.md (E1).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from nes_repro.model.errors import (
    ParameterError,
    check_finite,
    check_nonnegative,
    check_positive,
)
from nes_repro.model.rootfind import refine_root
from nes_repro.model.structure import NES, PrimaryStructure, state_matrix

__all__ = [
    "WingParameters",
    "wing_primary",
    "wing_nes",
    "wing_hopf_frequency",
    "COUPLING_CONVENTIONS",
]


# --------------------------------------------------------------------------------------
# The paper's wing (section 5)
# --------------------------------------------------------------------------------------

#: Sign conventions for the NES force in the pitch equation, see docs/errata.md.
#: ``"lagrangian"``: B~ = A^T = (1, -delta)^T, derived from the Lagrangian of Fig. 3 and
#: equal to the matrix form eq:matex.  ``"paper_eq"``: B~ = (1, +delta)^T as printed in
#: eq:airfioldim / eq:airfiolnodim / eq:airfiolnodim2a.
COUPLING_CONVENTIONS = ("lagrangian", "paper_eq")


@dataclass(frozen=True)
class WingParameters:
    """Dimensionless wing parameters, eq:airfoilpar (defaults are the paper's values)."""

    zeta_x: float = 0.01
    zeta_phi: float = 0.01
    s_phi: float = 0.2
    r_phi: float = 0.5
    Omega: float = 0.5
    eta: float = 0.4
    gamma: float = 0.2
    xi_x: float = 0.0
    xi_phi: float = 0.0

    def __post_init__(self) -> None:
        for name in ("zeta_x", "zeta_phi", "xi_x", "xi_phi"):
            check_nonnegative(name, getattr(self, name))
        for name in ("r_phi", "Omega", "gamma"):
            check_positive(name, getattr(self, name))
        check_finite("s_phi", self.s_phi)
        check_finite("eta", self.eta)
        if self.s_phi**2 >= self.r_phi**2:
            raise ParameterError(f"mass matrix not positive definite: s_phi^2={self.s_phi**2} >= r_phi^2")


def wing_primary(params: WingParameters | None = None) -> PrimaryStructure:
    """The 2-DOF aeroelastic wing of section 5 (eq:airfiolnodim2a, eq:matex).

    Parameters
    ----------
    params : WingParameters, optional
        Defaults to eq:airfoilpar.

    Returns
    -------
    PrimaryStructure
        ``x = (heave x, pitch phi)``, sigma = reduced flow speed Theta.

    References
    ----------
    eq:matex: ``C~ = [[zeta_x + gamma Theta, 0], [-eta gamma Theta, zeta_phi]]``,
    ``K~ = [[Omega^2, gamma Theta^2], [0, r_phi^2 - eta gamma Theta^2]]``.
    """
    p = params or WingParameters()
    mass = np.array([[1.0, p.s_phi], [p.s_phi, p.r_phi**2]])
    damping = (
        np.array([[p.zeta_x, 0.0], [0.0, p.zeta_phi]]),
        np.array([[p.gamma, 0.0], [-p.eta * p.gamma, 0.0]]),
    )
    stiffness = (
        np.array([[p.Omega**2, 0.0], [0.0, p.r_phi**2]]),
        np.zeros((2, 2)),
        np.array([[0.0, p.gamma], [0.0, -p.eta * p.gamma]]),
    )
    cubic = np.array([p.xi_x, p.xi_phi]) if (p.xi_x or p.xi_phi) else None
    return PrimaryStructure(
        mass=mass,
        damping=damping,
        stiffness=stiffness,
        cubic=cubic,
        parameter_name="Theta",
        sigma_range=(0.0, 2.0),
        dof_names=("x", "phi"),
        name="wing",
    )


@lru_cache(maxsize=16)
def wing_hopf_frequency(params: WingParameters | None = None) -> float:
    """``omega = Im lambda_1`` at the wing's first Hopf point: ``mu = zeta_h / omega`` (eq:parammualp).

    The Hopf point is the first sign change of ``max Re lambda`` of the state matrix over the
    wing's Theta range, refined by Brent's method (``xtol = 1e-13``), the same definition
    as :func:`nes_repro.theory.reduction.hopf_point`, which ``tests/test_model.py`` checks
    this against.
    """
    primary = wing_primary(params)
    lo, hi = primary.sigma_range
    grid = np.linspace(lo, hi, 401)

    def max_real(sigma: float) -> float:
        return float(np.max(np.linalg.eigvals(state_matrix(primary, sigma)).real))

    vals = np.array([max_real(x) for x in grid])
    k = int(np.flatnonzero(vals >= 0)[0])
    theta = refine_root(max_real, grid[k - 1], grid[k], xtol=1e-13, sign_hint=(vals[k - 1], vals[k]))
    lam = np.linalg.eigvals(state_matrix(primary, theta))
    upper = lam[lam.imag > 1e-12]
    return float(upper[np.argmax(upper.real)].imag)


def wing_nes(
    eps: float,
    zeta_h: float | None = None,
    xi_h: float = 5.0,
    m_h: float = 1.0,
    delta: float = -0.8,
    coupling: str = "lagrangian",
    *,
    mu: float | None = None,
    params: WingParameters | None = None,
) -> NES:
    """The NES of section 5 attached at offset ``delta`` (eq:NESpar).

    The damping is given either as ``zeta_h`` (the rescaled damping of eq:NESpar) or as
    ``mu = zeta_h / omega`` (eq:parammualp, the paper's and the figures' parameter), exactly
    one of them.

    Parameters
    ----------
    eps, zeta_h, xi_h, m_h, delta : float
        eq:NESpar (``xi_h = 5``, ``m_h = 1``, ``delta = -0.8``) and the rescaled damping.
    coupling : {"lagrangian", "paper_eq"}
        Sign of the NES force in the pitch equation, see :data:`COUPLING_CONVENTIONS`.
    mu : float, optional
        The NES damping as ``mu``; ``omega`` is the frequency at the Hopf point of the wing
        of ``params`` (:func:`wing_hopf_frequency`).
    params : WingParameters, optional
        The wing the NES is attached to, used only to convert ``mu`` (default: section 5).
    """
    if (zeta_h is None) == (mu is None):
        raise ParameterError("give exactly one of zeta_h and mu (mu = zeta_h / omega, eq:parammualp)")
    if mu is not None:
        zeta_h = float(check_finite("mu", mu)) * wing_hopf_frequency(params)
    if coupling not in COUPLING_CONVENTIONS:
        raise ParameterError(f"coupling must be one of {COUPLING_CONVENTIONS}, got {coupling!r}")
    d = check_finite("delta", delta)
    A = np.array([1.0, -d])
    B = np.array([1.0, -d]) if coupling == "lagrangian" else np.array([1.0, d])
    return NES(eps=eps, mass=m_h, damping=zeta_h, stiffness=xi_h, A=A, B_tilde=B)

"""How much the predicted limit moves when the slow-flow coefficients are not frozen.

The reduction of Section 2 evaluates ``a``, ``b``, ``omega`` (hence ``mu`` and ``alpha``) at
the Hopf point and keeps them over the whole range of the bifurcation parameter where the
limit is sought (LaTeX L290, eq:rhodef).  Where the eigenvalue curve is flat
(``d Re lambda_1 / d sigma`` small) the limit lies far from the Hopf point in sigma and the
coefficients have drifted there.  :func:`drifted_limit` solves eq:defNewrhoml with every
coefficient taken at the sigma of the limit itself; its relative distance to the frozen
prediction measures that premise (a diagnostic: benchmarks/design_textbook.py, docs/design.md
section 8).
"""

from __future__ import annotations

import math

import numpy as np

from nes_repro.model.errors import ParameterError
from nes_repro.model.rootfind import refine_root
from nes_repro.theory.reduction import ModalReduction, growth_rate, reduce_system
from nes_repro.theory.scaling_law import rho_eps_U

__all__ = ["drifted_limit"]


def _mismatch(red: ModalReduction, sigma: float) -> float:
    """``Re lambda_1(sigma) / (eps omega(sigma)) - rho^U_eps(coefficients at sigma)``."""
    loc = reduce_system(red.primary, red.nes, sigma)
    try:
        law = rho_eps_U(loc.a, loc.b, loc.mu, loc.alpha, loc.eps)
    except (ParameterError, ArithmeticError):  # NumericalError is an ArithmeticError
        return math.nan
    if law is None or not math.isfinite(law):
        return math.nan
    return growth_rate(red.primary, sigma) / (red.eps * loc.omega) - law


def drifted_limit(red: ModalReduction, rho_pred: float, n_scan: int = 24) -> float | None:
    """eq:defNewrhoml with ``a, b, omega, mu, alpha`` evaluated at the limit's own sigma.

    Parameters
    ----------
    red : ModalReduction
        The reduction at the Hopf point (its NES fixes eps, the damping ``eta_h`` and the
        stiffness; ``mu = eta_h / omega(sigma)`` follows ``omega``).
    rho_pred : float
        The frozen prediction ``rho^U_eps`` (eq:defNewrhoml); the root is sought for sigma
        from the Hopf point to three times the distance of ``sigma(rho_pred)``.
    n_scan : int
        Points of the scan that brackets the root before Brent's method.

    Returns
    -------
    float or None
        The self-consistent limit in the usual units, ``Re lambda_1 / (eps omega_Hopf)``
        (eq:rhodef), or ``None`` where no root is bracketed (the law has no root there, or
        the limit lies beyond the eigenvalue curve's reach).
    """
    if rho_pred is None or not (math.isfinite(rho_pred) and rho_pred > 0):
        return None
    s0 = red.sigma_hopf
    try:
        s1 = s0 + 3.0 * (red.sigma(rho_pred) - s0)
    except ParameterError:
        return None
    grid = np.linspace(s0, s1, n_scan + 1)
    prev_s, prev_g = s0, _mismatch(red, s0)
    for s in grid[1:]:
        g = _mismatch(red, float(s))
        if math.isfinite(prev_g) and math.isfinite(g) and prev_g * g <= 0:
            root = refine_root(
                lambda x: _mismatch(red, x), prev_s, float(s), xtol=1e-12, sign_hint=(prev_g, g)
            )
            return float(red.rho(root))
        prev_s, prev_g = float(s), g
    return None

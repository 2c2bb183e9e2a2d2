"""How much the predicted limit moves when the slow-flow coefficients are not frozen.

The reduction of Section 2 evaluates ``a``, ``b``, ``omega`` (hence ``mu`` and ``alpha``) at
the Hopf point and keeps them over the whole range of the bifurcation parameter where the
limit is sought (LaTeX L290, eq:rhodef).  Where the eigenvalue curve is flat
(``d Re lambda_1 / d sigma`` small) the limit lies far from the Hopf point in sigma and the
coefficients have drifted there.  :func:`drifted_limit` solves eq:defNewrhoml with every
coefficient taken at the sigma of the limit itself; its relative distance to the frozen
prediction (:func:`coefficient_drift`) is the premise :func:`with_frozen_coefficients` adds
to the mechanism check (docs/mechanism.md, section 4b).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from numpy.polynomial import Chebyshev

from nes_repro.model.errors import ParameterError
from nes_repro.model.rootfind import refine_root
from nes_repro.theory.reduction import ModalReduction, growth_rate, reduce_system
from nes_repro.theory.scaling_law import rho_eps_U
from nes_repro.theory.zeroth_order import mitigation_limit_zeroth_order

__all__ = [
    "DRIFT_MAX",
    "CoefficientCurves",
    "coefficient_curves",
    "coefficient_drift",
    "drifted_limit",
    "with_frozen_coefficients",
    "with_mu",
]

#: Largest relative move ``|rho_drifted / rho^U_eps - 1|`` for which the frozen coefficients
#: are used: the 5 % tolerance of a design's self-check (``--validate``).  On every structure
#: measured where the other conditions hold the full-order limit lies within 3.5 % (SI
#: structures, the wing) to 4.8 % (a textbook column) of the drifted one (docs/design.md,
#: "The single-mode premise, measured"), so a drift beyond this is an error of the frozen
#: theory of about its own size: Ziegler's pendulum +15.9 % / -8.5 %, the helicopter -9.2 %,
#: the wing at eps = 0.02 -6.3 % (the simulations -6.9 % to +14.1 %).
DRIFT_MAX = 0.05

#: Multiples of ``sigma(rho_pred) - sigma_Hopf`` at which the root is bracketed, outward.
_BRACKET_STEPS = (1.0, 1.25, 1.5, 2.0, 2.5, 3.0)


def _law(red: ModalReduction, order: str) -> float:
    """eq:defNewrhoml (``order="eps"``) or eq:laidNES (``"zeroth"``) with ``red``'s coefficients."""
    if order == "eps":
        return rho_eps_U(red.a, red.b, red.mu, red.alpha, red.eps)
    return mitigation_limit_zeroth_order(red.a, red.b, red.mu)


class _Direct:
    """The reduction's coefficients at any sigma, each computed (two eigen-solves)."""

    def __init__(self, red: ModalReduction) -> None:
        self.red = red

    def at(self, sigma: float) -> tuple[complex, complex, float, float]:
        """``(a, b, omega, Re lambda_1)`` at ``sigma``."""
        loc = reduce_system(self.red.primary, self.red.nes, sigma)
        return loc.a, loc.b, loc.omega, growth_rate(self.red.primary, sigma)

    def sigma(self, rho: float) -> float:
        return self.red.sigma(rho)


@dataclass(frozen=True, eq=False)
class CoefficientCurves:
    """``a, b, omega`` and ``Re lambda_1`` along sigma as Chebyshev interpolants (:func:`coefficient_curves`).

    They do not depend on the NES damping, so one set serves every mu of a design grid.
    Outside ``[lo, hi]`` the values are computed.
    """

    red: ModalReduction
    lo: float
    hi: float
    fits: tuple[Chebyshev, ...]

    def at(self, sigma: float) -> tuple[complex, complex, float, float]:
        if not self.lo <= sigma <= self.hi:
            return _Direct(self.red).at(sigma)
        ar, ai, br, bi, om, gr = (float(f(sigma)) for f in self.fits)
        return complex(ar, ai), complex(br, bi), om, gr

    def sigma(self, rho: float) -> float:
        """``sigma(rho)`` (eq:rhodef inverted) on the interpolated growth rate."""
        target = rho * self.red.eps * self.red.omega
        g = self.fits[5]
        if not (g(self.lo) - target) * (g(self.hi) - target) <= 0:
            return self.red.sigma(rho)
        return float(refine_root(lambda x: float(g(x)) - target, self.lo, self.hi, xtol=1e-14))


def coefficient_curves(
    red: ModalReduction, sigma_end: float, n_nodes: int = 12, rtol: float = 1e-7, n_max: int = 48
) -> CoefficientCurves | None:
    """Interpolants of the coefficients on ``[sigma_Hopf, sigma_end]``, checked between their nodes.

    Chebyshev nodes, doubled until the interpolants match computed values at every midpoint
    between nodes to ``rtol`` of each coefficient's scale; ``None`` if they never do (an
    eigenvalue crossing: the critical mode changes), and the caller computes instead.
    """
    lo, hi = sorted((float(red.sigma_hopf), float(sigma_end)))
    if not hi > lo:
        return None
    direct = _Direct(red)
    n = n_nodes
    while n <= n_max:
        k = np.arange(n)
        x = 0.5 * (lo + hi) + 0.5 * (hi - lo) * np.cos(np.pi * (k + 0.5) / n)
        vals = np.array([_flat(direct.at(float(v))) for v in x])
        fits = tuple(Chebyshev.fit(x, vals[:, j], n - 1, domain=[lo, hi]) for j in range(6))
        xs = np.sort(x)
        mids = 0.5 * (xs[1:] + xs[:-1])
        exact = np.array([_flat(direct.at(float(v))) for v in mids])
        approx = np.array([[f(v) for f in fits] for v in mids])
        scale = np.maximum(np.max(np.abs(vals), axis=0), 1e-300)
        if np.all(np.abs(approx - exact) <= rtol * scale):
            return CoefficientCurves(red, lo, hi, fits)
        n *= 2
    return None


def _flat(c: tuple[complex, complex, float, float]) -> list[float]:
    a, b, om, gr = c
    return [a.real, a.imag, b.real, b.imag, om, gr]


def _mismatch(
    red: ModalReduction, sigma: float, order: str = "eps", model: _Direct | CoefficientCurves | None = None
) -> float:
    """``Re lambda_1(sigma) / (eps omega(sigma)) - rho^U(coefficients at sigma)``.

    The NES of ``red`` sets ``mu = eta_h / omega(sigma)`` and ``alpha = k_h / omega(sigma)^2``.
    """
    a, b, om, gr = (model or _Direct(red)).at(sigma)
    nes = red.nes
    loc = replace(red, a=a, b=b, omega=om, mu=nes.damping / om, alpha=nes.stiffness / om**2)
    try:
        law = _law(loc, order)
    except (ParameterError, ArithmeticError):  # NumericalError is an ArithmeticError
        return math.nan
    if law is None or not math.isfinite(law):
        return math.nan
    return gr / (red.eps * om) - law


def drifted_limit(
    red: ModalReduction,
    rho_pred: float,
    xtol_rel: float = 1e-10,
    order: str = "eps",
    curves: CoefficientCurves | None = None,
) -> float | None:
    """eq:defNewrhoml with ``a, b, omega, mu, alpha`` evaluated at the limit's own sigma.

    Parameters
    ----------
    red : ModalReduction
        The reduction at the Hopf point (its NES fixes eps, the damping ``eta_h`` and the
        stiffness; ``mu = eta_h / omega(sigma)`` follows ``omega``).
    rho_pred : float
        The frozen prediction ``rho^U_eps`` (eq:defNewrhoml) of ``red`` (``rho^U_0``,
        eq:laidNES, for ``order="zeroth"``, which solves that law instead).  At the Hopf point
        the mismatch is ``-rho_pred`` (no growth); the root is bracketed outward from
        ``sigma(rho_pred)`` up to three times its distance from the Hopf point, then refined
        by Brent's method.
    xtol_rel : float
        Tolerance on the root in sigma, relative to ``|sigma(rho_pred) - sigma_Hopf|``.
    curves : CoefficientCurves, optional
        Interpolated coefficients (:func:`coefficient_curves`) instead of computed ones.

    Returns
    -------
    float or None
        The self-consistent limit in the usual units, ``Re lambda_1 / (eps omega_Hopf)``
        (eq:rhodef), or ``None`` where no root is bracketed (the law has no root there, or
        the limit lies beyond the eigenvalue curve's reach).
    """
    if rho_pred is None or not (math.isfinite(rho_pred) and rho_pred > 0):
        return None
    model = curves if curves is not None else _Direct(red)
    s0 = red.sigma_hopf
    try:
        d = model.sigma(rho_pred) - s0
    except ParameterError:
        return None
    prev_s, prev_g = s0, -float(rho_pred)
    for k in _BRACKET_STEPS:
        s = s0 + k * d
        g = _mismatch(red, s, order, model)
        if not math.isfinite(g):
            continue
        if g >= 0:
            root = refine_root(
                lambda x: _mismatch(red, x, order, model),
                prev_s,
                s,
                xtol=xtol_rel * abs(d),
                sign_hint=(prev_g, g),
            )
            return float(model.at(root)[3] / (red.eps * red.omega))
        prev_s, prev_g = s, g
    return None


def coefficient_drift(
    red: ModalReduction, xtol_rel: float = 1e-10, curves: CoefficientCurves | None = None
) -> tuple[float, str]:
    """``rho_drifted / rho_frozen - 1`` (:func:`drifted_limit`) and the law it is measured on.

    The law is eq:defNewrhoml where it has a positive root with ``red``'s coefficients,
    else eq:laidNES (``"zeroth"``); the drift is ``nan`` where neither has one, or the
    drifted law has no root.
    """
    for order in ("eps", "zeroth"):
        try:
            frozen = _law(red, order)
        except (ParameterError, ArithmeticError):
            continue
        if frozen is not None and math.isfinite(frozen) and frozen > 0:
            drifted = drifted_limit(red, frozen, xtol_rel, order, curves)
            return (math.nan if drifted is None else drifted / frozen - 1.0), order
    return math.nan, "none"


def with_mu(red: ModalReduction, mu: float) -> ModalReduction:
    """``red`` with the NES damping ``eta_h = mu omega`` (the coefficients do not depend on it)."""
    return replace(red, nes=replace(red.nes, damping=mu * red.omega), mu=float(mu))


def with_frozen_coefficients(
    chk: Any, red: ModalReduction, xtol_rel: float = 1e-10, curves: CoefficientCurves | None = None
) -> Any:
    """A :class:`~nes_repro.theory.mechanism.MechanismCheck` with the condition ``"frozen_coefficients"``.

    ``red``'s limit with the coefficients taken at its own sigma (:func:`coefficient_drift`)
    must lie within :data:`DRIFT_MAX` of the frozen one; where it does not, or has no root,
    the check fails with the reason.  The drift is reported as ``extra["coefficient_drift"]``.
    """
    drift, order = coefficient_drift(red, xtol_rel, curves)
    ok = math.isfinite(drift) and abs(drift) <= DRIFT_MAX
    reason = None
    if not ok:
        law = "eq:laidNES" if order == "zeroth" else "eq:defNewrhoml"
        found = (
            f"moves the limit by {drift:+.1%}"
            if math.isfinite(drift)
            else "has no root within three times the distance to the Hopf point"
        )
        reason = (
            "paper mechanism does not apply: the coefficients a, b, omega drift along the "
            f"parameter: {law} with them taken at the limit's own {red.primary.parameter_name} "
            f"{found} (more than {DRIFT_MAX:.0%})"
        )
    return chk.with_condition("frozen_coefficients", ok, reason, coefficient_drift=drift)

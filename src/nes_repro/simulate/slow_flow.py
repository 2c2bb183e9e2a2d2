"""Parameter bundles of the slow flow (complex and radial, eq:slowcomplex2 / eq:slowRealSlow2)
and of the normal form eq:slowRealSlow3, packed for the compiled kernel of
:mod:`nes_repro.simulate.rhs`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np

from nes_repro.model.errors import ParameterError, check_finite
from nes_repro.simulate.rhs import (
    NORMAL_FORM,
    SLOW_COMPLEX,
    SLOW_RADIAL,
    evaluate_rhs,
    packed_params,
    time_scale,
)
from nes_repro.theory.reduction import ModalReduction

__all__ = [
    "SlowFlowSystem",
    "NormalFormSystem",
    "slow_flow_polar_rhs",
    "fast_jacobian_radius",
    "rk4_step_limit",
]


# --------------------------------------------------------------------------------------
# Slow flow
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class SlowFlowSystem:
    """Complex averaged slow flow (eq:slowcomplex2 / eq:slowReal / eq:slowRealSlow2).

    Parameters
    ----------
    a, b : complex
        Slow-flow coefficients (``ModalReduction.a``, ``.b``).
    mu, alpha : float
        NES damping and stiffness, eq:parammualp.
    eps : float
        Small parameter.
    rho : float
        Generalised bifurcation parameter, eq:rhodef.
    variant : {"complex", "radial"}
        ``"complex"``: the full complex slow flow (eq:slowReal, with the eps-term of
        ``g~2``).  ``"radial"``: eq:slowRealSlow2 (the eps-term of ``g~2`` dropped), in
        the regular Cartesian form with the phase of ``phi1`` frozen at ``phase1``.
    phase1 : float
        Frozen phase ``theta1`` of ``phi1`` (radial variant only); ``phi1`` stays on the
        line ``r e^{j theta1}`` with signed ``r``.

    Notes
    -----
    Native (integration) time is the fast time ``T``; ``time="slow"`` evaluates the
    field with respect to ``tau = eps T``.
    """

    a: complex
    b: complex
    mu: float
    alpha: float
    eps: float
    rho: float
    variant: Literal["complex", "radial"] = "complex"
    phase1: float = 0.0

    n_state = 4

    def __post_init__(self) -> None:
        for name in ("mu", "alpha", "eps", "rho", "phase1"):
            object.__setattr__(self, name, check_finite(name, getattr(self, name)))
        for name in ("a", "b"):
            v = complex(getattr(self, name))
            if not (math.isfinite(v.real) and math.isfinite(v.imag)):
                raise ParameterError(f"{name} must be finite, got {v!r}")
            object.__setattr__(self, name, v)
        if self.eps <= 0:
            raise ParameterError(f"eps must be > 0, got {self.eps!r}")
        if self.mu < 0:
            raise ParameterError(f"mu must be >= 0, got {self.mu!r}")
        if self.alpha <= 0:
            raise ParameterError(f"alpha must be > 0, got {self.alpha!r}")
        if self.variant not in ("complex", "radial"):
            raise ParameterError(f"variant must be 'complex' or 'radial', got {self.variant!r}")

    @classmethod
    def from_reduction(
        cls, red: ModalReduction, rho: float, variant: str = "complex", phase1: float = 0.0
    ) -> SlowFlowSystem:
        """Slow flow of a :class:`~nes_repro.theory.reduction.ModalReduction` at ``rho``."""
        return cls(red.a, red.b, red.mu, red.alpha, red.eps, rho, variant, phase1)

    @property
    def kind(self) -> int:
        """Kernel kind code."""
        return SLOW_COMPLEX if self.variant == "complex" else SLOW_RADIAL

    @property
    def time_unit(self) -> str:
        """Name of the native time: fast time ``T = omega t``."""
        return "T"

    @property
    def slow_time_factor(self) -> float:
        """``tau = slow_time_factor * T``."""
        return self.eps

    def param_vector(self, time: str = "fast") -> np.ndarray:
        """Packed parameters ``[eps, rho, aR, aI, bR, bI, mu, alpha, scale, cos th1, sin th1]``."""
        sc = time_scale(time, self.eps)
        return np.array(
            [
                self.eps,
                self.rho,
                self.a.real,
                self.a.imag,
                self.b.real,
                self.b.imag,
                self.mu,
                self.alpha,
                sc,
                math.cos(self.phase1),
                math.sin(self.phase1),
            ]
        )

    def projections(self) -> np.ndarray:
        """Rows giving ``r = |phi1|`` and ``s = |phi2|``."""
        return np.eye(4)

    def rhs(self, t: float, y: np.ndarray, time: str = "fast") -> np.ndarray:
        """``dy/dT`` (or ``dy/dtau`` with ``time="slow"``) for scipy; ``t`` is unused."""
        return evaluate_rhs(self.kind, packed_params(self, time), y)

    def initial_state(self, r0: float, s0: float = 0.0, delta0: float = 0.0) -> np.ndarray:
        """State with ``phi1 = r0 e^{j phase1}``, ``phi2 = s0 e^{j (phase1 + delta0)}``."""
        th = self.phase1
        return np.array(
            [
                r0 * math.cos(th),
                r0 * math.sin(th),
                s0 * math.cos(th + delta0),
                s0 * math.sin(th + delta0),
            ]
        )

    @staticmethod
    def amplitudes(y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(r, s) = (|phi1|, |phi2|)`` of states ``y[..., 4]``."""
        y = np.asarray(y)
        return np.hypot(y[..., 0], y[..., 1]), np.hypot(y[..., 2], y[..., 3])


def slow_flow_polar_rhs(t: float, y: np.ndarray, sys: SlowFlowSystem, time: str = "fast") -> np.ndarray:
    """Polar form eq:slowReal of the slow flow, ``y = (r, s, Delta)``.

    ``r' = eps f``, ``s' = g1 = -(mu s + r cos D)/2``,
    ``D' = (3/8) alpha s^2 - 1/2 + r sin D/(2 s) + eps [a_I + (b_I cos D + b_R sin D) s/r]``
    with ``f = (rho - a_R) r - (b_R cos D - b_I sin D) s``.  With
    ``sys.variant == "radial"`` the eps-bracket is dropped (eq:slowRealSlow2).
    Singular at ``r = 0`` and ``s = 0``: used only to test the Cartesian forms.
    """
    r, s, d = y
    a, b = sys.a, sys.b
    cd, sd = math.cos(d), math.sin(d)
    f = (sys.rho - a.real) * r - (b.real * cd - b.imag * sd) * s
    g1 = -0.5 * (sys.mu * s + r * cd)
    g2 = 0.375 * sys.alpha * s * s - 0.5 + r * sd / (2.0 * s)
    if sys.variant == "complex":
        g2 += sys.eps * (a.imag + (b.imag * cd + b.real * sd) * s / r)
    sc = time_scale(time, sys.eps)
    return sc * np.array([sys.eps * f, g1, g2])


# --------------------------------------------------------------------------------------
# Normal form
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class NormalFormSystem:
    """Normal form of the dynamic saddle-node bifurcation, eq:slowRealSlow3.

    ``eps_hat dq/dtau = q^2 + v``, ``dv/dtau = 1``.  The native time is the fast time
    ``sigma = tau / eps_hat``: ``dq/dsigma = q^2 + v``, ``dv/dsigma = eps_hat`` (the
    attracting branch ``q = -sqrt(-v)`` relaxes on an O(1) scale in sigma, so a step of
    order 0.05 in sigma resolves it for every eps_hat).

    Parameters
    ----------
    eps_hat : float
        ``eps f^LF a2 / a1^2`` (eq:vepsh).
    """

    eps_hat: float

    n_state = 2

    def __post_init__(self) -> None:
        v = check_finite("eps_hat", self.eps_hat)
        if v <= 0:
            raise ParameterError(f"eps_hat must be > 0, got {self.eps_hat!r}")
        object.__setattr__(self, "eps_hat", v)

    @property
    def kind(self) -> int:
        return NORMAL_FORM

    @property
    def time_unit(self) -> str:
        return "sigma"

    @property
    def slow_time_factor(self) -> float:
        """``tau = slow_time_factor * sigma``."""
        return self.eps_hat

    def param_vector(self, time: str = "fast") -> np.ndarray:
        """``[eps_hat, scale]``."""
        return np.array([self.eps_hat, time_scale(time, self.eps_hat)])

    def projections(self) -> np.ndarray:
        """Rows giving ``r = |q|`` and ``s = |v|``."""
        P = np.zeros((4, 2))
        P[0, 0] = 1.0
        P[2, 1] = 1.0
        return P

    def rhs(self, t: float, y: np.ndarray, time: str = "fast") -> np.ndarray:
        return evaluate_rhs(NORMAL_FORM, packed_params(self, time), y)

    def initial_state(self, q0: float = -1.0, v0: float = -0.5) -> np.ndarray:
        """``(q0, v0)``; the defaults are those of Fig. 2 (section 4.2)."""
        return np.array([float(q0), float(v0)])

    @staticmethod
    def amplitudes(y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        y = np.asarray(y)
        return np.abs(y[..., 0]), np.abs(y[..., 1])


# --------------------------------------------------------------------------------------
# Admissible RK4 step of the slow flow
# --------------------------------------------------------------------------------------

#: Radius of the largest left half-disc inside the RK4 stability region
#: ``|1 + z + z^2/2 + z^3/6 + z^4/24| <= 1`` (computed: 2.6156 at arg z = 0.68 pi;
#: 2.785 on the negative real axis, 2 sqrt 2 on the imaginary axis).
RK4_HALF_DISC = 2.6156


def fast_jacobian_radius(s, mu: float, alpha: float):
    """Spectral radius of the fast (``phi2``) block of the slow-flow Jacobian, fast time ``T``.

    Linearising ``dphi2/dT = -phi1/2 - (mu + j) phi2/2 + j c |phi2|^2 phi2``
    (``c = 3 alpha/8``) at ``|phi2| = s`` gives
    ``d(dphi2) = A dphi2 + B conj(dphi2)`` with ``A = -mu/2 + j (2 c s^2 - 1/2)`` and
    ``|B| = c s^2``, hence the eigenvalues
    ``lambda = -mu/2 +- sqrt(c^2 s^4 - (2 c s^2 - 1/2)^2)``.  The ``phi1`` block is
    ``O(eps)``, so these are the eigenvalues of the whole slow flow up to ``O(eps)``.
    """
    s = np.asarray(s, dtype=float)
    c = 0.375 * alpha
    disc = (c * s * s) ** 2 - (2.0 * c * s * s - 0.5) ** 2
    root = np.sqrt(np.abs(disc))
    # real pair: |lambda| = mu/2 + root; complex pair: |lambda|^2 = mu^2/4 + root^2
    return np.where(disc >= 0, 0.5 * mu + root, np.sqrt(0.25 * mu * mu + root * root))


def rk4_step_limit(mu: float, alpha: float, r_max: float, n_grid: int = 2001) -> float:
    """Largest RK4 step (fast time ``T``) stable for the slow flow up to ``|phi1| = r_max``.

    The fast variable relaxes towards the critical manifold ``r = H(s)`` (eq:RealCMa) at a
    rate set by the NES (``mu/2``) and rotates at the detuning ``2 c s^2 - 1/2``; neither
    depends on eps, so the step is bounded in ``T`` whatever eps (the horizon in ``T`` is
    ``1/eps`` times the slow-time one).  ``s`` is bounded by the largest root of
    ``H(s) = r_max`` (the run stops at the amplitude bound); the step limit is
    ``RK4_HALF_DISC / max |lambda|`` over ``[0, s_max]`` (:func:`fast_jacobian_radius`).
    """
    if not (np.isfinite(r_max) and r_max > 0):
        raise ParameterError(f"r_max must be finite and > 0, got {r_max!r}")
    # H(s) >= 3 alpha s^3/4 - s for large s: s_max below the root of that cubic bound
    s_hi = 1.0 + (4.0 * (r_max + 1.0) / (3.0 * alpha)) ** (1.0 / 3.0)
    s = np.linspace(0.0, s_hi, n_grid)
    H = s * np.sqrt(mu**2 + (1.0 - 0.75 * alpha * s**2) ** 2)
    s_max = float(s[np.flatnonzero(H <= r_max)[-1]]) + s_hi / (n_grid - 1)
    grid = np.linspace(0.0, s_max, n_grid)
    return float(RK4_HALF_DISC / np.max(fast_jacobian_radius(grid, mu, alpha)))

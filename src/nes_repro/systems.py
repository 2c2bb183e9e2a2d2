"""Right-hand sides of every system the engine integrates.

Four families, each as a frozen parameter bundle that knows how to pack itself into the
flat parameter vector of the compiled kernel (:mod:`nes_repro.integrate`) and how to
evaluate its vector field from Python (for scipy reference solutions):

* :class:`SlowFlowSystem` -- the complex averaged slow flow eq:slowcomplex2 in the sign
  convention of eq:slowReal (``variant="complex"``), and the approximated slow flow
  eq:slowRealSlow2 in Cartesian form (``variant="radial"``).
* :class:`NormalFormSystem` -- the normal form of the dynamic saddle-node bifurcation,
  eq:slowRealSlow3.
* :class:`FullOrderSystem` -- the rescaled primary structure + NES, eq:systprotec4 /
  eq:airfiolnodim2a (generic N-DOF), optionally with the primary's cubic stiffnesses
  (eq:airfiolnodim with ``xi~ = eps xi``) and optionally without the NES (the no-NES
  reference of Fig. 4).

Conventions
-----------
Slow flow, fast time ``T = omega t`` (state ``phi1, phi2`` complex, stored as
``(Re phi1, Im phi1, Re phi2, Im phi2)``)::

    dphi1/dT = -eps ((a - rho) phi1 + b phi2)
    dphi2/dT = -phi1/2 - (mu + j) phi2/2 + j (3/8) alpha |phi2|^2 phi2

(the sign of the cubic term is the one consistent with the printed real form
eq:slowReal; the printed eq:slowcomplex2 has the opposite sign).  In polar coordinates
``phi1 = r e^{j theta1}``, ``phi2 = s e^{j theta2}``, ``Delta = theta2 - theta1`` this is
eq:slowReal (see :func:`slow_flow_polar_rhs`), whose phase equation contains the term
``eps (a_I + (b_I cos Delta + b_R sin Delta) s / r)`` -- the printed ``1/r`` instead of
``s/r`` is a typo.  That eps-bracket is exactly ``-d theta1/dT``, so eq:slowRealSlow2
(which drops it) freezes the phase of ``phi1``: ``phi1 = r u`` with a constant unit
complex number ``u`` and a *signed* real ``r``::

    dphi1/dT = eps u Re(((rho - a) phi1 - b phi2) conj(u))

which equals ``eps phi1 Re(((rho - a) phi1 - b phi2) conj(phi1)) / |phi1|^2`` wherever
``phi1 != 0`` but, unlike that expression and the polar form, is regular at ``r = 0``
and ``s = 0``.  Harmfulness must therefore be judged on ``|r|`` (``r`` may change sign).

Slow time is ``tau = eps T``; every system can be evaluated in either time unit through
the ``time`` argument (the kernel always integrates in the fast unit and converts).

Full-order system, wing time ``t`` (state ``(x_1..x_N, x'_1..x'_N, h, h')``)::

    x'' + C x' + K x + eps B h'' + eps^2 M~^-1 (xi o x^3) = 0
    h'' = -eta (h' - A x') - k (h - A x)^3

with ``C, K = M~^-1 C~(sigma), M~^-1 K~(sigma)``, ``B = m_h M~^-1 B~``.  The power of
eps of the cubic term: with ``xi~ = eps xi`` and ``x~ = sqrt(eps) x``,
``xi~ x~^3 = eps^(5/2) xi x^3``; eq:systprotec0a is divided by ``sqrt(eps)`` in the
rescaling (its linear terms are of order ``sqrt(eps)``), leaving ``eps^2 xi x^3``.  This
is why section 2.1 neglects the primary nonlinearity (it is of order eps^2, beyond the
first order kept), and why it only matters at the large amplitudes of the no-mitigation
LCO (``|x| = O(eps^-1/2)``).  Without the NES the ``eps B h''`` term is dropped and ``h``
is frozen.

Envelope projections
--------------------
Each system also provides four row vectors ``P`` (shape ``(4, n_state)``) so that the
kernel can compute the two slow-flow amplitudes of any state as
``r = |P0.y + j P1.y|`` and ``s = |P2.y + j P3.y|``.  For the slow flow these are
``|phi1|`` and ``|phi2|``; for the normal form ``|q|`` and ``|v|``; for the full-order
system (the mapping of section 2.2 / 3.1)::

    v = x + eps B h,  y = (v, v'),  q1 = l1 . y,  r = 2 |kappa| |q1|
    w = h - A x,      s = sqrt(w^2 + (w'/omega)^2)

(``phi1 = -2 kappa q1 e^{-jT}`` and ``psi = dw/dT + j w = phi2 e^{jT}``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal, Union

import numpy as np
from numba import njit

from .model import _finite  # noqa: F401  (shared validation)
from .model import (
    NES,
    ParameterError,
    PrimaryStructure,
    coupling_vector,
    mass_normalised_matrices,
)
from .reduction import ModalReduction, reduce_system

__all__ = [
    "SLOW_COMPLEX",
    "SLOW_RADIAL",
    "NORMAL_FORM",
    "FULL_ORDER",
    "SlowFlowSystem",
    "NormalFormSystem",
    "FullOrderSystem",
    "System",
    "rhs_kernel",
    "slow_flow_polar_rhs",
    "full_order_system",
    "cubic_eps_power",
]

#: Kind codes understood by the compiled kernel.
SLOW_COMPLEX = 0
SLOW_RADIAL = 1
NORMAL_FORM = 2
FULL_ORDER = 3

#: Power of eps carried by the primary's cubic terms in the rescaled equations.
cubic_eps_power = 2



def _time_scale(time: str, eps: float) -> float:
    if time == "fast":
        return 1.0
    if time == "slow":
        return 1.0 / eps
    raise ParameterError(f"time must be 'fast' or 'slow', got {time!r}")


# --------------------------------------------------------------------------------------
# Compiled right-hand side (shared by the kernel and by the Python wrappers)
# --------------------------------------------------------------------------------------


@njit(cache=True, inline="always", fastmath={"contract"})
def rhs_kernel(kind: int, y: np.ndarray, p: np.ndarray, out: np.ndarray) -> None:  # pragma: no cover - compiled
    """Evaluate the vector field of system ``kind`` at ``y`` into ``out``.

    Parameters
    ----------
    kind : int
        :data:`SLOW_COMPLEX`, :data:`SLOW_RADIAL`, :data:`NORMAL_FORM` or
        :data:`FULL_ORDER`.
    y : (n_state,) float array
    p : float array
        Packed parameters (see ``param_vector`` of each system class).
    out : (n_state,) float array
        Receives ``dy/dt``; the systems are autonomous.
    """
    if kind == 0 or kind == 1:
        eps = p[0]
        rho = p[1]
        aR = p[2]
        aI = p[3]
        bR = p[4]
        bI = p[5]
        mu = p[6]
        al = p[7]
        sc = p[8]
        x1 = y[0]
        y1 = y[1]
        x2 = y[2]
        y2 = y[3]
        # F = (rho - a) phi1 - b phi2
        Fr = (rho - aR) * x1 + aI * y1 - bR * x2 + bI * y2
        Fi = (rho - aR) * y1 - aI * x1 - bR * y2 - bI * x2
        if kind == 0:
            out[0] = sc * eps * Fr
            out[1] = sc * eps * Fi
        else:
            c1 = p[9]
            s1 = p[10]
            rad = Fr * c1 + Fi * s1  # Re(F conj(u))
            out[0] = sc * eps * rad * c1
            out[1] = sc * eps * rad * s1
        c = 0.375 * al * (x2 * x2 + y2 * y2)
        out[2] = sc * (-0.5 * x1 - 0.5 * (mu * x2 - y2) - c * y2)
        out[3] = sc * (-0.5 * y1 - 0.5 * (mu * y2 + x2) + c * x2)
    elif kind == 2:
        eh = p[0]
        sc = p[1]
        q = y[0]
        out[0] = sc * (q * q + y[1])
        out[1] = sc * eh
    else:
        n = (y.shape[0] - 2) // 2
        eps = p[1]
        eta = p[2]
        k = p[3]
        nes_on = p[4]
        sc = p[5]
        cubic_on = p[6]
        oC = 7
        oK = oC + n * n
        oB = oK + n * n
        oA = oB + n
        oG = oA + n
        w = y[2 * n]
        wd = y[2 * n + 1]
        for j in range(n):
            w -= p[oA + j] * y[j]
            wd -= p[oA + j] * y[n + j]
        if nes_on != 0.0:
            hdd = -eta * wd - k * w * w * w
            out[2 * n] = sc * y[2 * n + 1]
            out[2 * n + 1] = sc * hdd
        else:
            hdd = 0.0
            out[2 * n] = 0.0
            out[2 * n + 1] = 0.0
        for i in range(n):
            acc = -eps * p[oB + i] * hdd
            for j in range(n):
                acc -= p[oC + i * n + j] * y[n + j] + p[oK + i * n + j] * y[j]
            if cubic_on != 0.0:
                for j in range(n):
                    xj = y[j]
                    acc -= p[oG + i * n + j] * xj * xj * xj
            out[i] = sc * y[n + i]
            out[n + i] = sc * acc


def _py_rhs(kind: int, p: np.ndarray, y: np.ndarray) -> np.ndarray:
    y = np.ascontiguousarray(y, dtype=float)
    out = np.empty_like(y)
    rhs_kernel(kind, y, p, out)
    return out


def _params(system, time: str) -> np.ndarray:
    """``system.param_vector(time)``, packed once per instance and time unit."""
    cache = system.__dict__.setdefault("_param_cache", {})
    if time not in cache:
        cache[time] = system.param_vector(time)
    return cache[time]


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
            object.__setattr__(self, name, _finite(name, getattr(self, name)))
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
            raise ParameterError(
                f"variant must be 'complex' or 'radial', got {self.variant!r}"
            )

    @classmethod
    def from_reduction(
        cls, red: ModalReduction, rho: float, variant: str = "complex", phase1: float = 0.0
    ) -> "SlowFlowSystem":
        """Slow flow of a :class:`~nes_repro.reduction.ModalReduction` at ``rho``."""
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
        sc = _time_scale(time, self.eps)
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
        return _py_rhs(self.kind, _params(self, time), y)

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


def slow_flow_polar_rhs(
    t: float, y: np.ndarray, sys: SlowFlowSystem, time: str = "fast"
) -> np.ndarray:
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
    sc = _time_scale(time, sys.eps)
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
        v = _finite("eps_hat", self.eps_hat)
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
        return np.array([self.eps_hat, _time_scale(time, self.eps_hat)])

    def projections(self) -> np.ndarray:
        """Rows giving ``r = |q|`` and ``s = |v|``."""
        P = np.zeros((4, 2))
        P[0, 0] = 1.0
        P[2, 1] = 1.0
        return P

    def rhs(self, t: float, y: np.ndarray, time: str = "fast") -> np.ndarray:
        return _py_rhs(NORMAL_FORM, _params(self, time), y)

    def initial_state(self, q0: float = -1.0, v0: float = -0.5) -> np.ndarray:
        """``(q0, v0)``; the defaults are those of the figure of section 5.2."""
        return np.array([float(q0), float(v0)])

    @staticmethod
    def amplitudes(y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        y = np.asarray(y)
        return np.abs(y[..., 0]), np.abs(y[..., 1])


# --------------------------------------------------------------------------------------
# Full-order system
# --------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class FullOrderSystem:
    """Rescaled primary structure + NES, eq:systprotec4 / eq:airfiolnodim2a.

    Use :func:`full_order_system` (or :meth:`from_model`) to build one from the model
    layer.  Native time: the time ``t`` of the primary structure.

    Attributes
    ----------
    C, K : (N, N) arrays
        ``M~^-1 C~(sigma)``, ``M~^-1 K~(sigma)``.
    B, A : (N,) arrays
        ``m_h M~^-1 B~`` and the row influence vector.
    eta, k, eps : float
        NES damping ``eta_h``, cubic stiffness ``k_h`` and the small parameter.
    G : (N, N) array
        Effective cubic matrix ``eps^2 M~^-1 diag(xi)``: the term ``G (x o x o x)``
        (zeros for a linear primary).
    with_nes : bool
        False: the NES term ``eps B h''`` is dropped and ``h`` is frozen (no-NES
        reference).
    omega : float
        Hopf pulsation (fast time ``T = omega t``).
    kappa : complex
        ``ModalReduction.kappa`` (``phi1 = -2 kappa q1 e^{-jT}``).
    l1 : (2N,) complex array
        Left eigenvector of the critical mode at the Hopf point.
    sigma : float
        Value of the physical bifurcation parameter.
    r1 : (2N,) complex array, optional
        Right eigenvector of the critical mode (used by :meth:`initial_state`).
    """

    C: np.ndarray
    K: np.ndarray
    B: np.ndarray
    A: np.ndarray
    eta: float
    k: float
    eps: float
    G: np.ndarray
    with_nes: bool
    omega: float
    kappa: complex
    l1: np.ndarray
    sigma: float = math.nan
    r1: np.ndarray | None = None

    def __post_init__(self) -> None:
        n = np.asarray(self.C).shape[0]
        for name, shape in (("C", (n, n)), ("K", (n, n)), ("G", (n, n)), ("B", (n,)), ("A", (n,))):
            arr = np.asarray(getattr(self, name), dtype=float)
            if arr.shape != shape:
                raise ParameterError(f"{name} has shape {arr.shape}, expected {shape}")
            if not np.all(np.isfinite(arr)):
                raise ParameterError(f"{name} has non-finite entries")
            object.__setattr__(self, name, arr)
        l1 = np.asarray(self.l1, dtype=complex)
        if l1.shape != (2 * n,):
            raise ParameterError(f"l1 has shape {l1.shape}, expected {(2 * n,)}")
        object.__setattr__(self, "l1", l1)
        if self.r1 is not None:
            r1 = np.asarray(self.r1, dtype=complex)
            if r1.shape != (2 * n,):
                raise ParameterError(f"r1 has shape {r1.shape}, expected {(2 * n,)}")
            object.__setattr__(self, "r1", r1)
        for name in ("eta", "k", "eps", "omega"):
            object.__setattr__(self, name, _finite(name, getattr(self, name)))
        if self.eps <= 0 or self.omega <= 0:
            raise ParameterError("eps and omega must be > 0")

    n_dof = property(lambda self: self.C.shape[0])

    @property
    def n_state(self) -> int:
        return 2 * self.n_dof + 2

    @property
    def kind(self) -> int:
        return FULL_ORDER

    @property
    def time_unit(self) -> str:
        return "t"

    @property
    def slow_time_factor(self) -> float:
        """``tau = eps omega t``."""
        return self.eps * self.omega

    @property
    def nonlinear(self) -> bool:
        """True if the primary carries cubic stiffnesses."""
        return bool(np.any(self.G != 0))

    @classmethod
    def from_model(
        cls,
        primary: PrimaryStructure,
        nes: NES,
        sigma: float,
        reduction: ModalReduction | None = None,
        with_nes: bool = True,
        nonlinear: bool | None = None,
    ) -> "FullOrderSystem":
        """Build the rescaled system at ``sigma`` from the model layer.

        Parameters
        ----------
        primary, nes : model objects
        sigma : float
            Physical bifurcation parameter (``Theta`` for the wing).
        reduction : ModalReduction, optional
            Reused for the envelope projections (computed if omitted).
        with_nes : bool
            False for the no-NES reference run.
        nonlinear : bool, optional
            Include the primary's cubic stiffnesses ``eps^2 M~^-1 (xi o x^3)``.
            Default: whenever ``primary.cubic`` is set.
        """
        sigma = _finite(primary.parameter_name, sigma)
        red = reduction if reduction is not None else reduce_system(primary, nes)
        C, K = mass_normalised_matrices(primary, sigma)
        B = coupling_vector(primary, nes)
        n = primary.n_dof
        if nonlinear is None:
            nonlinear = primary.cubic is not None
        if nonlinear:
            if primary.cubic is None:
                raise ParameterError("nonlinear=True but the primary has no cubic stiffness")
            G = nes.eps**cubic_eps_power * np.linalg.solve(primary.mass, np.diag(primary.cubic))
        else:
            G = np.zeros((n, n))
        return cls(
            C=C,
            K=K,
            B=B,
            A=nes.A.copy(),
            eta=nes.damping,
            k=nes.stiffness,
            eps=nes.eps,
            G=G,
            with_nes=bool(with_nes),
            omega=red.omega,
            kappa=red.kappa,
            l1=red.l1,
            sigma=sigma,
            r1=red.r1,
        )

    def param_vector(self, time: str = "fast") -> np.ndarray:
        """``[N, eps, eta, k, nes_on, scale, cubic_on, C, K, B, A, G]`` (row-major).

        ``time="fast"`` is the native time ``t``; ``time="slow"`` is ``tau = eps omega t``.
        """
        sc = 1.0 if time == "fast" else _time_scale(time, self.slow_time_factor)
        head = [
            float(self.n_dof),
            self.eps,
            self.eta,
            self.k,
            1.0 if self.with_nes else 0.0,
            sc,
            1.0 if self.nonlinear else 0.0,
        ]
        return np.concatenate(
            [np.array(head), self.C.ravel(), self.K.ravel(), self.B, self.A, self.G.ravel()]
        )

    def projections(self) -> np.ndarray:
        """Rows ``P`` with ``r = |P0.y + j P1.y|``, ``s = |P2.y + j P3.y|``.

        ``r = 2 |kappa| |l1 . (x + eps B h, x' + eps B h')|`` and
        ``s = |w + j w'/omega|`` with ``w = h - A x`` (module docstring).
        """
        n = self.n_dof
        # q1 = l1^U.(x + eps B h) + l1^D.(x' + eps B h')
        lq = np.zeros(self.n_state, dtype=complex)
        lU, lD = self.l1[:n], self.l1[n:]
        lq[:n] = lU
        lq[n : 2 * n] = lD
        lq[2 * n] = self.eps * (lU @ self.B)
        lq[2 * n + 1] = self.eps * (lD @ self.B)
        lq *= 2.0 * abs(self.kappa)
        P = np.zeros((4, self.n_state))
        P[0] = lq.real
        P[1] = lq.imag
        P[2, :n] = -self.A
        P[2, 2 * n] = 1.0
        P[3, n : 2 * n] = -self.A / self.omega
        P[3, 2 * n + 1] = 1.0 / self.omega
        return P

    def rhs(self, t: float, y: np.ndarray, time: str = "fast") -> np.ndarray:
        return _py_rhs(FULL_ORDER, _params(self, time), y)

    def amplitudes(self, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Slow-flow amplitudes ``(r, s)`` of states ``y[..., n_state]``."""
        P = self.projections()
        y = np.asarray(y, dtype=float)
        z = y @ P.T
        return np.hypot(z[..., 0], z[..., 1]), np.hypot(z[..., 2], z[..., 3])

    def slow_flow_phases(self, y: np.ndarray, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Complex slow-flow variables ``(phi1, phi2)`` of full-order states at times ``t``.

        ``phi1 = -2 kappa q1 e^{-jT}``, ``phi2 = (w'/omega + j w) e^{-jT}``, ``T = omega t``.
        """
        n = self.n_dof
        y = np.asarray(y, dtype=float)
        T = self.omega * np.asarray(t, dtype=float)
        v = y[..., :n] + self.eps * y[..., [2 * n]] * self.B
        vd = y[..., n : 2 * n] + self.eps * y[..., [2 * n + 1]] * self.B
        q1 = v @ self.l1[:n] + vd @ self.l1[n:]
        w = y[..., 2 * n] - y[..., :n] @ self.A
        wd = y[..., 2 * n + 1] - y[..., n : 2 * n] @ self.A
        rot = np.exp(-1j * T)
        return -2.0 * self.kappa * q1 * rot, (wd / self.omega + 1j * w) * rot

    def initial_state(self, r0: float, s0: float = 0.0, phase: float = 0.0) -> np.ndarray:
        """Small perturbation of the trivial solution along the critical mode.

        ``y = 2 Re(r1 q1)`` with ``|phi1(0)| = 2 |kappa| |q1| = r0`` (phase of ``q1`` set
        by ``phase``), the NES moving with the primary (``w = w' = 0``) plus, if
        ``s0 > 0``, a relative NES displacement ``w(0) = s0``.  The eps-correction
        between ``x`` and ``v`` is neglected (it is O(eps r0)).
        """
        r1 = self.r1
        if r1 is None:
            raise ParameterError("initial_state needs the right eigenvector r1")
        n = self.n_dof
        q1 = r0 / (2.0 * abs(self.kappa)) * np.exp(1j * phase)
        yv = 2.0 * np.real(np.asarray(r1) * q1)
        y = np.zeros(self.n_state)
        y[: 2 * n] = yv
        if self.with_nes:
            y[2 * n] = self.A @ yv[:n] + s0
            y[2 * n + 1] = self.A @ yv[n:]
        return y


def full_order_system(
    primary: PrimaryStructure,
    nes: NES,
    sigma: float,
    reduction: ModalReduction | None = None,
    with_nes: bool = True,
    nonlinear: bool | None = None,
) -> FullOrderSystem:
    """Shorthand for :meth:`FullOrderSystem.from_model`."""
    return FullOrderSystem.from_model(primary, nes, sigma, reduction, with_nes, nonlinear)


System = Union[SlowFlowSystem, NormalFormSystem, FullOrderSystem]

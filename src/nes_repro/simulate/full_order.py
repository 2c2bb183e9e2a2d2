"""The full-order system: rescaled primary structure + NES (eq:systprotec4, eq:airfiolnodim2a),
optionally with the primary's cubic stiffnesses and optionally without the NES, packed
for the compiled kernel of :mod:`nes_repro.simulate.rhs`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from nes_repro.model.errors import ParameterError, check_finite
from nes_repro.model.structure import (
    NES,
    PrimaryStructure,
    coupling_vector,
    mass_normalised_matrices,
)
from nes_repro.simulate.rhs import FULL_ORDER, evaluate_rhs, packed_params, time_scale
from nes_repro.simulate.slow_flow import NormalFormSystem, SlowFlowSystem
from nes_repro.theory.reduction import ModalReduction, reduce_system

__all__ = [
    "FullOrderSystem",
    "System",
    "full_order_system",
    "cubic_eps_power",
]

#: Power of eps carried by the primary's cubic terms in the rescaled equations.
cubic_eps_power = 2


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
            object.__setattr__(self, name, check_finite(name, getattr(self, name)))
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
    ) -> FullOrderSystem:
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
        sigma = check_finite(primary.parameter_name, sigma)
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
        sc = 1.0 if time == "fast" else time_scale(time, self.slow_time_factor)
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
        return evaluate_rhs(FULL_ORDER, packed_params(self, time), y)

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


System = SlowFlowSystem | NormalFormSystem | FullOrderSystem

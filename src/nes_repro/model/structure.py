"""Primary structures, nonlinear energy sinks and the paper's 2-DOF wing.

A primary structure is a linear N-DOF system ``M x'' + C(sigma) x' + K(sigma) x = 0``
whose damping and stiffness matrices are polynomials in a physical bifurcation parameter
``sigma`` (eq:systini without its cubic part).  An NES is attached through the influence
vectors ``A`` (row: relative displacement ``w = h - A x``) and ``B~`` (column: where the
NES force acts on the primary), eq:systprotec0.

After the rescaling of section 2.1 (``x = x~/sqrt(eps)``, ``m~_h = eps m_h``, ...) the
coupled system is eq:systprotec4::

    x'' + C x' + K x + eps B h'' = 0,            C = M^-1 C~,  K = M^-1 K~,
    h'' + eta_h (h' - A x') + k_h (h - A x)^3 = 0,  B = m_h M^-1 B~.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from nes_repro.model.errors import ParameterError, check_nonnegative, check_positive

#: Upper bound of the NES damping ``mu = eta_h / omega`` for which the critical manifold of the
#: purely cubic NES has its two fold points (eq:rocond); a property of the NES alone.
MU_MAX = 1.0 / math.sqrt(3.0)

__all__ = [
    "MU_MAX",
    "PrimaryStructure",
    "NES",
    "state_matrix",
    "mass_normalised_matrices",
    "coupling_vector",
    "attachment_mass",
    "check_light_nes",
]


def _read_only(a: np.ndarray) -> np.ndarray:
    # a structure's matrices never change after construction: the eigen-decompositions
    # memoised on it (nes_repro.theory.reduction) stay those of its matrices
    a = np.array(a, dtype=float)
    a.setflags(write=False)
    return a


def _polyval_matrices(coeffs: Sequence[np.ndarray], sigma: float) -> np.ndarray:
    out = np.zeros_like(coeffs[0], dtype=float)
    for c in reversed(coeffs):  # Horner
        out = out * sigma + c
    return out


@dataclass(frozen=True, eq=False)
class PrimaryStructure:
    """Linear N-DOF primary structure with a bifurcation parameter (eq:systini).

    Parameters
    ----------
    mass : (N, N) array
        Mass matrix ``M~`` (independent of sigma).
    damping : sequence of (N, N) arrays
        Coefficients ``C~_k`` of ``C~(sigma) = sum_k C~_k sigma^k``.
    stiffness : sequence of (N, N) arrays
        Coefficients ``K~_k`` of ``K~(sigma) = sum_k K~_k sigma^k``.
    cubic : (N,) array, optional
        Rescaled cubic stiffnesses ``xi_i`` of the terms ``xi~_i x~_i^3`` with
        ``xi~ = eps xi`` (only used by the nonlinear full-order simulations of Fig. 4).
    parameter_name : str
        Name of sigma (``"Theta"`` for the wing).
    sigma_range : (float, float)
        Range of sigma in which the Hopf point is searched.
    dof_names : tuple of str
        Names of the degrees of freedom.
    """

    mass: np.ndarray
    damping: tuple[np.ndarray, ...]
    stiffness: tuple[np.ndarray, ...]
    cubic: np.ndarray | None = None
    parameter_name: str = "sigma"
    sigma_range: tuple[float, float] = (0.0, 2.0)
    dof_names: tuple[str, ...] = field(default=())
    name: str = "primary"

    def __post_init__(self) -> None:
        m = np.atleast_2d(np.asarray(self.mass, dtype=float))
        n = m.shape[0]
        if m.shape != (n, n):
            raise ParameterError(f"mass matrix must be square, got shape {m.shape}")
        if not np.all(np.isfinite(m)):
            raise ParameterError("mass matrix has non-finite entries")
        if np.linalg.cond(m) > 1e12:
            raise ParameterError("mass matrix is singular")
        damping = tuple(np.atleast_2d(np.asarray(c, dtype=float)) for c in self.damping)
        stiffness = tuple(np.atleast_2d(np.asarray(k, dtype=float)) for k in self.stiffness)
        for label, coeffs in (("damping", damping), ("stiffness", stiffness)):
            if not coeffs:
                raise ParameterError(f"{label} needs at least one coefficient matrix")
            for c in coeffs:
                if c.shape != (n, n):
                    raise ParameterError(f"{label} coefficient has shape {c.shape}, expected {(n, n)}")
                if not np.all(np.isfinite(c)):
                    raise ParameterError(f"{label} matrix has non-finite entries")
        object.__setattr__(self, "mass", _read_only(m))
        object.__setattr__(self, "damping", tuple(map(_read_only, damping)))
        object.__setattr__(self, "stiffness", tuple(map(_read_only, stiffness)))
        if self.cubic is not None:
            cub = np.asarray(self.cubic, dtype=float).reshape(-1)
            if cub.shape != (n,):
                raise ParameterError(f"cubic must have {n} entries, got {cub.shape}")
            object.__setattr__(self, "cubic", _read_only(cub))
        lo, hi = (float(v) for v in self.sigma_range)
        if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
            raise ParameterError(f"sigma_range must be increasing, got {self.sigma_range!r}")
        object.__setattr__(self, "sigma_range", (lo, hi))
        if not self.dof_names:
            object.__setattr__(self, "dof_names", tuple(f"x{i + 1}" for i in range(n)))

    def __getstate__(self) -> dict:
        # a pickle carries the structure, not the memos the theory keeps on it
        return {k: v for k, v in self.__dict__.items() if not k.startswith("_")}

    @property
    def n_dof(self) -> int:
        """Number of degrees of freedom N."""
        return self.mass.shape[0]

    def damping_matrix(self, sigma: float) -> np.ndarray:
        """``C~(sigma)``."""
        return _polyval_matrices(self.damping, sigma)

    def stiffness_matrix(self, sigma: float) -> np.ndarray:
        """``K~(sigma)``."""
        return _polyval_matrices(self.stiffness, sigma)


@dataclass(frozen=True, eq=False)
class NES:
    """Purely cubic ungrounded NES in rescaled form (eq:systprotec4).

    Parameters
    ----------
    eps : float
        Small parameter (mass ratio), ``m~_h = eps m_h``.
    mass : float
        Rescaled NES mass ``m_h``.
    damping : float
        ``eta_h = c_h / m_h`` (``zeta_h`` for the wing).
    stiffness : float
        ``k_h = k~_h / m_h`` (``xi_h`` for the wing).
    A : (N,) array
        Row influence vector: ``w = h - A x``.
    B_tilde : (N,) array
        Column influence vector of the NES force on the primary.
    """

    eps: float
    mass: float
    damping: float
    stiffness: float
    A: np.ndarray
    B_tilde: np.ndarray

    def __post_init__(self) -> None:
        object.__setattr__(self, "eps", check_positive("eps", self.eps))
        object.__setattr__(self, "mass", check_positive("m_h", self.mass))
        object.__setattr__(self, "damping", check_nonnegative("zeta_h", self.damping))
        object.__setattr__(self, "stiffness", check_positive("xi_h", self.stiffness))
        a = np.asarray(self.A, dtype=float).reshape(-1)
        b = np.asarray(self.B_tilde, dtype=float).reshape(-1)
        if a.shape != b.shape:
            raise ParameterError(f"A {a.shape} and B~ {b.shape} must have the same length")
        if not (np.all(np.isfinite(a)) and np.all(np.isfinite(b))):
            raise ParameterError("A and B~ must be finite")
        object.__setattr__(self, "A", a)
        object.__setattr__(self, "B_tilde", b)


# --------------------------------------------------------------------------------------
# Matrices of the rescaled system
# --------------------------------------------------------------------------------------


def mass_normalised_matrices(primary: PrimaryStructure, sigma: float) -> tuple[np.ndarray, np.ndarray]:
    """``C = M~^-1 C~(sigma)`` and ``K = M~^-1 K~(sigma)`` (eq:systprotec4)."""
    minv = np.linalg.inv(primary.mass)
    return minv @ primary.damping_matrix(sigma), minv @ primary.stiffness_matrix(sigma)


def coupling_vector(primary: PrimaryStructure, nes: NES) -> np.ndarray:
    """``B = m_h M~^-1 B~`` (eq:systprotec4)."""
    if nes.A.shape[0] != primary.n_dof:
        raise ParameterError(f"NES vectors have {nes.A.shape[0]} entries, primary has {primary.n_dof} DOFs")
    return nes.mass * np.linalg.solve(primary.mass, nes.B_tilde)


def attachment_mass(primary: PrimaryStructure, A: Sequence[float] | np.ndarray) -> float:
    """``1 / (A M~^-1 A^T)``: the primary's mass seen at the NES, the effective mass of ``A x``."""
    a = np.asarray(A, dtype=float)
    return float(1.0 / (a @ np.linalg.solve(primary.mass, a)))


def check_light_nes(
    primary: PrimaryStructure, A: Sequence[float] | np.ndarray, eps: float, m_h: float
) -> None:
    """Refuse an NES as heavy as the structure at its attachment (``eps m_h >= 1 / (A M~^-1 A^T)``).

    The slow flow is an expansion in a light NES (eq:systprotec4: ``m~_h = eps m_h``); an
    absorber heavier than what it is attached to is outside it.

    Raises
    ------
    ParameterError
        Naming ``eps``, ``m_h`` and the attachment mass.
    """
    m_att = attachment_mass(primary, A)
    if not eps * m_h < m_att:
        raise ParameterError(
            f"eps m_h = {eps:g} x {m_h:g} = {eps * m_h:.4g}: the NES would be as heavy as the structure "
            f"at its attachment (1/(A M~^-1 A^T) = {m_att:.4g}); the theory and the design need a light "
            "NES (lower --eps or --mh)"
        )


def state_matrix(primary: PrimaryStructure, sigma: float) -> np.ndarray:
    """State matrix ``D(sigma) = [[0, I], [-K, -C]]`` (eq:matA)."""
    C, K = mass_normalised_matrices(primary, sigma)
    n = primary.n_dof
    D = np.zeros((2 * n, 2 * n))  # filled in place: np.block costs more than the eigensolve
    D[:n, n:] = np.eye(n)
    D[n:, :n] = -K
    D[n:, n:] = -C
    return D

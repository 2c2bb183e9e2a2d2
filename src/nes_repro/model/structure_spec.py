"""The result type of structure files: :class:`StructureSpec` (primary structure + NES attachment)."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

import numpy as np

from nes_repro.model.errors import ParameterError
from nes_repro.model.polynomial import trim_coefficients
from nes_repro.model.structure import MU_MAX, NES, PrimaryStructure

__all__ = [
    "StructureSpec",
    "check_mass_matrix",
    "check_mu_range",
    "is_lagrangian",
    "make_spec",
    "structure_to_dict",
    "trim_matrix_coefficients",
]


# --------------------------------------------------------------------------------------
# Result type
# --------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class StructureSpec:
    """A primary structure with its NES attachment, as read from a structure file.

    Attributes
    ----------
    primary : PrimaryStructure
        ``M~``, ``C~(sigma)``, ``K~(sigma)`` (polynomial coefficients), cubic terms, sigma
        name and range.
    A : (N,) array
        Row influence vector, ``w = h - A x``.
    B_tilde : (N,) array
        Column influence vector of the NES force on the primary.
    m_h : float
        Default rescaled NES mass (``m~_h = eps m_h``).
    xi_h : float
        Default NES cubic stiffness ``k_h``.
    mu_range : (float, float) or None
        Default search interval of ``mu`` (None: the whole of ``(0, 1/sqrt 3)``).
    description : str
    source : str
        File the structure was read from (``"<python>"`` for the Python API).
    constants : mapping
        Named constants of the file (read-only).
    coupling : {"lagrangian", "non-lagrangian"}
        ``"lagrangian"``: ``B~ = A^T`` (checked); ``"non-lagrangian"``: declared in the file
        (``nes.coupling``), the NES force acts through a ``B~`` of its own.
    placement : mapping
        Placement parameters of the file (read-only): name -> ``{"range": (lo, hi)}`` or
        ``{"values": (v1, v2, ...)}``; each is a constant of the file that the NES vectors
        depend on (:func:`nes_repro.model.structure_file.with_constants`).
    data : mapping or None
        The parsed file content, kept to rebuild the structure with other constants.
    """

    primary: PrimaryStructure
    A: np.ndarray
    B_tilde: np.ndarray
    m_h: float = 1.0
    xi_h: float = 1.0
    mu_range: tuple[float, float] | None = None
    description: str = ""
    source: str = "<python>"
    constants: Mapping[str, float] = field(default_factory=dict)
    coupling: str = "lagrangian"
    placement: Mapping[str, Mapping[str, Any]] = field(default_factory=dict)
    data: Mapping[str, Any] | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "constants", MappingProxyType(dict(self.constants)))
        object.__setattr__(self, "placement", MappingProxyType(dict(self.placement)))

    @property
    def name(self) -> str:
        """Name of the structure (``primary.name``)."""
        return self.primary.name

    def nes(self, eps: float, damping: float, m_h: float | None = None, xi_h: float | None = None) -> NES:
        """The NES with this attachment.

        Parameters
        ----------
        eps : float
            Small parameter.
        damping : float
            ``eta_h = c_h / m_h`` (``zeta_h`` of the wing).
        m_h, xi_h : float, optional
            Override the file's defaults.
        """
        return NES(
            eps=eps,
            mass=self.m_h if m_h is None else m_h,
            damping=damping,
            stiffness=self.xi_h if xi_h is None else xi_h,
            A=self.A,
            B_tilde=self.B_tilde,
        )


def trim_matrix_coefficients(coeffs: Sequence[np.ndarray]) -> tuple[np.ndarray, ...]:
    """The matrix polynomial's coefficients (increasing powers of sigma) without trailing zero matrices.

    Parameters
    ----------
    coeffs : sequence of ndarray
        Coefficient matrices ``[M_0, M_1, ...]`` of ``M(sigma) = sum_k M_k sigma^k``.

    Returns
    -------
    tuple of ndarray
        Up to the last non-zero matrix; the first matrix alone when every one is zero.
    """
    nz = [k for k, c in enumerate(coeffs) if np.any(c != 0.0)]
    return tuple(coeffs[: (nz[-1] + 1 if nz else 1)])


def check_mass_matrix(mass: np.ndarray) -> None:
    """Raise :class:`ParameterError` unless the mass matrix ``M~`` is symmetric positive definite.

    Parameters
    ----------
    mass : (n, n) ndarray
        The (constant) mass matrix of a structure.

    Raises
    ------
    ParameterError
        Naming the first asymmetric pair of entries, or the smallest eigenvalue when it is
        not positive (relative to the largest).
    """
    if not np.allclose(mass, mass.T, rtol=1e-12, atol=0.0):
        i, j = np.unravel_index(np.argmax(np.abs(mass - mass.T)), mass.shape)
        raise ParameterError(
            f"mass: must be symmetric, got mass[{i}][{j}]={float(mass[i, j])!r} != "
            f"mass[{j}][{i}]={float(mass[j, i])!r}"
        )
    ev = np.linalg.eigvalsh(mass)
    if ev[0] <= 1e-12 * max(1.0, abs(ev[-1])):
        raise ParameterError(
            f"mass: must be positive definite (non-physical), smallest eigenvalue {ev[0]:.6g}"
        )


def check_mu_range(value: Any, name: str = "mu_range") -> tuple[float, float]:
    """Validate a search interval of ``mu`` strictly inside ``(0, 1/sqrt 3)``.

    Raises
    ------
    ParameterError
        Naming ``name`` and the value.
    """
    try:
        lo, hi = (float(v) for v in value)
    except (TypeError, ValueError):
        raise ParameterError(f"{name}: expected [lo, hi], got {value!r}") from None
    if not (math.isfinite(lo) and math.isfinite(hi) and 0.0 < lo < hi < MU_MAX):
        raise ParameterError(
            f"{name}: expected 0 < lo < hi < 1/sqrt(3)={MU_MAX:.6f} (eq:rocond), "
            f"got [{value[0]!r}, {value[1]!r}]"
        )
    return lo, hi


def make_spec(
    primary: PrimaryStructure,
    A: Any,
    B_tilde: Any,
    *,
    m_h: float,
    xi_h: float,
    mu_range: tuple[float, float] | None,
    description: str,
    source: str,
    constants: Mapping[str, float] | None = None,
    coupling: str | None = None,
    placement: Mapping[str, Mapping[str, Any]] | None = None,
    data: Mapping[str, Any] | None = None,
) -> StructureSpec:
    """A :class:`StructureSpec` from a primary structure and an NES attachment, checked.

    The one constructor behind structure files and arrays: the attachment ``A``, ``B~``
    must have one finite, not all-zero entry per DOF, ``m_h`` and ``xi_h`` must be > 0, the
    cubic stiffnesses finite, and a ``B~ != A^T`` must be declared (``coupling``).

    Parameters
    ----------
    primary : PrimaryStructure
    A, B_tilde : array_like, shape (n_dof,)
        The NES attachment (eq:systprotec4).
    m_h, xi_h : float
        Default NES mass and cubic stiffness.
    mu_range : (float, float) or None
        Default search interval of mu, already checked (:func:`check_mu_range`).
    description, source : str
        Free text and where the structure came from (a file name, ``"<python>"``).
    constants, coupling, placement, data : optional
        As the fields of :class:`StructureSpec`.

    Returns
    -------
    StructureSpec

    Raises
    ------
    ParameterError
        Naming the offending key (``nes.A``, ``nes.m_h``, ``cubic``, ...).
    """
    n = primary.n_dof
    vecs = []
    for key, v in (("A", A), ("B_tilde", B_tilde)):
        arr = np.asarray(v, dtype=float).reshape(-1)
        if arr.shape != (n,):
            raise ParameterError(f"nes.{key}: has {arr.size} entries, expected {n}")
        if not np.all(np.isfinite(arr)):
            raise ParameterError(f"nes.{key}: has non-finite entries: {arr.tolist()}")
        if not np.any(arr != 0.0):
            raise ParameterError(f"nes.{key}: is zero: the NES is not attached to the structure")
        vecs.append(arr)
    for key, v in (("m_h", m_h), ("xi_h", xi_h)):
        if not (math.isfinite(v) and v > 0):
            raise ParameterError(f"nes.{key}: must be > 0, got {v!r}")
    if primary.cubic is not None and not np.all(np.isfinite(primary.cubic)):
        raise ParameterError("cubic: has non-finite entries")
    coupling = _check_coupling(vecs[0], vecs[1], coupling)
    return StructureSpec(
        primary=primary,
        A=vecs[0],
        B_tilde=vecs[1],
        m_h=float(m_h),
        xi_h=float(xi_h),
        mu_range=mu_range,
        description=description,
        source=source,
        constants=dict(constants or {}),
        coupling=coupling,
        placement=dict(placement or {}),
        data=data,
    )


def is_lagrangian(A: Any, B_tilde: Any) -> bool:
    """``B~ = A^T`` to round-off: the attachment derives from a Lagrangian (docs/errata.md E1)."""
    a = np.asarray(A, dtype=float)
    b = np.asarray(B_tilde, dtype=float)
    return bool(np.allclose(a, b, rtol=1e-12, atol=1e-12 * max(1.0, float(np.max(np.abs(a))))))


def _check_coupling(A: np.ndarray, B_tilde: np.ndarray, coupling: str | None) -> str:
    """The declared coupling, or ``"lagrangian"``; refuses an undeclared ``B~ != A^T``."""
    if coupling is None:
        coupling = "lagrangian"
    if coupling not in ("lagrangian", "non-lagrangian"):
        raise ParameterError(f"nes.coupling: expected 'lagrangian' or 'non-lagrangian', got {coupling!r}")
    if coupling == "lagrangian" and not is_lagrangian(A, B_tilde):
        raise ParameterError(
            f"nes.B_tilde {[float(x) for x in B_tilde]} differs from nes.A {[float(x) for x in A]}: "
            "a Lagrangian attachment has B~ = A^T; if the NES force really acts elsewhere, "
            "declare nes.coupling: non-lagrangian"
        )
    return coupling


def structure_to_dict(spec: StructureSpec) -> dict[str, Any]:
    """Plain-data form of ``spec`` that :func:`parse_structure` reads back.

    Matrix entries are written as coefficient lists (numbers for constant entries).
    """
    p = spec.primary

    def mat(coeffs: Sequence[np.ndarray]) -> list[list[Any]]:
        n = p.n_dof
        out = []
        for i in range(n):
            row = []
            for j in range(n):
                c = trim_coefficients(np.array([ck[i, j] for ck in coeffs]))
                row.append(float(c[0]) if c.size == 1 else [float(x) for x in c])
            out.append(row)
        return out

    d: dict[str, Any] = {
        "name": p.name,
        "parameter": {"name": p.parameter_name, "range": [float(v) for v in p.sigma_range]},
        "dofs": list(p.dof_names),
        "mass": [[float(x) for x in row] for row in p.mass],
        "damping": mat(p.damping),
        "stiffness": mat(p.stiffness),
        "nes": {"A": spec.A.tolist(), "B_tilde": spec.B_tilde.tolist(), "m_h": spec.m_h, "xi_h": spec.xi_h},
    }
    if spec.coupling != "lagrangian":
        d["nes"]["coupling"] = spec.coupling
    if spec.description:
        d["description"] = spec.description
    if p.cubic is not None:
        d["cubic"] = [float(x) for x in p.cubic]
    if spec.mu_range is not None:
        d["nes"]["mu_range"] = list(spec.mu_range)
    return d

"""Structures given from Python: coefficient matrices, constant arrays or callables of sigma."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from nes_repro.model.errors import ParameterError
from nes_repro.model.structure import PrimaryStructure
from nes_repro.model.structure_spec import (
    StructureSpec,
    check_mass_matrix,
    check_mu_range,
    make_spec,
)

__all__ = [
    "structure_from_arrays",
    "polynomial_from_callable",
]

MatrixInput = np.ndarray | Sequence[np.ndarray] | Callable[[float], np.ndarray]


# --------------------------------------------------------------------------------------
# Python API: arrays, coefficient sequences or callables
# --------------------------------------------------------------------------------------


def polynomial_from_callable(
    fn: Callable[[float], Any],
    n: int,
    sigma_range: tuple[float, float],
    max_degree: int = 8,
    rtol: float = 1e-10,
    key: str = "matrix",
) -> tuple[np.ndarray, ...]:
    """Coefficient matrices of a matrix-valued polynomial given as a callable.

    The lowest degree ``d <= max_degree`` whose interpolant at ``d + 1`` Chebyshev nodes
    of ``sigma_range`` reproduces ``fn`` at 25 other points to ``rtol`` (relative to the
    largest entry) is used.

    Raises
    ------
    ParameterError
        If ``fn`` does not return an ``(n, n)`` finite array or is not a polynomial of
        degree ``<= max_degree`` on ``sigma_range`` (to ``rtol``).
    """
    lo, hi = sigma_range

    def ev(s: float) -> np.ndarray:
        try:
            v = np.asarray(fn(float(s)), dtype=float)
        except ParameterError:
            raise
        except Exception as err:  # user callable
            raise ParameterError(f"{key}: callable failed at sigma={s}: {err}") from None
        v = np.atleast_2d(v)
        if v.shape != (n, n) or not np.all(np.isfinite(v)):
            raise ParameterError(
                f"{key}: callable must return a finite ({n}, {n}) array, got shape {v.shape}"
            )
        return v

    check = np.linspace(lo, hi, 25) + 0.0137 * (hi - lo) * np.sin(np.arange(25))
    check = np.clip(check, lo, hi)
    vals_check = np.array([ev(s) for s in check])
    scale = max(1.0, float(np.max(np.abs(vals_check))))
    for d in range(max_degree + 1):
        k = np.arange(d + 1)
        nodes = 0.5 * (lo + hi) + 0.5 * (hi - lo) * np.cos((2 * k + 1) * np.pi / (2 * d + 2))
        vals = np.array([ev(s) for s in nodes]).reshape(d + 1, n * n)
        V = np.vander(nodes, d + 1, increasing=True)
        coef = np.linalg.solve(V, vals)  # (d + 1, n*n)
        pred = np.vander(check, d + 1, increasing=True) @ coef
        if np.max(np.abs(pred - vals_check.reshape(len(check), n * n))) <= rtol * scale:
            return tuple(coef[i].reshape(n, n) for i in range(d + 1))
    raise ParameterError(
        f"{key}: the callable is not a polynomial of degree <= {max_degree} in sigma on "
        f"[{lo}, {hi}] (to rtol={rtol}); give coefficient matrices instead"
    )


def _as_coeffs(
    value: MatrixInput, n: int, sigma_range: tuple[float, float], key: str, max_degree: int
) -> tuple[np.ndarray, ...]:
    if callable(value):
        return polynomial_from_callable(value, n, sigma_range, max_degree, key=key)
    if isinstance(value, np.ndarray) and value.ndim == 2:
        return (value,)
    arr = np.asarray(value, dtype=float)
    if arr.ndim == 2:
        return (arr,)
    if arr.ndim == 3:
        return tuple(arr[k] for k in range(arr.shape[0]))
    raise ParameterError(
        f"{key}: expected an (N, N) array, a sequence of (N, N) coefficient matrices or a "
        f"callable, got an array of shape {arr.shape}"
    )


def structure_from_arrays(
    mass: Any,
    damping: MatrixInput,
    stiffness: MatrixInput,
    A: Any,
    B_tilde: Any,
    *,
    parameter_name: str = "sigma",
    sigma_range: tuple[float, float] = (0.0, 2.0),
    cubic: Any = None,
    dof_names: Sequence[str] = (),
    name: str = "structure",
    m_h: float = 1.0,
    xi_h: float = 1.0,
    mu_range: tuple[float, float] | None = None,
    max_degree: int = 8,
    coupling: str | None = None,
) -> StructureSpec:
    """Build a :class:`StructureSpec` directly from Python objects.

    Parameters
    ----------
    mass : (N, N) array_like
        ``M~``, symmetric positive definite.
    damping, stiffness : array_like or callable
        ``C~(sigma)``, ``K~(sigma)`` as one of: an ``(N, N)`` array (constant), a sequence
        ``(C_0, C_1, ...)`` of ``(N, N)`` coefficient matrices in increasing powers, or a
        callable ``sigma -> (N, N)`` array that is a polynomial in sigma (interpolated by
        :func:`polynomial_from_callable`, rejected if it is not a polynomial).
    A, B_tilde : (N,) array_like
        NES influence vectors.
    parameter_name, sigma_range, cubic, dof_names, name
        As in :class:`~nes_repro.model.structure.PrimaryStructure`.
    m_h, xi_h, mu_range
        Default NES mass, stiffness and mu search interval.
    max_degree : int
        Highest degree tried for callables.
    coupling : {"lagrangian", "non-lagrangian"}, optional
        ``"non-lagrangian"`` declares ``B~ != A^T``; without it such a ``B~`` is refused.

    Returns
    -------
    StructureSpec
    """
    m = np.atleast_2d(np.asarray(mass, dtype=float))
    if m.ndim != 2 or m.shape[0] != m.shape[1]:
        raise ParameterError(f"mass: must be a square matrix, got shape {m.shape}")
    if not np.all(np.isfinite(m)):
        raise ParameterError("mass: has non-finite entries")
    check_mass_matrix(m)
    n = m.shape[0]
    lo, hi = (float(v) for v in sigma_range)
    if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
        raise ParameterError(f"sigma_range: expected finite lo < hi, got {sigma_range!r}")
    C = _as_coeffs(damping, n, (lo, hi), "damping", max_degree)
    K = _as_coeffs(stiffness, n, (lo, hi), "stiffness", max_degree)
    for key, coeffs in (("damping", C), ("stiffness", K)):
        for c in coeffs:
            if np.shape(c) != (n, n):
                raise ParameterError(f"{key}: coefficient has shape {np.shape(c)}, expected {(n, n)}")
    if mu_range is not None:
        mu_range = check_mu_range(mu_range)
    primary = PrimaryStructure(
        mass=m,
        damping=C,
        stiffness=K,
        cubic=cubic,
        parameter_name=parameter_name,
        sigma_range=(lo, hi),
        dof_names=tuple(dof_names),
        name=name,
    )
    return make_spec(
        primary,
        A,
        B_tilde,
        m_h=m_h,
        xi_h=xi_h,
        mu_range=mu_range,
        description="",
        source="<python>",
        coupling=coupling,
    )

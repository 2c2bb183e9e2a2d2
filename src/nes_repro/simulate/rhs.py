"""Right-hand sides of every system the engine integrates, compiled (:func:`rhs_kernel`).

The systems themselves are frozen parameter bundles in :mod:`nes_repro.simulate.slow_flow`
(:class:`SlowFlowSystem`, :class:`NormalFormSystem`) and :mod:`nes_repro.simulate.full_order`
(:class:`FullOrderSystem`); each packs itself into the flat parameter vector of the compiled
kernel (:mod:`nes_repro.simulate.rk4`) and evaluates its vector field from Python through
:func:`evaluate_rhs` (for scipy reference solutions):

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

import numpy as np
from numba import njit

from nes_repro.model.errors import ParameterError

__all__ = [
    "SLOW_COMPLEX",
    "SLOW_RADIAL",
    "NORMAL_FORM",
    "FULL_ORDER",
    "evaluate_rhs",
    "packed_params",
    "rhs_kernel",
    "time_scale",
]

#: Kind codes understood by the compiled kernel.
SLOW_COMPLEX = 0
SLOW_RADIAL = 1
NORMAL_FORM = 2
FULL_ORDER = 3


def time_scale(time: str, eps: float) -> float:
    """The factor from the fast-time derivative to the derivative in the unit ``time``.

    Parameters
    ----------
    time : {"fast", "slow"}
        Fast time ``T`` (factor 1) or slow time ``tau = eps T`` (factor ``1/eps``).
    eps : float
        The small parameter of the system.

    Returns
    -------
    float

    Raises
    ------
    ParameterError
        For any other ``time``.
    """
    if time == "fast":
        return 1.0
    if time == "slow":
        return 1.0 / eps
    raise ParameterError(f"time must be 'fast' or 'slow', got {time!r}")


# --------------------------------------------------------------------------------------
# Compiled right-hand side (shared by the kernel and by the Python wrappers)
# --------------------------------------------------------------------------------------


@njit(cache=True, inline="always", fastmath={"contract"})
def rhs_kernel(
    kind: int, y: np.ndarray, p: np.ndarray, out: np.ndarray
) -> None:  # pragma: no cover - compiled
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


def evaluate_rhs(kind: int, p: np.ndarray, y: np.ndarray) -> np.ndarray:
    """The vector field of system ``kind`` at ``y``, from Python (the compiled :func:`rhs_kernel`).

    Parameters
    ----------
    kind : int
        :data:`SLOW_COMPLEX`, :data:`SLOW_RADIAL`, :data:`NORMAL_FORM` or :data:`FULL_ORDER`.
    p : float array
        The system's packed parameter vector (:func:`packed_params`).
    y : (n_state,) array_like
        The state.

    Returns
    -------
    (n_state,) ndarray
        ``dy/dt`` in the time unit the parameters were packed for.
    """
    y = np.ascontiguousarray(y, dtype=float)
    out = np.empty_like(y)
    rhs_kernel(kind, y, p, out)
    return out


def packed_params(system, time: str) -> np.ndarray:
    """``system.param_vector(time)``, packed once per instance and time unit.

    Parameters
    ----------
    system : SlowFlowSystem, NormalFormSystem or FullOrderSystem
        A frozen parameter bundle; the packed vectors are cached on it.
    time : {"fast", "slow"}
        The time unit of the vector field.

    Returns
    -------
    float ndarray
        The kernel's parameter vector (the same array on every call: do not modify it).
    """
    cache = system.__dict__.setdefault("_param_cache", {})
    if time not in cache:
        cache[time] = system.param_vector(time)
    return cache[time]

"""Compiled fixed-step RK4 batch integrator with early stop, decimation and envelopes.

One code path: :func:`integrate_batch` calls the numba kernel :func:`_rk4_batch`
(``parallel=True`` over the batch, ``cache=True``); there is no Python fallback.  All
systems of :mod:`nes_repro.simulate.full_order` go through the same kernel, selected by their kind
code.

What the kernel does for each run ``b`` of the batch
----------------------------------------------------
* classic RK4 with the fixed step ``dt[b]`` for ``n_steps[b]`` steps, in the native
  (fast) time of the system;
* after every step, the two slow-flow amplitudes ``r = |P0.y + j P1.y|`` and
  ``s = |P2.y + j P3.y|`` (projections of :mod:`nes_repro.simulate.full_order`) are computed;
  the run stops early with ``status = BLOWUP`` as soon as ``r > bound[b]`` (the stated
  amplitude bound), or with ``status = NONFINITE`` if the state stops being finite
  without having crossed the bound first (a step-size failure, never a physical
  outcome);
* every ``decim[b]`` steps a sample is stored: the state, ``(r, s)`` at the sample, and
  the *window envelope*: the maxima of ``r``, ``s`` and of ``|y_j|`` over all step points
  of the closed window ``[t_(k-1), t_k]`` between the previous sample and this one (so a
  decimated output never misses a peak; closing the window on the left makes the
  envelope of a monotone stretch independent of the step, and its step error second
  order).  The last, possibly partial, window is stored when the run stops early.

Everything is deterministic (no shared state between runs; results do not depend on the
number of threads).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from nes_repro.simulate.rhs import rhs_kernel

__all__ = [
    "COMPLETED",
    "BLOWUP",
    "NONFINITE",
]

#: Run reached the end of its horizon.
COMPLETED = 0
#: Run stopped because ``r`` exceeded the amplitude bound.
BLOWUP = 1
#: Run stopped because the state became non-finite before reaching the bound.
NONFINITE = 2


@njit(cache=True, inline="always")
def _amp2(P: np.ndarray, row: int, y: np.ndarray) -> float:  # pragma: no cover - compiled
    """Squared amplitude ``(P[row].y)^2 + (P[row+1].y)^2``."""
    u = 0.0
    v = 0.0
    for j in range(y.shape[0]):
        u += P[row, j] * y[j]
        v += P[row + 1, j] * y[j]
    return u * u + v * v


@njit(cache=True, parallel=True, fastmath={"contract"})
def _rk4_batch(
    kind,
    params,
    proj,
    y0,
    dt,
    n_steps,
    decim,
    bound,
    out_t,
    out_y,
    out_amp,
    out_envmax,
    out_peak,
    status,
    t_stop,
    n_valid,
    r_max,
):  # pragma: no cover - compiled
    """RK4 over the batch (see the module docstring); fills the ``out_*`` arrays in place.

    Inputs: ``kind`` (int), ``params (nb, npar)``, ``proj (nb, 4, ns)``, ``y0 (nb, ns)``,
    ``dt (nb,)``, ``n_steps (nb,)``, ``decim (nb,)``, ``bound (nb,)``.  Outputs:
    ``out_t (nb, n_out)``, ``out_y``/``out_peak (nb, n_out, ns)``,
    ``out_amp``/``out_envmax (nb, n_out, 2)``, ``status``, ``t_stop``, ``n_valid``,
    ``r_max (nb,)``.
    """
    nb = y0.shape[0]
    ns = y0.shape[1]
    for b in prange(nb):
        p = params[b]
        P = proj[b]
        h = dt[b]
        y = y0[b].copy()
        k1 = np.empty(ns)
        k2 = np.empty(ns)
        k3 = np.empty(ns)
        k4 = np.empty(ns)
        tmp = np.empty(ns)
        peak = np.zeros(ns)
        # amplitudes are handled squared inside the loop (sqrt only when stored)
        r2 = _amp2(P, 0, y)
        s2 = _amp2(P, 2, y)
        # sample 0
        out_t[b, 0] = 0.0
        for j in range(ns):
            out_y[b, 0, j] = y[j]
            out_peak[b, 0, j] = abs(y[j])
        out_amp[b, 0, 0] = math.sqrt(r2)
        out_amp[b, 0, 1] = math.sqrt(s2)
        out_envmax[b, 0, 0] = math.sqrt(r2)
        out_envmax[b, 0, 1] = math.sqrt(s2)
        k = 1
        # windows are closed: [t_(k-1), t_k]; start each with the sample's own values
        wr2 = r2
        ws2 = s2
        for j in range(ns):
            peak[j] = abs(y[j])
        rmax2 = r2
        st = 0
        nstep = n_steps[b]
        dec = decim[b]
        bnd = bound[b]
        bnd2 = bnd * bnd
        last = 0
        for i in range(nstep):
            rhs_kernel(kind, y, p, k1)
            for j in range(ns):
                tmp[j] = y[j] + 0.5 * h * k1[j]
            rhs_kernel(kind, tmp, p, k2)
            for j in range(ns):
                tmp[j] = y[j] + 0.5 * h * k2[j]
            rhs_kernel(kind, tmp, p, k3)
            for j in range(ns):
                tmp[j] = y[j] + h * k3[j]
            rhs_kernel(kind, tmp, p, k4)
            tot = 0.0
            for j in range(ns):
                y[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
                tot += y[j]
                a = abs(y[j])
                if a > peak[j]:
                    peak[j] = a
            r2 = _amp2(P, 0, y)
            s2 = _amp2(P, 2, y)
            if r2 > wr2:
                wr2 = r2
            if s2 > ws2:
                ws2 = s2
            if r2 > rmax2:
                rmax2 = r2
            last = i + 1
            if r2 > bnd2:
                st = 1
            elif not math.isfinite(tot) or not math.isfinite(r2):
                st = 2
            if st != 0 or (i + 1) % dec == 0:
                out_t[b, k] = (i + 1) * h
                for j in range(ns):
                    out_y[b, k, j] = y[j]
                    out_peak[b, k, j] = peak[j]
                    peak[j] = abs(y[j])
                out_amp[b, k, 0] = math.sqrt(r2)
                out_amp[b, k, 1] = math.sqrt(s2)
                out_envmax[b, k, 0] = math.sqrt(wr2)
                out_envmax[b, k, 1] = math.sqrt(ws2)
                wr2 = r2
                ws2 = s2
                k += 1
            if st != 0:
                break
        status[b] = st
        t_stop[b] = last * h
        n_valid[b] = k
        r_max[b] = math.sqrt(rmax2)

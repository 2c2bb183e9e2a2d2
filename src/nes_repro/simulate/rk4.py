"""Compiled fixed-step RK4 batch integrator with early stop, decimation and envelopes.

One code path: :func:`nes_repro.simulate.integrate.integrate_batch` calls the numba
kernel :func:`rk4_batch` (``cache=True``, ``nogil=True``); there is no Python fallback.
All systems of :mod:`nes_repro.simulate.full_order` go through the same kernel, selected
by their kind code: one compiled specialisation for every system.  The kernel itself is
serial; ``integrate_batch`` runs slices of the batch on threads (the GIL is released), so
no numba parallel (parfor) compilation is needed: it tripled the cold compile time for
nothing in the pipeline, whose jobs run one thread each.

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
import warnings

import numpy as np
from numba import njit
from numba.core.errors import NumbaPerformanceWarning

from nes_repro.simulate.rhs import rhs_kernel

__all__ = [
    "COMPLETED",
    "BLOWUP",
    "NONFINITE",
    "rk4_batch",
]

# numba's parallel pipeline with every parfor conversion switched off: no threads, no
# parfor lowering (compiles faster than parallel=True), yet the kernel runs ~2x faster
# than under the plain serial pipeline (measured, benchmarks/bench_atlas.py)
_SERIAL_PARALLEL_PASSES = dict(
    comprehension=False,
    prange=False,
    numpy=False,
    reduction=False,
    setitem=False,
    stencil=False,
    fusion=False,
    inplace_binop=False,
)
# ...which numba reports as "parallel=True but no transformation was possible": intended
warnings.filterwarnings(
    "ignore", message=r"(?s).*parallel=True.*no transformation", category=NumbaPerformanceWarning
)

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


@njit(cache=True, nogil=True, fastmath={"contract"}, parallel=_SERIAL_PARALLEL_PASSES)
def rk4_batch(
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
    for b in range(nb):
        p = params[b]
        P = proj[b]
        h = dt[b]
        nstep = n_steps[b]
        dec = decim[b]
        bnd = bound[b]
        hh = 0.5 * h
        h6 = h / 6.0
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
        bnd2 = bnd * bnd
        last = 0
        # countdown to the next sample (an integer modulo per step costs ~10 % here)
        left = dec
        for i in range(nstep):
            rhs_kernel(kind, y, p, k1)
            for j in range(ns):
                tmp[j] = y[j] + hh * k1[j]
            rhs_kernel(kind, tmp, p, k2)
            for j in range(ns):
                tmp[j] = y[j] + hh * k2[j]
            rhs_kernel(kind, tmp, p, k3)
            for j in range(ns):
                tmp[j] = y[j] + h * k3[j]
            rhs_kernel(kind, tmp, p, k4)
            tot = 0.0
            u0 = 0.0
            u1 = 0.0
            u2 = 0.0
            u3 = 0.0
            for j in range(ns):
                yj = y[j] + h6 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
                y[j] = yj
                tot += yj
                a = abs(yj)
                if a > peak[j]:
                    peak[j] = a
                # the four projections in the same pass over the state
                u0 += P[0, j] * yj
                u1 += P[1, j] * yj
                u2 += P[2, j] * yj
                u3 += P[3, j] * yj
            r2 = u0 * u0 + u1 * u1
            s2 = u2 * u2 + u3 * u3
            if r2 > wr2:
                wr2 = r2
            if s2 > ws2:
                ws2 = s2
            if r2 > rmax2:
                rmax2 = r2
            last = i + 1
            left -= 1
            if r2 > bnd2:
                st = 1
            elif not math.isfinite(tot + r2):
                st = 2
            if st != 0 or left == 0:
                left = dec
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

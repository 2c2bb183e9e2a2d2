"""Harmful or not for four full-order runs at once: the RK4 kernel in lockstep lanes.

A mitigation-limit search asks of most of its batches (the dense local check, the
verification scan) only whether each run crosses the amplitude bound, and when. The serial
kernel :func:`nes_repro.simulate.rk4.rk4_batch` advances one run at a time; a step of the
wing's six states costs ~85 ns, a chain of scalar operations. :func:`escape_lanes4`
advances four runs of the same linear primary structure + NES in lockstep, every statement
written for the four lanes side by side (load the four, compute, store the four), so that
LLVM's straight-line vectoriser puts the lanes in one vector register: a batch of four
harmless runs costs about half the serial time (benchmarks/bench_lanes.py).

Each lane performs exactly the serial kernel's operations in the same order (the right-hand
side of :func:`nes_repro.simulate.rhs.rhs_kernel` for the full order, the RK4 stages and
update, the amplitude ``r`` of the projections, the bound and non-finite tests), so its
status and stop time equal the serial kernel's to the bit: tests/test_lanes.py compares
them. A lane that has stopped keeps its state and is carried along until the four have
stopped or the horizon is reached. Only the linear primary with the NES
(``nes_on = 1``, ``cubic_on = 0``: the limit searches' system) has lanes; any other batch
goes through the serial kernel.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor

import numba
import numpy as np
from numba import njit

from nes_repro.simulate.rhs import FULL_ORDER
from nes_repro.simulate.rk4 import BLOWUP, NONFINITE

__all__ = ["LANES", "MIN_RUNS", "compile_lanes", "escape_lanes4", "escape_runs", "has_lanes"]

#: Runs per lockstep group.
LANES = 4
#: Fewest runs of a batch that take the lanes: a group costs about two serial runs, so a
#: batch of one or two is cheaper through the serial kernel.
MIN_RUNS = 3


@njit(cache=True, nogil=True, inline="always", fastmath={"contract"})
def _full_order_rhs4(Y, P, OUT, n):  # pragma: no cover - compiled
    """The full-order field (NES on, no cubic term) of four lanes: ``Y, OUT (2n+2, 4)``, ``P (npar, 4)``."""
    oC = 7
    oK = oC + n * n
    oB = oK + n * n
    oA = oB + n
    w0, w1, w2, w3 = Y[2 * n, 0], Y[2 * n, 1], Y[2 * n, 2], Y[2 * n, 3]
    v0, v1, v2, v3 = Y[2 * n + 1, 0], Y[2 * n + 1, 1], Y[2 * n + 1, 2], Y[2 * n + 1, 3]
    for j in range(n):
        a0, a1, a2, a3 = P[oA + j, 0], P[oA + j, 1], P[oA + j, 2], P[oA + j, 3]
        w0 -= a0 * Y[j, 0]
        w1 -= a1 * Y[j, 1]
        w2 -= a2 * Y[j, 2]
        w3 -= a3 * Y[j, 3]
        v0 -= a0 * Y[n + j, 0]
        v1 -= a1 * Y[n + j, 1]
        v2 -= a2 * Y[n + j, 2]
        v3 -= a3 * Y[n + j, 3]
    h0 = -P[2, 0] * v0 - P[3, 0] * w0 * w0 * w0
    h1 = -P[2, 1] * v1 - P[3, 1] * w1 * w1 * w1
    h2 = -P[2, 2] * v2 - P[3, 2] * w2 * w2 * w2
    h3 = -P[2, 3] * v3 - P[3, 3] * w3 * w3 * w3
    s0, s1, s2, s3 = P[5, 0], P[5, 1], P[5, 2], P[5, 3]
    d0, d1, d2, d3 = Y[2 * n + 1, 0], Y[2 * n + 1, 1], Y[2 * n + 1, 2], Y[2 * n + 1, 3]
    OUT[2 * n, 0], OUT[2 * n, 1], OUT[2 * n, 2], OUT[2 * n, 3] = s0 * d0, s1 * d1, s2 * d2, s3 * d3
    OUT[2 * n + 1, 0], OUT[2 * n + 1, 1] = s0 * h0, s1 * h1
    OUT[2 * n + 1, 2], OUT[2 * n + 1, 3] = s2 * h2, s3 * h3
    for i in range(n):
        c0 = -P[1, 0] * P[oB + i, 0] * h0
        c1 = -P[1, 1] * P[oB + i, 1] * h1
        c2 = -P[1, 2] * P[oB + i, 2] * h2
        c3 = -P[1, 3] * P[oB + i, 3] * h3
        for j in range(n):
            c0 -= P[oC + i * n + j, 0] * Y[n + j, 0] + P[oK + i * n + j, 0] * Y[j, 0]
            c1 -= P[oC + i * n + j, 1] * Y[n + j, 1] + P[oK + i * n + j, 1] * Y[j, 1]
            c2 -= P[oC + i * n + j, 2] * Y[n + j, 2] + P[oK + i * n + j, 2] * Y[j, 2]
            c3 -= P[oC + i * n + j, 3] * Y[n + j, 3] + P[oK + i * n + j, 3] * Y[j, 3]
        y0, y1, y2, y3 = Y[n + i, 0], Y[n + i, 1], Y[n + i, 2], Y[n + i, 3]
        OUT[i, 0], OUT[i, 1], OUT[i, 2], OUT[i, 3] = s0 * y0, s1 * y1, s2 * y2, s3 * y3
        OUT[n + i, 0], OUT[n + i, 1], OUT[n + i, 2], OUT[n + i, 3] = s0 * c0, s1 * c1, s2 * c2, s3 * c3


@njit(cache=True, nogil=True, inline="always", fastmath={"contract"})
def _stage4(T, Y, h, K, ns):  # pragma: no cover - compiled
    """``T = Y + h K`` for the four lanes."""
    for j in range(ns):
        y0, y1, y2, y3 = Y[j, 0], Y[j, 1], Y[j, 2], Y[j, 3]
        k0, k1, k2, k3 = K[j, 0], K[j, 1], K[j, 2], K[j, 3]
        T[j, 0], T[j, 1], T[j, 2], T[j, 3] = y0 + h * k0, y1 + h * k1, y2 + h * k2, y3 + h * k3


@njit(cache=True, nogil=True, fastmath={"contract"})
def escape_lanes4(P, R, Y0, h, nstep, bound, status, t_stop):  # pragma: no cover - compiled
    """RK4 of four full-order runs in lockstep until each crosses ``bound`` or ``nstep`` steps.

    Inputs: ``P (npar, 4)`` packed parameters, ``R (2, ns, 4)`` the two projection rows of
    ``r``, ``Y0 (ns, 4)`` initial states, the common step ``h``, number of steps and bound.
    Outputs, filled in place: ``status (4,)`` (0, :data:`BLOWUP`, :data:`NONFINITE`) and
    ``t_stop (4,)``, as :func:`nes_repro.simulate.rk4.rk4_batch` gives them.
    """
    ns = Y0.shape[0]
    n = (ns - 2) // 2
    Y = Y0.copy()
    K1 = np.empty((ns, 4))
    K2 = np.empty((ns, 4))
    K3 = np.empty((ns, 4))
    K4 = np.empty((ns, 4))
    T = np.empty((ns, 4))
    r2s = np.zeros(4)
    tot = np.zeros(4)
    active = np.ones(4, dtype=np.bool_)
    n_active = 4
    hh = 0.5 * h
    h6 = h / 6.0
    bnd2 = bound * bound
    for lane in range(4):
        status[lane] = 0
        t_stop[lane] = nstep * h
    for i in range(nstep):
        _full_order_rhs4(Y, P, K1, n)
        _stage4(T, Y, hh, K1, ns)
        _full_order_rhs4(T, P, K2, n)
        _stage4(T, Y, hh, K2, ns)
        _full_order_rhs4(T, P, K3, n)
        _stage4(T, Y, h, K3, ns)
        _full_order_rhs4(T, P, K4, n)
        t0 = t1 = t2 = t3 = 0.0
        p0 = p1 = p2 = p3 = 0.0
        q0 = q1 = q2 = q3 = 0.0
        for j in range(ns):
            n0 = Y[j, 0] + h6 * (K1[j, 0] + 2.0 * K2[j, 0] + 2.0 * K3[j, 0] + K4[j, 0])
            n1 = Y[j, 1] + h6 * (K1[j, 1] + 2.0 * K2[j, 1] + 2.0 * K3[j, 1] + K4[j, 1])
            n2 = Y[j, 2] + h6 * (K1[j, 2] + 2.0 * K2[j, 2] + 2.0 * K3[j, 2] + K4[j, 2])
            n3 = Y[j, 3] + h6 * (K1[j, 3] + 2.0 * K2[j, 3] + 2.0 * K3[j, 3] + K4[j, 3])
            # a stopped lane keeps its state (its update is computed and dropped)
            if active[0]:
                Y[j, 0] = n0
            if active[1]:
                Y[j, 1] = n1
            if active[2]:
                Y[j, 2] = n2
            if active[3]:
                Y[j, 3] = n3
            t0, t1, t2, t3 = t0 + n0, t1 + n1, t2 + n2, t3 + n3
            p0, p1 = p0 + R[0, j, 0] * n0, p1 + R[0, j, 1] * n1
            p2, p3 = p2 + R[0, j, 2] * n2, p3 + R[0, j, 3] * n3
            q0, q1 = q0 + R[1, j, 0] * n0, q1 + R[1, j, 1] * n1
            q2, q3 = q2 + R[1, j, 2] * n2, q3 + R[1, j, 3] * n3
        tot[0], tot[1], tot[2], tot[3] = t0, t1, t2, t3
        r2s[0], r2s[1] = p0 * p0 + q0 * q0, p1 * p1 + q1 * q1
        r2s[2], r2s[3] = p2 * p2 + q2 * q2, p3 * p3 + q3 * q3
        for lane in range(4):
            if active[lane]:
                r2 = r2s[lane]
                st = 0
                if r2 > bnd2:
                    st = BLOWUP
                elif not math.isfinite(tot[lane] + r2):
                    st = NONFINITE
                if st != 0:
                    status[lane] = st
                    t_stop[lane] = (i + 1) * h
                    active[lane] = False
                    n_active -= 1
        if n_active == 0:
            break


def has_lanes(kind: int, params: np.ndarray, dt: np.ndarray, n_steps: np.ndarray, bound: np.ndarray) -> bool:
    """Whether a batch can run in lanes: full order, NES on, no cubic term, one step, horizon and bound."""
    return (
        kind == FULL_ORDER
        and params.shape[0] >= MIN_RUNS
        and bool(np.all(params[:, 4] != 0.0))
        and bool(np.all(params[:, 6] == 0.0))
        and np.unique(dt).size == 1
        and np.unique(n_steps).size == 1
        and np.unique(bound).size == 1
    )


def escape_runs(
    params: np.ndarray, proj: np.ndarray, y0: np.ndarray, dt: float, n_steps: int, bound: float
) -> tuple[np.ndarray, np.ndarray]:
    """Status and stop time of every run of a batch that :func:`has_lanes`, four at a time.

    Parameters
    ----------
    params : (nb, npar) array
        Packed full-order parameters, one row per run.
    proj : (nb, 4, ns) array
        Projection rows of each run (the first two give ``r``).
    y0 : (nb, ns) array
    dt, n_steps, bound
        The batch's common step (native time), number of steps and amplitude bound.

    Returns
    -------
    (status, t_stop) : (nb,) arrays
        As :func:`nes_repro.simulate.rk4.rk4_batch` gives them.
    """
    nb = y0.shape[0]
    groups = [list(range(g, min(g + LANES, nb))) for g in range(0, nb, LANES)]
    status = np.zeros(nb, dtype=np.int64)
    t_stop = np.zeros(nb)

    def one(rows: Sequence[int]) -> None:
        idx = list(rows) + [rows[-1]] * (LANES - len(rows))  # a short group repeats its last run
        st, ts = np.zeros(LANES, dtype=np.int64), np.zeros(LANES)
        P = np.ascontiguousarray(params[idx].T)
        R = np.ascontiguousarray(proj[idx][:, :2, :].transpose(1, 2, 0))
        escape_lanes4(P, R, np.ascontiguousarray(y0[idx].T), float(dt), int(n_steps), float(bound), st, ts)
        status[rows], t_stop[rows] = st[: len(rows)], ts[: len(rows)]

    n_threads = min(len(groups), max(1, int(numba.config.NUMBA_NUM_THREADS)))
    if n_threads == 1:
        for rows in groups:
            one(rows)
    else:
        one(groups[0])  # compiles (or loads) the kernel once
        with ThreadPoolExecutor(n_threads) as pool:
            list(pool.map(one, groups[1:]))
    return status, t_stop


def compile_lanes() -> None:
    """Compile :func:`escape_lanes4` into the numba cache (or load it): one step of a dummy group."""
    n = 2  # the layout of FullOrderSystem.param_vector: 7 scalars, C, K, G (n x n), B, A (n)
    ns, npar = 2 * n + 2, 7 + 3 * n * n + 2 * n
    P = np.zeros((npar, LANES))
    P[4], P[5] = 1.0, 1.0  # NES on, unit time scale
    status, t_stop = np.zeros(LANES, np.int64), np.zeros(LANES)
    escape_lanes4(P, np.zeros((2, ns, LANES)), np.zeros((ns, LANES)), 0.1, 1, 1.0, status, t_stop)

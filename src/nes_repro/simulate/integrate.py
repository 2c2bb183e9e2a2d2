"""Python side of the integrator: batch set-up, validation, :class:`BatchResult` and :func:`simulate`.

The compiled kernel is :func:`nes_repro.simulate.rk4.rk4_batch`; this module checks the
inputs, sizes the output arrays and wraps the results.
"""

from __future__ import annotations

import contextlib
import time as _time
import warnings
from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numba
import numpy as np

from nes_repro._interrupt import raise_if_stopped
from nes_repro.model.errors import IntegrationError, ParameterError
from nes_repro.simulate.full_order import System
from nes_repro.simulate.lanes import escape_runs, has_lanes
from nes_repro.simulate.rk4 import BLOWUP, NONFINITE, rk4_batch

__all__ = [
    "BatchResult",
    "IntegrationError",
    "escape",
    "integrate_batch",
    "simulate",
]


@dataclass(frozen=True, eq=False)
class BatchResult:
    """Output of :func:`integrate_batch` (arrays over runs ``b`` and samples ``k``).

    Attributes
    ----------
    t : (n_batch, n_out) array
        Sample times in the native time unit (NaN after ``n_valid[b]``).
    y : (n_batch, n_out, n_state) array
        Decimated states.
    amp : (n_batch, n_out, 2) array
        ``(r, s)`` at the samples.
    env : (n_batch, n_out, 2) array
        Maxima of ``(r, s)`` over the window ending at each sample (window envelope).
    peak : (n_batch, n_out, n_state) array
        Maxima of ``|y_j|`` over the window ending at each sample.
    status : (n_batch,) int array
        :data:`COMPLETED`, :data:`BLOWUP` or :data:`NONFINITE`.
    t_stop : (n_batch,) array
        Time at which the run ended.
    n_valid : (n_batch,) int array
        Number of stored samples.
    r_max : (n_batch,) array
        Maximum of ``r`` over the whole run.
    dt, bound : (n_batch,) arrays
        Step and amplitude bound used.
    slow_time_factor : (n_batch,) array
        ``tau = slow_time_factor * t``.
    wall_s : float
        Wall-clock time of the kernel call.
    kind : int
        System kind code of the batch.
    """

    t: np.ndarray
    y: np.ndarray
    amp: np.ndarray
    env: np.ndarray
    peak: np.ndarray
    status: np.ndarray
    t_stop: np.ndarray
    n_valid: np.ndarray
    r_max: np.ndarray
    dt: np.ndarray
    bound: np.ndarray
    slow_time_factor: np.ndarray
    wall_s: float
    kind: int = -1

    @property
    def n_batch(self) -> int:
        return self.y.shape[0]

    @property
    def blew_up(self) -> np.ndarray:
        """True where the amplitude bound was exceeded."""
        return self.status == BLOWUP

    def run(self, b: int) -> dict[str, np.ndarray]:
        """Valid samples of run ``b`` as a dict (``t, tau, y, r, s, r_env, s_env, peak``)."""
        n = int(self.n_valid[b])
        t = self.t[b, :n]
        return {
            "t": t,
            "tau": t * self.slow_time_factor[b],
            "y": self.y[b, :n],
            "r": self.amp[b, :n, 0],
            "s": self.amp[b, :n, 1],
            "r_env": self.env[b, :n, 0],
            "s_env": self.env[b, :n, 1],
            "peak": self.peak[b, :n],
        }


def _as_batch(name: str, value, n: int, dtype) -> np.ndarray:
    arr = np.asarray(value, dtype=dtype)
    if arr.ndim == 0:
        arr = np.full(n, arr, dtype=dtype)
    if arr.shape != (n,):
        raise ParameterError(f"{name} must be a scalar or have {n} entries, got shape {arr.shape}")
    return np.require(arr, dtype, ("C", "A", "W"))


@contextlib.contextmanager
def _quiet_compile():
    """Silence numba's note that the kernel's parallel pipeline made no parfor (intended, see rk4)."""
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message=r"(?s).*parallel=True.*no transformation")
        yield


def integrate_batch(
    kind: int,
    params: np.ndarray,
    proj: np.ndarray,
    y0: np.ndarray,
    dt,
    n_steps,
    decim,
    bound=np.inf,
    slow_time_factor=1.0,
) -> BatchResult:
    """Low-level entry point: run the compiled RK4 kernel on a batch.

    Parameters
    ----------
    kind : int
        System kind (:mod:`nes_repro.simulate.full_order`); the same for the whole batch.
    params : (n_batch, n_par) array
        Packed parameter vectors (``System.param_vector()``).
    proj : (n_batch, 4, n_state) or (4, n_state) array
        Envelope projections (``System.projections()``).
    y0 : (n_batch, n_state) array
        Initial states.
    dt, n_steps, decim : scalar or (n_batch,)
        Step, number of steps and decimation (samples every ``decim`` steps).
    bound : scalar or (n_batch,)
        Amplitude bound on ``r``; ``inf`` disables early stop on amplitude.
    slow_time_factor : scalar or (n_batch,)
        Stored for conversion of the sample times to slow time.

    Returns
    -------
    BatchResult

    Raises
    ------
    ParameterError
        On inconsistent shapes, non-finite inputs, ``dt <= 0``, ``n_steps < 1`` or
        ``decim < 1``.
    """
    # one compiled specialisation: every array C-contiguous, aligned and writeable
    # (a read-only broadcast view would otherwise trigger a second compilation)
    req = ("C", "A", "W")
    y0 = np.require(np.atleast_2d(np.asarray(y0, dtype=float)), float, req)
    nb, ns = y0.shape
    params = np.require(np.atleast_2d(np.asarray(params, dtype=float)), float, req)
    if params.shape[0] != nb:
        raise ParameterError(f"params has {params.shape[0]} rows, y0 has {nb}")
    proj = np.asarray(proj, dtype=float)
    if proj.ndim == 2:
        proj = np.broadcast_to(proj, (nb,) + proj.shape)
    proj = np.require(proj, float, req)
    if proj.shape != (nb, 4, ns):
        raise ParameterError(f"proj must have shape {(nb, 4, ns)}, got {proj.shape}")
    for name, arr in (("y0", y0), ("params", params), ("proj", proj)):
        if not np.all(np.isfinite(arr)):
            raise ParameterError(f"{name} has non-finite entries")
    dt = _as_batch("dt", dt, nb, float)
    if not np.all(np.isfinite(dt) & (dt > 0)):
        raise ParameterError(f"dt must be finite and > 0, got {dt}")
    n_steps = _as_batch("n_steps", n_steps, nb, np.int64)
    if np.any(n_steps < 1):
        raise ParameterError(f"n_steps must be >= 1, got {n_steps}")
    decim = _as_batch("decim", decim, nb, np.int64)
    if np.any(decim < 1):
        raise ParameterError(f"decim must be >= 1, got {decim}")
    bound = _as_batch("bound", bound, nb, float)
    if np.any(np.isnan(bound)) or np.any(bound <= 0):
        raise ParameterError(f"bound must be > 0, got {bound}")
    stf = _as_batch("slow_time_factor", slow_time_factor, nb, float)
    n_out = int(np.max(n_steps // decim)) + 2
    out_t = np.full((nb, n_out), np.nan)
    out_y = np.full((nb, n_out, ns), np.nan)
    out_amp = np.full((nb, n_out, 2), np.nan)
    out_env = np.full((nb, n_out, 2), np.nan)
    out_peak = np.full((nb, n_out, ns), np.nan)
    status = np.zeros(nb, dtype=np.int64)
    t_stop = np.zeros(nb)
    n_valid = np.zeros(nb, dtype=np.int64)
    r_max = np.zeros(nb)
    arrays = (params, proj, y0, dt, n_steps, decim, bound)
    outs = (out_t, out_y, out_amp, out_env, out_peak, status, t_stop, n_valid, r_max)
    t0 = _time.perf_counter()
    n_threads = min(nb, max(1, int(numba.config.NUMBA_NUM_THREADS)))
    if n_threads == 1:
        with _quiet_compile():
            rk4_batch(int(kind), *arrays, *outs)
    else:
        # runs are independent: slices of the batch on threads (the kernel releases the
        # GIL); small slices balance runs that stop early against full-horizon ones
        def one(sl: slice) -> None:
            rk4_batch(int(kind), *(a[sl] for a in arrays), *(o[sl] for o in outs))

        step = max(1, nb // (8 * n_threads))
        with _quiet_compile():
            one(slice(0, min(step, nb)))  # compiles (or loads) the kernel once
        with ThreadPoolExecutor(n_threads) as pool:
            list(pool.map(one, [slice(i, min(i + step, nb)) for i in range(step, nb, step)]))
    wall = _time.perf_counter() - t0
    return BatchResult(
        t=out_t,
        y=out_y,
        amp=out_amp,
        env=out_env,
        peak=out_peak,
        status=status,
        t_stop=t_stop,
        n_valid=n_valid,
        r_max=r_max,
        dt=dt,
        bound=bound,
        slow_time_factor=stf,
        wall_s=wall,
        kind=int(kind),
    )


def _prepare(systems, y0, t_end, dt, sample_dt, time: str):
    """The kernel's inputs of a batch: kind, packed parameters, projections, states, steps."""
    raise_if_stopped()  # a batch is where a long run ends promptly on a stop request
    if not isinstance(systems, (list, tuple)):
        systems = [systems]
    if not systems:
        raise ParameterError("no systems given")
    kinds = {s.kind for s in systems}
    if len(kinds) != 1:
        raise ParameterError(f"a batch must contain a single system kind, got {sorted(kinds)}")
    ns = {s.n_state for s in systems}
    if len(ns) != 1:
        raise ParameterError("all systems of a batch must have the same state size")
    nb = len(systems)
    n_state = ns.pop()
    y0 = np.asarray(y0, dtype=float)
    if y0.ndim == 1 and y0.shape == (n_state,):
        y0 = np.broadcast_to(y0, (nb, n_state))
    if y0.shape != (nb, n_state):
        raise ParameterError(f"y0 must have shape {(n_state,)} or {(nb, n_state)}, got {y0.shape}")
    if time not in ("slow", "fast"):
        raise ParameterError(f"time must be 'slow' or 'fast', got {time!r}")
    stf = np.array([s.slow_time_factor for s in systems])
    conv = 1.0 / stf if time == "slow" else np.ones(nb)
    t_end = _as_batch("t_end", t_end, nb, float)
    if not np.all(np.isfinite(t_end) & (t_end > 0)):
        raise ParameterError(f"t_end must be finite and > 0, got {t_end}")
    dt = _as_batch("dt", dt, nb, float)
    if not np.all(np.isfinite(dt) & (dt > 0)):
        raise ParameterError(f"dt must be finite and > 0, got {dt}")
    t_fast = t_end * conv
    n_steps = np.maximum(1, np.round(t_fast / dt)).astype(np.int64)
    if sample_dt is None:
        decim = np.maximum(1, n_steps // 2000)
    else:
        sdt = _as_batch("sample_dt", sample_dt, nb, float)
        if not np.all(np.isfinite(sdt) & (sdt > 0)):
            raise ParameterError(f"sample_dt must be finite and > 0, got {sdt}")
        decim = np.maximum(1, np.round(sdt * conv / dt)).astype(np.int64)
    params = np.array([s.param_vector() for s in systems])
    proj = np.array([s.projections() for s in systems])
    return systems[0].kind, params, proj, y0, dt, n_steps, decim, stf


def simulate(
    systems: System | Sequence[System],
    y0: np.ndarray,
    t_end: float | Sequence[float],
    dt: float | Sequence[float],
    sample_dt: float | Sequence[float] | None = None,
    bound: float | Sequence[float] = np.inf,
    time: str = "slow",
    raise_on_nonfinite: bool = True,
) -> BatchResult:
    """Integrate one system or a batch of systems of the same kind.

    Parameters
    ----------
    systems : System or sequence of System
        All of the same kind and state size.
    y0 : (n_state,) or (n_batch, n_state) array
        Initial state(s).
    t_end : float or sequence
        Horizon, in slow time ``tau`` if ``time == "slow"`` (default) or in the native
        fast time of the systems if ``time == "fast"``.
    dt : float or sequence
        RK4 step in the native fast time (``T`` for the slow flow, ``t`` for the
        full-order system, ``sigma = tau/eps_hat`` for the normal form).  No default: the
        step is the caller's, with its convergence evidence (the limit searches take theirs
        from :data:`nes_repro.simulate.limit_search.DEFAULT_DT`, the pipeline from its config).
    sample_dt : float or sequence, optional
        Sampling interval of the output in the same unit as ``t_end`` (rounded to a
        multiple of ``dt``); default: ~2000 samples over the horizon.
    bound : float or sequence
        Amplitude bound on ``r`` for early stop (``inf``: none).
    time : {"slow", "fast"}
        Unit of ``t_end`` and ``sample_dt``.
    raise_on_nonfinite : bool
        Raise :class:`IntegrationError` if any run ends with status
        :data:`NONFINITE`.

    Returns
    -------
    BatchResult
        Sample times are in the native fast time; ``BatchResult.run(b)["tau"]`` gives
        slow time.
    """
    kind, params, proj, y0, dt, n_steps, decim, stf = _prepare(systems, y0, t_end, dt, sample_dt, time)
    res = integrate_batch(kind, params, proj, y0, dt, n_steps, decim, bound, stf)
    if raise_on_nonfinite and np.any(res.status == NONFINITE):
        b = int(np.flatnonzero(res.status == NONFINITE)[0])
        raise IntegrationError(
            f"run {b}: the state became non-finite at t={res.t_stop[b]:.6g} "
            f"(native time) before reaching the amplitude bound {res.bound[b]:.6g}; "
            f"reduce dt (={res.dt[b]:.6g}) or lower the bound"
        )
    return res


def escape(
    systems: Sequence[System],
    y0: np.ndarray,
    t_end: float,
    dt: float,
    bound: float,
    time: str = "slow",
) -> tuple[np.ndarray, np.ndarray]:
    """Status and stop time of each run of a batch: all a limit search asks of it.

    The same integration as :func:`simulate` with one sample at the horizon, without the
    samples: four full-order runs at a time in lockstep lanes where the batch allows it
    (:mod:`nes_repro.simulate.lanes`), else the serial kernel, with the same numbers
    either way.

    Parameters
    ----------
    systems, y0, t_end, dt, time
        As :func:`simulate`.
    bound : float
        Amplitude bound on ``r``, > 0.

    Returns
    -------
    (status, t_stop) : (n_batch,) arrays
        :data:`~nes_repro.simulate.rk4.COMPLETED`, :data:`BLOWUP` or :data:`NONFINITE`, and
        the native time at which each run ended.
    """
    kind, params, proj, y0, dt, n_steps, _, stf = _prepare(systems, y0, t_end, dt, None, time)
    bnd = _as_batch("bound", bound, y0.shape[0], float)
    if np.any(np.isnan(bnd)) or np.any(bnd <= 0):
        raise ParameterError(f"bound must be > 0, got {bnd}")
    if has_lanes(kind, params, dt, n_steps, bnd) and np.all(np.isfinite(y0)) and np.all(np.isfinite(params)):
        return escape_runs(params, proj, np.ascontiguousarray(y0, dtype=float), dt[0], n_steps[0], bnd[0])
    res = integrate_batch(kind, params, proj, y0, dt, n_steps, n_steps, bnd, stf)
    return res.status, res.t_stop

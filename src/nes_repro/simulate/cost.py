"""Work estimate of a run before it starts, and the refusal of runs that would take hours.

A fixed-step RK4 run of horizon ``t_end`` (slow time ``tau``) with step ``dt`` (native
fast time) takes ``t_end / (f dt)`` steps, where ``tau = f t`` is the system's slow-time
factor: ``f = eps`` for the slow flow (fast time ``T = omega t``), ``f = eps omega`` for
the full-order system (wing time ``t``), ``f = eps_hat`` for the normal form
(eq:vepsh).  The work is therefore proportional to ``1/eps``, to the horizon and to
``1/dt``; at ``eps = 1e-9`` a ``limit full`` is 5 x 10^6 times the default run.

The estimated wall time is

    n_runs x steps per run x cost of one RK4 step of the compiled kernel,

an upper bound: every run is counted over its whole horizon (harmful runs stop early
at the amplitude bound) and on one thread (the kernel runs a batch in parallel when
``NUMBA_NUM_THREADS > 1``).  The cost per step is a documented constant, not a timing
taken at start, so the refusal is immediate and deterministic.

Measured here (``benchmarks/step_cost.py`` re-measures and prints the ratio to these
constants): 2 cores shared by other jobs (load ~2.3), ``NUMBA_NUM_THREADS=1``, 2e6 steps
of one run, 2026-12-15: complex slow flow 66-77 ns, radial slow flow 73-118 ns,
full-order with N = 1, 2, 3 primary DOF 72, 99-117, 202 ns per step.  The constants
below round these up: :data:`SLOW_STEP_S` for the slow flow and the normal form, and
``FULL_STEP_S[0] + FULL_STEP_S[1] N^2`` for the full-order system (the N x N
mass/damping/stiffness products dominate as N grows).

The constants are for this machine as it usually runs (a few jobs on its 2 cores); with
many jobs sharing the cores the wall time grows with the share lost: the benchmark
measured 1.4-2.2 times the constants at load ~12, and once 8-14 times at load ~10 while
the kernel was being reworked (recompiled) by another job.  The estimate stays
deterministic on purpose: the same command is refused or run whatever the load.

The number of simulations of a limit search is that of the unseeded protocol (coarse
scan, bisection of one scan cell, verification scan: :func:`limit_simulations`); the
seeded search of :mod:`nes_repro.simulate.seeded_search` usually needs fewer, and a
seeded search that falls back to the scan needs at most a few tens more.

A run estimated above :data:`MAX_SECONDS` (10 minutes) is refused with a one-line
:class:`~nes_repro.model.errors.ParameterError` naming the estimate and the option that
drives it, unless ``force`` is set.  Independently, a run that would store more than
:data:`MAX_SAMPLES` output samples is refused (``force`` or not): its arrays would not
fit in memory.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from nes_repro.model.errors import ParameterError, WorkLimitError

__all__ = [
    "FULL_STEP_S",
    "MAX_SAMPLES",
    "MAX_SECONDS",
    "SLOW_STEP_S",
    "DESIGN_EIGEN_SOLVES",
    "EIG_S",
    "HOPF_EIGEN_SOLVES",
    "EigenEstimate",
    "WorkEstimate",
    "eigen_cost_s",
    "bisection_rounds",
    "check_samples",
    "check_work",
    "estimate_limit",
    "estimate_runs",
    "format_duration",
    "limit_simulations",
    "step_cost_s",
    "steps_per_run",
]

#: Seconds per RK4 step of the slow flow (either variant) and of the normal form.
SLOW_STEP_S = 120e-9
#: Seconds per RK4 step of the full-order system: ``FULL_STEP_S[0] + FULL_STEP_S[1] N^2``.
FULL_STEP_S = (60e-9, 16e-9)
#: Runs estimated above this wall time (seconds) are refused unless forced.
MAX_SECONDS = 600.0
#: Largest number of stored output samples of one run (memory guard, not forceable).
MAX_SAMPLES = 1_000_000


def step_cost_s(system: str, n_dof: int = 2) -> float:
    """Documented cost (s) of one RK4 step of ``system`` with ``n_dof`` primary DOF.

    Parameters
    ----------
    system : {"slow", "normal-form", "full"}
    n_dof : int
        Number of DOF of the primary structure (full-order system only).
    """
    if system in ("slow", "normal-form"):
        return SLOW_STEP_S
    if system == "full":
        if n_dof < 1:
            raise ParameterError(f"n_dof must be >= 1, got {n_dof!r}")
        return FULL_STEP_S[0] + FULL_STEP_S[1] * n_dof**2
    raise ParameterError(f"system must be 'slow', 'normal-form' or 'full', got {system!r}")


def steps_per_run(t_end: float, dt: float, slow_time_factor: float) -> float:
    """RK4 steps of one run: ``t_end / (slow_time_factor dt)`` (a float: it may be huge).

    ``t_end`` is in slow time ``tau``, ``dt`` in the native fast time and
    ``tau = slow_time_factor * t`` (``eps`` slow flow, ``eps omega`` full order,
    ``eps_hat`` normal form).
    """
    for name, v in (("t_end", t_end), ("dt", dt), ("slow_time_factor", slow_time_factor)):
        if not (math.isfinite(v) and v > 0):
            raise ParameterError(f"{name} must be finite and > 0, got {v!r}")
    return max(1.0, t_end / (slow_time_factor * dt))


def bisection_rounds(lo: float, hi: float, n_scan: int, rtol: float, points_per_round: int = 1) -> int:
    """Refinement rounds of :func:`~nes_repro.simulate.limit_search.search_limit`.

    The first transition is bracketed by one cell ``(hi - lo)/(n_scan - 1)`` of the scan
    and each round divides the bracket by ``points_per_round + 1`` until it is narrower
    than ``rtol`` times its lower end, taken as the middle of the range ``(lo + hi)/2``
    (the transition is not known beforehand).
    """
    cell = (hi - lo) / (n_scan - 1)
    target = rtol * 0.5 * (lo + hi)
    if not (cell > 0 and target > 0):
        raise ParameterError(f"invalid scan range [{lo}, {hi}] or rtol={rtol!r}")
    if cell <= target:
        return 0
    return math.ceil(math.log(cell / target) / math.log(points_per_round + 1))


def limit_simulations(settings, lo: float, hi: float) -> int:
    """Simulations of one limit search: scan + refinement rounds + dense local check (its
    cells and the two round-off probes) + verification scan.

    Range extensions of the scan (when the range holds no transition) are not counted;
    each adds ``n_scan`` simulations. Points the dense check shares with the bracket or the
    verification are counted twice (an upper bound).
    """
    rounds = bisection_rounds(lo, hi, settings.n_scan, settings.rtol, settings.points_per_round)
    local = 2 * settings.n_dense + 2
    return settings.n_scan + rounds * settings.points_per_round + local + settings.n_verify


@dataclass(frozen=True)
class WorkEstimate:
    """Estimated work of a command.

    Attributes
    ----------
    n_runs : int
        Simulations (each over its whole horizon).
    steps_per_run : float
        RK4 steps of one simulation.
    step_s : float
        Cost of one step (s), :func:`step_cost_s`.
    formula : str
        How ``steps_per_run`` follows from the options (for the message).
    driver : str
        The option that drives the estimate (named in the refusal).
    driver_value : float, optional
        Its value.
    """

    n_runs: int
    steps_per_run: float
    step_s: float
    formula: str = "t_end/(eps dt)"
    driver: str = "--eps"
    driver_value: float | None = None

    @property
    def seconds(self) -> float:
        """Estimated wall time (one thread, every run over its whole horizon)."""
        return self.n_runs * self.steps_per_run * self.step_s

    @property
    def remedy(self) -> str:
        """What a refusal advises: the option that drives the work."""
        return f"change {self.driver}"

    def describe(self) -> str:
        """``~T: n runs x steps RK4 steps (formula) x cost/step``."""
        return (
            f"~{format_duration(self.seconds)} here: {self.n_runs} simulation(s) x "
            f"{self.steps_per_run:.3g} RK4 steps ({self.formula}) x {self.step_s * 1e9:.0f} ns/step"
        )


#: Cost (s) of one dense eigen-solve of the ``2N x 2N`` state matrix with its eigenvectors:
#: an overhead plus LAPACK's cubic term, ``EIG_S[0] + EIG_S[1] (2N)^3`` (measured on this
#: machine, CPU time: N = 2: 22 us, N = 40: 2.7 ms, N = 100: 48 ms, N = 200: 0.46 s).
EIG_S = (2e-5, 7e-9)
#: Eigen-solves of one design by the theory (the Hopf scan, the inversions of eq:rhodef along
#: the two limit curves over 61 mu, the premises): 2350 to 4230 measured on the shipped
#: structures, counted here as the most.
DESIGN_EIGEN_SOLVES = 4500
#: Eigen-solves of the Hopf point alone (its 401-point scan and the refinement): 411 to 413.
HOPF_EIGEN_SOLVES = 450


def eigen_cost_s(n_dof: int) -> float:
    """Estimated cost (s) of one eigen-solve of the state matrix of an ``n_dof`` structure."""
    return EIG_S[0] + EIG_S[1] * (2 * int(n_dof)) ** 3


@dataclass(frozen=True)
class EigenEstimate:
    """Estimated eigen-solves of a command (:func:`check_work` takes it like a
    :class:`WorkEstimate`): a structure with many DOF is dear before any simulation."""

    n_solves: int
    n_dof: int
    driver: str = "the structure's size"
    driver_value: float | None = None

    @property
    def seconds(self) -> float:
        return self.n_solves * eigen_cost_s(self.n_dof)

    @property
    def remedy(self) -> str:
        """What a refusal advises: the cubic cost is the model's size."""
        return "reduce the model"

    def describe(self) -> str:
        """``~T: n eigen-solves of the 2N x 2N state matrix x cost``."""
        m = 2 * self.n_dof
        return (
            f"~{format_duration(self.seconds)} here: {self.n_solves} eigen-solves of the {m}x{m} "
            f"state matrix ({self.n_dof} DOF) x {eigen_cost_s(self.n_dof) * 1e3:.3g} ms"
        )


def format_duration(s: float) -> str:
    """A wall time for a message: ``"42 s"``, ``"7 min"``, ``"1.5 h"``, ``"3 days"``, ``"forever"``."""
    if not math.isfinite(s):
        return "forever"
    if s < 120:
        return f"{s:.0f} s"
    if s < 7200:
        return f"{s / 60:.0f} min"
    if s < 2 * 86400:
        return f"{s / 3600:.1f} h"
    if s < 2 * 3.156e7:
        return f"{s / 86400:.0f} days"
    return f"{s / 3.156e7:.2g} years"


def _driver(ratios: dict[str, float]) -> str:
    """The option whose value is furthest (in the costly direction) from its default."""
    return max(ratios, key=lambda k: ratios[k])


def estimate_runs(
    system: str,
    *,
    t_end: float,
    dt: float,
    slow_time_factor: float,
    n_runs: int = 1,
    n_dof: int = 2,
    defaults: dict[str, float] | None = None,
    values: dict[str, float] | None = None,
) -> WorkEstimate:
    """Work of ``n_runs`` runs of ``system`` with the same horizon and step.

    Parameters
    ----------
    system : {"slow", "normal-form", "full"}
    t_end, dt, slow_time_factor : float
        See :func:`steps_per_run`.
    n_runs, n_dof : int
    defaults, values : dict, optional
        Default and actual value of the options that set the work, keyed by option name
        (``{"--eps": 0.005, "--t-end": 200, "--dt": 0.05}``); the option with the largest
        cost ratio ``value/default`` (``default/value`` for ``--eps``, ``--dt`` and
        ``--eps-hat``, which make runs longer as they shrink) is the named driver.
    """
    steps = steps_per_run(t_end, dt, slow_time_factor)
    formula = {
        "slow": "t_end/(eps dt)",
        "full": "t_end/(eps omega dt)",
        "normal-form": "t_end/(eps_hat dt)",
    }.get(system, "t_end/(f dt)")
    driver = "--eps"
    values = values or {}
    if defaults:
        inverse = ("--eps", "--dt", "--eps-hat", "--rtol")
        ratios = {}
        for k, d in defaults.items():
            v = values.get(k)
            if v is None or not (v > 0 and d > 0):
                continue
            ratios[k] = d / v if k in inverse else v / d
        if ratios:
            driver = _driver(ratios)
    return WorkEstimate(n_runs, steps, step_cost_s(system, n_dof), formula, driver, values.get(driver))


def estimate_limit(
    system: str,
    settings,
    lo: float,
    hi: float,
    slow_time_factor: float,
    n_dof: int = 2,
    n_searches: int = 1,
    values: dict[str, float] | None = None,
) -> WorkEstimate:
    """Work of ``n_searches`` limit searches of ``system`` on the scan range ``[lo, hi]``.

    ``settings`` is a :class:`~nes_repro.simulate.limit_search.LimitSettings`;
    ``values`` the actual ``--eps``.  The named driver is the option with the largest
    cost ratio against the defaults of :class:`LimitSettings` (``--eps`` against 0.005):
    ``--t-end``, ``--dt`` and ``--eps`` act on the steps per run, ``--n-scan``,
    ``--n-verify``, ``--points-per-round`` and ``--rtol`` on the number of runs (each by
    the runs it adds: :func:`limit_simulations` with that option alone changed).
    """
    from nes_repro.simulate.limit_search import LimitSettings

    d = LimitSettings()
    n = n_searches * limit_simulations(settings, lo, hi)
    n_default = limit_simulations(d, lo, hi)
    est = estimate_runs(
        system,
        t_end=settings.t_end,
        dt=settings.dt,
        slow_time_factor=slow_time_factor,
        n_runs=n,
        n_dof=n_dof,
        defaults={"--t-end": d.t_end, "--dt": d.dt, "--eps": 0.005},
        values={"--t-end": settings.t_end, "--dt": settings.dt, **(values or {})},
    )
    ratios = {est.driver: _ratio(est.driver, values or {}, settings, d)}
    for opt, field in _COUNT_OPTIONS.items():
        alone = replace(d, **{field: getattr(settings, field)})
        ratios[opt] = limit_simulations(alone, lo, hi) / n_default
    driver = _driver(ratios)
    if driver != est.driver:
        est = replace(est, driver=driver, driver_value=getattr(settings, _COUNT_OPTIONS[driver]))
    return est


#: Options of ``limit`` that set the number of simulations, and their LimitSettings field.
_COUNT_OPTIONS = {
    "--n-scan": "n_scan",
    "--n-verify": "n_verify",
    "--n-dense": "n_dense",
    "--points-per-round": "points_per_round",
    "--rtol": "rtol",
}


def _ratio(opt: str, values: dict[str, float], settings, d) -> float:
    """Cost ratio of one of ``--eps``, ``--t-end``, ``--dt`` against its default."""
    if opt == "--t-end":
        return settings.t_end / d.t_end
    if opt == "--dt":
        return d.dt / settings.dt
    eps = values.get("--eps")
    return 0.005 / eps if eps else 1.0


def check_work(estimate: WorkEstimate, force: bool = False, max_seconds: float | None = None) -> None:
    """Raise :class:`WorkLimitError` (a :class:`ParameterError`) if ``estimate`` exceeds
    ``max_seconds`` and not ``force``.

    ``max_seconds`` defaults to :data:`MAX_SECONDS` (read at call time).  The one-line
    message names the estimate, the option that drives it and ``--force``.
    """
    if max_seconds is None:
        max_seconds = MAX_SECONDS
    if force or estimate.seconds <= max_seconds:
        return
    opt = estimate.driver
    named = opt if estimate.driver_value is None else f"{opt} {estimate.driver_value:g}"
    raise WorkLimitError(
        f"{named} makes this run too long: {estimate.describe()}, over the "
        f"{max_seconds / 60:.0f}-minute limit; {estimate.remedy} or pass --force"
    )


def check_samples(n_steps: float, t_end: float, sample_dt: float | None, option: str = "--sample-dt") -> None:
    """Raise :class:`ParameterError` if a run would store more than :data:`MAX_SAMPLES` samples.

    The kernel stores one sample every ``max(1, round(sample_dt/(f dt)))`` steps, so the
    count is ``min(n_steps, t_end/sample_dt)``; ``sample_dt=None`` is the default of
    the command (a few thousand samples).
    """
    if sample_dt is None:
        return
    n = min(n_steps, t_end / sample_dt)
    if n > MAX_SAMPLES:
        raise ParameterError(
            f"{option} {sample_dt:g} would store {n:.3g} samples (> {MAX_SAMPLES:.0e}): "
            f"raise {option} to at least {t_end / MAX_SAMPLES:.3g}"
        )

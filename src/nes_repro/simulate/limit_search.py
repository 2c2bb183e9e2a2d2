"""Numerical mitigation limits: coarse scan + bisection on harmless/harmful (section 3.5).

Definition (sec:predzero): starting from a small perturbation of the trivial solution,
the mitigation limit is the value of rho separating harmless responses (complete
suppression, periodic, SMR) from harmful ones.  For the linear-primary systems searched
here -- the slow flow eq:slowRealSlow2 (or the complex slow flow) and the full-order
system eq:airfiolnodim2a without the primary's cubic terms -- harmful means unbounded
growth, detected by the integrator's early stop when ``|r| > bound_factor * r^LF``.

Protocol (all of it in :class:`LimitSettings`, documented defaults)
-------------------------------------------------------------------
* initial condition: slow flow ``phi1 = r0`` (real), ``phi2 = s0``; full order: the
  critical mode with ``|phi1(0)| = r0`` and the NES moving with the primary
  (:meth:`~nes_repro.simulate.full_order.FullOrderSystem.initial_state`); ``r0 = 1e-3``;
* horizon ``t_end = 100`` slow-time units ``tau``: most harmful runs escape within a few
  relaxation cycles, but those just above a limit escape late, up to tau ~ 65 at the first
  harmful grid value (``benchmarks/escape_times.py``), so the horizon is not cut shorter;
* amplitude bound ``5 r^LF`` (relaxation cycles stay below ``r^inf ~ 1.2 r^LF``);
* RK4 step in fast time: :data:`DEFAULT_DT`, 0.1 for the full order (wing time t) and
  0.5 for the slow flow (fast time T; its step is bounded by its NES variable, not by
  eps, :func:`nes_repro.simulate.slow_flow.rk4_step_limit`);
  :meth:`LimitSettings.for_system` picks the one of a system.
The tests show that doubling the horizon, doubling ``r0``, doubling the bound and
halving the step leave the limit unchanged within the tolerance.

Search
------
With a seed (``settings.seeded`` and ``search_limit(..., seed=...)``; the theory's
``rho^U_eps`` or the previous mu's limit, see :mod:`nes_repro.simulate.limits` and
:func:`nes_repro.pipeline.sweeps.limit_sweep_dataset`) steps 1-2 are replaced by a bracket
around the seed refined on a fixed geometric grid of ratio ``1 + rtol``
(:mod:`nes_repro.simulate.seeded_search`; about half the simulations, and the limit of a
monotone transition independent of the seed); the coarse scan remains the fallback.
Without a seed:

1. coarse scan of ``n_scan`` points on ``[rho_min, rho_max]`` (default
   ``[0.05, 1.5] x rho*_0``, the zeroth-order limit eq:laidNES), extended upward if
   nothing is harmful and downward if everything is;
2. refinement of the *first* harmless -> harmful transition of the scan by bisection
   (or k-section with ``points_per_round`` parallel simulations per round) until the
   bracket ``(rho_limit, rho_harmful)`` is narrower than ``rtol * rho_limit``;
3. the dense local check (:mod:`nes_repro.simulate.local_check`): ``n_dense`` grid cells
   on each side of the bracket and round-off probes of its ends (each nudged by 1e-9
   towards the other);
4. a verification scan of ``n_verify`` points on
   ``[rho_limit (1 - verify_width), rho_harmful (1 + verify_width)]``, outside the dense
   cells.
Any harmless value above a harmful one (in the scan, a refinement round, the dense check or
the verification) sets ``non_monotone``; a probe that disagrees with its end sets
``roundoff_sensitive``. ``band = (low, high)`` is the bracket widened to the cells that
enclose every interleaving and every ambiguous end, the band that Fig. 6 draws as an error
bar (``rho_lo``, ``rho_hi`` of the sweep files) when it is wider than the tolerance.
The returned ``rho_limit`` is always the last harmless value of the refined transition
(path-independent given the scan grid, or the seeded grid).  The oracles are in
:mod:`nes_repro.simulate.oracles` (re-exported here).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from nes_repro._json import to_jsonable
from nes_repro.model.errors import ParameterError
from nes_repro.simulate.local_check import local_check
from nes_repro.simulate.oracles import FullOrderOracle, SlowFlowOracle
from nes_repro.simulate.progress import ProgressBar
from nes_repro.simulate.seeded_search import seeded_bracket

__all__ = [
    "DEFAULT_DT",
    "RTOL_MAX",
    "RTOL_MIN",
    "VARIANTS",
    "LimitSettings",
    "LimitResult",
    "SearchOutcome",
    "SlowFlowOracle",
    "FullOrderOracle",
    "search_limit",
]


#: Default RK4 step of each system, in its native fast time (the one place it is written):
#: the full order in wing time ``t``, 1/23 of the fastest period a search meets (the NES at
#: the amplitude bound), whose limits move by at most one grid cell under halving outside
#: interleaved bands, as those of the step 0.05 do (benchmarks/step_convergence.py,
#: docs/engine.md); the slow flow in fast time ``T``, stable below ~1.6 at every mu and with
#: limits unchanged under halving.
DEFAULT_DT = {"slow": 0.5, "full": 0.1}


#: Largest relative tolerance of a limit search: a bracket over 10 % of the limit is no limit.
RTOL_MAX = 0.1

#: Smallest relative tolerance: the search grid of ratio ``1 + rtol`` and the bisection of a
#: bracket must stay resolvable in double precision (below, a search never ends).
RTOL_MIN = 1e-10

#: Slow-flow variants of a search (:class:`LimitSettings` ``variant``).
VARIANTS = ("radial", "complex")


def _option(default: Any, help: str, **extra: Any) -> Any:
    """A field that a command-line option sets: its help text in ``metadata``.

    ``help`` may hold ``{default}`` (formatted with the field's value in the settings the
    command line starts from); ``extra`` goes to the metadata too (``choices``).  The
    options are registered by :func:`nes_repro.cli.options.add_field_options`.
    """
    return field(default=default, metadata={"help": help, **extra})


@dataclass(frozen=True)
class LimitSettings:
    """Protocol of a mitigation-limit search (see the module docstring).

    Attributes
    ----------
    t_end : float
        Horizon in slow time ``tau = eps omega t``.
    r0, s0 : float
        Initial ``|phi1|`` and (slow flow only) ``|phi2|``.
    bound_factor : float
        Harmful when ``|r| > bound_factor * r^LF``.
    dt : float
        RK4 step in the native fast time (``T`` slow flow, ``t`` full order).
    rtol : float
        Relative tolerance on rho: final bracket width ``<= rtol * rho_limit``.
    n_scan : int
        Points of the coarse scan.
    rho_min, rho_max : float, optional
        Scan range (default ``[0.05, 1.5] x rho*_0``).
    n_verify : int
        Points of the verification scan (0 disables it); those within the dense local
        check are not simulated again.
    verify_width : float
        Relative half-width of the verification scan.
    n_dense : int
        Grid cells (ratio ``1 + rtol``) simulated on each side of the final bracket by the
        dense local check, with the round-off probes of its ends
        (:mod:`nes_repro.simulate.local_check`); a limit is monotone only after it.
    points_per_round : int
        Simulations per refinement round (1 = bisection).
    variant : {"radial", "complex"}
        Slow-flow variant (``"radial"`` = eq:slowRealSlow2, as in Fig. 6).
    max_extend : int
        Maximum number of range extensions of the coarse scan.
    seeded : bool
        Use the seed given to :func:`search_limit` (theory or neighbouring limit, see
        :mod:`nes_repro.simulate.seeded_search`) instead of the coarse scan; False
        restores the unseeded scan + bisection.
    seed_width : float
        Relative half-width of the first seeded bracket.
    """

    t_end: float = _option(100.0, "horizon in slow time tau (default {default:g})")
    r0: float = _option(1e-3, "initial |phi1| (default {default:g})")
    s0: float = 0.0
    bound_factor: float = _option(5.0, "harmful when |r| > factor * r^LF (default {default:g})")
    dt: float = _option(DEFAULT_DT["full"], "RK4 step in fast time (default {default:g})")
    rtol: float = _option(1e-3, "relative tolerance on rho (default {default:g})")
    n_scan: int = _option(16, "coarse-scan points (default {default})")
    rho_min: float | None = _option(None, "scan start")
    rho_max: float | None = _option(None, "scan end")
    n_verify: int = _option(8, "verification-scan points (default {default})")
    verify_width: float = 0.05
    n_dense: int = _option(
        3, "grid cells of the dense local check on each side of the limit (default {default})"
    )
    points_per_round: int = _option(1, "parallel simulations per refinement round (default {default})")
    variant: str = _option(
        "radial", "slow-flow variant (default {default} = eq:slowRealSlow2)", choices=VARIANTS
    )
    max_extend: int = 4
    seeded: bool = True
    seed_width: float = 0.02

    @classmethod
    def for_system(cls, system: str, **overrides) -> LimitSettings:
        """The settings of ``system`` (its :data:`DEFAULT_DT` unless ``dt`` is given).

        Parameters
        ----------
        system : {"slow", "full"}
        **overrides
            Any field of :class:`LimitSettings`; an unknown name is a
            :class:`~nes_repro.model.errors.ParameterError` naming it.
        """
        if system not in DEFAULT_DT:
            raise ParameterError(f"system must be 'slow' or 'full', got {system!r}")
        unknown = sorted(set(overrides) - set(cls.__dataclass_fields__))
        if unknown:
            raise ParameterError(f"unknown limit-search setting(s) {', '.join(unknown)}")
        return cls(**{"dt": DEFAULT_DT[system], **overrides})

    def __post_init__(self) -> None:
        for name in ("t_end", "r0", "bound_factor", "dt", "rtol", "verify_width", "seed_width"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise ParameterError(f"{name} must be a finite number > 0, got {v!r}")
        for name, top in (("rtol", RTOL_MAX), ("verify_width", 1.0), ("seed_width", 1.0)):
            if (v := getattr(self, name)) >= top:  # fractions of the limit
                raise ParameterError(f"{name} must be < {top:g} (a fraction of the limit), got {v!r}")
        if not (math.isfinite(self.s0) and self.s0 >= 0):
            raise ParameterError(f"s0 must be >= 0, got {self.s0!r}")
        if self.bound_factor <= 1:
            raise ParameterError(f"bound_factor must be > 1, got {self.bound_factor!r}")
        if self.rtol < RTOL_MIN:
            raise ParameterError(
                f"rtol {self.rtol!r} is below the resolvable {RTOL_MIN:g} (double precision)"
            )
        for name, low in (
            ("n_scan", 3),
            ("n_verify", 0),
            ("n_dense", 1),
            ("points_per_round", 1),
            ("max_extend", 0),
        ):
            if (v := getattr(self, name)) < low:
                raise ParameterError(f"{name} must be >= {low}, got {v!r}")
        if self.variant not in VARIANTS:
            raise ParameterError(f"variant must be 'radial' or 'complex', got {self.variant!r}")
        for name in ("rho_min", "rho_max"):
            v = getattr(self, name)
            if v is not None and not math.isfinite(v):
                raise ParameterError(f"{name} must be finite, got {v!r}")
        if self.rho_min is not None and self.rho_max is not None and not self.rho_min < self.rho_max:
            raise ParameterError(f"rho_min must be < rho_max, got {self.rho_min!r} >= {self.rho_max!r}")


@dataclass(frozen=True)
class SearchOutcome:
    """Outcome of :func:`search_limit`: the refined transition of one oracle.

    Attributes
    ----------
    rho_limit : float
        Last harmless rho of the refined first transition (nan if none found).
    rho_harmful : float
        First harmful rho of that bracket (nan if none found).
    non_monotone : bool
        A harmless value was found above a harmful one.
    roundoff_sensitive : bool
        A round-off probe of a bracket end gave the other verdict.
    band : (float, float)
        ``(low, high)``, the bracket widened by the dense local check
        (:func:`nes_repro.simulate.local_check.decide_band`); ``(nan, nan)`` when no
        transition was found.
    scan_rho, scan_harmful : tuples
        All simulated points, in order of simulation.
    message : str
        Diagnostics (range extensions, no transition found, ...).
    """

    rho_limit: float
    rho_harmful: float
    non_monotone: bool
    roundoff_sensitive: bool
    band: tuple[float, float]
    scan_rho: tuple[float, ...]
    scan_harmful: tuple[bool, ...]
    message: str = ""

    @property
    def n_simulations(self) -> int:
        """Number of simulations the search ran."""
        return len(self.scan_rho)


@dataclass(frozen=True)
class LimitResult:
    """Outcome of :func:`~nes_repro.simulate.limits.mitigation_limit`.

    Attributes
    ----------
    rho_limit : float
        Last harmless rho of the refined first transition (nan if none found).
    rho_harmful : float
        First harmful rho of that bracket.
    sigma_limit : float
        The bifurcation parameter ``sigma`` of the structure at ``rho_limit`` (eq:rhodef
        inverted on the eigenvalue curve; Theta for the wing), nan when the curve does not
        reach it.
    parameter_name : str
        Name of ``sigma`` in the structure (``"Theta"`` for the wing).
    tolerance : float
        Absolute tolerance ``rtol * rho_limit`` reached by the bracket.
    non_monotone : bool
        A harmless value was found above a harmful one.
    roundoff_sensitive : bool
        A round-off probe of a bracket end (nudged by 1e-9 towards the other) gave the other verdict:
        the limit's cell can differ on another machine; the band covers it.
    band : (float, float)
        ``(low, high)``: the rho interval the limit is known within, the refined bracket
        ``[rho_limit, rho_harmful]`` widened to the grid cells that enclose every
        harmless/harmful interleaving and every ambiguous end found by the dense local
        check (:func:`nes_repro.simulate.local_check.decide_band`); ``(nan, nan)`` when no
        transition was found.
    n_simulations : int
    wall_s : float
    scan_rho, scan_harmful : tuples
        All simulated points, in order of simulation.
    system : str
        ``"slow"``, ``"full"`` or ``"scipy"``.
    eps, mu : float
    settings : LimitSettings
    message : str
        Diagnostics (range extensions, no transition found, ...).
    """

    rho_limit: float
    rho_harmful: float
    sigma_limit: float
    parameter_name: str
    tolerance: float
    non_monotone: bool
    band: tuple[float, float]
    n_simulations: int
    wall_s: float
    scan_rho: tuple[float, ...]
    scan_harmful: tuple[bool, ...]
    system: str
    eps: float
    mu: float
    settings: LimitSettings
    message: str = ""
    roundoff_sensitive: bool = False

    def to_json(self) -> dict[str, Any]:
        """JSON-ready dict of every field (``settings`` nested, non-finite floats as ``None``).

        Returns
        -------
        dict
            Plain ``float``, ``int``, ``bool``, ``str``, ``None``, lists and dicts only.
        """
        return to_jsonable(asdict(self))


# --------------------------------------------------------------------------------------
# Search
# --------------------------------------------------------------------------------------


def search_limit(
    oracle: Callable[[Sequence[float]], np.ndarray],
    rho_min: float,
    rho_max: float,
    settings: LimitSettings,
    progress: bool | None = None,
    seed: float | None = None,
) -> SearchOutcome:
    """Bracket the harmless -> harmful transition of ``oracle``, then verify it.

    Parameters
    ----------
    oracle : callable
        ``oracle(rhos) -> bool array`` (True = harmful); called with batches.
    rho_min, rho_max : float
        Initial scan range (seeded: the range the seeded bracket may explore, with
        ``rho_max`` extended as the scan would be when ``max_extend > 0``).
    settings : LimitSettings
    progress : bool, optional
        tqdm progress bar (default: only when stderr is a terminal).
    seed : float, optional
        Guess of the limit; used when ``settings.seeded`` and finite > 0
        (:func:`nes_repro.simulate.seeded_search.seeded_bracket`); the coarse scan
        is the fallback when the seeded bracket finds no transition.

    Returns
    -------
    SearchOutcome
    """
    if not (math.isfinite(rho_min) and math.isfinite(rho_max) and rho_min < rho_max):
        raise ParameterError(f"invalid scan range [{rho_min}, {rho_max}]")
    bar = ProgressBar(progress, "mitigation limit", "sim", leave=False)
    seen_r: list[float] = []
    seen_h: list[bool] = []
    messages: list[str] = []

    def run(rhos) -> np.ndarray:
        rhos = [float(r) for r in rhos]
        h = np.asarray(oracle(rhos), dtype=bool)
        seen_r.extend(rhos)
        seen_h.extend(bool(x) for x in h)
        bar.update(len(rhos))
        return h

    try:
        found = None
        if settings.seeded and seed is not None and math.isfinite(seed) and seed > 0 and rho_min > 0:
            top = rho_max * 3.0**settings.max_extend
            found = seeded_bracket(
                run, seed, rho_min, top, settings.rtol, settings.seed_width, settings.points_per_round
            )
            if found is None:
                messages.append(f"no transition near the seed rho={seed:.6g}; coarse scan")
        if found is None:
            found = _scan_bracket(run, rho_min, rho_max, settings, messages)
        if found is None:
            return SearchOutcome(
                rho_limit=math.nan,
                rho_harmful=math.nan,
                non_monotone=False,
                roundoff_sensitive=False,
                band=(math.nan, math.nan),
                scan_rho=tuple(seen_r),
                scan_harmful=tuple(seen_h),
                message="; ".join(messages) + "; no harmless -> harmful transition found",
            )
        b_lo, b_hi, non_monotone = found
        check = local_check(
            run,
            seen_r,
            seen_h,
            (b_lo, b_hi),
            non_monotone,
            rtol=settings.rtol,
            n_dense=settings.n_dense,
            verify=(settings.n_verify, settings.verify_width),
        )
        return SearchOutcome(
            rho_limit=b_lo,
            rho_harmful=b_hi,
            non_monotone=check.non_monotone,
            roundoff_sensitive=check.roundoff_sensitive,
            band=check.band,
            scan_rho=tuple(seen_r),
            scan_harmful=tuple(seen_h),
            message="; ".join(messages),
        )
    finally:
        bar.close()


def _scan_bracket(run, rho_min: float, rho_max: float, settings: LimitSettings, messages: list):
    """Unseeded coarse scan (with range extensions) + k-section of its first transition.

    Returns ``(b_lo, b_hi, non_monotone)`` or None if no transition was found.
    """
    lo, hi = float(rho_min), float(rho_max)
    for _ext in range(settings.max_extend + 1):
        grid = np.linspace(lo, hi, settings.n_scan)
        harm = run(grid)
        if harm.any() and not harm[0]:
            break
        if not harm.any():
            messages.append(f"no harmful rho in [{lo:.6g}, {hi:.6g}]")
            lo, hi = hi, hi + 2.0 * (hi - lo)
        else:  # harmful already at the lower end
            messages.append(f"harmful at the lower end rho={lo:.6g}")
            span = hi - lo
            hi = lo
            lo = lo - span if lo - span > 0 else lo / 4.0
    else:
        return None
    i1 = int(np.argmax(harm))
    non_monotone = bool(np.any(~harm[i1:]))
    b_lo, b_hi = float(grid[i1 - 1]), float(grid[i1])
    k = settings.points_per_round
    while b_hi - b_lo > settings.rtol * abs(b_lo):
        pts = np.linspace(b_lo, b_hi, k + 2)[1:-1]
        h = run(pts)
        if not h.any():
            b_lo = float(pts[-1])
            continue
        j = int(np.argmax(h))
        if np.any(~h[j:]):
            non_monotone = True
        b_hi = float(pts[j])
        if j > 0:
            b_lo = float(pts[j - 1])
    return b_lo, b_hi, non_monotone

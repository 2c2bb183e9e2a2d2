"""Classification of a simulated response into the four regimes of section 3.4.

The regimes (sec:respregimes) and the criteria used here (also in docs/regimes.md):

``no_mitigation`` (harmful)
    * linear primary (slow flow, eq:airfiolnodim2a): unbounded growth, detected by the
      integrator as ``r`` exceeding the stated amplitude bound (early stop);
    * nonlinear primary (Fig. 4): an LCO whose mean envelope ``r`` over the analysis
      window is at least ``lco_fraction`` (default 0.5) times the one of the no-NES
      reference run.  The two scales are far apart: mitigated responses live on the
      critical manifold (``r = O(r^LF)``), the no-NES LCO at ``r = O(eps^-1/2)``
      because the cubic terms carry ``eps^2`` in the rescaled variables.
    * if neither applies but ``r`` is still growing at the end of the horizon without
      oscillating (``A3 > growth_ratio A1``, no cycle), the response is labelled
      ``no_mitigation`` with ``converged=False``.
``complete_suppression``
    The response decays to the trivial solution: over the analysis window the envelope
    of ``r`` (for full-order runs: of the primary's displacements, see below) is still
    decreasing (``A3 <= decay_ratio A1``) *and* it has fallen below
    ``small_fraction`` (default 5 %) of its maximum over the run.  A decay that is
    still exponential (``A3 < A2 < A1`` with ``ln(A3/A2) <= ln(A2/A1)/2``: not slowing
    down as a convergence to a non-zero envelope would) but not yet below that fraction
    gives the same label with ``converged=False``.  Once ``r`` is below
    ``zero_fraction`` (default 1e-3) of its peak the response is at rest whatever its
    trend: a purely cubic NES keeps a frozen static offset ``w0`` when the primary
    stops (no linear restoring force), and since ``v = x + eps B h`` this leaves a
    constant floor ``O(eps |w0|)`` in the measured ``r`` of the full-order system,
    while the primary itself, ``|x|``, keeps decaying exponentially.  For full-order
    runs the suppression test therefore uses the displacement envelope of the primary
    (``max_j |x_j|``) instead of ``r``.  Only ``r`` (the
    primary's modal amplitude) is used: the relative NES displacement ``s`` of a purely
    cubic NES decays only algebraically once the primary is at rest.
``periodic``
    Constant envelope: the modulation depth ``m = (max - min)/(max + min)`` of both ``r``
    and ``s`` over the analysis window is below ``periodic_modulation`` (default 0.05).
    A modulated response whose modulation is dying out (the second half of the window
    has less than half the modulation of the first) is also periodic (a converging
    spiral), with ``converged=False`` if its modulation is still above the threshold.
``smr``
    Strongly modulated response: sustained modulation above the threshold with at least
    ``min_cycles`` (default 2) complete cycles in the analysis window, a cycle being
    a rise of ``s`` from below 25 % to above 75 % of its range (hysteresis, so ripple is
    never counted).  The diagnostic ``jump_fraction`` (median 25-75 % rise time over
    the mean cycle period) is reported: relaxation oscillations (fast jumps between the
    branches of the critical manifold) have ``jump_fraction << 1``.

The analysis window is the last ``window_fraction`` (default 1/4) of the run, split into
thirds with maxima ``A1, A2, A3`` of ``r``.  For the full-order system, pass the window
envelopes ``r_env, s_env`` of :class:`~nes_repro.simulate.integrate.BatchResult` sampled at least
once per fast period, so that the harmonic ripple of ``s`` is removed.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import NamedTuple

import numpy as np

from nes_repro.model.errors import ParameterError

__all__ = [
    "REGIMES",
    "RegimeCriteria",
    "RegimeResult",
    "classify_response",
    "classify_run",
    "modulation_depth",
    "count_cycles",
]

#: The four regime labels, in order of increasing rho.
REGIMES = ("complete_suppression", "periodic", "smr", "no_mitigation")


@dataclass(frozen=True)
class RegimeCriteria:
    """Thresholds of :func:`classify_response` (see the module docstring).

    None of them is tuned to a particular parameter point: each separates quantities
    that differ by orders of magnitude between the regimes (docs/regimes.md).
    """

    window_fraction: float = 0.25
    small_fraction: float = 0.05
    decay_ratio: float = 0.9
    periodic_modulation: float = 0.05
    min_cycles: int = 2
    lco_fraction: float = 0.5
    growth_ratio: float = 1.5
    zero_fraction: float = 1e-3

    def __post_init__(self) -> None:
        for name in (
            "window_fraction",
            "small_fraction",
            "decay_ratio",
            "periodic_modulation",
            "lco_fraction",
            "zero_fraction",
        ):
            v = getattr(self, name)
            if not (0.0 < v < 1.0):
                raise ParameterError(f"{name} must be in (0, 1), got {v!r}")
        if self.min_cycles < 1:
            raise ParameterError(f"min_cycles must be >= 1, got {self.min_cycles!r}")
        if not self.growth_ratio > 1.0:
            raise ParameterError(f"growth_ratio must be > 1, got {self.growth_ratio!r}")


@dataclass(frozen=True)
class RegimeResult:
    """Outcome of a classification.

    Attributes
    ----------
    regime : str
        One of :data:`REGIMES`.
    reason : str
        Which criterion decided.
    converged : bool
        False when the decision rests on a trend that has not settled within the
        horizon (extend it to confirm).
    r_mean, r_max_window : float
        Mean and maximum of ``r`` over the analysis window.
    modulation_r, modulation_s : float
        Modulation depths over the analysis window.
    n_cycles : int
        Number of complete modulation cycles of ``s`` in the window.
    cycle_period : float
        Mean cycle period (slow time), nan if fewer than two cycles.
    jump_fraction : float
        Median 25-75 % rise time of ``s`` over the cycle period (nan if undefined).
    decay_ratio : float
        ``A3 / A1`` (thirds of the window).
    """

    regime: str
    reason: str
    converged: bool
    r_mean: float
    r_max_window: float
    modulation_r: float
    modulation_s: float
    n_cycles: int
    cycle_period: float
    jump_fraction: float
    decay_ratio: float

    def to_dict(self) -> dict:
        """Plain-dict form (JSON-serialisable)."""
        return asdict(self)


def modulation_depth(x: np.ndarray) -> float:
    """``(max - min) / (max + min)`` of a non-negative signal (0 for an empty one)."""
    x = np.asarray(x, dtype=float)
    if x.size == 0:
        return 0.0
    hi, lo = float(np.max(x)), float(np.min(x))
    return 0.0 if hi + lo <= 0 else (hi - lo) / (hi + lo)


def count_cycles(t: np.ndarray, x: np.ndarray) -> tuple[int, float, float]:
    """Complete rises of ``x`` from below 25 % to above 75 % of its range.

    Returns
    -------
    n : int
        Number of complete cycles (rises after the first one).
    period : float
        Mean time between consecutive rises (nan if fewer than two).
    jump_fraction : float
        Median duration of a rise (last time below 25 % to first time above 75 %)
        divided by ``period`` (nan if undefined).
    """
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    if x.size < 3:
        return 0, math.nan, math.nan
    lo_v, hi_v = float(np.min(x)), float(np.max(x))
    if hi_v <= lo_v:
        return 0, math.nan, math.nan
    lo = lo_v + 0.25 * (hi_v - lo_v)
    hi = lo_v + 0.75 * (hi_v - lo_v)
    state = 0  # 0: unknown, -1: was low, +1: was high
    t_low = math.nan
    rises: list[float] = []
    durations: list[float] = []
    for ti, xi in zip(t, x):
        if xi < lo:
            state = -1
            t_low = ti
        elif xi > hi and state == -1:
            state = 1
            rises.append(ti)
            durations.append(ti - t_low)
    if len(rises) < 2:
        return 0, math.nan, math.nan
    period = float(np.mean(np.diff(rises)))
    return len(rises) - 1, period, float(np.median(durations)) / period


def classify_response(
    tau: np.ndarray,
    r: np.ndarray,
    s: np.ndarray,
    *,
    blew_up: bool = False,
    reference_amplitude: float | None = None,
    rest_amplitude: np.ndarray | None = None,
    criteria: RegimeCriteria = RegimeCriteria(),
) -> RegimeResult:
    """Decide the regime of one simulated response.

    Parameters
    ----------
    tau : (n,) array
        Sample times (slow time; any unit works, only ``cycle_period`` carries it).
    r, s : (n,) arrays
        Envelopes of the slow-flow amplitudes (``|phi1|``, ``|phi2|`` or the
        full-order projections, see :mod:`nes_repro.simulate.full_order`).
    blew_up : bool
        The integrator stopped on the amplitude bound (harmful, linear primary).
    reference_amplitude : float, optional
        Mean ``r`` of the no-NES LCO (nonlinear primary).  Enables the LCO criterion.
    rest_amplitude : (n,) array, optional
        Amplitude that vanishes at the trivial solution, used instead of ``r`` for the
        complete-suppression test (full-order runs: the displacement envelope of the
        primary, see :func:`classify_run`).  Default ``r``.
    criteria : RegimeCriteria

    Returns
    -------
    RegimeResult
    """
    tau, r, s, rest = _finite_samples(tau, r, s, rest_amplitude)
    if blew_up:
        return _result(
            "no_mitigation",
            "amplitude bound exceeded (unbounded growth)",
            True,
            r_max_window=float(np.max(r)) if r.size else math.nan,
        )
    win = _analysis_window(tau, r, s, rest, criteria)
    regime, reason, converged = _decide(win, float(np.max(rest)), reference_amplitude, criteria)
    return _result(regime, reason, converged, **win.stats)


def _finite_samples(tau, r, s, rest_amplitude):
    """The samples where every series is finite, as float arrays of magnitudes."""
    tau = np.asarray(tau, dtype=float)
    r = np.abs(np.asarray(r, dtype=float))
    s = np.abs(np.asarray(s, dtype=float))
    rest = r if rest_amplitude is None else np.abs(np.asarray(rest_amplitude, dtype=float))
    if not (tau.shape == r.shape == s.shape == rest.shape) or tau.ndim != 1:
        raise ParameterError(
            "tau, r, s (and rest_amplitude) must be 1-D arrays of equal length, got "
            f"{tau.shape}, {r.shape}, {s.shape}, {rest.shape}"
        )
    ok = np.isfinite(tau) & np.isfinite(r) & np.isfinite(s) & np.isfinite(rest)
    return tau[ok], r[ok], s[ok], rest[ok]


def _result(regime: str, reason: str, converged: bool, **kw) -> RegimeResult:
    base = dict(
        r_mean=math.nan,
        r_max_window=math.nan,
        modulation_r=math.nan,
        modulation_s=math.nan,
        n_cycles=0,
        cycle_period=math.nan,
        jump_fraction=math.nan,
        decay_ratio=math.nan,
    )
    base.update(kw)
    return RegimeResult(regime=regime, reason=reason, converged=converged, **base)


class _Window(NamedTuple):
    """The analysis window: its series, the maxima of its thirds and the statistics."""

    rw: np.ndarray
    sw: np.ndarray
    A: tuple[float, float, float]  # max of the rest amplitude over each third
    G: tuple[float, float]  # max of r over the first and the last third
    stats: dict


def _analysis_window(tau, r, s, rest, criteria: RegimeCriteria) -> _Window:
    if tau.size < 12:
        raise ParameterError(f"need at least 12 finite samples to classify, got {tau.size}")
    t_end = tau[-1]
    t0 = t_end - criteria.window_fraction * (t_end - tau[0])
    w = tau >= t0
    if np.count_nonzero(w) < 12:
        raise ParameterError("analysis window has fewer than 12 samples; sample more densely")
    tw, rw, sw, aw = tau[w], r[w], s[w], rest[w]
    thirds = np.array_split(np.arange(tw.size), 3)
    A1, A2, A3 = (float(np.max(aw[idx])) for idx in thirds)
    G1, G3 = float(np.max(rw[thirds[0]])), float(np.max(rw[thirds[2]]))
    m_r, m_s = modulation_depth(rw), modulation_depth(sw)
    if max(m_r, m_s) >= criteria.periodic_modulation:
        n_cyc, period, jump = count_cycles(tw, sw)
    else:  # a constant envelope has no cycles (its ripple is not counted)
        n_cyc, period, jump = 0, math.nan, math.nan
    stats = dict(
        r_mean=float(np.mean(rw)),
        r_max_window=float(np.max(rw)),
        modulation_r=m_r,
        modulation_s=m_s,
        n_cycles=n_cyc,
        cycle_period=period,
        jump_fraction=jump,
        decay_ratio=A3 / A1 if A1 > 0 else math.nan,
    )
    return _Window(rw, sw, (A1, A2, A3), (G1, G3), stats)


def _decide(
    win: _Window, r_peak: float, reference_amplitude: float | None, criteria: RegimeCriteria
) -> tuple[str, str, bool]:
    """``(regime, reason, converged)``, the criteria of the module docstring in order."""
    st = win.stats
    A1, A2, A3 = win.A
    G1, G3 = win.G
    n_cyc, jump = st["n_cycles"], st["jump_fraction"]
    if reference_amplitude is not None:
        if not (reference_amplitude > 0 and math.isfinite(reference_amplitude)):
            raise ParameterError(f"reference_amplitude must be > 0, got {float(reference_amplitude)}")
        if st["r_mean"] >= criteria.lco_fraction * reference_amplitude:
            return (
                "no_mitigation",
                f"LCO at {st['r_mean'] / reference_amplitude:.2f} x the no-NES amplitude",
                True,
            )
    if A3 <= criteria.zero_fraction * r_peak:
        return "complete_suppression", "r is at rest (below the zero fraction of its peak)", True
    if A3 <= criteria.decay_ratio * A1:
        if A3 <= criteria.small_fraction * r_peak:
            return "complete_suppression", "r decays and is below the small fraction of its peak", True
        if n_cyc == 0 and A3 < A2 < A1 and math.log(A3 / A2) <= 0.5 * math.log(A2 / A1):
            # exponential (not slowing) decay, not yet small
            return "complete_suppression", "r still decaying exponentially at the end of the horizon", False
    if G3 >= criteria.growth_ratio * G1 and n_cyc == 0:
        return "no_mitigation", "r still growing at the end of the horizon", False
    if max(st["modulation_r"], st["modulation_s"]) < criteria.periodic_modulation:
        return "periodic", "constant envelope", True
    half = win.rw.size // 2
    m1 = max(modulation_depth(win.rw[:half]), modulation_depth(win.sw[:half]))
    m2 = max(modulation_depth(win.rw[half:]), modulation_depth(win.sw[half:]))
    if m2 < 0.5 * m1:
        reason = "modulation dying out (converging to a periodic response)"
        return "periodic", reason, m2 < criteria.periodic_modulation
    if n_cyc >= criteria.min_cycles:
        kind = "relaxation" if (math.isfinite(jump) and jump < 0.25) else "smooth"
        return "smr", f"sustained {kind} modulation, {n_cyc} cycles", True
    return "smr", f"modulated but only {n_cyc} cycles in the window", False


def classify_run(
    res,
    b: int = 0,
    reference_amplitude: float | None = None,
    criteria: RegimeCriteria = RegimeCriteria(),
) -> RegimeResult:
    """:func:`classify_response` on run ``b`` of a :class:`~nes_repro.simulate.integrate.BatchResult`.

    Uses the window envelopes ``r_env``, ``s_env`` and the slow time ``tau``; for a
    full-order run the complete-suppression test uses the displacement envelope of the
    primary, ``max_j peak |x_j|`` (``rest_amplitude``).
    """
    from nes_repro.simulate.rhs import FULL_ORDER
    from nes_repro.simulate.rk4 import BLOWUP, NONFINITE

    st = int(res.status[b])
    if st == NONFINITE:
        raise ParameterError(f"run {b} became non-finite; it cannot be classified")
    run = res.run(b)
    rest = None
    if res.kind == FULL_ORDER:
        n = (run["peak"].shape[1] - 2) // 2
        rest = np.max(run["peak"][1:, :n], axis=1)
    return classify_response(
        run["tau"][1:],
        run["r_env"][1:],
        run["s_env"][1:],
        blew_up=(st == BLOWUP),
        reference_amplitude=reference_amplitude,
        rest_amplitude=rest,
        criteria=criteria,
    )

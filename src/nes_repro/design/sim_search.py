"""The simulated optimum over mu: where the paper's mechanism fails, maximise the simulation.

Each evaluation is a full-order mitigation-limit search
(:func:`nes_repro.design.simulated.simulated_limit`, about 1-2 s on the wing).  The
maximum over ``mu`` is found by a bracketing search:

1. three points around the theory's optimum (``seed``, ``seed -+ h``, ``h`` a quarter of
   the mu range, clipped to it);
2. while an end point is the best, the bracket moves towards it, growing by the golden
   ratio, until the middle point is the best or the end of the range is reached;
3. golden-section refinement of the bracket ``(a, c, b)``, ``f(c) >= f(a), f(b)``.

It stops when the bracket is narrower than ``mu_tolerance`` or when both end values lie
within the middle's, each within the uncertainty of its own and the middle's simulated
limit (the search tolerance, or the interleaving band of a non-monotone transition: the
``uncertainty`` of a point of :func:`~nes_repro.design.simulated.simulated_limit`): the
simulation cannot rank them, and for a concave limit the peak inside such a flat bracket
exceeds the middle by at most a few uncertainties.  One end level with the middle is not
enough: the peak may lie between them, well above both.  Each limit search is seeded with
the nearest simulated limit (a few simulations fewer than the theory's seed where the
theory is off).  The best simulated point is the optimum; its uncertainty is the
bracket in mu and the uncertainty of its limit in rho.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from typing import Any

__all__ = ["MU_TOLERANCE", "N_LIMITS_MAX", "simulated_optimum"]

#: Width of the final mu bracket (absolute): the limit is flat near its maximum, a bracket
#: of 0.02 in mu costs well under the search tolerance in rho on the wing (docs/design.md).
MU_TOLERANCE = 0.02

#: Largest number of limit searches of one optimisation (cost guard and progress total).
N_LIMITS_MAX = 14

_INVPHI = 0.5 * (math.sqrt(5.0) - 1.0)  # 0.618...
_GOLD = 1.0 - _INVPHI  # 0.382...


class _Evaluator:
    """Cache of simulated points; each search seeded with the nearest simulated limit."""

    def __init__(self, sim: Callable[[float, float | None], dict[str, Any]], n_max: int, bar: Any) -> None:
        self.sim, self.n_max, self.bar = sim, n_max, bar
        self.points: dict[float, dict[str, Any]] = {}

    def __call__(self, mu: float) -> float:
        mu = float(mu)
        if mu not in self.points:
            if len(self.points) >= self.n_max:
                return -math.inf
            done = [(abs(m - mu), p["rho"]) for m, p in self.points.items() if p["rho"] is not None]
            seed = min(done)[1] if done else None
            if self.bar is not None:
                self.bar.set_postfix_str(f"mu={mu:.4g}")
            self.points[mu] = self.sim(mu, seed)
            if self.bar is not None:
                self.bar.update(1)
        rho = self.points[mu]["rho"]
        return -math.inf if rho is None else float(rho)

    def unc(self, *mus: float) -> float:
        u = [self.points[m].get("uncertainty") for m in mus if m in self.points]
        return max([x for x in u if x is not None] or [0.0])


def _bracket(f: _Evaluator, lo: float, hi: float, seed: float) -> tuple[float, float, float]:
    """``(a, c, b)`` with ``f(c) >= f(a), f(b)`` (``c`` may be an end of ``[lo, hi]``)."""
    h = 0.25 * (hi - lo)
    c = min(max(seed, lo), hi)
    a, b = max(lo, c - h), min(hi, c + h)
    if a == c:
        c = a + 0.5 * (b - a)
    if b == c:
        c = b - 0.5 * (b - a)
    while True:
        fa, fc, fb = f(a), f(c), f(b)
        if fa > fc and fa >= fb and a > lo:
            a, c, b = max(lo, a - (1.0 + _INVPHI) * (c - a)), a, c
        elif fb > fc and fb > fa and b < hi:
            a, c, b = c, b, min(hi, b + (1.0 + _INVPHI) * (b - c))
        else:
            best = max((fa, a), (fc, c), (fb, b))[1]
            return a, best, b


def _golden(f: _Evaluator, a: float, c: float, b: float, mu_tol: float) -> tuple[float, float, float, str]:
    """Golden-section refinement of the bracket; returns it and why it stopped."""
    while True:
        fa, fc, fb = f(a), f(c), f(b)
        if not math.isfinite(fc):
            return a, c, b, "no simulated limit in the bracket"
        if b - a <= mu_tol:
            return a, c, b, f"bracket narrower than {mu_tol:g} in mu"
        # flat bracket: each end within the uncertainty of itself and the middle.  Two equal
        # points alone do not bound the interior (a concave limit equal at a and c peaks
        # between them); both ends level with c do: the peak then exceeds f(c) by at most
        # (b - a) / min(c - a, b - c) uncertainties.  Each end is judged with its own
        # uncertainty, so a noisy end (an interleaving band at mu -> 0) cannot stop it alone.
        if all(math.isfinite(fe) and fc - fe <= f.unc(c, e) for fe, e in ((fa, a), (fb, b))):
            return a, c, b, "bracket values within the simulated limits' uncertainty"
        if len(f.points) >= f.n_max:
            return a, c, b, f"limit of {f.n_max} searches reached"
        x = c + _GOLD * (b - c) if (b - c) >= (c - a) else c - _GOLD * (c - a)
        fx = f(x)
        if fx > fc:
            a, c, b = (c, x, b) if x > c else (a, x, c)
        elif x > c:
            b = x
        else:
            a = x


def simulated_optimum(
    sim: Callable[[float, float | None], dict[str, Any]],
    lo: float,
    hi: float,
    seed: float,
    mu_tolerance: float = MU_TOLERANCE,
    n_limits_max: int = N_LIMITS_MAX,
    bar: Any = None,
) -> dict[str, Any]:
    """Maximise the simulated mitigation limit over ``mu`` in ``[lo, hi]``.

    Parameters
    ----------
    sim : callable
        ``sim(mu, seed_rho)`` -> a point of :func:`nes_repro.design.simulated.simulated_limit`.
    lo, hi : float
        Search interval of mu.
    seed : float
        Start of the search: the theory's optimum.
    mu_tolerance, n_limits_max : float, int
        Stopping rules (module docstring).
    bar : ProgressBar, optional
        Updated once per limit search.

    Returns
    -------
    dict
        ``mu``, ``rho`` (best simulated point), ``mu_bracket`` (the final bracket),
        ``rho_uncertainty``, ``at_end`` (the best point is an end of ``[lo, hi]``),
        ``stopped`` (why), ``n_limits``, ``n_simulations``, ``wall_s``, ``points``
        (sorted by mu) and ``best`` (the best point).
    """
    t0 = time.perf_counter()
    f = _Evaluator(sim, n_limits_max, bar)
    a, c, b = _bracket(f, lo, hi, seed)
    a, c, b, why = _golden(f, a, c, b, mu_tolerance)
    pts = sorted(f.points.values(), key=lambda p: p["mu"])
    ok = [p for p in pts if p["rho"] is not None]
    best = max(ok, key=lambda p: p["rho"]) if ok else None
    return {
        "mu": None if best is None else best["mu"],
        "rho": None if best is None else best["rho"],
        "mu_bracket": [a, b],
        "rho_uncertainty": None if best is None else best.get("uncertainty"),
        "at_end": best is not None and best["mu"] in (lo, hi),
        "stopped": why,
        "n_limits": len(pts),
        "n_simulations": int(sum(p["n_simulations"] for p in pts)),
        "wall_s": time.perf_counter() - t0,
        "points": pts,
        "best": best,
    }

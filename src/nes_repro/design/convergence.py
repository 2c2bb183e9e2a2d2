"""The step of a design's full-order runs, and the convergence of its simulated answers.

A design's simulations run with the step of the structure's own time scales
(:func:`nes_repro.design.step.full_order_step`, unless ``dt`` is given) and every simulated
limit a design reports is checked by a rerun with the step halved -- and, for a lightly
damped NES (``mu <`` :data:`MU_LIGHT`, whose transients outlast the default horizon), the
horizon doubled (:func:`converge`).  Where the rerun moves the limit by more than the
search tolerance (the larger of ``rtol * rho`` and the band of either search), the whole
answer is recomputed at the finer step and checked again, at most :data:`MAX_HALVINGS`
times; a limit that never settles is reported as unconverged, never as the answer.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

from nes_repro.design.options import DesignOptions
from nes_repro.design.step import full_order_step, initial_amplitude
from nes_repro.model.errors import ParameterError
from nes_repro.theory.reduction import ModalReduction

__all__ = ["MAX_HALVINGS", "MU_LIGHT", "converge", "finer", "points_agree", "structure_step"]

#: Largest number of step halvings of one convergence check (each doubles the work).
MAX_HALVINGS = 3

#: Below this mu the NES is lightly damped: its slow transients are not over within the
#: default horizon (the pipeline's simulated mu start here too, docs/architecture.md).
MU_LIGHT = 0.05

Point = dict[str, Any]


def structure_step(
    red: ModalReduction, options: DesignOptions, mu_range: tuple[float, float]
) -> tuple[DesignOptions, dict[str, Any]]:
    """``options`` with the structure's RK4 step and initial amplitude (unless given), and their record.

    The NES frequency is taken at the ends and the middle of ``mu_range``, so that every
    mu a design simulates uses one step and their limits compare on the same footing.
    The initial amplitude is :func:`~nes_repro.design.step.initial_amplitude`.
    """
    lim = options.limit
    opts = options if "r0" in lim else options.with_limit(r0=initial_amplitude(red)[0])
    rec = {"r0": float(opts.limit["r0"]), "amplitude_scale": 1.0 / math.sqrt(red.alpha)}
    if "dt" in lim:
        return opts, {"dt": float(lim["dt"]), "source": "given", **rec}
    settings = opts.settings()
    lo, hi = mu_range
    st = full_order_step(red, (lo, 0.5 * (lo + hi), hi), settings.bound_factor, settings.r0)
    return opts.with_limit(dt=st.dt), {**st.to_dict(), "source": "structure", **rec}


def finer(options: DesignOptions, mu: float) -> DesignOptions:
    """``options`` with the step halved and, for ``mu < MU_LIGHT``, the horizon doubled.

    Each refinement is a rerun of the previous level: a light NES's horizon doubles at every
    level with its step halved (the work guard refuses a rerun that would cost too much).
    """
    settings = options.settings()
    if mu < MU_LIGHT:
        return options.with_limit(dt=0.5 * settings.dt, t_end=2.0 * settings.t_end)
    return options.with_limit(dt=0.5 * settings.dt)


def points_agree(p: Point, q: Point, rtol: float) -> tuple[bool, float | None, float | None]:
    """Whether two simulated limits agree: ``(agree, q - p, tolerance)``.

    The tolerance is the search's (``rtol * rho``) or the uncertainty (band) of either
    point, whichever is larger.
    """
    if p.get("rho") is None or q.get("rho") is None:
        return False, None, None
    tol = max(rtol * abs(p["rho"]), p.get("uncertainty") or 0.0, q.get("uncertainty") or 0.0)
    delta = float(q["rho"] - p["rho"])
    return abs(delta) <= tol, delta, float(tol)


def _level(options: DesignOptions, p: Point) -> dict[str, Any]:
    s = options.settings()
    return {"dt": s.dt, "t_end": s.t_end, "rho": p.get("rho"), "sigma": p.get("sigma")}


def converge(
    solve: Callable[[DesignOptions, list[Point]], tuple[Any, Point | None]],
    check: Callable[[DesignOptions, Point], Point],
    options: DesignOptions,
) -> tuple[Any, DesignOptions, dict[str, Any]]:
    """Solve at the finest step needed for the answer not to move when the step is halved.

    Parameters
    ----------
    solve : callable
        ``solve(options, known) -> (result, main point)``: the whole answer at the step of
        ``options`` (``known``: points already simulated at that step, to reuse).
    check : callable
        ``check(options, main) -> point``: the main point's limit search at ``options``.
    options : DesignOptions
        The design's options, with ``dt`` set.

    Returns
    -------
    (result, options, record)
        The result at the step where it converged (or the finest tried), its options and
        the record: ``converged`` (True, False, or None when there is no simulated limit to
        check), ``dt`` (the step of the answer), ``levels`` (step, horizon, rho, sigma of
        each search), ``delta``, ``tolerance`` (of the last comparison) and ``reason``.
    """
    rtol = options.settings().rtol
    known: list[Point] = []
    levels: list[dict[str, Any]] = []
    rec: dict[str, Any] = {"converged": None, "dt": None, "delta": None, "tolerance": None, "reason": ""}
    prev: tuple[Any, DesignOptions] | None = None  # the answer of the coarser step

    def failed(reason: str) -> tuple[Any, DesignOptions, dict[str, Any]]:
        assert prev is not None
        dt = prev[1].settings().dt
        return prev[0], prev[1], {**rec, "converged": False, "dt": dt, "reason": reason, "levels": levels}

    for k in range(MAX_HALVINGS):
        try:
            result, main = solve(options, known)
        except ParameterError as err:  # only the work guard refuses a finer step (k > 0)
            if k == 0:
                raise
            return failed(f"the step could not be refined further: {err}")
        if main is None or main.get("rho") is None:
            if k == 0:
                return result, options, {**rec, "reason": "no simulated limit to check", "levels": levels}
            return failed("at the finer step the search found no limit")
        if not levels or levels[-1] != _level(options, main):
            levels.append(_level(options, main))
        fine = finer(options, float(main["mu"]))
        try:
            chk = check(fine, main)
        except ParameterError as err:  # the work guard refuses the check
            prev = (result, options)
            return failed(f"the rerun at half the step was refused: {err}")
        levels.append(_level(fine, chk))
        ok, delta, tol = points_agree(main, chk, rtol)
        rec.update(dt=options.settings().dt, delta=delta, tolerance=tol)
        if ok:
            return result, options, {**rec, "converged": True, "levels": levels}
        prev = (result, options)
        options, known = fine, [chk]
    moved = f"moves by {delta:+.4g} (tolerance {tol:.3g})" if delta is not None else "has no limit"
    return failed(f"the limit at half the step still {moved} after {MAX_HALVINGS} halvings")

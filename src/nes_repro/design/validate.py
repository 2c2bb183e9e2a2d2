"""Full-order validation of a design: the simulated mitigation limit next to the predicted one."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import replace
from typing import Any

import numpy as np

from nes_repro.model.errors import ParameterError
from nes_repro.model.structure import NES, PrimaryStructure
from nes_repro.model.structure_spec import check_mu_range
from nes_repro.simulate.progress import ProgressBar
from nes_repro.theory.reduction import ModalReduction, reduce_system
from nes_repro.theory.scaling_law import rho_eps_U

__all__ = [
    "auto_validation_mu",
    "beyond_range_note",
    "validation_settings",
    "verdict",
    "VALIDATION_KEYS",
    "VALIDATION_TOLERANCE",
]

#: Keys added by ``validate=True``.
VALIDATION_KEYS = (
    "rho_limit_sim",
    "sigma_limit_sim",
    "rho_limit_sim_bracket",
    "sigma_limit_sim_bracket",
    "validation",
)


# --------------------------------------------------------------------------------------
# Full-order validation
# --------------------------------------------------------------------------------------


#: Relative deviation ``|rho_sim - rho_pred| / rho_pred`` below which the simulation
#: confirms the predicted limit.
VALIDATION_TOLERANCE = 0.05


def _f(x: Any) -> float | None:
    """JSON-safe float (``None`` for nan/inf/None)."""
    if x is None:
        return None
    x = float(x)
    return x if math.isfinite(x) else None


def _sigma(red: ModalReduction, rho: float | None, warnings: list[str]) -> float | None:
    """The parameter at ``rho`` (eq:rhodef inverted along the eigenvalue curve), else ``None``.

    A limit beyond the file's range keeps its value (the file's matrices extrapolated along
    the eigenvalue curve) and adds, once, a plain warning saying so
    (:func:`beyond_range_note`); ``None`` only where the curve does not reach ``rho``.
    """
    if rho is None or not math.isfinite(rho):
        return None
    p = red.primary.parameter_name
    try:
        s = red.sigma(rho)
    except ParameterError:
        msg = (
            f"{p}: a limit lies where the critical eigenvalue's growth rate never reaches it "
            "(no parameter value on the eigenvalue curve); it is given in rho only"
        )
        if msg not in warnings:
            warnings.append(msg)
        return None
    note = beyond_range_note(red.primary, s)
    if note:
        msg = (
            f"{p}: some limits lie beyond the parameter range of the structure file; they are "
            f"reported with their value ({note}); widen parameter.range if the model holds there"
        )
        if msg not in warnings:
            warnings.append(msg)
    return s


def beyond_range_note(primary: PrimaryStructure, sigma: float | None) -> str | None:
    """``"beyond parameter.range [lo, hi]: ..."`` for a ``sigma`` outside the file's range, else ``None``."""
    if sigma is None:
        return None
    lo, hi = primary.sigma_range
    if lo <= sigma <= hi:
        return None
    return (
        f"beyond parameter.range [{lo:g}, {hi:g}]: extrapolated along the eigenvalue curve of the "
        "file's matrices"
    )


def auto_validation_mu(lo: float, hi: float, mu_design: float, n: int = 4) -> list[float]:
    """``n`` values of mu spread over ``[lo, hi]`` for the simulated points of the plot.

    Interior points of ``linspace(lo, hi, n + 2)``, dropping any within ``(hi - lo)/20``
    of ``mu_design`` (which is always simulated).
    """
    pts = np.linspace(lo, hi, n + 2)[1:-1]
    return [float(m) for m in pts if abs(m - mu_design) > (hi - lo) / 20.0]


def _simulated_limit(
    primary: PrimaryStructure,
    red: ModalReduction,
    mu: float,
    nes0: NES,
    settings: Any,
    progress: bool | None = False,
    seed: float | None = None,
) -> dict[str, Any]:
    """One full-order mitigation-limit search at ``mu`` (JSON-ready point of a design).

    ``seed`` is a guess of the limit for the seeded search (default: the theory's
    ``rho^U_eps`` at ``mu``).  ``band`` is ``[low, high]`` whatever order the engine keeps.
    """
    from nes_repro.simulate.limits import mitigation_limit

    nes = NES(
        eps=nes0.eps,
        mass=nes0.mass,
        damping=mu * red.omega,
        stiffness=nes0.stiffness,
        A=nes0.A,
        B_tilde=nes0.B_tilde,
    )
    red_mu = reduce_system(primary, nes, red.sigma_hopf)
    res = mitigation_limit("full", primary, nes, settings, red_mu, progress=progress, seed=seed)
    warnings: list[str] = []
    rho_l, rho_h = res.rho_limit, res.rho_harmful
    s_l = _sigma(red_mu, rho_l, warnings) if math.isfinite(rho_l) else None
    s_h = _sigma(red_mu, rho_h, warnings) if math.isfinite(rho_h) else None
    try:
        rho_pred = rho_eps_U(red_mu.a, red_mu.b, mu, red_mu.alpha, red_mu.eps)
    except ParameterError:
        rho_pred = math.nan
    band = sorted(float(x) for x in res.band) if all(math.isfinite(x) for x in res.band) else [None, None]
    return {
        "mu": mu,
        "rho": _f(rho_l),
        "rho_bracket": [_f(rho_l), _f(rho_h)],
        "sigma": _f(s_l),
        "sigma_bracket": [_f(s_l), _f(s_h)],
        "rho_predicted": _f(rho_pred),
        "non_monotone": bool(res.non_monotone),
        "roundoff_sensitive": bool(res.roundoff_sensitive),
        "band": band,
        "uncertainty": _uncertainty(_f(rho_l), _f(rho_h), band),
        "n_simulations": int(res.n_simulations),
        "wall_s": float(res.wall_s),
        "message": "; ".join([m for m in [res.message, *warnings] if m]),
        "settings": res.to_dict()["settings"],
    }


def _uncertainty(rho: float | None, rho_h: float | None, band: list) -> float | None:
    """Uncertainty of a simulated limit: the width of its band (the bracket widened to every
    interleaving and ambiguous end the dense local check found), at least the bracket's."""
    if rho is None:
        return None
    u = (rho_h - rho) if rho_h is not None else 0.0
    if band[0] is not None:
        u = max(u, band[1] - band[0])
    return float(abs(u))


def _check_validation_work(
    primary: PrimaryStructure,
    red: ModalReduction,
    settings: Any,
    n_searches: int,
    force: bool,
    driver: tuple[str, float] | None = None,
) -> None:
    """Refuse (one line) a validation estimated above 10 minutes unless ``force``.

    ``driver`` (option, value) names what the user set that makes the work, where it is not
    one of the estimate's own (a map's ``--n-vary``, a mass curve's ``--eps-range``).

    :mod:`nes_repro.simulate.cost`: ``n_searches`` full-order searches of
    :func:`~nes_repro.simulate.cost.limit_simulations` runs each, over ``t_end`` with
    ``dt``; the bisection count depends only on the relative range, so the default
    range ``[0.05, 1.5] x rho*_0`` is taken as ``[0.05, 1.5]``.
    """
    from nes_repro.simulate.cost import check_work, estimate_limit

    lo = settings.rho_min if settings.rho_min is not None else 0.05
    hi = settings.rho_max if settings.rho_max is not None else 1.5
    est = estimate_limit(
        "full",
        settings,
        lo,
        hi,
        red.eps * red.omega,
        n_dof=primary.n_dof,
        n_searches=n_searches,
        values={"--eps": red.eps},
    )
    if driver is not None:
        est = replace(est, driver=driver[0], driver_value=driver[1])
    elif est.driver != "--eps":  # the other drivers are validation_options of design()
        key = est.driver.lstrip("-").replace("-", "_")
        est = replace(est, driver=f"validation_options[{key!r}] =")
    check_work(est, force=force)


def validation_settings(options: dict[str, Any]) -> tuple[Any, float, bool, bool | None]:
    """``(LimitSettings, verdict tolerance, force, progress)`` from ``validation_options``."""
    from nes_repro.simulate.limit_search import LimitSettings

    opts = dict(options)
    tol = float(opts.pop("tolerance", VALIDATION_TOLERANCE))
    force = bool(opts.pop("force", False))
    progress = opts.pop("progress", None)
    for key in ("n_limits_max", "mu_tolerance"):
        opts.pop(key, None)
    try:
        settings = LimitSettings(**opts)
    except TypeError as err:
        raise ParameterError(f"validation_options: {err}") from None
    return settings, tol, force, progress


def verdict(rho_p: float | None, rho_s: float | None, tol: float) -> tuple[str, float | None]:
    """Verdict of a simulated limit against a predicted one, and the relative deviation."""
    if rho_s is None:
        return "inconclusive", None
    if rho_p is None:
        return "no prediction to compare", None
    dev = (rho_s - rho_p) / rho_p
    side = (
        "conservative: the NES does better than predicted"
        if dev >= 0
        else "non-conservative: the NES does worse than predicted"
    )
    if abs(dev) <= tol:
        return f"confirmed (|deviation| = {abs(dev):.1%} <= {tol:.0%})", dev
    return f"refuted (deviation {dev:+.1%}, {side})", dev


def _notes(out: dict[str, Any], main: dict[str, Any], best: dict[str, Any] | None) -> list[str]:
    mu_d, rho_s = out["mu_design"], main["rho"]
    notes = []
    if out["optimum"] != "interior" and out.get("design_source") != "simulation":
        notes.append(f"no interior optimum: validated at the boundary-adjacent mu={mu_d:.6g}")
    if main["non_monotone"]:
        notes.append(
            "harmless and harmful values of rho interleave (band "
            f"{main['band']}): the limit is the first transition"
        )
    if rho_s is None:
        notes.append("the full-order search found no harmless -> harmful transition: " + main["message"])
    if best is not None and best["mu"] != mu_d and rho_s is not None and best["rho"] > rho_s:
        notes.append(
            f"among the simulated points the best is mu={best['mu']:.4g} "
            f"(rho={best['rho']:.4g} > {rho_s:.4g} at mu_design)"
        )
    return notes


def validation_record(
    out: dict[str, Any], main: dict[str, Any], points: list[dict[str, Any]], tol: float
) -> dict[str, Any]:
    """The ``validation`` entry: the simulated point ``main`` at ``mu_design`` against the theory."""
    rho_p = out["rho_eps_U_max"] if out["mu_design"] == out.get("mu_theory") else main.get("rho_predicted")
    sig_p = out["sigma_limit"] if out["mu_design"] == out.get("mu_theory") else None
    rho_s = main["rho"]
    text, dev = verdict(rho_p, rho_s, tol)
    mdev = None
    if dev is not None and main["sigma"] is not None and out["sigma_margin"] and sig_p is not None:
        mdev = (main["sigma"] - out["sigma_hopf"]) / out["sigma_margin"] - 1.0
    sim_pts = [p for p in points if p["rho"] is not None]
    best = max(sim_pts, key=lambda p: p["rho"]) if sim_pts else None
    return {
        "mu": out["mu_design"],
        "rho_predicted": rho_p,
        "rho_simulated": rho_s,
        "relative_deviation": _f(dev),
        "sigma_predicted": sig_p,
        "sigma_simulated": main["sigma"],
        "sigma_margin_predicted": out["sigma_margin"] if sig_p is not None else None,
        "sigma_margin_simulated": (None if main["sigma"] is None else main["sigma"] - out["sigma_hopf"]),
        "margin_relative_deviation": _f(mdev),
        "tolerance": tol,
        "verdict": text,
        "conservative": None if dev is None else bool(dev >= 0),
        "non_monotone": main["non_monotone"],
        "notes": _notes(out, main, best),
        "best_simulated": None
        if best is None
        else {"mu": best["mu"], "rho": best["rho"], "sigma": best["sigma"]},
        "points": sorted(points, key=lambda p: p["mu"]),
        "system": "full-order (linear primary + NES, eq:systprotec4), nes_repro.simulate.limits",
    }


def sim_keys(main: dict[str, Any], val: dict[str, Any]) -> dict[str, Any]:
    """The top-level keys of a validated design (:data:`VALIDATION_KEYS`)."""
    return {
        "rho_limit_sim": main["rho"],
        "sigma_limit_sim": main["sigma"],
        "rho_limit_sim_bracket": main["rho_bracket"],
        "sigma_limit_sim_bracket": main["sigma_bracket"],
        "validation": val,
    }


def _validate(
    primary: PrimaryStructure,
    red: ModalReduction,
    out: dict[str, Any],
    nes_opt: NES,
    extra_mu: Sequence[float] | None,
    options: dict[str, Any],
) -> dict[str, Any]:
    """Full-order mitigation limits at ``mu_design`` (and ``extra_mu``), side by side.

    ``options`` holds :class:`~nes_repro.simulate.limit_search.LimitSettings` fields and
    ``tolerance`` (of the verdict), ``force`` (run even when the work estimate of
    :mod:`nes_repro.simulate.cost` exceeds 10 minutes) and ``progress`` (tqdm bar on
    stderr over the points and each search; default: only on a terminal).
    """
    settings, tol, force, progress = validation_settings(options)
    mu_d = out["mu_design"]
    lo, hi = out["mu_range"]
    if extra_mu is None:
        extra_mu = auto_validation_mu(lo, hi, mu_d)
    for m in extra_mu:
        check_mu_range((m / 2, m), "validate_mu")  # 0 < m < 1/sqrt(3)
    _check_validation_work(primary, red, settings, 1 + len(extra_mu), force)
    bar = ProgressBar(progress, "design --validate", "limit", total=1 + len(extra_mu))
    points = []
    try:
        for m in [mu_d, *extra_mu]:
            bar.set_postfix_str(f"mu={float(m):.4g}")
            points.append(_simulated_limit(primary, red, float(m), nes_opt, settings, progress=bar.enabled))
            bar.update(1)
    finally:
        bar.close()
    main = points[0]
    return sim_keys(main, validation_record(out, main, points, tol))

"""The simulated answers of a design, each at a step where it has converged.

Every full-order run of a design goes through :func:`simulated_limit` (one mitigation-limit
search at one mu, a JSON-ready point), after the work guard :func:`check_validation_work`;
the verdict and the record of a validation are :mod:`nes_repro.design.validate`'s.

Two answers of :func:`nes_repro.design.optimise.design` come from full-order simulation:
the validation at the theory's optimum (:func:`validated`) and the simulated optimum over
mu (:func:`simulated_design`).  Each is recomputed until halving the step (and doubling the
horizon of a lightly damped NES) no longer moves its limit beyond the search tolerance
(:func:`nes_repro.design.convergence.converge`); one that does not settle is kept in the
``convergence`` record and is not an answer: ``rho_limit_sim`` and ``sigma_limit_sim`` are
then null, and the validation cannot refute the theory (``refutation``).
:func:`checked_refusal` checks the theory's "no mitigation" by simulation where the
single-mode premise fails.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import replace
from typing import Any

from nes_repro.design.convergence import converge
from nes_repro.design.options import DesignOptions
from nes_repro.design.result import SimulatedPart
from nes_repro.design.sim_search import simulated_optimum
from nes_repro.design.validate import (
    auto_validation_mu,
    json_float,
    limit_sigma,
    sim_keys,
    validation_record,
)
from nes_repro.model.errors import ParameterError
from nes_repro.model.structure import NES, PrimaryStructure
from nes_repro.model.structure_spec import check_mu_range
from nes_repro.simulate.progress import ProgressBar
from nes_repro.theory.reduction import ModalReduction, reduce_system
from nes_repro.theory.scaling_law import rho_eps_U

__all__ = [
    "check_validation_work",
    "checked_refusal",
    "limit_checker",
    "refutation",
    "simulated_design",
    "simulated_limit",
    "validated",
]

Point = dict[str, Any]


def simulated_limit(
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
    Every simulated limit of a design is one call of this function (the validation, its
    convergence reruns, the simulated optimum, the check of a refusal).

    Parameters
    ----------
    primary : PrimaryStructure
    red : ModalReduction
        The design's reduction (its Hopf point and omega; its NES is replaced).
    mu : float
        NES damping ``eta_h / omega`` (eq:parammualp) of the search.
    nes0 : NES
        The NES whose damping is set to ``mu omega``.
    settings : LimitSettings
        The search's settings (:meth:`~nes_repro.design.options.DesignOptions.settings`).
    progress : bool or None
        Progress bar of the search (``None``: only on a terminal).
    seed : float, optional
        Guess of the limit for the seeded search.

    Returns
    -------
    dict
        ``mu``, ``rho`` (last harmless), ``rho_bracket``, ``sigma``, ``sigma_bracket``,
        ``rho_predicted`` (eq:defNewrhoml at ``mu``), ``non_monotone``,
        ``roundoff_sensitive``, ``band``, ``uncertainty``, ``n_simulations``, ``wall_s``,
        ``message``, ``settings``; a value that does not exist is ``None``.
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
    s_l = limit_sigma(red_mu, rho_l, warnings) if math.isfinite(rho_l) else None
    s_h = limit_sigma(red_mu, rho_h, warnings) if math.isfinite(rho_h) else None
    try:
        rho_pred = rho_eps_U(red_mu.a, red_mu.b, mu, red_mu.alpha, red_mu.eps)
    except ParameterError:
        rho_pred = math.nan
    band = sorted(float(x) for x in res.band) if all(math.isfinite(x) for x in res.band) else [None, None]
    return {
        "mu": mu,
        "rho": json_float(rho_l),
        "rho_bracket": [json_float(rho_l), json_float(rho_h)],
        "sigma": json_float(s_l),
        "sigma_bracket": [json_float(s_l), json_float(s_h)],
        "rho_predicted": json_float(rho_pred),
        "non_monotone": bool(res.non_monotone),
        "roundoff_sensitive": bool(res.roundoff_sensitive),
        "band": band,
        "uncertainty": _uncertainty(json_float(rho_l), json_float(rho_h), band),
        "n_simulations": int(res.n_simulations),
        "wall_s": float(res.wall_s),
        "message": "; ".join([m for m in [res.message, *warnings] if m]),
        "settings": res.to_json()["settings"],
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


def check_validation_work(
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

    Parameters
    ----------
    primary : PrimaryStructure
    red : ModalReduction
    settings : LimitSettings
        The settings of every search.
    n_searches : int
        How many :func:`simulated_limit` calls the work will make.
    force : bool
        Run whatever the estimate.
    driver : (str, float), optional
        The option and value named in the refusal.

    Raises
    ------
    WorkLimitError
        The estimate exceeds the limit and ``force`` is false.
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
    elif est.driver != "--eps":  # the other drivers are limit-search options of design()
        key = est.driver.lstrip("-").replace("-", "_")
        est = replace(est, driver=f"DesignOptions.limit[{key!r}] =")
    check_work(est, force=force)


def _validate(
    primary: PrimaryStructure,
    red: ModalReduction,
    out: Mapping[str, Any],
    nes_opt: NES,
    extra_mu: Sequence[float] | None,
    options: DesignOptions,
) -> dict[str, Any]:
    """Full-order mitigation limits at ``mu_design`` (and ``extra_mu``), side by side.

    ``out`` is the view of the design so far (:func:`~nes_repro.design.result.design_view`)
    with the prediction to compare; ``options.progress`` shows a bar over the points and
    each search.  Returns the :data:`~nes_repro.design.result.VALIDATION_KEYS` fields.
    """
    settings, tol, force, progress = options.settings(), options.tolerance, options.force, options.progress
    mu_d = out["mu_design"]
    lo, hi = out["mu_range"]
    if extra_mu is None:
        extra_mu = auto_validation_mu(lo, hi, mu_d)
    for m in extra_mu:
        check_mu_range((m / 2, m), "validate_mu")  # 0 < m < 1/sqrt(3)
    check_validation_work(primary, red, settings, 1 + len(extra_mu), force)
    bar = ProgressBar(progress, "design --validate", "limit", total=1 + len(extra_mu))
    points = []
    try:
        for m in [mu_d, *extra_mu]:
            bar.set_postfix_str(f"mu={float(m):.4g}")
            points.append(simulated_limit(primary, red, float(m), nes_opt, settings, progress=bar.enabled))
            bar.update(1)
    finally:
        bar.close()
    main = points[0]
    return sim_keys(main, validation_record(out, main, points, tol))


def refutation(out: Mapping[str, Any]) -> str:
    """Why the validation at the theory's optimum refutes the theory ("" if it does not).

    Only a converged simulation refutes: one whose limit moves when the step is halved says
    nothing about the theory.
    """
    val = out.get("validation") or {}
    dev, tol = val.get("relative_deviation"), val.get("tolerance")
    if dev is None or tol is None or abs(dev) <= tol or val.get("mu") != out.get("mu_theory"):
        return ""
    if val.get("converged") is False:
        return ""
    step = f" at dt={val['dt']:.4g}" if val.get("dt") is not None else ""
    return (
        f"the full-order simulation{step} at the theory's optimum mu={out['mu_theory']:.4g} refutes "
        f"the theory (deviation {dev:+.1%}, beyond {tol:.0%})"
    )


def _simulated_design(
    primary: PrimaryStructure,
    red: Any,
    ref: Mapping[str, Any],
    prior: SimulatedPart,
    options: DesignOptions,
    known: Sequence[dict[str, Any]],
    warnings: list[str],
) -> SimulatedPart:
    """Maximise the simulated full-order limit over the mu range: ``prior`` with its answer.

    ``ref`` is the view of the design so far; ``known`` holds points already simulated (the
    validation's), reused by mu.  Where no mu gives a limit, ``prior`` keeps its
    ``mu_design`` and simulated keys, with the search's summary.
    """
    settings, tol, force, progress = options.settings(), options.tolerance, options.force, options.progress
    done = {float(p["mu"]): p for p in known}
    n_max = options.n_limits_max
    check_validation_work(primary, red, settings, n_max, force)
    lo, hi = ref["mu_range"]
    bar = ProgressBar(progress, "design: simulated optimum", "limit", total=n_max)
    try:
        res = simulated_optimum(
            lambda m, seed: (
                done.get(m) or simulated_limit(primary, red, m, red.nes, settings, progress=False, seed=seed)
            ),
            lo,
            hi,
            ref["mu_theory"],
            mu_tolerance=options.mu_tolerance,
            n_limits_max=n_max,
            bar=bar,
        )
    finally:
        bar.close()
    summary = {k: v for k, v in res.items() if k not in ("points", "best")}
    if res["best"] is None:
        warnings.append("simulated optimum: no harmless -> harmful transition found at any mu searched")
        return replace(prior, simulated_optimum=summary)
    mu = float(res["mu"])
    if res["at_end"]:
        warnings.append(f"simulated optimum at the end mu={res['mu']:.4g} of the mu range: widen the range")
    main = res["best"]
    at = {**ref, "mu_design": mu, "design_source": "simulation"}
    return replace(
        prior,
        mu_design=mu,
        design_source="simulation",
        simulated_optimum=summary,
        **sim_keys(main, validation_record(at, main, res["points"], tol)),
    )


def _main_point(validation: dict[str, Any] | None, mu: float | None) -> Point | None:
    """The simulated point at ``mu`` among a validation's points."""
    pts = (validation or {}).get("points", [])
    return next((p for p in pts if p["mu"] == mu), None)


def limit_checker(primary: PrimaryStructure, red: Any):
    """``check(options, main)``: the main point's limit search at ``options``."""

    def check(opts: DesignOptions, main: Point) -> Point:
        settings = opts.settings()
        check_validation_work(primary, red, settings, 1, opts.force)
        return simulated_limit(primary, red, main["mu"], red.nes, settings, progress=False, seed=main["rho"])

    return check


def _with_convergence(
    part: SimulatedPart, record: dict[str, Any], warnings: list[str], fresh: bool = True
) -> SimulatedPart:
    """``part`` with its convergence ``record``; an unconverged limit is no answer.

    ``fresh`` is False where the stage simulated no limit of its own (``part.validation`` is
    an earlier stage's, left as it is).
    """
    val = dict(part.validation, converged=record["converged"], dt=record["dt"]) if fresh else None
    changes: dict[str, Any] = {"convergence": record}
    if record["converged"] is False:
        changes.update(rho_limit_sim=None, sigma_limit_sim=None)
        if val is not None:
            val["verdict"] = f"inconclusive: the simulation did not converge ({record['reason']})"
        warnings.append(
            f"the simulated limit did not converge: {record['reason']}; it is not reported as the answer "
            "(the searches are under convergence.levels; give a smaller --dt)"
        )
    if val is not None:
        changes["validation"] = val
    return replace(part, **changes)


def validated(
    primary: PrimaryStructure,
    red: Any,
    ref: Mapping[str, Any],
    prior: SimulatedPart,
    nes_opt: NES,
    extra_mu: Sequence[float] | None,
    options: DesignOptions,
    warnings: list[str],
    check_convergence: bool = True,
) -> SimulatedPart:
    """:func:`_validate` with the main point's convergence: ``prior`` validated.

    ``ref`` is the view of the design so far with the prediction to compare.  A refinement
    reruns only the point at ``mu_design``; the other points stay at the first step (they
    are drawn, not reported).
    """
    first = _validate(primary, red, ref, nes_opt, extra_mu, options)
    if not check_convergence:
        return replace(prior, validated=True, **first)
    tol = options.tolerance
    mu_d = ref["mu_design"]
    others = [p for p in first["validation"]["points"] if p["mu"] != mu_d]

    def solve(opts: DesignOptions, known: list[Point]) -> tuple[dict[str, Any], Point | None]:
        if not known:
            return first, _main_point(first["validation"], mu_d)
        main = known[0]
        return sim_keys(main, validation_record(ref, main, [main, *others], tol)), main

    keys, _, record = converge(solve, limit_checker(primary, red), options)
    return _with_convergence(replace(prior, validated=True, **keys), record, warnings)


def simulated_design(
    primary: PrimaryStructure,
    red: Any,
    ref: Mapping[str, Any],
    prior: SimulatedPart,
    options: DesignOptions,
    warnings: list[str],
    known: Sequence[Point] = (),
    check_convergence: bool = True,
) -> SimulatedPart:
    """:func:`_simulated_design` at a step where its answer has converged.

    A refinement reruns the whole maximisation over mu at the finer step (the optimum may
    move with it), reusing the check's point.  ``warnings`` ends as those of the step kept.
    """
    if not check_convergence:
        return _simulated_design(primary, red, ref, prior, options, known, warnings)
    warnings0 = list(warnings)

    def solve(opts: DesignOptions, pts: list[Point]) -> tuple[Any, Point | None]:
        w = list(warnings0)
        part = _simulated_design(
            primary, red, ref, prior, opts, [*known, *pts] if opts is options else pts, w
        )
        # only a stage that found a limit has a main point of its own (else prior's validation)
        found = part.design_source == "simulation"
        return (part, w), _main_point(part.validation, part.mu_design) if found else None

    (part, w), _, record = converge(solve, limit_checker(primary, red), options)
    warnings[:] = w
    return _with_convergence(part, record, warnings, fresh=part.design_source == "simulation")


def checked_refusal(
    primary: PrimaryStructure,
    red: Any,
    err: Exception,
    options: DesignOptions,
    mu_range: tuple[float, float],
) -> Exception:
    """The theory's "no mitigation" refusal, checked by simulation where its premise fails.

    The single-mode theory finds no limit beyond the Hopf point.  Where the other modes
    lie closer than :data:`~nes_repro.theory.single_mode.MODE_SEPARATION_MIN` times
    ``eps omega`` to the critical one the theory's premise fails, so one full-order limit search at the middle
    of ``mu_range`` (the structure's step) decides: a limit beyond the Hopf point replaces
    "cannot delay" by what the simulation found; otherwise the refusal says it was checked.
    A check the work guard refuses is skipped, and the refusal says so.
    """
    from nes_repro.design.convergence import structure_step
    from nes_repro.design.theory_path import DesignError
    from nes_repro.theory.single_mode import MODE_SEPARATION_MIN, other_modes_separation

    ratio = other_modes_separation(red, 0.0)[0]
    if ratio >= MODE_SEPARATION_MIN:
        return err
    mu = 0.5 * (mu_range[0] + mu_range[1])
    premise = (
        f"the single-mode theory's premise fails here (another eigenvalue lies only {ratio:.3g} eps "
        f"omega from the critical one, below {MODE_SEPARATION_MIN:g})"
    )
    opts, _ = structure_step(red, options, mu_range)
    settings = opts.settings()
    try:
        check_validation_work(primary, red, settings, 1, opts.force)
    except ParameterError as guard:
        return DesignError(f"{err}; {premise}, and the check by simulation was not run: {guard}")
    p = simulated_limit(primary, red, mu, red.nes, settings, progress=False)
    if p["rho"] is None or p["rho"] <= 0:
        return DesignError(
            f"{err}; {premise}: checked by a full-order simulation at mu={mu:.4g}, which finds no "
            "harmless response beyond the Hopf point either"
        )
    where = f", {primary.parameter_name}={p['sigma']:.6g}" if p["sigma"] is not None else ""
    head = str(err).split(": no mitigation:")[0]
    return DesignError(
        f"{head}: no mitigation by the theory, but {premise}, and a full-order simulation at "
        f"mu={mu:.4g} does delay the instability: rho={p['rho']:.4g}{where} (dt={settings.dt:.4g}); "
        f"the design cannot optimise it: map it with nes-repro limit full --system FILE --mu {mu:.4g}"
    )

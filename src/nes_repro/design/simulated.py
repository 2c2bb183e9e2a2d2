"""The simulated answers of a design, each at a step where it has converged.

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

from collections.abc import Sequence
from typing import Any

from nes_repro.design.convergence import converge
from nes_repro.design.sim_search import MU_TOLERANCE, N_LIMITS_MAX, simulated_optimum
from nes_repro.design.validate import (
    _check_validation_work,
    _simulated_limit,
    _validate,
    sim_keys,
    validation_record,
    validation_settings,
)
from nes_repro.model.structure import NES, PrimaryStructure
from nes_repro.simulate.progress import ProgressBar

__all__ = ["checked_refusal", "limit_checker", "refutation", "simulated_design", "validated"]

Point = dict[str, Any]


def refutation(out: dict[str, Any]) -> str:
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
    out: dict[str, Any],
    options: dict[str, Any],
    known: Sequence[dict[str, Any]] = (),
) -> dict[str, Any]:
    """Maximise the simulated full-order limit over the mu range; the keys it sets.

    ``known`` holds points already simulated (the validation's), reused by mu.
    """
    settings, tol, force, progress = validation_settings(options)
    done = {float(p["mu"]): p for p in known}
    n_max = int(options.get("n_limits_max", N_LIMITS_MAX))
    mu_tol = float(options.get("mu_tolerance", MU_TOLERANCE))
    _check_validation_work(primary, red, settings, n_max, force)
    lo, hi = out["mu_range"]
    bar = ProgressBar(progress, "design: simulated optimum", "limit", total=n_max)
    try:
        res = simulated_optimum(
            lambda m, seed: (
                done.get(m) or _simulated_limit(primary, red, m, red.nes, settings, progress=False, seed=seed)
            ),
            lo,
            hi,
            out["mu_theory"],
            mu_tolerance=mu_tol,
            n_limits_max=n_max,
            bar=bar,
        )
    finally:
        bar.close()
    summary = {k: v for k, v in res.items() if k not in ("points", "best")}
    if res["best"] is None:
        out["warnings"].append(
            "simulated optimum: no harmless -> harmful transition found at any mu searched"
        )
        return {"simulated_optimum": summary}
    out["mu_design"] = float(res["mu"])
    out["design_source"] = "simulation"
    if res["at_end"]:
        out["warnings"].append(
            f"simulated optimum at the end mu={res['mu']:.4g} of the mu range: widen the range"
        )
    main = res["best"]
    return {"simulated_optimum": summary, **sim_keys(main, validation_record(out, main, res["points"], tol))}


def _main_point(keys: dict[str, Any], mu: float | None) -> Point | None:
    """The simulated point at ``mu`` among a validation's points."""
    pts = (keys.get("validation") or {}).get("points", [])
    return next((p for p in pts if p["mu"] == mu), None)


def limit_checker(primary: PrimaryStructure, red: Any):
    """``check(options, main)``: the main point's limit search at ``options``."""

    def check(opts: dict[str, Any], main: Point) -> Point:
        settings, _, force, _ = validation_settings(opts)
        _check_validation_work(primary, red, settings, 1, force)
        return _simulated_limit(primary, red, main["mu"], red.nes, settings, progress=False, seed=main["rho"])

    return check


def _with_convergence(keys: dict[str, Any], record: dict[str, Any], warnings: list[str]) -> dict[str, Any]:
    """Keys of a simulated answer with its convergence; an unconverged limit is no answer."""
    val = keys.get("validation")
    if val is not None:
        val.update(converged=record["converged"], dt=record["dt"])
    if record["converged"] is False:
        keys.update(rho_limit_sim=None, sigma_limit_sim=None)
        if val is not None:
            val["verdict"] = f"inconclusive: the simulation did not converge ({record['reason']})"
        warnings.append(
            f"the simulated limit did not converge: {record['reason']}; it is not reported as the answer "
            "(the searches are under convergence.levels; give a smaller --dt)"
        )
    return {**keys, "convergence": record}


def validated(
    primary: PrimaryStructure,
    red: Any,
    ref: dict[str, Any],
    nes_opt: NES,
    extra_mu: Sequence[float] | None,
    options: dict[str, Any],
    check_convergence: bool = True,
) -> dict[str, Any]:
    """:func:`~nes_repro.design.validate._validate` with the main point's convergence.

    A refinement reruns only the point at ``mu_design``; the other points stay at the
    first step (they are drawn, not reported).
    """
    first = _validate(primary, red, ref, nes_opt, extra_mu, options)
    if not check_convergence:
        return first
    tol = validation_settings(options)[1]
    mu_d = ref["mu_design"]
    others = [p for p in first["validation"]["points"] if p["mu"] != mu_d]

    def solve(opts: dict[str, Any], known: list[Point]) -> tuple[dict[str, Any], Point | None]:
        if not known:
            return first, _main_point(first, mu_d)
        main = known[0]
        return sim_keys(main, validation_record(ref, main, [main, *others], tol)), main

    keys, _, record = converge(solve, limit_checker(primary, red), options)
    return _with_convergence(keys, record, ref["warnings"])


def simulated_design(
    primary: PrimaryStructure,
    red: Any,
    out: dict[str, Any],
    options: dict[str, Any],
    known: Sequence[Point] = (),
    check_convergence: bool = True,
) -> dict[str, Any]:
    """:func:`_simulated_design` at a step where its answer has converged.

    A refinement reruns the whole maximisation over mu at the finer step (the optimum may
    move with it), reusing the check's point.
    """
    if not check_convergence:
        return _simulated_design(primary, red, out, options, known)
    warnings0 = list(out["warnings"])

    def solve(opts: dict[str, Any], pts: list[Point]) -> tuple[Any, Point | None]:
        o = {**out, "warnings": list(warnings0)}
        keys = _simulated_design(primary, red, o, opts, [*known, *pts] if opts is options else pts)
        return (o, keys), _main_point(keys, o["mu_design"]) if keys.get("validation") else None

    (o, keys), _, record = converge(solve, limit_checker(primary, red), options)
    out.update(o)
    return _with_convergence(keys, record, out["warnings"])


def checked_refusal(
    primary: PrimaryStructure,
    red: Any,
    err: Exception,
    options: dict[str, Any],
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
    from nes_repro.model.errors import ParameterError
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
    settings, _, force, _ = validation_settings(opts)
    try:
        _check_validation_work(primary, red, settings, 1, force)
    except ParameterError as guard:
        return DesignError(f"{err}; {premise}, and the check by simulation was not run: {guard}")
    p = _simulated_limit(primary, red, mu, red.nes, settings, progress=False)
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

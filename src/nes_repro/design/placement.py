"""Where to attach the NES and how heavy to make it: the placement x mu map and the mass curve.

:func:`placement_map` designs the NES for each value of a placement parameter of a
structure file (a constant the NES vectors depend on, declared under ``placement``, e.g.
the wing's offset ``delta``; ``nes-repro design --vary NAME=LO:HI``) and
:func:`mass_curve` for each mass ratio ``eps`` (``--eps-range LO HI``).  Each cell follows
the rule of :func:`nes_repro.design.optimise.design`: the theory where the paper's
mechanism holds, the simulated optimum over mu elsewhere, labelled by its source.

A map runs many optimisations, so its simulated searches use the coarser
:data:`MAP_OPTIONS` (a looser limit tolerance, fewer verification runs, a wider final mu
bracket): a cell's limit is then known to about 0.3 %, which is what the map's
recommendation carries; ``nes-repro design`` at the recommended placement gives it at the
full accuracy.  The cells' searches run at the structure's step
(:func:`nes_repro.design.step.full_order_step`); the recommended cell's simulated limit is
rerun at half the step (:func:`recommendation_convergence`, the ``convergence`` record of
``best``), the other cells are not: ``nes-repro design`` at a point refines it fully
(:mod:`nes_repro.design.convergence`).
"""

from __future__ import annotations

import math
import time
from typing import Any

import numpy as np

from nes_repro.design.convergence import finer, points_agree, structure_step
from nes_repro.design.optimise import DEFAULT_MU_RANGE, design_structure
from nes_repro.design.options import DesignOptions
from nes_repro.design.result import Design
from nes_repro.design.simulated import check_validation_work, limit_checker
from nes_repro.design.theory_path import DesignError, reduce_for_design
from nes_repro.model.errors import NumericalError, ParameterError, WorkLimitError
from nes_repro.model.structure_file import with_constants
from nes_repro.model.structure_spec import StructureSpec
from nes_repro.simulate.cost import DESIGN_EIGEN_SOLVES, EigenEstimate, check_work
from nes_repro.simulate.progress import ProgressBar

__all__ = [
    "MAP_OPTIONS",
    "N_PLACEMENTS",
    "map_options",
    "map_search_options",
    "map_work_seconds",
    "mass_curve",
    "parse_vary",
    "placement_map",
    "placement_values",
    "recommendation_convergence",
]

#: Search options of the simulated cells of a map: limit tolerance ``rtol = 3e-3`` (three
#: times the single design's), 2 verification runs, final mu bracket 0.04, at most 8 limit
#: searches per cell (benchmarks/design_map_cost.py measures the cost against the plain
#: search).
MAP_OPTIONS = {"rtol": 3e-3, "n_verify": 2, "mu_tolerance": 0.04, "n_limits_max": 8}

#: Number of placements of a continuous ``--vary`` range.
N_PLACEMENTS = 20

#: Keys of a design result kept in each cell of a map.
CELL_KEYS = (
    "design_source",
    "limit_source",
    "paper_mechanism",
    "mu_theory",
    "mu_design",
    "rho_eps_U_max",
    "rho_limit_answer",
    "rho_limit_answer_uncertainty",
    "sigma_limit_answer",
    "sigma_margin_answer",
    "sigma_margin_percent_answer",
)


def parse_vary(text: str) -> tuple[str, float, float]:
    """``(name, lo, hi)`` of a ``NAME=LO:HI`` placement range (``--vary``, ``design_map.vary``).

    Raises
    ------
    ParameterError
        The text is not of that form.
    """
    name, sep, rng = str(text).partition("=")
    lo, sep2, hi = rng.partition(":")
    try:
        if not (sep and sep2 and name.strip()):
            raise ValueError
        return name.strip(), float(lo), float(hi)
    except ValueError:
        raise ParameterError(f"vary {text!r}: expected NAME=LO:HI, e.g. delta=-1.5:1.5") from None


def map_options(overrides: dict[str, Any] | None = None) -> dict[str, Any]:
    """:data:`MAP_OPTIONS` with ``overrides`` (search options of a map's simulated cells).

    Raises
    ------
    ParameterError
        An override that is neither a key of :data:`MAP_OPTIONS` nor a field of
        :class:`~nes_repro.simulate.limit_search.LimitSettings`.
    """
    opts = {**MAP_OPTIONS, **(overrides or {})}
    DesignOptions.from_mapping(opts)  # refuses an unknown or invalid option by name
    return opts


def placement_values(
    spec: StructureSpec, name: str, lo: float, hi: float, n: int = N_PLACEMENTS
) -> list[float]:
    """The placements of ``--vary name=lo:hi``: ``n`` evenly spaced, or the declared values.

    Raises
    ------
    ParameterError
        ``name`` is not a placement parameter of the file, or ``[lo, hi]`` leaves its range
        (or holds none of its values).
    """
    decl = spec.placement.get(name)
    if decl is None:
        known = ", ".join(spec.placement) or "none declared (see docs/design.md, placement)"
        raise ParameterError(
            f"--vary {name}: not a placement parameter of {spec.source} (placement: {known})"
        )
    if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
        raise ParameterError(f"--vary {name}={lo:g}:{hi:g}: expected LO < HI")
    if "values" in decl:
        vals = [v for v in decl["values"] if lo <= v <= hi]
        if not vals:
            raise ParameterError(f"--vary {name}={lo:g}:{hi:g}: none of the values {list(decl['values'])}")
        return vals
    r_lo, r_hi = decl["range"]
    if lo < r_lo or hi > r_hi:
        raise ParameterError(f"--vary {name}={lo:g}:{hi:g}: outside the declared range [{r_lo:g}, {r_hi:g}]")
    return [float(x) for x in np.linspace(lo, hi, n)]


def _cell(value: float, res: Design | None, error: str | None, wall: float) -> dict[str, Any]:
    cell: dict[str, Any] = {"value": float(value), "wall_s": wall}
    if res is None:
        cell.update({k: None for k in CELL_KEYS}, source="no design", error=error)
        return cell
    so = res.simulated_optimum or {}
    simulated = res.design_source == "simulation"
    pts = (res.validation or {}).get("points", []) if simulated else []
    cell.update({k: getattr(res, k) for k in CELL_KEYS})
    cell.update(
        source="simulation" if simulated else "theory",
        error=None,
        mu_bracket=so.get("mu_bracket"),
        n_limits=so.get("n_limits", 0),
        n_simulations=so.get("n_simulations", 0),
        curve={k: res.curve[k] for k in ("mu", "rho_eps", "rho0", "paper_mechanism")},
        points=[
            {k: p.get(k) for k in ("mu", "rho", "uncertainty", "non_monotone", "roundoff_sensitive")}
            for p in pts
        ],
    )
    return cell


def _run_cells(jobs: list[tuple[float, Any]], label: str, progress: bool | None) -> list[dict[str, Any]]:
    """Run ``(value, thunk)`` jobs; a structure that admits no design, or whose searches fail
    on a bad value or a numerical failure, is a cell saying why."""
    bar = ProgressBar(progress, label, "design", total=len(jobs))
    cells = []
    try:
        for value, thunk in jobs:
            bar.set_postfix_str(f"{value:.4g}")
            t0 = time.perf_counter()
            try:
                res, err = thunk(), None
            except DesignError as exc:
                res, err = None, str(exc)
            except WorkLimitError:
                raise  # a cost guard refuses the command, not a cell
            except (ParameterError, NumericalError) as exc:
                # a failure inside one cell's searches is that cell's answer, with its reason:
                # the finished cells of the map are kept
                res, err = None, f"{type(exc).__name__.replace('Error', ' error').lower()}: {exc}"
            cells.append(_cell(value, res, err, time.perf_counter() - t0))
            bar.update(1)
    finally:
        bar.close()
    return cells


def _best(cells: list[dict[str, Any]]) -> dict[str, Any] | None:
    ok = [c for c in cells if c.get("rho_limit_answer") is not None]
    return dict(max(ok, key=lambda c: c["rho_limit_answer"])) if ok else None


def _mu_range(spec: StructureSpec) -> tuple[float, float]:
    """The mu range a design of ``spec`` searches (the file's, else the default)."""
    return tuple(spec.mu_range) if spec.mu_range is not None else DEFAULT_MU_RANGE


def map_search_options(spec: StructureSpec, eps: float, options: DesignOptions) -> tuple[Any, DesignOptions]:
    """The reduction of a map's structure at ``eps`` and the options its cells search with.

    Returns
    -------
    (ModalReduction, DesignOptions)
        ``options`` with the structure's RK4 step and initial amplitude where they are not
        given (:func:`nes_repro.design.convergence.structure_step`).
    """
    red, _ = reduce_for_design(spec.primary, spec.A, spec.B_tilde, eps, spec.m_h, spec.xi_h)
    return red, structure_step(red, options, _mu_range(spec))[0]


def _guard(
    spec: StructureSpec, eps: float, n_cells: int, options: DesignOptions, driver: tuple[str, float]
) -> None:
    """Cost guard of a map: every cell assumed to need its full simulated search; a refusal
    names ``driver``, the option of the command that sets the work.  The theory's eigen-solves
    are guarded first: for a structure with many DOF they cost more than the simulations."""
    check_work(_map_eigen_solves(spec, n_cells, driver), force=options.force)
    red, stepped = map_search_options(spec, eps, options)
    n = n_cells * options.n_limits_max
    check_validation_work(spec.primary, red, stepped.settings(), n, stepped.force, driver=driver)


def map_work_seconds(
    spec: StructureSpec, eps: float, n_cells: int, options: dict[str, Any] | None = None
) -> float:
    """CPU seconds (one core) the cost guard of a map assumes: the estimate it checks.

    Every cell is counted with its largest simulated search (``n_limits_max`` full-order
    limit searches, :func:`nes_repro.simulate.cost.estimate_limit`, every run over its whole
    horizon) and the theory's eigen-solves
    (:data:`~nes_repro.simulate.cost.DESIGN_EIGEN_SOLVES`): an upper bound, as in the guard.
    """
    from nes_repro.simulate.cost import estimate_limit

    opts = DesignOptions.from_mapping(map_options(options))
    red, stepped = map_search_options(spec, eps, opts)
    settings = stepped.settings()
    lo = settings.rho_min if settings.rho_min is not None else 0.05
    hi = settings.rho_max if settings.rho_max is not None else 1.5
    n = n_cells * opts.n_limits_max
    sims = estimate_limit("full", settings, lo, hi, red.eps * red.omega, spec.primary.n_dof, n).seconds
    return sims + _map_eigen_solves(spec, n_cells).seconds


def _map_eigen_solves(
    spec: StructureSpec, n_cells: int, driver: tuple[str, float | None] = ("the structure's size", None)
) -> EigenEstimate:
    """The theory's eigen-solves of a map: one design's worth per cell."""
    return EigenEstimate(n_cells * DESIGN_EIGEN_SOLVES, spec.primary.n_dof, *driver)


def _summary(cells: list[dict[str, Any]], t0: float) -> dict[str, Any]:
    return {
        "cells": cells,
        "best": _best(cells),
        "n_theory": sum(c["source"] == "theory" for c in cells),
        "n_simulated": sum(c["source"] == "simulation" for c in cells),
        "n_limits": int(sum(c.get("n_limits") or 0 for c in cells)),
        "n_simulations": int(sum(c.get("n_simulations") or 0 for c in cells)),
        "wall_s": time.perf_counter() - t0,
    }


def placement_map(
    spec: StructureSpec,
    eps: float,
    name: str,
    values: list[float],
    options: dict[str, Any] | None = None,
    **design_kw: Any,
) -> dict[str, Any]:
    """The mitigation limit over placement x mu, and the best placement with its mu.

    Parameters
    ----------
    spec : StructureSpec
        Read from a file declaring ``name`` under ``placement``.
    eps : float
    name : str
        Placement parameter (a constant of the file).
    values : list of float
        Its values (:func:`placement_values`).
    options : dict, optional
        Search options of the cells (:meth:`DesignOptions.from_mapping
        <nes_repro.design.options.DesignOptions.from_mapping>`; default :data:`MAP_OPTIONS` with ``force``,
        ``progress`` as given).
    **design_kw
        Passed to :func:`~nes_repro.design.optimise.design_structure` (``m_h``, ``mu_range``, ...).

    Returns
    -------
    dict
        ``parameter``, ``eps``, ``cells`` (one per value: its source ``"theory"`` /
        ``"simulation"`` / ``"no design"``, the answer, the theory's curve over mu with the
        mechanism flag, the simulated points), ``best`` (the cell with the largest
        ``rho_limit_answer``; the primary is the same in every cell, so rho ranks the
        parameter limit too), counts and wall time.
    """
    opts = DesignOptions.from_mapping({**MAP_OPTIONS, **(options or {})})
    progress = opts.progress
    _guard(spec, eps, len(values), opts, ("--n-vary", len(values)))
    cell_opts = opts.with_options(progress=False, force=True)  # guarded once for the map
    jobs = [
        (
            v,
            lambda v=v: design_structure(
                with_constants(spec, {name: v}),
                eps,
                options=cell_opts,
                check_convergence=False,
                **design_kw,
            ),
        )
        for v in values
    ]
    t0 = time.perf_counter()
    cells = _run_cells(jobs, f"design --vary {name}", progress)
    out = {
        "kind": "placement",
        "parameter": name,
        "eps": eps,
        "limit_parameter": spec.primary.parameter_name,
        **_summary(cells, t0),
    }
    b = out["best"]
    if b is not None:
        at_best = with_constants(spec, {name: b["value"]})
        b["convergence"] = recommendation_convergence(at_best, eps, b, cell_opts, design_kw)
    out["wall_s"] = time.perf_counter() - t0
    return out


def mass_curve(
    spec: StructureSpec, eps_values: list[float], options: dict[str, Any] | None = None, **design_kw: Any
) -> dict[str, Any]:
    """The limit at the optimal mu against the NES mass ratio eps (same rule as a map)."""
    opts = DesignOptions.from_mapping({**MAP_OPTIONS, **(options or {})})
    progress = opts.progress
    # a full-order run costs ~1/eps: every cell counted at the lightest NES, the dearest one
    _guard(spec, min(eps_values), len(eps_values), opts, ("--eps-range LO", min(eps_values)))
    cell_opts = opts.with_options(progress=False, force=True)
    jobs = [
        (
            e,
            lambda e=e: design_structure(spec, e, options=cell_opts, check_convergence=False, **design_kw),
        )
        for e in eps_values
    ]
    t0 = time.perf_counter()
    cells = _run_cells(jobs, "design --eps-range", progress)
    out = {"kind": "mass", "parameter": "eps", **_summary(cells, t0)}
    # rho is normalised by eps: across masses the physical margin is what a designer trades
    ok = [c for c in cells if c.get("sigma_margin_answer") is not None]
    b = out["best"] = dict(max(ok, key=lambda c: c["sigma_margin_answer"])) if ok else None
    if b is not None:
        b["convergence"] = recommendation_convergence(spec, b["value"], b, cell_opts, design_kw)
    out["wall_s"] = time.perf_counter() - t0
    return out


def recommendation_convergence(
    spec: StructureSpec, eps: float, best: dict[str, Any], options: DesignOptions, design_kw: dict[str, Any]
) -> dict[str, Any] | None:
    """The recommended cell's simulated limit rerun at half the step (and, for a lightly damped
    NES, twice the horizon): one limit search, seeded by the cell's limit.

    Returns
    -------
    dict or None
        ``converged`` (the rerun within the search tolerance, or the band of either search,
        :func:`~nes_repro.design.convergence.points_agree`), ``dt`` (the cells' step),
        ``dt_check``, ``rho_check``, ``delta`` and ``tolerance``; ``None`` for a cell answered
        by the theory (nothing simulated to check).
    """
    main = next((p for p in best.get("points") or [] if p["mu"] == best["mu_design"]), None)
    if best.get("source") != "simulation" or main is None or main.get("rho") is None:
        return None
    m_h = design_kw.get("m_h") or spec.m_h
    xi_h = design_kw.get("xi_h") or spec.xi_h
    red, _ = reduce_for_design(spec.primary, spec.A, spec.B_tilde, eps, m_h, xi_h)
    opts = structure_step(red, options, design_kw.get("mu_range") or _mu_range(spec))[0]
    fine = finer(opts, float(main["mu"]))
    chk = limit_checker(spec.primary, red)(fine, main)
    ok, delta, tol = points_agree(main, chk, opts.settings().rtol)
    return {
        "converged": ok,
        "dt": opts.settings().dt,
        "dt_check": fine.settings().dt,
        "rho_check": chk.get("rho"),
        "delta": delta,
        "tolerance": tol,
    }

"""Work estimate of a pipeline configuration, checked before any job starts.

The estimate uses the cost model of the command line (:mod:`nes_repro.simulate.cost`):
simulations x RK4 steps per simulation x the documented cost of one step, every run over
its whole horizon (an upper bound: harmful runs stop early) and every limit search counted
with the unseeded protocol (:func:`~nes_repro.simulate.cost.limit_simulations`; the seeded
search usually needs fewer). Counted: the Fig. 6 sweeps, the Fig. 2, 4 and 5 runs, the
jump-scaling and claims-data runs (at the horizons and steps of the config, which their rules
run with), the design map (its cost guard's estimate, every cell with its largest simulated search) and,
when asked for, the atlas. The jobs share the machine's cores, so the wall time is the
total divided by the cores. A configuration estimated above its ``budget.max_minutes``
is refused with one line naming the config keys that drive the largest part, unless
``budget.allow_over_budget`` is set.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from nes_repro.model.errors import ParameterError
from nes_repro.simulate.cost import estimate_runs, format_duration, limit_simulations

__all__ = ["WorkItem", "pipeline_work", "check_budget", "search_seconds", "design_map_seconds"]

#: Scan range (in units of the zeroth-order limit) of an unseeded search: the number of
#: bisection rounds depends only on its ratio (nes_repro.simulate.limit_search).
_SCAN = (0.05, 1.5)


@dataclass(frozen=True)
class WorkItem:
    """Estimated CPU time of one part of the pipeline.

    Attributes
    ----------
    label : str
        What it is (``"Fig. 6 limit sweeps"``).
    keys : str
        The config keys that set its size, for the refusal message.
    seconds : float
        CPU seconds on one core.
    rules : tuple of str
        The workflow rules whose simulations it prices (a rule that simulates, i.e. takes
        the compiled kernel as its ``kernel`` input, must be priced by one item).
    """

    label: str
    keys: str
    seconds: float
    rules: tuple[str, ...] = ()


def search_seconds(config: dict[str, Any], system: str, eps: float, n_mu: int, omega: float) -> float:
    """Estimated CPU seconds (one core) of the limit searches of one sweep over ``n_mu`` values of mu.

    Parameters
    ----------
    config : dict
        A validated pipeline config (its ``search`` block).
    system : {"slow", "full"}
        The slow flow or the full order.
    eps : float
        The mass ratio of the sweep.
    n_mu : int
        Limit searches, one per mu.
    omega : float
        The wing's Hopf frequency (the full order runs ``t_end / (eps omega dt)`` steps).

    Returns
    -------
    float
        The unseeded protocol, every run over its whole horizon: an upper bound.
    """
    from nes_repro.pipeline.settings import search_settings

    s = search_settings(config.get("search", {}), system)
    runs = n_mu * limit_simulations(s, *_SCAN)
    factor = float(eps) * (omega if system == "full" else 1.0)
    return _runs_seconds(system, s.t_end, s.dt, factor, runs)


def _search_seconds(config: dict[str, Any], systems, eps_values, n_mu: int, omega: float) -> float:
    return sum(search_seconds(config, system, eps, n_mu, omega) for system in systems for eps in eps_values)


def _runs_seconds(system: str, t_end: float, dt: float, slow_time_factor: float, n_runs: int = 1) -> float:
    """``n_runs`` runs of the wing (2 DOF) under the cost model of the command line."""
    return estimate_runs(system, t_end=t_end, dt=dt, slow_time_factor=slow_time_factor, n_runs=n_runs).seconds


def _slow_runs_seconds(eps_values, t_end: float, dt: float) -> float:
    """Slow-flow runs, one per eps, over ``t_end`` slow time with step ``dt`` in fast time."""
    return sum(_runs_seconds("slow", t_end, dt, float(e)) for e in eps_values)


def _jump_scaling_seconds(config: dict[str, Any]) -> float:
    js = config["jump_scaling"]
    return _slow_runs_seconds(js["eps"], js["tau_end"], js["dt"])


def _claims_data_seconds(config: dict[str, Any], omega: float) -> float:
    """fold passage (slow flows), paired runs (full order + slow flow, two rho), SMR bound."""
    c = config["claims_data"]
    fp, pr, smr = c["fold_passage"], c["paired"], c["smr_bound"]
    total = _slow_runs_seconds(fp["eps"], fp["tau_end"], fp["dt"])
    full = _runs_seconds("full", pr["tau_end"], pr["dt"], pr["eps"] * omega)
    total += 2 * (full + _slow_runs_seconds([pr["eps"]], pr["tau_end"], pr["dt"]))
    n_smr = len(smr["mu"]) * len(smr["rho"])
    total += n_smr * _slow_runs_seconds([smr["eps"]], smr["tau_end"], smr["dt"])
    return total + _first_unchecked_seconds(config, omega)


def _first_unchecked_seconds(config: dict[str, Any], omega: float) -> float:
    """The claims first listed as not checkable (nes_repro.claims.data_slow): slow flows at the
    slow-flow search's protocol, at two steps (dt, dt/2); Fig. 5 runs over eps; Fig. 4-type
    full-order runs (with and without NES) on either side of the full-order limit."""
    from nes_repro.pipeline.settings import search_settings

    c, slow = config["claims_data"], search_settings(config.get("search", {}), "slow")
    f4, f5 = config["fig04"], config["fig05"]
    et, se, lr = c["eps_terms"], c["se2_bound"], c["limit_regimes"]
    step = slow.dt / 1.5  # dt and dt/2: 3 steps of dt/2 per step of dt
    total = 2 * 2 * len(et["mu"]) * _slow_runs_seconds(et["eps"], slow.t_end, step)
    total += (
        len(se["mu"])
        * (len(se["below"]) + len(se["above"]))
        * _slow_runs_seconds([se["eps"]], slow.t_end, step)
    )
    total += _slow_runs_seconds(c["slow_parts"]["eps"], f5["tau_end"], f5["dt"])
    n_full = 2 * 2 * len(lr["mu"]) * len(lr["eps"])
    return total + _runs_seconds("full", f4["t_end"], f4["dt"], 1.0, n_full)  # t_end in fast time


def design_map_seconds(config: dict[str, Any], root: str | Path) -> float:
    """Estimated CPU seconds (one core) of the design map of config ``design_map``.

    The map's cost-guard estimate (:func:`nes_repro.design.placement.map_work_seconds`),
    with its structure file read from ``root``: an upper bound.
    """
    from nes_repro.design.placement import map_work_seconds, parse_vary, placement_values
    from nes_repro.model.structure_file import load_structure

    d = config["design_map"]
    spec = load_structure(Path(root) / d["system"])
    name, lo, hi = parse_vary(d["vary"])
    n = len(placement_values(spec, name, lo, hi, d["n_vary"]))
    try:
        return map_work_seconds(spec, float(d["eps"]), n, d["search"])
    except ParameterError as err:  # the schema leaves the keys to the design options
        raise ParameterError(f"config design_map.search: {err}") from None


def pipeline_work(
    config: dict[str, Any], omega: float, atlas_eps=None, root: str | Path = "."
) -> list[WorkItem]:
    """The simulation work of ``config``, part by part.

    Parameters
    ----------
    config : dict
        A validated pipeline config.
    omega : float
        The wing's Hopf frequency (the full order runs ``t_end / (eps omega dt)`` steps).
    atlas_eps : sequence of float, optional
        The atlas's eps grid; the atlas is counted only when it is given.
    root : path-like, optional
        The repository, which relative structure-file paths of the config are read from.
    """
    f6 = config["fig06"]
    items = [
        WorkItem(
            "Fig. 6 limit sweeps",
            "fig06.n_mu_sim, fig06.eps, fig06.systems, search",
            _search_seconds(config, f6["systems"], f6["eps"], f6["n_mu_sim"], omega),
            ("limit_sweep", "limit_sweep_chunk"),
        )
    ]
    f4, f5, f2 = config["fig04"], config["fig05"], config["fig02"]
    items.append(
        WorkItem(
            "Fig. 4 runs",
            "fig04.t_end, fig04.dt, fig04.thetas",
            _runs_seconds("full", f4["t_end"], f4["dt"], 1.0, 2 * len(f4["thetas"])),  # t_end in fast time
            ("fig04_runs",),
        )
    )
    items.append(
        WorkItem(
            "Fig. 5 run",
            "fig05.tau_end, fig05.eps, fig05.dt",
            _runs_seconds("slow", f5["tau_end"], f5["dt"], f5["eps"]),
            ("fig05_slow_flow",),
        )
    )
    span = f2["v_end"] - f2["v0"]  # the slow time of the normal form's run
    fig2 = _runs_seconds("normal-form", span, f2["dt"], f2["eps_hat"]) if span > 0 else 0.0
    items.append(WorkItem("Fig. 2 run", "fig02.eps_hat, fig02.dt", fig2, ("normal_form",)))
    if "jump_scaling" in config:
        items.append(
            WorkItem(
                "jump scaling runs",
                "jump_scaling.eps, jump_scaling.tau_end, jump_scaling.dt",
                _jump_scaling_seconds(config),
                ("jump_scaling",),
            )
        )
    if "claims_data" in config:
        items.append(
            WorkItem(
                "claims data runs",
                "claims_data.fold_passage.eps, claims_data.paired, claims_data.smr_bound",
                _claims_data_seconds(config, omega),
                ("claims_data",),
            )
        )
    if "design_map" in config:
        items.append(
            WorkItem(
                "design map",
                "design_map.n_vary, design_map.eps, design_map.search",
                design_map_seconds(config, root),
                ("design_map",),
            )
        )
    if atlas_eps is not None:
        a = config["atlas"]
        items.append(
            WorkItem(
                "atlas limit searches",
                "atlas.n_eps, atlas.eps_min, atlas.n_mu, atlas.systems, search",
                _search_seconds(config, a["systems"], atlas_eps, a["n_mu"], omega),
                ("atlas_chunk",),
            )
        )
    return items


def check_budget(items: list[WorkItem], budget: dict[str, Any], cores: int) -> float:
    """Refuse work estimated above ``budget["max_minutes"]`` of wall time on ``cores``.

    Returns
    -------
    float
        The estimated wall time in seconds (the CPU total divided by ``cores``).

    Raises
    ------
    ParameterError
        One line naming the largest part, its config keys, the estimate and the budget.
    """
    cores = max(1, int(cores))
    wall = sum(i.seconds for i in items) / cores
    limit = 60.0 * float(budget["max_minutes"])
    if wall > limit and not budget.get("allow_over_budget", False):
        top = max(items, key=lambda i: i.seconds)
        raise ParameterError(
            f"config {top.keys}: this run is estimated at ~{format_duration(wall)} on {cores} core(s), "
            f"most of it the {top.label} (nes_repro.pipeline.budget), over budget.max_minutes = "
            f"{float(budget['max_minutes']):g}; make them smaller or set budget.allow_over_budget: true"
        )
    return wall

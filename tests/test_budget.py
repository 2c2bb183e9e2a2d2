"""The work budget of a pipeline configuration (nes_repro.pipeline.budget)."""

from __future__ import annotations

import copy
import time
from pathlib import Path

import pytest
import yaml

from nes_repro.model.errors import ParameterError
from nes_repro.pipeline.budget import check_budget, pipeline_work
from nes_repro.simulate.limit_search import DEFAULT_DT

ROOT = Path(__file__).resolve().parents[1]
CONFIG = yaml.safe_load((ROOT / "config/config.yaml").read_text())
OMEGA = 0.78  # the wing's Hopf frequency, to two digits (the estimate is linear in 1/omega)


def test_shipped_config_is_within_budget_atlas_included():
    from nes_repro.pipeline.atlas import atlas_eps_grid

    a = CONFIG["atlas"]
    items = pipeline_work(CONFIG, OMEGA, atlas_eps_grid(a["eps_min"], a["eps_max"], a["n_eps"]))
    wall = check_budget(items, CONFIG["budget"], 2)
    assert 0 < wall < 60 * CONFIG["budget"]["max_minutes"]


def test_over_budget_refused_fast_naming_the_key():
    cfg = copy.deepcopy(CONFIG)
    cfg["fig06"]["n_mu_sim"] = 100_000_000
    t0 = time.perf_counter()
    with pytest.raises(ParameterError, match=r"fig06\.n_mu_sim.*over budget\.max_minutes = 30"):
        check_budget(pipeline_work(cfg, OMEGA), cfg["budget"], 2)
    assert time.perf_counter() - t0 < 1.0
    cfg["budget"]["allow_over_budget"] = True
    assert check_budget(pipeline_work(cfg, OMEGA), cfg["budget"], 2) > 1e6


def test_budget_grows_with_the_work():
    base = sum(i.seconds for i in pipeline_work(CONFIG, OMEGA))
    cfg = copy.deepcopy(CONFIG)
    cfg["fig06"]["n_mu_sim"] *= 2
    cfg["search"] = {"full": {"dt": DEFAULT_DT["full"] / 2}}
    assert sum(i.seconds for i in pipeline_work(cfg, OMEGA)) > 1.9 * base


def test_design_map_jump_scaling_and_claims_data_are_counted():
    items = {i.label: i for i in pipeline_work(CONFIG, OMEGA)}
    assert {"design map", "jump scaling runs", "claims data runs"} <= set(items)
    assert all(items[k].seconds > 0 for k in ("design map", "jump scaling runs", "claims data runs"))
    cfg = copy.deepcopy(CONFIG)
    cfg["design_map"]["n_vary"] = 2 * CONFIG["design_map"]["n_vary"]
    cfg["jump_scaling"]["eps"] = [e / 2 for e in CONFIG["jump_scaling"]["eps"]]
    more = {i.label: i.seconds for i in pipeline_work(cfg, OMEGA)}
    assert more["design map"] == pytest.approx(2 * items["design map"].seconds)
    assert more["jump scaling runs"] == pytest.approx(2 * items["jump scaling runs"].seconds)


def test_design_map_estimate_is_the_cost_guard_s():
    """The budget counts what the map's cost guard checks (n_limits_max searches a cell)."""
    from nes_repro.design.placement import MAP_OPTIONS, map_work_seconds
    from nes_repro.model.structure_file import load_structure

    spec = load_structure(ROOT / CONFIG["design_map"]["system"])
    one = map_work_seconds(spec, CONFIG["design_map"]["eps"], 1, CONFIG["design_map"]["search"])
    item = next(i for i in pipeline_work(CONFIG, OMEGA) if i.label == "design map")
    assert item.seconds == pytest.approx(CONFIG["design_map"]["n_vary"] * one)
    fewer = map_work_seconds(
        spec,
        CONFIG["design_map"]["eps"],
        1,
        {**CONFIG["design_map"]["search"], "n_limits_max": MAP_OPTIONS["n_limits_max"] // 2},
    )
    # the simulations halve with the searches; the theory's eigen-solves stay
    from nes_repro.simulate.cost import DESIGN_EIGEN_SOLVES, EigenEstimate

    eig = EigenEstimate(DESIGN_EIGEN_SOLVES, spec.primary.n_dof).seconds
    assert eig > 0 and fewer - eig == pytest.approx((one - eig) / 2, rel=0.01)


def test_over_budget_design_map_names_its_keys():
    cfg = copy.deepcopy(CONFIG)
    cfg["design_map"]["n_vary"] = 200
    cfg["design_map"]["eps"] = 1e-4
    cfg["budget"]["max_minutes"] = 1
    with pytest.raises(ParameterError, match=r"design_map\.n_vary.*design map"):
        check_budget(pipeline_work(cfg, OMEGA), cfg["budget"], 2)


@pytest.mark.parametrize(
    "path, label",
    [
        (("jump_scaling", "dt"), "jump scaling runs"),
        (("claims_data", "fold_passage", "dt"), "claims data runs"),
        (("claims_data", "paired", "dt"), "claims data runs"),
        (("claims_data", "smr_bound", "dt"), "claims data runs"),
    ],
)
def test_budget_counts_the_steps_the_rules_run_with(path, label):
    """The horizons and steps of these runs are config keys (their rules pass them): halving
    one makes its part dearer, as the runs are."""
    import copy

    def seconds(cfg):
        return next(i.seconds for i in pipeline_work(cfg, OMEGA) if i.label == label)

    cfg = copy.deepcopy(CONFIG)
    node = cfg
    for k in path[:-1]:
        node = node[k]
    before = seconds(cfg)
    node[path[-1]] /= 2
    assert seconds(cfg) > before * 1.001


def test_every_rule_that_simulates_is_priced():
    """A rule that takes the compiled kernel as its ``kernel`` input simulates; the budget must
    price it, or a new simulation would pass the guard unpriced (the engine's compile rule
    itself is the kernel's producer)."""
    import re

    from nes_repro.pipeline.atlas import atlas_eps_grid

    simulating = set()
    for smk in (ROOT / "workflow/rules").glob("*.smk"):
        for m in re.finditer(r"^rule (\w+):\n(.*?)(?=^rule |\Z)", smk.read_text(), re.S | re.M):
            if re.search(r"^\s+kernel=", m.group(2), re.M):
                simulating.add(m.group(1))
    assert {"limit_sweep", "atlas_chunk", "claims_data"} <= simulating  # the pattern finds them
    a = CONFIG["atlas"]
    items = pipeline_work(CONFIG, OMEGA, atlas_eps_grid(a["eps_min"], a["eps_max"], a["n_eps"]), root=ROOT)
    priced = {r for i in items for r in i.rules}
    assert simulating - priced == set(), f"rules that simulate with no budget item: {simulating - priced}"
    assert priced <= simulating


def test_a_misspelt_design_map_search_key_is_refused_naming_it():
    cfg = copy.deepcopy(CONFIG)
    cfg["design_map"]["search"]["rtoll"] = 1e-3
    with pytest.raises(ParameterError, match=r"^config design_map\.search: unknown design option\(s\) rtoll"):
        pipeline_work(cfg, OMEGA, root=ROOT)


def test_the_sweeps_estimate_is_the_sum_of_its_searches():
    from nes_repro.pipeline.budget import search_seconds

    cfg = yaml.safe_load(open(ROOT / "config" / "config.yaml"))
    f6 = cfg["fig06"]
    each = [search_seconds(cfg, s, e, f6["n_mu_sim"], 0.83) for s in f6["systems"] for e in f6["eps"]]
    item = next(i for i in pipeline_work(cfg, 0.83, root=ROOT) if i.label == "Fig. 6 limit sweeps")
    assert item.seconds == pytest.approx(sum(each), rel=1e-12)
    # one full-order search at eps costs what ten at 10 eps do: t_end / (eps omega dt) steps each
    assert search_seconds(cfg, "full", 0.001, 10, 0.83) == pytest.approx(
        search_seconds(cfg, "full", 0.01, 100, 0.83)
    )


def test_the_design_map_estimate_follows_its_step():
    from nes_repro.design.placement import map_work_seconds
    from nes_repro.model.structure_file import load_structure
    from nes_repro.simulate.cost import DESIGN_EIGEN_SOLVES, EigenEstimate

    spec = load_structure(ROOT / CONFIG["design_map"]["system"])
    eps = CONFIG["design_map"]["eps"]
    eig = EigenEstimate(DESIGN_EIGEN_SOLVES, spec.primary.n_dof).seconds
    coarse, fine = (map_work_seconds(spec, eps, 1, {"dt": dt}) - eig for dt in (0.1, 0.05))
    assert fine == pytest.approx(2 * coarse, rel=1e-3)  # twice the RK4 steps a run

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

"""Config -> library glue (nes_repro.pipeline.config): one source for each setting, validation."""

from __future__ import annotations

import copy
import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from nes_repro.model.errors import ParameterError, plain_numbers
from nes_repro.pipeline.config import pick
from nes_repro.pipeline.settings import search_schema, search_settings, validate_config
from nes_repro.simulate.limit_search import DEFAULT_DT, LimitSettings

ROOT = Path(__file__).resolve().parents[1]
CONFIG = yaml.safe_load((ROOT / "config/config.yaml").read_text())
SCHEMA = yaml.safe_load((ROOT / "workflow/schemas/config.schema.yaml").read_text())


def _merged(*files):
    cfg = {}
    for f in files:
        for k, v in yaml.safe_load((ROOT / f).read_text()).items():
            cfg[k] = {**cfg.get(k, {}), **v} if isinstance(v, dict) else v
    return cfg


def test_search_schema_is_the_dataclass():
    props = search_schema()["properties"]
    assert set(props) - {"slow", "full"} == {f.name for f in dataclasses.fields(LimitSettings)}
    assert props["rtol"]["type"] == "number" and props["n_scan"]["type"] == "integer"
    assert props["seeded"]["type"] == "boolean" and props["rho_min"]["type"] == ["number", "null"]


def test_defaults_live_in_the_library():
    """The shipped config restates no default: its search block is empty, and the
    settings of each system are the dataclass's with that system's step."""
    assert CONFIG["search"] == {}
    for system in ("slow", "full"):
        s = search_settings(CONFIG["search"], system)
        assert s == dataclasses.replace(LimitSettings(), dt=DEFAULT_DT[system])


def test_search_overrides_common_and_per_system():
    s = search_settings({"rtol": 0.002, "n_verify": 0, "slow": {"dt": 0.25}}, "slow")
    assert (s.rtol, s.n_verify, s.dt) == (0.002, 0, 0.25)
    assert search_settings({"slow": {"dt": 0.25}}, "full").dt == DEFAULT_DT["full"]
    with pytest.raises(ParameterError, match="unknown limit-search setting.*rtoll"):
        search_settings({"rtoll": 1e-3}, "slow")


@pytest.mark.parametrize("files", [["config/config.yaml"], ["config/config.yaml", "config/quick.yaml"]])
def test_shipped_configs_validate(files):
    validate_config(_merged(*files), SCHEMA)


@pytest.mark.parametrize(
    ("edit", "named"),
    [
        (lambda c: c["fig06"].update(n_mu_simm=3), "config fig06: .*'n_mu_simm'"),
        (lambda c: c["search"].update(slow={"dt": "x"}), "config search.slow.dt"),
        (lambda c: c["search"].update(n_scan=2), r"config search \(slow\): n_scan must be >= 3, got 2"),
        (lambda c: c.update(figure9={}), "config top level: .*'figure9'"),
        # a list whose repeated value would be drawn or computed twice
        (lambda c: c["fig06"].update(eps=[0.005, 0.02, 0.005]), r"config fig06.eps: .* non-unique"),
        (lambda c: c["fig04"].update(thetas=[0.9, 0.9]), r"config fig04.thetas: .* non-unique"),
        (lambda c: c["fig06"].update(systems=["full", "full"]), r"config fig06.systems: .* non-unique"),
    ],
)
def test_bad_config_names_the_key(edit, named):
    cfg = copy.deepcopy(CONFIG)
    edit(cfg)
    with pytest.raises(ParameterError, match=named):
        validate_config(cfg, SCHEMA)


def test_pick_is_exactly_the_keys_read():
    got = json.loads(pick(CONFIG, "wing", "fig06.eps", "nes.xi_h"))
    assert got == {"wing": CONFIG["wing"], "fig06": {"eps": CONFIG["fig06"]["eps"]}, "nes": {"xi_h": 5.0}}
    assert pick(CONFIG, "fig06.eps") == pick(CONFIG, "fig06.eps")  # canonical


def test_messages_show_plain_numbers():
    msg = f"exponent {np.float64(99999999.0)!r} bad, n={np.int64(3)!r}, {np.True_!r}"
    assert plain_numbers(msg) == "exponent 99999999.0 bad, n=3, True"
    assert str(ParameterError(msg)) == "exponent 99999999.0 bad, n=3, True"


@pytest.mark.parametrize(
    ("key", "value"), [("rtol", 1), ("rtol", 0.1), ("seed_width", 1.5), ("verify_width", 1)]
)
def test_a_search_tolerance_that_is_no_tolerance_is_refused(key, value):
    cfg = copy.deepcopy(CONFIG)
    cfg["search"] = {key: value}
    with pytest.raises(ParameterError, match=rf"config search \(slow\): {key} must be < .* got {value}"):
        validate_config(cfg, SCHEMA)

from pathlib import Path

import yaml

from nes_repro.claims import run_config
from nes_repro.claims.report_md import fmt

ROOT = Path(__file__).resolve().parents[1]


def _shipped():
    return run_config.shipped_configs(ROOT / "config/config.yaml", ROOT / "config/quick.yaml")


def test_shipped_configurations_are_recognised():
    shipped = _shipped()
    full = run_config.describe_config(shipped["full"], shipped, ["config/config.yaml"])
    assert full["profile"] == "full" and full["changed"] == {} and len(full["hash"]) == 12
    quick = run_config.describe_config(shipped["quick"], shipped, ["config/config.yaml", "config/quick.yaml"])
    assert quick["profile"] == "quick" and quick["changed"] == {} and quick["hash"] != full["hash"]


def test_changed_keys_are_named_against_the_nearest_profile():
    shipped = _shipped()
    over = yaml.safe_load("fig06: {eps: [0.001, 0.005, 0.02]}\nfig05: {eps: 0.01}")
    cfg = run_config.deep_merge(shipped["full"], over)
    files = run_config.shown_files(
        ["config/config.yaml", str(ROOT / "config/config.yaml"), "/somewhere/mine.yaml"], ROOT
    )
    assert files == ["config/config.yaml", "mine.yaml"]
    d = run_config.describe_config(cfg, shipped, files)
    assert d["profile"] == "full" and d["files"] == files
    assert d["changed"] == {
        "fig05.eps": {"run": 0.01, "shipped": 0.005},
        "fig06.eps": {"run": [0.001, 0.005, 0.02], "shipped": [0.001, 0.005, 0.02, 0.1]},
    }
    assert shipped["full"]["fig06"]["eps"][-1] == 0.1  # the merge copies, the shipped config stays


def test_report_numbers_are_rounded_to_what_is_stable():
    assert fmt(0.123456) == "0.123" and fmt(2.5e-14) == "~0" and fmt(-3e-15) == "~0" and fmt(0.0) == "~0"
    assert fmt(float("nan")) == "-" and fmt([1.23456, 7]) == "[1.23, 7]" and fmt(3) == "3"
    # a judged value far below its threshold is a bound, and its margin the threshold
    from nes_repro.claims.pointwise import judge
    from nes_repro.claims.report_md import _point_row

    row = _point_row(judge({"mu": 0.1}, 8.86e-11, below=1e-7, name="dev").to_dict())
    assert "| < 1e-09 | [< 1e-09, < 1e-09] |" in row and "| ~1e-07 |" in row
    assert "| 0.5 |" in _point_row(judge({"mu": 0.1}, 0.5, below=1.0, name="q").to_dict())

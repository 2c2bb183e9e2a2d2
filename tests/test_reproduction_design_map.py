"""The reproduction check covers the design map (rule design_map): its table by name and
tolerance, its preview by the hash of its table and of the map code."""

import shutil
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pandas as pd
import pytest

from nes_repro.design.placement import MAP_OPTIONS
from nes_repro.design.report_map import map_table, write_map_outputs
from nes_repro.pipeline import reproduction

ROOT = Path(__file__).resolve().parents[1]
CONFIG = reproduction.load_config(ROOT / "config/reproduction.yaml", ROOT / "config/config.yaml")
TABLE = "figures/data/design_map_wing.csv"
PREVIEW = "docs/figures/design_map_wing.png"


def _cell(value: float, rho: float, source: str = "simulation") -> dict:
    mu = [0.1, 0.3, 0.5]
    pts = [{"mu": m, "rho": rho * (1 - (m - 0.3) ** 2), "uncertainty": 3e-3 * rho} for m in mu]
    return {
        "value": value,
        "curve": {
            "mu": mu,
            "rho_eps": [None, 1.1 * rho, rho],
            "rho0": [1.0, 1.2, 1.1],
            "paper_mechanism": [False, True, True],
        },
        "points": pts if source == "simulation" else [],
        "mu_design": 0.3,
        "rho_limit_answer": rho,
        "rho_limit_answer_uncertainty": 3e-3 * rho if source == "simulation" else None,
        "sigma_limit_answer": 0.93 + 0.01 * rho,
        "sigma_margin_percent_answer": 1.0 + rho,
        "source": source,
        "paper_mechanism": source == "theory",
        "n_limits": 3 if source == "simulation" else 0,
        "n_simulations": 30 if source == "simulation" else 0,
    }


@pytest.fixture(scope="module")
def wing_map():
    cells = [_cell(-1.5, 4.9), _cell(0.0, 0.22), _cell(1.5, 4.5, "theory")]
    return {
        "kind": "placement",
        "parameter": "delta",
        "eps": 0.01,
        "limit_parameter": "Theta",
        "cells": cells,
        "best": dict(cells[0]),
    }


def _tree(root: Path, m: dict) -> Path:
    """A tree holding the map's table and preview as the rule writes them, and the map code."""
    shutil.copytree(
        ROOT / "src/nes_repro", root / "src/nes_repro", ignore=shutil.ignore_patterns("__pycache__")
    )
    out = SimpleNamespace(
        csv=str(root / TABLE), png=str(root / PREVIEW), pdf=str(root / "figures/design_map_wing.pdf")
    )
    write_map_outputs(m, "wing", out)
    return root


def _moved(m: dict, factor: float) -> dict:
    """The second simulated point of the first placement scaled by ``factor``."""
    out = {**m, "cells": [dict(c) for c in m["cells"]]}
    c = out["cells"][0]
    c["points"] = [dict(p) for p in c["points"]]
    c["points"][1]["rho"] *= factor
    return out


def test_the_map_tolerance_is_the_library_s_map_search_tolerance():
    assert CONFIG["tolerances"]["design_map_band"].cell == MAP_OPTIONS["rtol"]
    assert CONFIG["tolerances"]["design_map_mu"].atol == MAP_OPTIONS["mu_tolerance"]


def test_identical_map_trees_pass(tmp_path, wing_map):
    a, b = _tree(tmp_path / "a", wing_map), _tree(tmp_path / "b", wing_map)
    assert reproduction.check_trees(a, b, CONFIG) == ([], 2)


def test_a_simulated_map_limit_beyond_its_band_fails_naming_the_point(tmp_path, wing_map):
    a = _tree(tmp_path / "a", wing_map)
    b = _tree(tmp_path / "b", _moved(wing_map, 1.01))
    diffs, _ = reproduction.check_trees(a, b, CONFIG)
    assert (
        f"{TABLE}: series 'simulated', point delta [-]=-1.5, mu [-]=0.3: rho [-] in [rho [-], rho_upper [-]] "
        "committed 4.9 [4.9, 4.9147], fresh 4.949 [4.949, 4.9637]: (a) the fresh value is outside the "
        "committed band widened by one cell; (b) the committed value is outside the fresh band widened by "
        "one cell; (c) the bands do not overlap; (d) an end of one band is outside the other band widened by "
        "one cell (limit band, one cell = 0.003 |x| [design_map_band])" in diffs
    )
    # within the map's search tolerance the table passes
    c = _tree(tmp_path / "c", _moved(wing_map, 1.002))
    assert [d for d in reproduction.check_trees(a, c, CONFIG)[0] if d.startswith(TABLE)] == []


def test_counts_of_searches_are_not_compared_flags_are(tmp_path, wing_map):
    a = _tree(tmp_path / "a", wing_map)
    m = {**wing_map, "cells": [dict(c) for c in wing_map["cells"]]}
    m["cells"][1]["n_simulations"] += 5
    m["cells"][1]["n_limits"] += 1
    m["cells"][2]["paper_mechanism"] = False
    diffs, _ = reproduction.check_trees(a, _tree(tmp_path / "b", m), CONFIG)
    assert not any("n_simulations" in d or "n_limits" in d for d in diffs)
    assert any("series 'optimum', point delta [-]=1.5 #0: paper_mechanism [bool]" in d for d in diffs)


def _path(m: dict, points: list[dict]) -> dict:
    """The map with the first placement's search having visited ``points`` instead."""
    out = {**m, "cells": [dict(c) for c in m["cells"]]}
    out["cells"][0]["points"] = points
    return out


def test_another_search_path_reproduces_unless_its_points_contradict(wing_map):
    spec, tols = CONFIG["tables"]["design_map_wing"], CONFIG["tolerances"]
    pts = wing_map["cells"][0]["points"]
    base = map_table(wing_map, "wing")
    # one more intermediate point, on the curve: another path, the same answer
    extra = {"mu": 0.2, "rho": 4.9 * (1 - 0.1**2) - 0.01, "uncertainty": 0.0147}
    assert (
        reproduction.compare_table(TABLE, base, map_table(_path(wing_map, [*pts, extra]), "wing"), spec, tols)
        == []
    )
    # one point fewer
    assert (
        reproduction.compare_table(TABLE, base, map_table(_path(wing_map, pts[:2]), "wing"), spec, tols) == []
    )
    # a fresh point above every committed one: the committed search missed a better mu
    high = {"mu": 0.35, "rho": 5.2, "uncertainty": 0.0147}
    (line,) = reproduction.compare_table(
        TABLE, base, map_table(_path(wing_map, [*pts, high]), "wing"), spec, tols
    )
    assert line.startswith(
        f"{TABLE}: series 'simulated', point delta [-]=-1.5, mu [-]=0.35: point only in the fresh search, "
        "rho [-] 5.2: above every point of the other search (its highest band top 4.9147)"
    )
    # a fresh point below both its committed neighbours: a dip the committed search did not see
    low = {"mu": 0.2, "rho": 4.0, "uncertainty": 0.012}
    (line,) = reproduction.compare_table(
        TABLE, base, map_table(_path(wing_map, [*pts, low]), "wing"), spec, tols
    )
    assert "mu [-]=0.2: point only in the fresh search, rho [-] 4: below both neighbouring points" in line


def test_the_optimum_and_the_best_placement_must_match(wing_map):
    spec, tols = CONFIG["tables"]["design_map_wing"], CONFIG["tolerances"]
    base = map_table(wing_map, "wing")
    fresh = base[base["series"] != "best"]
    assert reproduction.compare_table(TABLE, base, fresh, spec, tols) == [
        f"{TABLE}: series 'best', point delta [-]=-1.5 #0: row only in the committed table"
    ]


def test_a_map_preview_not_drawn_from_the_committed_table_and_map_code_fails(tmp_path, wing_map):
    a = _tree(tmp_path / "a", wing_map)
    c = _tree(tmp_path / "c", wing_map)
    with open(a / "src/nes_repro/design/report_map.py", "a") as fh:
        fh.write("# edited\n")
    (line,) = reproduction.check_trees(a, c, CONFIG)[0]
    assert line.startswith(
        f"{PREVIEW}: not drawn from the committed {TABLE} and map code (preview records sha256:"
    )


def test_the_map_table_is_self_describing(wing_map):
    df = map_table(wing_map, "wing")
    assert list(df.columns[:3]) == ["series", "system", "delta [-]"] and "Theta_limit [-]" in df.columns
    assert set(df["series"]) == {"theory", "simulated", "optimum", "best"}
    best = df[df["series"] == "best"].iloc[0]
    assert (best["delta [-]"], best["rho [-]"], best["source"]) == (-1.5, 4.9, "simulation")
    opt = df[df["series"] == "optimum"]
    assert np.allclose(opt["rho_upper [-]"].iloc[:2] - opt["rho [-]"].iloc[:2], [3e-3 * 4.9, 3e-3 * 0.22])
    assert pd.isna(opt["rho_upper [-]"].iloc[2])  # a theory cell has no simulated uncertainty
    th = df[df["series"] == "theory"]
    assert list(th["source"].unique()) == ["theory, eq:defNewrhoml"]

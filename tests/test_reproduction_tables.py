"""The reproduction check's table rules on the committed tables: a 5 % change of any one
value fails, naming the file, the series, the point and the column; limits are intervals."""

import subprocess
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from nes_repro.pipeline import reproduction
from nes_repro.pipeline.reproduction_bands import zone_cells

ROOT = Path(__file__).resolve().parents[1]
CONFIG = reproduction.load_config(ROOT / "config/reproduction.yaml", ROOT / "config/config.yaml")
TOLS = CONFIG["tolerances"]

#: (table, series, column) whose reproducible precision is coarser than 5 % of its values.
COARSE = {
    # the maximiser over the atlas mu grid agrees to one grid step (0.028), the values are <= 0.58
    ("atlas_limits", "mu_opt_sim_full", "mu [-]"),
    ("atlas_limits", "mu_opt_sim_slow", "mu [-]"),
    # a placement's optimal mu agrees to the map's mu tolerance (0.04), the values are <= 0.58
    ("design_map_wing", "optimum", "mu [-]"),
    ("design_map_wing", "best", "mu [-]"),
    # the abscissa of a point of a search path: another point of another path, judged by
    # whether its limit contradicts the other path's points (test_reproduction_design_map)
    ("design_map_wing", "simulated", "mu [-]"),
}


def _tracked() -> list[str]:
    out = subprocess.run(
        ["git", "-C", str(ROOT), "ls-files", "figures/data/*.csv"], capture_output=True, text=True
    ).stdout.split()
    return out or pytest.skip("no figure table committed in this checkout")


def _cases(rel: str) -> list[tuple[str, str]]:
    """(series, column) of every compared numeric value of a committed table."""
    spec = CONFIG["tables"][Path(rel).stem]
    df = reproduction.read_table(ROOT / rel)
    skip = set(spec["key"]) | set(spec.get("not_compared", {}).get("columns", []))
    by = spec.get("series_column", "series")
    series = df[by].astype(str) if by in df else pd.Series("-", index=df.index)
    cols = [c for c in df.columns if c not in skip and not c.endswith("[bool]")]
    cols = [c for c in cols if pd.api.types.is_numeric_dtype(df[c])]
    return [(s, c) for s in series.unique() for c in cols if df.loc[series == s, c].abs().gt(0).any()]


def _window(df: pd.DataFrame, series: str, i: int, by: str = "series") -> pd.DataFrame:
    """The rows of one series (at most 200 around row ``i``: the rules are per series and row)."""
    rows = df.index[(df[by].astype(str) == series) if by in df else slice(None)]
    if len(rows) > 500:
        k = rows.get_loc(i)
        rows = rows[max(0, k - 100) : k + 100]
    return df.loc[rows]


def _zone_rows(df: pd.DataFrame, spec: dict, series: str, col: str) -> np.ndarray:
    """Rows whose ``col`` is judged by the zone rule of a flagged limit."""
    for rule in spec["quantities"]:
        band = rule.get("band", {})
        if col in band.values() and ("series" not in rule or series in rule["series"]):
            return zone_cells(df, df, band, TOLS[rule["tolerance"]]) > 0
    return np.zeros(len(df), bool)


def test_a_five_percent_change_of_any_value_of_any_table_fails_naming_it():
    # every value but those of a flagged limit, whose zone is known only to 10 %: 12 % there
    checked = 0
    for rel in _tracked():
        name = Path(rel).stem
        df = reproduction.read_table(ROOT / rel)
        for s, col in _cases(rel):
            if (name, s, col) in COARSE:
                continue
            by = CONFIG["tables"][name].get("series_column", "series")
            sel = (df[by].astype(str) == s) if by in df else np.ones(len(df), bool)
            factor = 1.05
            flagged = _zone_rows(df, CONFIG["tables"][name], s, col)
            if flagged.any() and not flagged[sel].all():
                sel = sel & ~flagged  # 5 % of a limit judged by the band rule
            elif flagged.any():
                factor = 1.12  # a zone is judged to its zone tolerance, 10 %
            i = df.loc[sel, col].abs().idxmax()  # the largest value: 5 % of it is the largest change
            moved = df.astype({col: float})
            moved.loc[i, col] *= factor
            a, b = _window(df, s, i, by), _window(moved, s, i, by)
            lines = reproduction.compare_table(rel, a, b, CONFIG["tables"][name], TOLS)
            assert any(ln.startswith(f"{rel}: series {s!r}, point ") and col in ln for ln in lines), (
                rel,
                s,
                col,
                lines,
            )
            checked += 1
    assert checked > 60


def test_the_line_of_a_moved_limit_names_both_values_bands_and_the_rule():
    rel = "figures/data/atlas_limits.csv"
    df = reproduction.read_table(ROOT / rel)
    i = df.index[df["series"] == "full_order_limit"][0]
    moved = df.copy()
    moved.loc[i, ["rho_limit [-]", "rho_lo [-]", "rho_hi [-]"]] *= 1.05
    lines = reproduction.compare_table(rel, df, moved, CONFIG["tables"]["atlas_limits"], TOLS)
    r = df.loc[i]
    assert lines == [
        f"{rel}: series 'full_order_limit', point eps [-]={r['eps [-]']:.10g} #0: "
        f"rho_limit [-] in [rho_lo [-], rho_hi [-]] committed {r['rho_limit [-]']:.10g} "
        f"[{r['rho_lo [-]']:.10g}, {r['rho_hi [-]']:.10g}], fresh {1.05 * r['rho_limit [-]']:.10g} "
        f"[{1.05 * r['rho_lo [-]']:.10g}, {1.05 * r['rho_hi [-]']:.10g}]: (a) the fresh value is outside "
        "the committed band widened by one cell; (b) the committed value is outside the fresh band "
        "widened by one cell; (c) the bands do not overlap; (d) an end of one band is outside the other "
        "band widened by one cell (limit band, one cell = 0.001 |x| [limit_band])"
    ]


def test_a_column_computed_from_a_limit_moves_with_it():
    rel = "figures/data/atlas_limits.csv"
    df = reproduction.read_table(ROOT / rel)
    i = df.index[df["series"] == "full_order_limit"][3]
    spec = CONFIG["tables"]["atlas_limits"]
    # the limit one cell up, its band with it: Theta may follow by as much, relatively
    moved = df.copy()
    moved.loc[i, ["rho_limit [-]", "rho_lo [-]", "rho_hi [-]", "Theta_limit [-]"]] *= 1.001
    assert reproduction.compare_table(rel, df, moved, spec, TOLS) == []
    # Theta moving with an unmoved limit fails, by its own rule
    moved = df.copy()
    moved.loc[i, "Theta_limit [-]"] *= 1 + 1e-6
    (line,) = reproduction.compare_table(rel, df, moved, spec, TOLS)
    assert "Theta_limit [-] committed" in line and "its limit rho_limit [-] moved by 0" in line
    assert line.endswith("[follows_limit])")


def test_a_band_is_closed_and_nan_equals_nan():
    tol = reproduction.LimitBand("t", 1e-3, 0.0, "r")
    v = np.array([1.0, np.nan, 1.0])
    committed = (v, v, v * 1.001)
    fresh = (np.array([1.001, np.nan, np.nan]), np.array([1.001, np.nan, np.nan]), np.array([1.002001, 1, 1]))
    fails = reproduction.band_failures(committed, fresh, tol)
    assert [bool(f[0]) for f in fails.values()] == [False] * 4  # touching brackets reproduce
    assert [bool(f[1]) for f in fails.values()] == [False] * 4  # NaN on both sides
    assert bool(fails["a"][2])  # NaN on one side only


def _flagged_row(rel: str = "figures/data/atlas_limits.csv"):
    df = reproduction.read_table(ROOT / rel)
    rows = df.index[(df["series"] == "full_order_limit") & df["non_monotone [bool]"]]
    if not len(rows):
        pytest.skip("no flagged limit in the committed table")
    return rel, df, rows[0]


def test_a_flagged_limit_is_judged_by_its_zone_and_its_flags_may_flip():
    rel, df, i = _flagged_row()
    spec, tol = CONFIG["tables"]["atlas_limits"], TOLS["limit_band"]
    k = tol.zone_cells * tol.cell
    lo, hi = df.loc[i, "rho_lo [-]"], df.loc[i, "rho_hi [-]"]
    # another path: the value anywhere in the zone, the ends within the zone tolerance, flags off
    moved = df.copy()
    moved.loc[i, ["rho_limit [-]", "rho_lo [-]", "rho_hi [-]"]] = [hi, lo * (1 - 0.9 * k), hi * (1 + 0.9 * k)]
    moved.loc[i, ["non_monotone [bool]", "roundoff_sensitive [bool]"]] = False
    moved.loc[i, "Theta_limit [-]"] *= moved.loc[i, "rho_limit [-]"] / df.loc[i, "rho_limit [-]"]
    assert reproduction.compare_table(rel, df, moved, spec, TOLS) == []
    # an end beyond the zone tolerance, or a value outside its own band, fails
    far = df.copy()
    far.loc[i, "rho_hi [-]"] = hi * (1 + 1.2 * k)
    (line,) = reproduction.compare_table(rel, df, far, spec, TOLS)
    assert "(z)" in line and "zone of a flagged limit" in line
    out = df.copy()
    out.loc[i, "rho_limit [-]"] = hi * (1 + 0.5 * k)
    out.loc[i, "Theta_limit [-]"] *= out.loc[i, "rho_limit [-]"] / df.loc[i, "rho_limit [-]"]
    (line,) = reproduction.compare_table(rel, df, out, spec, TOLS)
    assert "(e) a value lies outside its own band" in line


def test_an_infinity_is_reproduced_by_the_same_infinity_only():
    inf = np.inf
    tol = reproduction.Tolerance("t", 1e-6, 0.0, "r")
    ok = tol.accepts(np.array([inf, -inf, inf, 1.0]), np.array([inf, -inf, 1e308, inf]))
    assert ok.tolist() == [True, True, False, False]
    band = reproduction.LimitBand("t", 1e-3, 0.0, "r")
    v = np.array([inf, inf])
    fails = reproduction.band_failures((v, v, v), (v, v, np.array([inf, 2.0])), band)
    assert not any(bool(f[0]) for f in fails.values())  # the same infinite limit and band
    assert any(bool(f[1]) for f in fails.values())  # a band end that moved is a difference

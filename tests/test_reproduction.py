"""The reproduction check fails, naming the point, when a published result moves beyond its tolerance."""

import importlib.util
import shutil
import subprocess
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pandas as pd
import pytest
import xarray as xr

from nes_repro.figures import _style, fig06_mitigation_limits, tables
from nes_repro.model.wing import wing_nes, wing_primary
from nes_repro.pipeline import analytics, reproduction
from nes_repro.simulate.limit_search import LimitSettings
from nes_repro.theory.reduction import reduce_system

ROOT = Path(__file__).resolve().parents[1]
CONFIG = reproduction.load_config(ROOT / "config/reproduction.yaml", ROOT / "config/config.yaml")
TABLE = "figures/data/fig06_mitigation_limits.csv"
PREVIEW = "docs/figures/fig06_mitigation_limits.png"
SCRIPT = ROOT / "scripts" / "check_reproduction.py"


@pytest.fixture(scope="module")
def fig06_table():
    red = reduce_system(wing_primary(), wing_nes(0.005, 0.25))
    lim = analytics.analytic_limits_dataset(red.a, red.b, red.alpha, [0.005, 0.1], n_mu=12)
    sweep = xr.Dataset(
        {
            "rho_limit": ("mu", [1.8, 2.2]),
            "rho_lo": ("mu", [1.799, 2.199]),
            "rho_hi": ("mu", [1.8018, 2.2022]),
        },
        coords={"mu": [0.2, 0.4]},
        attrs={"system": "full", "eps": 0.005},
    )
    return tables.fig06_table(lim, [sweep])


def _tree(root: Path, df: pd.DataFrame, report: str = "# Report\nverdict: reproduced\n") -> Path:
    """A tree with the three kinds of published file, written as the figure rule writes them."""
    (root / "config").mkdir(parents=True)
    # the figure code and the package modules it imports
    shutil.copytree(
        ROOT / "src/nes_repro", root / "src/nes_repro", ignore=shutil.ignore_patterns("__pycache__")
    )
    (root / "REPORT.md").write_text(report)
    out = SimpleNamespace(
        csv=root / TABLE, png=root / PREVIEW, pdf=root / "figures/fig06_mitigation_limits.pdf"
    )
    _style.write_outputs(df, fig06_mitigation_limits.draw(df), out)
    return root


def _moved(df, series, column, factor, eps=0.005, mu=0.4):
    """One point of one series scaled by ``factor`` (a simulated limit moves with its band)."""
    out = df.copy()
    if series == "full order":
        column = ["rho [-]", "rho_lo [-]", "rho_hi [-]"]
    i = out.index[(out.series == series) & np.isclose(out["eps [-]"], eps) & np.isclose(out["mu [-]"], mu)]
    if not len(i):  # the analytic curves sit on their own mu grid: take the point nearest mu
        rows = out.index[(out.series == series) & np.isclose(out["eps [-]"], eps)]
        i = [rows[np.argmin(np.abs(out.loc[rows, "mu [-]"].to_numpy() - mu))]]
    out.loc[i, column] = out.loc[i, column] * factor
    return out


def test_identical_trees_pass(tmp_path, fig06_table):
    a = _tree(tmp_path / "a", fig06_table)
    b = _tree(tmp_path / "b", fig06_table)
    assert reproduction.check_trees(a, b, CONFIG) == ([], 3)


def test_a_simulated_limit_beyond_its_band_fails_naming_the_point(tmp_path, fig06_table):
    a = _tree(tmp_path / "a", fig06_table)
    b = _tree(tmp_path / "b", _moved(fig06_table, "full order", "rho [-]", 1.003))
    diffs, _ = reproduction.check_trees(a, b, CONFIG)
    (line,) = [d for d in diffs if d.startswith(TABLE)]
    assert line.startswith(
        f"{TABLE}: series 'full order', point eps [-]=0.005, mu [-]=0.4 #0: rho [-] in [rho_lo [-], "
        "rho_hi [-]] committed 2.2 [2.199, 2.2022], fresh 2.2066 [2.205597, 2.2088066]: (a) the fresh "
        "value is outside the committed band widened by one cell; (b) "
    )
    assert line.endswith("(limit band, one cell = 0.001 |x| [limit_band])")
    # within one cell the table passes (the preview is compared on its own)
    c = _tree(tmp_path / "c", _moved(fig06_table, "full order", "rho [-]", 1.0005))
    assert [d for d in reproduction.check_trees(a, c, CONFIG)[0] if d.startswith(TABLE)] == []


def _shifted(df: pd.DataFrame, cells: int) -> pd.DataFrame:
    """The full-order limit at eps 0.005, mu 0.4 found ``cells`` grid cells higher: its
    bracket (limit, harmful) one cell wide on the grid of ratio 1 + rtol."""
    out = df.copy()
    i = out.index[(out.series == "full order") & np.isclose(out["mu [-]"], 0.4)]
    r = 1 + LimitSettings().rtol
    rho = 2.2 * r**cells
    out.loc[i, ["rho [-]", "rho_lo [-]", "rho_hi [-]"]] = [rho, rho, rho * r]
    return out


def test_a_limit_one_grid_cell_away_reproduces_two_cells_do_not():
    spec, tols = CONFIG["tables"]["fig06_mitigation_limits"], CONFIG["tolerances"]
    red = reduce_system(wing_primary(), wing_nes(0.005, 0.25))
    lim = analytics.analytic_limits_dataset(red.a, red.b, red.alpha, [0.005], n_mu=3)
    sweep = xr.Dataset(
        {"rho_limit": ("mu", [2.2]), "rho_lo": ("mu", [2.2]), "rho_hi": ("mu", [2.2 * 1.001])},
        coords={"mu": [0.4]},
        attrs={"system": "full", "eps": 0.005},
    )
    df = tables.fig06_table(lim, [sweep])
    # two runs that disagree at one grid point: their brackets touch
    assert reproduction.compare_table("t.csv", df, _shifted(df, 1), spec, tols) == []
    assert reproduction.compare_table("t.csv", _shifted(df, 1), df, spec, tols) == []
    # two cells: the fresh limit is at the committed harmful end widened by one cell (a and b
    # hold, just), but the brackets are disjoint
    (line,) = reproduction.compare_table("t.csv", df, _shifted(df, 2), spec, tols)
    assert "(a)" not in line and "(c) the bands do not overlap" in line


def test_an_analytic_curve_moved_by_round_off_plus_fails(tmp_path, fig06_table):
    a = _tree(tmp_path / "a", fig06_table)
    b = _tree(tmp_path / "b", _moved(fig06_table, "rho0* zeroth order (eq:laidNES)", "rho [-]", 1 + 1e-7))
    diffs, _ = reproduction.check_trees(a, b, CONFIG)
    assert any("series 'rho0* zeroth order (eq:laidNES)', point eps [-]=0.005, mu [-]=" in d for d in diffs)
    assert all("[analytic]" in d for d in diffs if d.startswith(TABLE))


def test_a_changed_report_line_fails_naming_the_line(tmp_path, fig06_table):
    a = _tree(tmp_path / "a", fig06_table)
    b = _tree(tmp_path / "b", fig06_table, report="# Report\nverdict: partly reproduced\n")
    diffs, _ = reproduction.check_trees(a, b, CONFIG)
    assert diffs == [
        "REPORT.md: line 2: committed 'verdict: reproduced', fresh 'verdict: partly reproduced' "
        "(text differs: compared exactly)"
    ]


def test_a_preview_not_drawn_from_the_committed_table_fails(tmp_path, fig06_table):
    a = _tree(tmp_path / "a", fig06_table)
    # a fresh table within tolerance: its preview differs, the committed one is still its table's
    c = _tree(tmp_path / "c", _moved(fig06_table, "full order", "rho [-]", 1.0009))
    assert reproduction.check_trees(a, c, CONFIG)[0] == []
    # a stale committed preview: drawn from the zeroth-order curve 5 % high
    stale = _tree(tmp_path / "stale", _moved(fig06_table, "rho0* zeroth order (eq:laidNES)", "rho [-]", 1.05))
    shutil.copy(stale / PREVIEW, a / PREVIEW)
    (line,) = reproduction.check_trees(a, c, CONFIG)[0]
    assert line.startswith(
        f"{PREVIEW}: not drawn from the committed {TABLE} and figure code (preview records sha256:"
    )
    # figure code changed after the preview was drawn
    a = _tree(tmp_path / "a2", fig06_table)
    with open(a / "src/nes_repro/figures/fig06_mitigation_limits.py", "a") as fh:
        fh.write("# edited\n")
    assert reproduction.check_trees(a, c, CONFIG)[0][0].startswith(f"{PREVIEW}: not drawn from the committed")


def test_an_edited_preview_fails_naming_its_pixels(tmp_path, fig06_table):
    from PIL import Image, PngImagePlugin

    a = _tree(tmp_path / "a", fig06_table)
    b = _tree(tmp_path / "b", fig06_table)
    im = Image.open(a / PREVIEW)
    info = PngImagePlugin.PngInfo()
    info.add_text(_style.SOURCE_KEY, im.info[_style.SOURCE_KEY])  # the hash kept, the pixels edited
    edited = im.convert("RGB")
    edited.paste((255, 0, 0), (100, 100, 160, 160))
    edited.save(a / PREVIEW, pnginfo=info)
    (line,) = reproduction.check_trees(a, b, CONFIG)[0]
    assert line.startswith(f"{PREVIEW}: pixels: RMS difference") and "x 100-159, y 100-159" in line
    edited.save(a / PREVIEW)  # saved without the hash
    assert "preview records no source hash" in reproduction.check_trees(a, b, CONFIG)[0][0]


def test_missing_rows_files_and_tolerances_are_differences(tmp_path, fig06_table):
    a = _tree(tmp_path / "a", fig06_table)
    last_full = fig06_table.index[fig06_table["series"] == "full order"][-1]
    b = _tree(tmp_path / "b", fig06_table.drop(index=last_full))
    diffs, _ = reproduction.check_trees(a, b, CONFIG)
    assert any(
        "series 'full order', point eps [-]=0.005, mu [-]=0.4 #0: row only in the committed table" in d
        for d in diffs
    )
    (b / PREVIEW).unlink()
    assert (
        f"{PREVIEW}: committed but not produced by the fresh run" in reproduction.check_trees(a, b, CONFIG)[0]
    )
    spec = {"key": ["series", "eps [-]", "mu [-]"], "quantities": []}
    lines = reproduction.compare_table("t.csv", fig06_table, fig06_table, spec, CONFIG["tolerances"])
    assert "t.csv: series 'full order': column 'rho [-]' has no tolerance in the reproduction config" in lines


def test_every_committed_table_has_a_key_and_a_tolerance_per_numeric_column():
    tracked = subprocess.run(
        ["git", "-C", str(ROOT), "ls-files", "figures/data/*.csv"], capture_output=True, text=True
    ).stdout.split()
    if not tracked:
        pytest.skip("no figure table committed in this checkout")
    from nes_repro.figures import REGISTRY

    missing = sorted(s.name for s in REGISTRY if f"figures/data/{s.name}.csv" not in tracked)
    assert not missing, f"figures of the registry without a committed table (build, commit): {missing}"
    for rel in tracked:
        name = Path(rel).stem
        assert name in CONFIG["tables"], rel
        df = reproduction.read_table(ROOT / rel)
        assert reproduction.compare_table(rel, df, df, CONFIG["tables"][name], CONFIG["tolerances"]) == []


def test_every_tolerance_states_its_reason_and_config_keys_resolve(tmp_path):
    tols = CONFIG["tolerances"].values()
    assert all(t.reason and (getattr(t, "cell", 0) > 0 or t.rtol > 0 or t.atol > 0) for t in tols)
    assert CONFIG["tolerances"]["limit_band"].cell == LimitSettings().rtol  # the library's, not a copy
    assert CONFIG["reports"]["rule"].rtol == 2 * LimitSettings().rtol
    bad = tmp_path / "r.yaml"
    bad.write_text(
        "reports: {files: [], digits: 3, reason: r}\npreviews: {pattern: x}\n"
        "tolerances: {t: {rtol_from: fig06.nope, reason: r}}\ntables: {}\n"
    )
    with pytest.raises(ValueError, match="'fig06.nope' is not a key of the pipeline config"):
        reproduction.load_config(bad, ROOT / "config/config.yaml")


def _script():
    spec = importlib.util.spec_from_file_location("check_reproduction", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _with_config(root: Path) -> Path:
    for f in ("config.yaml", "reproduction.yaml"):
        shutil.copy(ROOT / "config" / f, root / "config" / f)
    return root


def test_script_exit_codes(tmp_path, fig06_table, capsys):
    mod = _script()
    a = _with_config(_tree(tmp_path / "a", fig06_table))
    b = _tree(tmp_path / "b", fig06_table, report="other\n")
    assert mod.main([str(a), str(a), "--committed-worktree"]) == 0
    assert mod.main([str(a), str(b), "--committed-worktree"]) == 1
    out = capsys.readouterr().out
    assert "REPORT.md: line 1: committed '# Report', fresh 'other'" in out
    assert (
        "REPORT.md: line 2: committed 'verdict: reproduced', fresh '<no line>'" in out
        and "2 difference line(s)" in out
    )
    # a committed tree that is not a checkout: one line, exit 2
    assert mod.main([str(a), str(b)]) == 2
    err = capsys.readouterr().err
    assert err == (
        f"error: {a} is not a git checkout: pass --committed-worktree to compare its files as they are\n"
    )


def test_every_committed_preview_is_drawn_from_the_committed_table_and_code():
    tracked = subprocess.run(
        ["git", "-C", str(ROOT), "ls-files", "docs/figures/*.png"], capture_output=True, text=True
    ).stdout.split()
    if not tracked:
        pytest.skip("no preview committed in this checkout")
    stale = [d for rel in tracked for d in reproduction.compare_preview(rel, ROOT, ROOT, 0.0)]
    assert stale == [], "regenerate the previews with the workflow (see scripts/test.sh)"


def _commit(root: Path) -> Path:
    """Make ``root`` a git checkout with everything in it committed."""
    git = ["git", "-C", str(root), "-c", "user.name=t", "-c", "user.email=t@example.org"]
    subprocess.run([*git, "init", "-q"], check=True)
    subprocess.run([*git, "add", "-A"], check=True)
    subprocess.run([*git, "-c", "commit.gpgsign=false", "commit", "-q", "-m", "results"], check=True)
    return root


def test_the_committed_side_is_head_not_the_working_tree(tmp_path, fig06_table, capsys):
    mod = _script()
    a = _commit(_with_config(_tree(tmp_path / "a", fig06_table)))
    assert mod.main([str(a), str(a)]) == 0
    assert "published files of HEAD " in capsys.readouterr().out
    # a build in place rewrites the published files: the check compares them with HEAD's blobs
    b = _tree(
        tmp_path / "b", _moved(fig06_table, "full order", "rho [-]", 1.05), "# Report\nverdict: partly\n"
    )
    for rel in (TABLE, PREVIEW, "REPORT.md"):
        shutil.copy(b / rel, a / rel)
    assert mod.main([str(a), str(a)]) == 1
    out = capsys.readouterr().out
    assert "REPORT.md: line 2: committed 'verdict: reproduced', fresh 'verdict: partly'" in out
    assert f"{TABLE}: series 'full order', point eps [-]=0.005, mu [-]=0.4 #0: rho [-] in " in out
    # the working tree compared with itself (the option for plain directories) sees nothing
    assert mod.main([str(a), str(a), "--committed-worktree"]) == 0


def test_deleted_and_missing_published_files_are_one_line_each(tmp_path, fig06_table, capsys):
    mod = _script()
    a = _commit(_with_config(_tree(tmp_path / "a", fig06_table)))
    fresh = _tree(tmp_path / "fresh", fig06_table)
    (fresh / TABLE).unlink()  # deleted in the fresh tree
    (a / PREVIEW).unlink()  # in HEAD, deleted from the committed working tree
    assert mod.main([str(a), str(fresh)]) == 1
    lines = capsys.readouterr().out.splitlines()
    # HEAD still holds the preview, which is compared (and reproduced)
    assert lines[:-1] == [f"{TABLE}: committed but not produced by the fresh run"]
    assert lines[-1].startswith("reproduction check: compared 2 published files of HEAD ")
    assert mod.main([str(a), str(fresh), "--committed-worktree"]) == 1
    out = capsys.readouterr().out
    assert f"{PREVIEW}: tracked by git but missing from the committed tree (not compared)\n" in out
    assert f"{TABLE}: committed but not produced by the fresh run\n" in out and "Traceback" not in out


def test_an_unreadable_file_and_a_missing_blob_are_one_line_each(tmp_path, fig06_table, capsys):
    a = _commit(_with_config(_tree(tmp_path / "a", fig06_table)))
    fresh = _tree(tmp_path / "fresh", fig06_table)
    (fresh / TABLE).write_bytes(b'"unclosed\n')
    diffs, _ = reproduction.check_head(a, fresh)
    (line,) = [d for d in diffs if d.startswith(TABLE)]
    assert line.startswith(f"{TABLE}: cannot be read (ParserError: ")
    sha = subprocess.run(
        ["git", "-C", str(a), "rev-parse", "HEAD:REPORT.md"], capture_output=True, text=True, check=True
    ).stdout.strip()
    (a / ".git" / "objects" / sha[:2] / sha[2:]).unlink()  # as in a partial clone
    diffs, _ = reproduction.check_head(a, fresh)
    assert diffs[0] == "REPORT.md: in HEAD but its content is missing from the repository (not compared)"
    empty = tmp_path / "empty"
    empty.mkdir()
    subprocess.run(["git", "-C", str(empty), "init", "-q"], check=True)
    with pytest.raises(reproduction.NotACheckout, match="has no commit"):
        reproduction.check_head(empty, fresh)


def test_a_table_without_an_expected_column_and_a_corrupt_preview_are_one_line_each(tmp_path, fig06_table):
    a = _commit(_with_config(_tree(tmp_path / "a", fig06_table)))
    fresh = _tree(tmp_path / "fresh", fig06_table)
    fig06_table.drop(columns=["series"]).to_csv(fresh / TABLE, index=False)
    (fresh / PREVIEW).write_bytes(b"\x89PNG\r\n\x1a\n not a picture")
    diffs, _ = reproduction.check_head(a, fresh)
    table = [d for d in diffs if d.startswith(TABLE)]
    assert len(table) == 1 and ("series" in table[0]) and "\n" not in table[0], diffs
    png = [d for d in diffs if d.startswith(PREVIEW)]
    assert len(png) == 1 and "cannot be read" in png[0], diffs

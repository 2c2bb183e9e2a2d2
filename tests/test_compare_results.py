"""scripts/compare_results.py: identical trees pass, any changed value, file or figure fails."""

import importlib.util
import json
from pathlib import Path

import numpy as np
import xarray as xr

SCRIPT = Path(__file__).resolve().parents[1] / "scripts" / "compare_results.py"
spec = importlib.util.spec_from_file_location("compare_results", SCRIPT)
compare_results = importlib.util.module_from_spec(spec)
spec.loader.exec_module(compare_results)


def _tree(root: Path, value: float = 1.0, created: str = "t0", pdf: bytes = b"%PDF-1") -> Path:
    (root / "results" / "sub").mkdir(parents=True)
    (root / "figures").mkdir()
    ds = xr.Dataset(
        {"rho": ("mu", np.array([0.5, value]))},
        coords={"mu": [0.1, 0.2]},
        attrs={"created": created, "git_commit": created, "equation": "eq:x"},
    )
    ds.to_netcdf(root / "results" / "sub" / "a.nc", engine="h5netcdf")
    (root / "results" / "claims.json").write_text(json.dumps([{"id": "x", "verdict": "reproduced"}]))
    (root / "figures" / "f.pdf").write_bytes(pdf)
    (root / "REPORT.md").write_text("report\n")
    return root


def test_identical_up_to_volatile_attributes(tmp_path):
    a = _tree(tmp_path / "a")
    b = _tree(tmp_path / "b", created="t1")
    diffs, n = compare_results.compare_trees(a, b)
    assert diffs == [] and n == 4
    assert compare_results.main([str(a), str(b)]) == 0


def test_a_changed_value_is_reported(tmp_path, capsys):
    a = _tree(tmp_path / "a")
    b = _tree(tmp_path / "b", value=1.0 + 1e-12)
    assert compare_results.main([str(a), str(b)]) == 1
    assert "variable 'rho' differs" in capsys.readouterr().out
    assert compare_results.main([str(a), str(b), "--rtol", "1e-9"]) == 0


def test_a_changed_report_line_is_named(tmp_path):
    a = _tree(tmp_path / "a")
    b = _tree(tmp_path / "b")
    (b / "REPORT.md").write_text("other\n")
    diffs, _ = compare_results.compare_trees(a, b)
    assert diffs == ["REPORT.md: line 1: A 'report', B 'other' (text, compared exactly)"]


def test_changed_figure_and_missing_file_are_reported(tmp_path):
    a = _tree(tmp_path / "a")
    b = _tree(tmp_path / "b", pdf=b"%PDF-2")
    (b / "results" / "claims.json").unlink()
    diffs, _ = compare_results.compare_trees(a, b)
    assert any("f.pdf: bytes differ" in d for d in diffs)
    assert any("claims.json: only in A" in d for d in diffs)

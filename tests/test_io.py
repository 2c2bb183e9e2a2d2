"""netCDF I/O (atomic write, provenance attributes) and ``nes-repro simulate``."""

import builtins
import json
import os

import numpy as np
import pytest
import xarray as xr

import nes_repro
from nes_repro.cli.main import main
from nes_repro.model.errors import ParameterError
from nes_repro.pipeline.io import git_commit, read_dataset, to_jsonable, write_dataset


def small_ds():
    t = np.linspace(0, 1, 11)
    return xr.Dataset({"r": ("time", t**2), "s": ("time", np.sqrt(t))}, coords={"time": t})


def test_round_trip_with_provenance(tmp_path):
    path = tmp_path / "run.nc"
    params = {"eps": 0.01, "flag": True, "nan": float("nan"), "a": [1.0, 2.0], "c": complex(1, 2)}
    write_dataset(small_ds(), path, parameters=params, equation="eq:slowReal", units={"time": "T", "r": "1"})
    ds = read_dataset(path)
    np.testing.assert_array_equal(ds.r.values, small_ds().r.values)
    assert ds.attrs["parameters"] == {
        "eps": 0.01,
        "flag": True,
        "nan": None,
        "a": [1.0, 2.0],
        "c": {"re": 1.0, "im": 2.0},
    }
    assert ds.attrs["equation"] == "eq:slowReal (eq. 22)"
    assert ds.attrs["nes_repro_version"] == nes_repro.__version__
    assert "git_commit" in ds.attrs and "created" in ds.attrs
    assert ds.time.attrs["units"] == "T" and ds.s.attrs["units"] == "1"


def test_parameters_given_as_json_string_are_merged(tmp_path):
    ds = small_ds()
    ds.attrs["parameters"] = json.dumps({"eps": 0.1, "mu": 0.3})
    write_dataset(ds, tmp_path / "a.nc", parameters={"mu": 0.4})
    assert read_dataset(tmp_path / "a.nc").attrs["parameters"] == {"eps": 0.1, "mu": 0.4}


def test_write_is_atomic(tmp_path, monkeypatch):
    path = tmp_path / "run.nc"
    write_dataset(small_ds(), path, parameters={"version": 1})

    def boom(self, *a, **k):
        raise RuntimeError("cannot encode")

    monkeypatch.setattr(xr.Dataset, "to_netcdf", boom)
    with pytest.raises(RuntimeError, match="cannot encode"):
        write_dataset(small_ds(), path, parameters={"version": 2})
    monkeypatch.undo()

    class Partial:  # a write that stops half-way (a full disk, a kill)
        def __init__(self, name, mode):
            self.fh = builtins.open(name, mode)

        def __enter__(self):
            return self

        def __exit__(self, *exc):
            self.fh.close()

        def write(self, data):
            self.fh.write(data[: len(data) // 2])
            raise OSError(28, "No space left on device")

    import nes_repro.pipeline.io as io

    monkeypatch.setattr(io, "open", Partial, raising=False)
    with pytest.raises(OSError, match="No space"):
        write_dataset(small_ds(), path, parameters={"version": 3})
    monkeypatch.undo()
    assert read_dataset(path).attrs["parameters"] == {"version": 1}
    assert os.listdir(tmp_path) == ["run.nc"]  # no temporary file left behind


def test_missing_paths_raise_parameter_error(tmp_path):
    with pytest.raises(ParameterError, match="does not exist"):
        write_dataset(small_ds(), tmp_path / "nope" / "a.nc")
    with pytest.raises(ParameterError, match="no such file"):
        read_dataset(tmp_path / "missing.nc")


def test_git_commit_reads_loose_packed_and_detached(tmp_path):
    sha1, sha2, sha3 = "a" * 40, "b" * 40, "c" * 40
    repo = tmp_path / "repo"
    (repo / ".git" / "refs" / "heads").mkdir(parents=True)
    (repo / "pkg").mkdir()
    (repo / ".git" / "HEAD").write_text("ref: refs/heads/main\n")
    (repo / ".git" / "refs" / "heads" / "main").write_text(sha1 + "\n")
    assert git_commit(repo / "pkg") == sha1
    (repo / ".git" / "refs" / "heads" / "main").unlink()
    (repo / ".git" / "packed-refs").write_text(f"# pack-refs\n{sha2} refs/heads/main\n")
    assert git_commit(repo / "pkg") == sha2
    (repo / ".git" / "HEAD").write_text(sha3 + "\n")
    assert git_commit(repo / "pkg") == sha3
    assert git_commit(tmp_path / "elsewhere") is None  # outside a checkout


def test_to_jsonable():
    assert to_jsonable({"a": np.float64(1.5), "b": np.array([1, 2]), "c": (np.inf,)}) == {
        "a": 1.5,
        "b": [1, 2],
        "c": [None],
    }


# ------------------------------------------------------------------ simulate CLI


@pytest.mark.parametrize(
    "argv, regime",
    [
        (["slow", "--theta", "0.95"], "smr"),
        (["slow", "--rho", "0.3", "--variant", "radial"], "complete_suppression"),
        (
            [
                "full",
                "--theta",
                "0.945",
                "--eps",
                "0.01",
                "--zeta-h",
                "0.3",
                "--xi-h",
                "4",
                "--xi-x",
                "4",
                "--xi-phi",
                "8",
                "--t-end",
                "200",
            ],
            "periodic",
        ),
        (["full", "--rho", "3.0", "--t-end", "50"], "no_mitigation"),
    ],
)
def test_simulate_json_and_netcdf(tmp_path, capsys, argv, regime):
    out = tmp_path / "run.nc"
    assert main(["simulate", *argv, "--json", "--out", str(out)]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["regime"] == regime
    ds = read_dataset(out)
    assert ds.attrs["regime"] == regime
    assert ds.attrs["summary"]["regime"] == regime
    assert ds.attrs["parameters"]["eps"] == d["parameters"]["eps"]
    assert {"r", "s", "r_env", "s_env", "tau"} <= set(ds.variables)
    assert ds.tau.attrs["units"].startswith("tau")


def test_simulate_normal_form_reports_the_airy_blowup(capsys):
    assert main(["simulate", "normal-form", "--eps-hat", "0.01", "--dt", "0.005", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["blew_up"] and d["regime"] is None
    assert d["v_blowup"] == pytest.approx(d["v_blowup_airy"], rel=2e-3)


@pytest.mark.parametrize(
    "argv, needle",
    [
        (["slow"], "--theta"),
        (["slow", "--theta", "0.95", "--t-end", "-1"], "--t-end"),
        (["full", "--theta", "0.95", "--dt", "0"], "--dt"),
        (["full", "--theta", "0.95", "--xi-x", "-1"], "--xi-x"),
        (["slow", "--rho", "1e6"], "--rho"),
        (["slow", "--theta", "0.95", "--out", "/nonexistent/dir/a.nc"], "--out"),
        (["normal-form", "--eps-hat", "-2"], "--eps-hat"),
        (["normal-form", "--theta", "0.94"], "eps_hat"),
    ],
)
def test_simulate_bad_input_exits_2(capsys, argv, needle):
    assert main(["simulate", *argv]) == 2
    err = capsys.readouterr().err
    assert needle in err and len(err.strip().splitlines()) == 1


def test_atomic_write_gives_the_usual_file_mode(tmp_path):
    import os

    from nes_repro._atomic import atomic_write_text

    umask = os.umask(0o022)
    try:
        p = atomic_write_text(tmp_path / "x.txt", "hello")
    finally:
        os.umask(umask)
    assert p.read_text() == "hello"
    assert (p.stat().st_mode & 0o777) == 0o644
    assert [f.name for f in tmp_path.iterdir()] == ["x.txt"]  # no temporary file left behind


def test_truncated_intermediate_names_file_and_command(tmp_path):
    path = tmp_path / "wing_reduction.nc"
    write_dataset(xr.Dataset({"x": ("i", np.arange(1000.0), {"units": "1", "long_name": "x"})}), path)
    assert float(read_dataset(path).x.sum()) == pytest.approx(499500.0)
    path.write_bytes(path.read_bytes()[:2000])
    with pytest.raises(ParameterError) as info:
        read_dataset(path)
    msg = str(info.value)
    assert "\n" not in msg and str(path) in msg and f"snakemake --cores 2 --force {path}" in msg


def test_not_netcdf(tmp_path):
    path = tmp_path / "x.nc"
    path.write_text("hello")
    with pytest.raises(ParameterError, match="cannot read"):
        read_dataset(path)

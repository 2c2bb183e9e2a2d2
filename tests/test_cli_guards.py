"""No silent hours, no tracebacks: extreme inputs of predict/simulate/limit/design exit 2 at once.

Every case runs in-process through ``nes_repro.cli.main.main`` and must end with exit
status 2 and one line on stderr naming the option and its value; none may start a
simulation (runs that would take hours are refused by the work estimate of
:mod:`nes_repro.simulate.cost` before they start).
"""

import json
import math

import numpy as np
import pytest
from fakes import limit_point

from nes_repro.cli.main import main
from nes_repro.simulate import cost

WING = "config/systems/wing.yaml"
PRED = ["predict", "--theta", "0.95"]
SLOW = ["simulate", "slow", "--theta", "0.95"]
FULL = ["simulate", "full", "--theta", "0.95"]
NF = ["simulate", "normal-form", "--theta", "0.95"]
LSLOW = ["limit", "slow"]
LFULL = ["limit", "full"]


def _design(tmp):
    return ["design", "--system", WING, "--out", str(tmp)]


def _value_forms(v: str) -> set[str]:
    """Ways a value may be printed: as typed, str(float), %g."""
    forms = {v}
    try:
        x = float(v)
    except ValueError:
        return forms
    forms |= {str(x), f"{x:g}", repr(x)}
    if math.isfinite(x) and x == int(x) and abs(x) < 1e16:
        forms.add(str(int(x)))
    return forms


CASES = [
    # predict: overflowing / non-physical values (--theta 1e308 was a numpy LinAlgError)
    (PRED, "--theta", "1e308"),
    (PRED, "--theta", "-1e308"),
    (PRED, "--theta", "1e300"),
    (PRED, "--theta", "inf"),
    (PRED, "--theta", "nan"),
    (PRED, "--theta", "-1"),
    (PRED, "--eps", "1e308"),
    (PRED, "--eps", "1"),
    (PRED, "--eps", "inf"),
    (PRED, "--eps", "0"),
    (PRED, "--xi-h", "1e308"),
    (PRED, "--xi-h", "1e-300"),
    (PRED, "--xi-h", "0"),
    (PRED, "--mh", "1e300"),
    (PRED, "--mh", "1e10"),  # finite, but the NES heavier than the structure it is on
    (PRED, "--mh", "-1"),
    (PRED, "--zeta-h", "1e308"),
    (PRED, "--zeta-h", "-1e308"),
    (PRED, "--mu", "1e308"),
    (PRED, "--mu", "0"),
    (PRED, "--delta", "1e308"),
    (PRED, "--delta", "nan"),
    (PRED, "--rho", "inf"),
    # simulate slow
    (SLOW, "--eps", "1e-9"),  # ~80 min of RK4: refused by the work estimate
    (SLOW, "--t-end", "1e308"),
    (SLOW, "--t-end", "0"),
    (SLOW, "--dt", "1e308"),
    (SLOW, "--dt", "1e-9"),
    (SLOW, "--dt", "-1"),
    (SLOW, "--r0", "1e308"),
    (SLOW, "--s0", "1e300"),
    (SLOW, "--s0", "-1"),
    (SLOW, "--sample-dt", "0"),
    (SLOW, "--theta", "1e308"),
    # simulate full
    (FULL, "--eps", "1e-9"),
    (FULL, "--t-end", "1e7"),
    (FULL, "--dt", "1e300"),
    (FULL, "--r0", "1e308"),
    (FULL, "--xi-x", "1e308"),
    (FULL, "--xi-phi", "-1"),
    (FULL, "--theta", "-1e308"),
    (FULL, "--mu", "nan"),
    # simulate normal-form
    (NF, "--eps-hat", "1e308"),
    (NF, "--eps-hat", "1e-12"),
    (NF, "--eps-hat", "0"),
    (NF, "--v0", "1e308"),
    (NF, "--v0", "-1e308"),
    (NF, "--q-bound", "1e308"),
    (NF, "--q0", "1e308"),
    (NF, "--dt", "1e308"),
    # limit: an hours-long run (eps = 1e-9) and the range/tolerance limits
    (LFULL + ["--zeta-h", "0.3"], "--eps", "1e-9"),
    (LSLOW, "--eps", "1e-9"),
    (LFULL, "--t-end", "1e308"),
    (LFULL, "--t-end", "1e6"),
    (LSLOW, "--dt", "1e-7"),
    (LSLOW, "--dt", "1e308"),
    (LSLOW, "--rtol", "1e-300"),
    (LSLOW, "--rtol", "0.6"),
    (LSLOW, "--rtol", "0"),
    (LSLOW, "--rho-max", "1e308"),
    (LSLOW, "--rho-max", "1e-9"),
    (LSLOW, "--rho-min", "1e308"),
    (LFULL, "--rho-min", "-1e308"),
    (LSLOW, "--mu", "0.5773502691896258"),
    (LSLOW, "--mu", "0.6"),
    (LFULL, "--zeta-h", "0"),
    (LSLOW, "--r0", "1e308"),
    (LSLOW, "--bound-factor", "1"),
    (LFULL, "--xi-h", "1e308"),
    (LFULL, "--mh", "1e-300"),
    (LSLOW, "--n-scan", "1000000000"),
    (LSLOW, "--n-verify", "100000000"),
    (LSLOW, "--points-per-round", "1000000000"),
]


def _run(capsys, argv):
    try:
        code = main(argv)
    except SystemExit as exc:
        code = exc.code
    out = capsys.readouterr()
    return code, out.out, out.err


def _argv(base, opt, value):
    """``base`` with ``opt=value``, dropping ``opt`` (and ``--theta`` for ``--rho``) from it."""
    argv = list(base)
    for o in {opt, "--theta"} if opt == "--rho" else {opt}:
        if o in argv:
            i = argv.index(o)
            del argv[i : i + 2]
    return [*argv, f"{opt}={value}"]


def _ids():
    return [" ".join(c[0][:2]) + f" {c[1]}={c[2]}" for c in CASES]


@pytest.mark.parametrize("base, opt, value", CASES, ids=_ids())
def test_extreme_input_is_a_one_line_exit_2(capsys, base, opt, value):
    code, out, err = _run(capsys, _argv(base, opt, value))
    assert code == 2, (code, out[-300:], err[-500:])
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert "Traceback" not in err and lines[0].startswith("nes-repro: error:")
    assert opt in lines[0], lines[0]
    assert any(f in lines[0] for f in _value_forms(value)), lines[0]


@pytest.mark.parametrize(
    "opt, value",
    [
        ("--eps", "1"),
        ("--eps", "1e308"),
        ("--eps", "0"),
        ("--xi-h", "1e308"),
        ("--mh", "1e300"),
        ("--mh", "1e10"),
    ],
)
def test_design_extreme_input_is_a_one_line_exit_2(capsys, tmp_path, opt, value):
    argv = _design(tmp_path) + (["--eps", "0.005"] if opt != "--eps" else []) + [f"{opt}={value}"]
    code, _, err = _run(capsys, argv)
    assert code == 2 and len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert opt in err and any(f in err for f in _value_forms(value)), err
    assert not any(tmp_path.iterdir())  # nothing written


def test_hours_long_run_is_refused_at_once_with_the_estimate(capsys):
    code, _, err = _run(capsys, ["limit", "full", "--eps", "1e-9", "--zeta-h", "0.3"])
    assert code == 2
    assert "--eps 1e-09" in err and "RK4 steps" in err and "--force" in err and "ns/step" in err


def test_design_validate_is_refused_before_any_simulation(capsys, tmp_path):
    code, out, err = _run(capsys, _design(tmp_path) + ["--eps", "1e-6", "--validate"])
    assert code == 2 and len(err.strip().splitlines()) == 1
    assert "--eps 1e-06" in err and "--force" in err
    assert not any(tmp_path.iterdir())


def test_force_runs_what_the_estimate_refuses(capsys):
    # above the limit the horizon is ~100 min of RK4, but the run blows up at tau < 1
    argv = ["simulate", "full", "--theta", "1.2", "--t-end", "1e7", "--json"]
    code, _, err = _run(capsys, argv)
    assert code == 2 and "--t-end" in err
    code, out, _ = _run(capsys, [*argv, "--force"])
    assert code == 0
    d = json.loads(out)
    assert d["blew_up"] is True and d["t_stop"] < 10


def test_force_on_limit_and_the_threshold(capsys, monkeypatch):
    argv = ["limit", "slow", "--rtol", "0.05", "--n-verify", "0", "--json"]
    monkeypatch.setattr(cost, "MAX_SECONDS", 1e-6)  # every search is now "too long"
    code, _, err = _run(capsys, argv)
    assert code == 2 and "10-minute" not in err and "--force" in err
    code, out, _ = _run(capsys, [*argv, "--force"])
    assert code == 0 and json.loads(out)["rho_limit"] > 0


def test_default_runs_are_not_refused(capsys):
    # the default limit search is a few seconds here: far below the threshold
    from nes_repro.cli.common import wing_from_args
    from nes_repro.cli.main import build_parser
    from nes_repro.simulate.cost import estimate_limit
    from nes_repro.simulate.limit_search import LimitSettings

    args = build_parser().parse_args(["limit", "full"])
    _, _, red = wing_from_args(args)
    est = estimate_limit("full", LimitSettings(), 0.05, 1.5, red.eps * red.omega)
    assert est.seconds < cost.MAX_SECONDS / 20


def test_design_validate_progress_bar(capsys, monkeypatch):
    """``progress=True`` draws one tqdm bar over the validation points on stderr."""
    from nes_repro.design import simulated as sim
    from nes_repro.design.optimise import DesignOptions, design_structure
    from nes_repro.model.structure_file import load_structure

    seen = []

    def fake(primary, red, mu, nes0, settings, progress=False, seed=None):
        seen.append((mu, progress))
        return limit_point(mu, 2.0, rho_predicted=2.0)

    # every simulated limit of the design is faked (the validation's and its convergence
    # reruns: all run through design.simulated, whose name is patched here): the bar, not the
    # limits, is under test
    monkeypatch.setattr(sim, "simulated_limit", fake)
    spec = load_structure(WING)
    design_structure(
        spec, 0.005, validate=True, validate_mu=(0.2, 0.4), n_mu=21, options=DesignOptions(progress=True)
    )
    err = capsys.readouterr().err
    assert "design --validate" in err and "3/3" in err
    assert [p for _, p in seen[:3]] == [True, True, True]
    design_structure(
        spec, 0.005, validate=True, validate_mu=(0.2,), n_mu=21, options=DesignOptions(progress=False)
    )
    assert "design --validate" not in capsys.readouterr().err


def test_out_path_errors_are_one_line(capsys, tmp_path):
    code, _, err = _run(capsys, [*SLOW, "--t-end", "1", "--out", str(tmp_path)])
    assert code == 2 and "--out" in err and str(tmp_path) in err and len(err.strip().splitlines()) == 1
    code, _, err = _run(capsys, [*SLOW, "--t-end", "1", "--out", str(tmp_path / "no" / "x.nc")])
    assert code == 2 and "does not exist" in err and len(err.strip().splitlines()) == 1
    (tmp_path / "plain").write_text("")
    code, _, err = _run(capsys, [*SLOW, "--t-end", "1", "--out", str(tmp_path / "plain" / "x.nc")])
    assert code == 2 and "is a file, not a directory" in err and len(err.strip().splitlines()) == 1
    blocker = tmp_path / "file"
    blocker.write_text("")
    code, _, err = _run(capsys, _design(blocker / "sub") + ["--eps", "0.005"])
    assert code == 2 and "cannot write output" in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1
    # a loop of symbolic links is named as such, not as "File exists"
    (tmp_path / "a").symlink_to(tmp_path / "b")
    (tmp_path / "b").symlink_to(tmp_path / "a")
    code, _, err = _run(capsys, _design(tmp_path / "a") + ["--eps", "0.005"])
    assert code == 2 and "symbolic link" in err and "loop" in err and len(err.strip().splitlines()) == 1


def test_a_name_taken_from_the_file_name_follows_the_name_pattern(tmp_path):
    from nes_repro.model.structure_file import load_structure

    text = open(WING).read()
    f = tmp_path / "my wing (v2)!.yaml"
    f.write_text("\n".join(line for line in text.splitlines() if not line.startswith("name:")))
    assert load_structure(f).name == "my_wing_v2"


def test_design_out_that_cannot_be_written_is_refused_before_the_work(tmp_path, capsys, monkeypatch):
    import nes_repro.cli.design as cli_design

    def never(*a, **k):
        raise AssertionError("the design ran before --out was checked")

    monkeypatch.setattr(cli_design, "design_structure", never)
    blocker = tmp_path / "file"
    blocker.write_text("")
    for out, said in ((str(blocker / "sub"), "cannot write output"), ("", "--out must name a directory")):
        code, _, err = _run(capsys, ["design", "--system", WING, "--eps", "0.005", "--out", out])
        assert code == 2 and said in err and "Traceback" not in err


def test_atomic_files_leave_every_target_as_it_was_when_the_block_fails(tmp_path):
    from nes_repro._atomic import atomic_files

    old = tmp_path / "design.pdf"
    old.write_text("the previous answer")
    with pytest.raises(OSError):
        with atomic_files([tmp_path / "design.json", old]) as tmp:
            (tmp_path / "x").write_text("")
            with open(tmp[str(tmp_path / "design.json")], "w") as fh:
                fh.write("{}")
            raise OSError(28, "No space left on device")  # the second file cannot be written
    assert sorted(p.name for p in tmp_path.iterdir()) == ["design.pdf", "x"]
    assert old.read_text() == "the previous answer"
    with atomic_files([tmp_path / "a.json", tmp_path / "b.pdf"]) as tmp:
        for p in tmp.values():
            with open(p, "w") as fh:
                fh.write("new")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.json", "b.pdf", "design.pdf", "x"]


def test_design_stopped_by_sigterm_leaves_no_output_and_no_traceback(tmp_path):
    import signal
    import subprocess
    import sys
    import time

    out = tmp_path / "out"
    # a map of 12 placements runs for half a minute: the signal lands inside the work, or in
    # an import on its way there, where its interrupt can be dropped (recorded: see _interrupt)
    argv = ["design", "--system", WING, "--eps", "0.005", "--vary", "delta=-0.8:0.8", "--n-vary", "12"]
    proc = subprocess.Popen(
        [sys.executable, "-m", "nes_repro.cli", *argv, "--force", "--no-progress", "--out", str(out)],
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.monotonic() + 60
    while not out.exists() and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.1)  # --out is created once the arguments are checked, before the work
    time.sleep(1.0)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert "interrupted" in err and "Traceback" not in err
    assert not out.exists() or list(out.iterdir()) == []


class _FullDisk:
    """A file object on a full disk: every write fails as the kernel says (ENOSPC)."""

    def __init__(self, *a, **k):
        pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False

    def write(self, data):
        import errno

        raise OSError(errno.ENOSPC, "No space left on device")


def test_a_full_disk_is_one_line_naming_the_output_and_leaves_nothing(capsys, tmp_path, monkeypatch):
    import nes_repro.pipeline.io as io

    monkeypatch.setattr(io, "open", _FullDisk, raising=False)  # the netCDF bytes' write
    out = tmp_path / "run.nc"
    code, _, err = _run(capsys, [*SLOW, "--t-end", "1", "--out", str(out)])
    assert code == 2 and len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert f"cannot write output: {out}: No space left on device" in err
    assert list(tmp_path.iterdir()) == []


def test_atomic_files_name_the_target_of_a_failed_write(tmp_path):
    import errno

    from nes_repro._atomic import atomic_files

    target = tmp_path / "a.json"
    with pytest.raises(OSError) as info, atomic_files([target]) as staged:
        raise OSError(errno.ENOSPC, "No space left on device", staged[str(target)])
    assert info.value.filename == str(target) and info.value.errno == errno.ENOSPC
    assert list(tmp_path.iterdir()) == []


def _many_dof(n):
    """A stable-to-unstable primary of ``n`` uncoupled DOF (mode 0 loses stability at sigma = 0.02)."""
    from nes_repro.model.structure import PrimaryStructure

    c0 = np.diag(np.r_[0.02, np.full(n - 1, 0.5)])
    c1 = np.diag(np.r_[-1.0, np.zeros(n - 1)])
    return PrimaryStructure(
        mass=np.eye(n),
        damping=(c0, c1),
        stiffness=(np.diag(np.linspace(1.0, 3.0, n)), np.zeros((n, n))),
        sigma_range=(0.0, 0.2),
    )


def test_a_structure_with_many_dof_is_refused_before_its_eigen_solves(monkeypatch):
    import nes_repro.design.theory_path as theory_path
    from nes_repro.design.optimise import design
    from nes_repro.model.errors import WorkLimitError
    from nes_repro.simulate.cost import DESIGN_EIGEN_SOLVES, EigenEstimate, eigen_cost_s

    def never(*a, **k):
        raise AssertionError("an eigen-solve ran before the guard")

    monkeypatch.setattr(theory_path, "hopf_point", never)
    n = 400
    unit = np.zeros(n)
    unit[0] = 1.0
    with pytest.raises(WorkLimitError) as err:
        design(_many_dof(n), unit, unit, 0.01)
    msg = str(err.value)
    assert "800x800 state matrix (400 DOF)" in msg and "--force" in msg and "\n" not in msg
    assert EigenEstimate(DESIGN_EIGEN_SOLVES, n).seconds > 600
    assert eigen_cost_s(2) < eigen_cost_s(40) < eigen_cost_s(400)
    # a small structure is not refused: the guard counts, it does not forbid
    assert EigenEstimate(DESIGN_EIGEN_SOLVES, 2).seconds < 1


def test_the_limit_command_counts_the_hopf_scan_before_it_runs(capsys, monkeypatch):
    import nes_repro.simulate.cost as cost
    import nes_repro.theory.reduction as reduction

    def never(*a, **k):
        raise AssertionError("the Hopf scan ran before the guard")

    monkeypatch.setattr(cost, "EIG_S", (10.0, 0.0))  # every eigen-solve as dear as a large model's
    monkeypatch.setattr(reduction, "hopf_point", never)
    argv = ["limit", "full", "--system", WING, "--eps", "0.01", "--mu", "0.3"]
    code, _, err = _run(capsys, argv)
    assert code == 2 and "eigen-solves of the 4x4 state matrix" in err and "--force" in err
    assert len(err.strip().splitlines()) == 1


def test_a_long_theory_design_shows_its_progress_per_mu(capsys, monkeypatch):
    import nes_repro.simulate.cost as cost
    from nes_repro.design.optimise import DesignOptions, design_structure
    from nes_repro.model.structure_file import load_structure

    monkeypatch.setattr(cost, "EIG_S", (0.01, 0.0))  # ~45 s estimated: over 5 s, under the limit
    opts = DesignOptions(progress=True)
    design_structure(load_structure(WING), 0.01, optimise="theory", n_mu=21, options=opts)
    err = capsys.readouterr().err
    assert "design: theory" in err and "23/23" in err  # the Hopf point, the curves, 21 mu

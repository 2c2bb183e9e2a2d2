"""A stop request is never lost: an interrupt dropped inside a callback still ends the run with no output."""

from __future__ import annotations

import argparse
import importlib
import signal

import numpy as np
import pytest

from nes_repro._atomic import atomic_files, atomic_write_text
from nes_repro._interrupt import clear_stop, raise_if_stopped, request_stop, stop_requested
from nes_repro.model.wing import wing_nes, wing_primary
from nes_repro.simulate.integrate import simulate
from nes_repro.simulate.slow_flow import SlowFlowSystem
from nes_repro.theory.reduction import reduce_system

# the module, not the function the package re-exports under the same name
cli_main = importlib.import_module("nes_repro.cli.main")


@pytest.fixture(autouse=True)
def _no_stop_left():
    clear_stop()
    yield
    clear_stop()


def test_a_request_is_kept_until_cleared():
    raise_if_stopped()  # nothing requested: no raise
    request_stop(signal.SIGTERM)
    assert stop_requested()
    for _ in range(2):  # every check raises, not only the first
        with pytest.raises(KeyboardInterrupt):
            raise_if_stopped()
    clear_stop()
    assert not stop_requested()


def test_writers_commit_nothing_once_a_stop_is_requested(tmp_path):
    (tmp_path / "old.json").write_text("the previous answer")
    request_stop(signal.SIGTERM)
    with pytest.raises(KeyboardInterrupt):
        atomic_write_text(tmp_path / "new.md", "text")
    with pytest.raises(KeyboardInterrupt):
        with atomic_files([tmp_path / "old.json", tmp_path / "b.pdf"]) as tmp:
            for p in tmp.values():
                with open(p, "w") as fh:
                    fh.write("new")
    assert [p.name for p in tmp_path.iterdir()] == ["old.json"]  # no target, no temporary file
    assert (tmp_path / "old.json").read_text() == "the previous answer"


def test_the_engine_starts_no_batch_once_a_stop_is_requested():
    system = SlowFlowSystem.from_reduction(reduce_system(wing_primary(), wing_nes(0.005, 0.25)), 0.5)
    y0 = np.full(system.n_state, 0.1)
    request_stop(signal.SIGTERM)
    with pytest.raises(KeyboardInterrupt):
        simulate(system, y0, t_end=1.0, dt=0.01)


def test_the_theory_starts_no_eigen_solve_once_a_stop_is_requested(wing, theta_hopf):
    from nes_repro.model.structure import PrimaryStructure
    from nes_repro.theory.reduction import growth_rate

    fresh = PrimaryStructure(wing.mass, wing.damping, wing.stiffness)
    request_stop(signal.SIGINT)
    with pytest.raises(KeyboardInterrupt):
        growth_rate(fresh, theta_hopf)


class _SignalInFinaliser:
    """A finaliser that receives SIGTERM: a handler that raised there would have its raise dropped."""

    def __del__(self):
        signal.raise_signal(signal.SIGTERM)


def _command(monkeypatch, work):
    def parser():
        p = argparse.ArgumentParser()
        p.set_defaults(func=work)
        return p

    monkeypatch.setattr(cli_main, "build_parser", parser)
    return cli_main.main([])


def test_a_signal_in_a_finaliser_still_ends_the_command_with_no_output(tmp_path, capsys, monkeypatch):
    target = tmp_path / "answer.md"

    def work(args):
        obj = _SignalInFinaliser()
        del obj
        atomic_write_text(target, "the answer")
        return 0

    handler = signal.getsignal(signal.SIGTERM)
    assert _command(monkeypatch, work) == 130
    err = capsys.readouterr().err
    assert "interrupted" in err and "Traceback" not in err and "Exception ignored" not in err
    assert list(tmp_path.iterdir()) == []
    # the command leaves the process as it found it
    assert signal.getsignal(signal.SIGTERM) is handler and not stop_requested()


def test_the_handler_only_records_the_run_ends_at_its_next_check(tmp_path, capsys, monkeypatch):
    reached = []

    def work(args):
        signal.raise_signal(signal.SIGTERM)  # no raise here, in whatever code the signal lands
        reached.append("after the signal")
        raise_if_stopped()
        reached.append("after the check")
        return 0

    assert _command(monkeypatch, work) == 130
    assert reached == ["after the signal"]
    assert capsys.readouterr().err.count("interrupted") == 1

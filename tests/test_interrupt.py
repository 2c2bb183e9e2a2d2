"""A stop request is never lost: an interrupt dropped inside a callback still ends the run with no output."""

from __future__ import annotations

import argparse
import importlib
import signal
import sys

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


class _SignalInFinaliser:
    """A finaliser that receives SIGTERM: Python runs the handler there and drops its raise."""

    def __del__(self):
        signal.raise_signal(signal.SIGTERM)


def test_an_interrupt_lost_in_a_finaliser_still_ends_the_command(tmp_path, capsys, monkeypatch):
    target = tmp_path / "answer.md"

    def work(args):
        obj = _SignalInFinaliser()
        del obj  # the handler's KeyboardInterrupt is reported as unraisable, not raised here
        atomic_write_text(target, "the answer")
        return 0

    def parser():
        p = argparse.ArgumentParser()
        p.set_defaults(func=work)
        return p

    monkeypatch.setattr(cli_main, "build_parser", parser)
    hook, handler = sys.unraisablehook, signal.getsignal(signal.SIGTERM)
    assert cli_main.main([]) == 130
    err = capsys.readouterr().err
    assert "interrupted" in err and "Traceback" not in err and "Exception ignored" not in err
    assert list(tmp_path.iterdir()) == []
    # the command leaves the process as it found it
    assert sys.unraisablehook is hook and signal.getsignal(signal.SIGTERM) is handler
    assert not stop_requested()

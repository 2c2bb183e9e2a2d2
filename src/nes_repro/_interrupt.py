"""A stop request (SIGTERM, Ctrl-C) that cannot be lost on its way to the outputs.

A signal handler runs between two bytecodes of the main thread, wherever that thread is.
When it lands inside a callback whose exceptions Python only prints (importlib's
module-lock weakref callback, a ``__del__``), the ``KeyboardInterrupt`` it raises is
reported as "Exception ignored" and dropped, and the run goes on to write its outputs
as if no signal had come.  The command line's handler therefore also records the request
here; the writers of :mod:`nes_repro._atomic` ask :func:`raise_if_stopped` before they
commit a file, and the engine before each batch of runs, so a recorded request always
ends the run with no output.

The record is process-wide, as the signal itself is; only the command line sets and
clears it (:func:`nes_repro.cli.main.main`), so a library caller never sees it set.
"""

from __future__ import annotations

__all__ = ["request_stop", "stop_requested", "raise_if_stopped", "clear_stop"]

_requested: list[int] = []


def request_stop(signum: int) -> None:
    """Record that signal ``signum`` asked the process to stop."""
    _requested.append(int(signum))


def stop_requested() -> bool:
    """Whether a stop was requested since the last :func:`clear_stop`."""
    return bool(_requested)


def raise_if_stopped() -> None:
    """Raise ``KeyboardInterrupt`` if a stop was requested, even one whose first raise was lost.

    Raises
    ------
    KeyboardInterrupt
        When :func:`request_stop` was called and not cleared.
    """
    if _requested:
        raise KeyboardInterrupt(f"stopped by signal {_requested[0]}")


def clear_stop() -> None:
    """Forget every recorded stop request."""
    _requested.clear()

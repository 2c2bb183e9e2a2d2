"""A stop request (SIGTERM, Ctrl-C) that cannot be lost on its way to the outputs.

The command line's signal handler only records the request here; the run ends at the next
check, :func:`raise_if_stopped`, which the writers of :mod:`nes_repro._atomic` call before
they commit a file, the engine before each batch of runs and the theory before each
eigen-solve. So a recorded request always ends the run with no output, and the
``KeyboardInterrupt`` that ends it is raised in the package's own code. A handler that
raised it itself would raise it wherever the main thread happens to be: inside a callback
whose exceptions Python only reports ("Exception ignored in ...": importlib's module-lock
callback), the interrupt is dropped and the run goes on to write its outputs; and once the
process ended by SIGINT (exit status -2) after the command had returned 130, which CPython
does when a ``KeyboardInterrupt`` escaped some Python code run from C code (its
``_Py_UnhandledKeyboardInterrupt`` flag). Both were seen, one run in about twenty under load.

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

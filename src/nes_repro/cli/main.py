"""Command line: ``nes-repro predict | simulate | limit | design``.

Errors in the input exit with status 2 and one line on stderr naming the option and
its value; no traceback.  So does an output path that cannot be written, and a run
whose work estimate exceeds 10 minutes without ``--force`` (:mod:`nes_repro.simulate.cost`).
"""

from __future__ import annotations

import argparse
import signal
import sys
from collections.abc import Sequence

from nes_repro._interrupt import clear_stop, request_stop, stop_requested
from nes_repro.cli.check_claims import add_check_claims_parser
from nes_repro.cli.common import OneLineParser
from nes_repro.cli.predict import add_predict_parser
from nes_repro.model.errors import NumericalError, ParameterError

__all__ = [
    "main",
    "build_parser",
]


def build_parser() -> argparse.ArgumentParser:
    """The ``nes-repro`` argument parser with every subcommand registered."""
    parser = OneLineParser(prog="nes-repro", description=__doc__.splitlines()[0])
    from nes_repro import __version__

    parser.add_argument("--version", action="version", version=f"nes-repro {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=OneLineParser)
    add_predict_parser(sub)
    add_check_claims_parser(sub)
    try:
        from nes_repro.cli.limit import add_limit_parser
        from nes_repro.cli.simulate import add_simulate_parser
    except ImportError:  # pragma: no cover - engine not installed in this tree
        pass
    else:
        add_simulate_parser(sub)
        add_limit_parser(sub)
    try:
        from nes_repro.cli.design import add_design_parser
    except ImportError:  # pragma: no cover
        pass
    else:
        add_design_parser(sub)
    return parser


def _terminate(signum: int, frame: object) -> None:
    # only recorded: the run ends at its next check (nes_repro._interrupt). A raise here
    # would land wherever the main thread is, and some places lose it or keep it (a callback
    # whose exceptions Python only reports; Python run from C code, after which CPython ends
    # the process by SIGINT whatever main returned)
    request_stop(signum)


def _install_stop_handlers() -> dict[int, object]:
    """SIGTERM, and Ctrl-C unless it is ignored, both end the run through :func:`_terminate`."""
    previous: dict[int, object] = {}
    for signum in (signal.SIGTERM, signal.SIGINT):
        if signum == signal.SIGINT and signal.getsignal(signum) is not signal.default_int_handler:
            continue  # started with Ctrl-C ignored (nohup, a background job): so it stays
        try:
            previous[signum] = signal.signal(signum, _terminate)
        except ValueError:  # not the main thread (an embedding program): its own handlers stay
            break
    return previous


_INTERRUPTED = "nes-repro: interrupted; no partial output was left"


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``nes-repro`` console script."""
    parser = build_parser()
    args = parser.parse_args(argv)
    # SIGTERM ends the run as Ctrl-C does: at the next check, through the handlers that
    # remove partial outputs
    clear_stop()
    previous = _install_stop_handlers()
    try:
        status = int(args.func(args) or 0)
        if stop_requested():  # a stop after the last check: the outputs were complete
            print(_INTERRUPTED, file=sys.stderr)
            return 130
        return status
    except KeyboardInterrupt:  # raised by a check once a stop was requested
        print(_INTERRUPTED, file=sys.stderr)
        return 130
    except ParameterError as err:
        print(f"nes-repro: error: {err}", file=sys.stderr)
        return 2
    except NumericalError as err:  # a root or an integration that cannot be completed
        print(f"nes-repro: error: numerical failure: {err}", file=sys.stderr)
        return 2
    except OSError as err:  # an output path that cannot be written (--out)
        where = f": {err.filename}" if err.filename else ""
        print(f"nes-repro: error: cannot write output{where}: {err.strerror or err}", file=sys.stderr)
        return 2
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)
        clear_stop()

"""``nes-repro check-claims``: compare the claims' verdicts with the registry's expectation."""

from __future__ import annotations

import argparse
import sys

from nes_repro.model.errors import ParameterError

__all__ = ["add_check_claims_parser"]


def add_check_claims_parser(sub: argparse._SubParsersAction) -> None:
    """Register ``check-claims FILE [--reference OTHER]``."""
    c = sub.add_parser(
        "check-claims",
        help="fail unless every evaluated claim has its expected verdict (or the reference's)",
    )
    c.add_argument("file", nargs="?", default="results/claims.json")
    c.add_argument(
        "--reference",
        default=None,
        help="another claims.json: compare the verdicts of the claims evaluated in both",
    )
    c.set_defaults(func=_cmd_check_claims)


def _cmd_check_claims(args: argparse.Namespace) -> int:
    from pathlib import Path

    from nes_repro.claims.report import check_verdicts

    for f in (args.file, getattr(args, "reference", None)):
        if f is not None and not Path(f).is_file():
            raise ParameterError(f"claims file {f!r} does not exist (run the pipeline first)")
    n, bad, skipped = check_verdicts(args.file, getattr(args, "reference", None))
    for line in bad:
        print(f"claim mismatch: {line}", file=sys.stderr)
    tail = f", {skipped} not evaluated (skipped)" if skipped else ""
    print(f"claims: {n - len(bad)} passed, {len(bad)} failed{tail}")
    return 1 if bad else 0

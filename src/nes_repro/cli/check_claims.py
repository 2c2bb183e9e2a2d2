"""``nes-repro check-claims``: compare the claims' verdicts with the registry's expectation."""

from __future__ import annotations

import argparse
import sys

from nes_repro.model.errors import ParameterError


def _cmd_check_claims(args: argparse.Namespace) -> int:
    from pathlib import Path

    from nes_repro.claims.report import check_verdicts

    if not Path(args.file).is_file():
        raise ParameterError(f"claims file {args.file!r} does not exist (run the pipeline first)")
    n, bad = check_verdicts(args.file)
    for line in bad:
        print(f"claim mismatch: {line}", file=sys.stderr)
    print(f"claims: {n - len(bad)} passed, {len(bad)} failed")
    return 1 if bad else 0

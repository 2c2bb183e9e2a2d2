"""``nes-repro check-claims``: a run's claims file against the registry (the CI gate)."""

from __future__ import annotations

import argparse
import sys

from nes_repro.model.errors import ParameterError

__all__ = ["add_check_claims_parser"]


def add_check_claims_parser(sub: argparse._SubParsersAction) -> None:
    """Register ``check-claims FILE [--reference OTHER] [--config-dir DIR]``."""
    c = sub.add_parser(
        "check-claims",
        help="fail unless every registered claim is there once, evaluated where the configuration "
        "can decide it, with the registry's expected verdict (or the reference's)",
        description="Check a claims file (results/claims.json, or the atlas's results/atlas/claims.json) "
        "against the registry: see nes_repro.claims.check. Exit 0 when it passes, 1 when a claim "
        "fails (one line each on stderr), 2 when a file is malformed.",
    )
    c.add_argument("file", nargs="?", default="results/claims.json")
    c.add_argument(
        "--reference",
        default=None,
        help="another claims file: compare the verdicts of the claims evaluated in both, "
        "instead of the registry's expected ones",
    )
    c.add_argument(
        "--config-dir",
        default="config",
        help="directory of the registry (claims.yaml, claims_atlas.yaml) and of the shipped "
        "configuration (config.yaml, quick.yaml); default: config",
    )
    c.set_defaults(func=_cmd_check_claims)


def _cmd_check_claims(args: argparse.Namespace) -> int:
    from pathlib import Path

    from nes_repro.claims.check import check_claims

    for f in (args.file, args.reference):
        if f is not None and not Path(f).is_file():
            raise ParameterError(f"claims file {f!r} does not exist (run the pipeline first)")
    res = check_claims(args.file, args.reference, args.config_dir)
    for line in res.failures:
        print(f"{args.file}: {line}", file=sys.stderr)
    print(res.summary())
    return 1 if res.failures else 0

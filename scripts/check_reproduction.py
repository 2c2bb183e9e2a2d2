"""Check that the published results committed in a checkout are reproduced by a fresh build.

    python scripts/check_reproduction.py COMMITTED FRESH [--config FILE] [--committed-worktree]

``COMMITTED`` is the top of a git checkout: its committed published files are read from the
blobs of ``HEAD`` (not from its working tree, which ``snakemake --cores 2`` run in place has
overwritten), with the figure and map code their previews were drawn by; the check's rules
(``config/reproduction.yaml`` and the ``config/config.yaml`` it refers to) from its working
tree, like the code that applies them.  ``FRESH`` is a tree in
which ``snakemake --cores 2`` (and ``snakemake --cores 2 atlas`` when the atlas tables are
committed) has rebuilt every published file; it may be ``COMMITTED`` itself after a build in
place.  The reports, each figure table column and each README preview are compared as
stated in ``config/reproduction.yaml`` (:mod:`nes_repro.pipeline.reproduction`).

``--committed-worktree`` compares the files of ``COMMITTED`` as they are on disk instead
(those tracked by git if it is a checkout), e.g. two plain directories.  ``--config`` reads
the check's rules from another file.

Prints one line per difference (file, series or claim, point, committed value, fresh
value, rule) and a summary; exits 1 if anything differs, 2 on a bad argument (a committed
tree that is not a checkout without ``--committed-worktree``, an unreadable config), 0
otherwise.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from nes_repro.pipeline.reproduction import NotACheckout, check_head, check_trees, head_commit, load_config


def _check(args: argparse.Namespace) -> tuple[list[str], int, str]:
    """Differences, files compared, and what the committed side was."""
    if args.committed_worktree:
        conf = args.config or args.committed / "config" / "reproduction.yaml"
        cfg = load_config(conf, args.committed / "config" / "config.yaml")
        diffs, n = check_trees(args.committed, args.fresh, cfg)
        return diffs, n, f"{args.committed} (working tree)"
    commit = head_commit(args.committed)
    diffs, n = check_head(args.committed, args.fresh, args.config)
    return diffs, n, f"HEAD {commit[:12]} of {args.committed}"


def _one_line(exc: Exception) -> str:
    text = str(exc).strip().splitlines()
    if isinstance(exc, KeyError) or not text:  # a KeyError's text is only the missing key
        return f"{type(exc).__name__}: {text[0] if text else 'no detail'}"
    return text[0]


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("committed", type=Path)
    p.add_argument("fresh", type=Path)
    p.add_argument("--config", type=Path, help="default: COMMITTED/config/reproduction.yaml")
    p.add_argument(
        "--committed-worktree",
        action="store_true",
        help="read COMMITTED's files from disk, not from HEAD (e.g. a plain directory)",
    )
    args = p.parse_args(argv)
    for d in (args.committed, args.fresh):
        if not d.is_dir():
            p.error(f"{d} is not a directory")
    try:
        diffs, n, side = _check(args)
    except (NotACheckout, OSError, ValueError, KeyError) as exc:
        print(f"error: {_one_line(exc)}", file=sys.stderr)
        return 2
    for d in diffs:
        print(d)
    verdict = "every published result reproduced" if not diffs else f"{len(diffs)} difference line(s)"
    print(f"reproduction check: compared {n} published files of {side} with {args.fresh}: {verdict}")
    return 1 if diffs else 0


if __name__ == "__main__":
    sys.exit(main())

"""Check that the published results of a committed tree equal a freshly built tree.

    python scripts/check_reproduction.py COMMITTED FRESH [--config config/reproduction.yaml]

``COMMITTED`` is the repository checkout (files tracked by git are the committed ones),
``FRESH`` a copy of it in which ``snakemake --cores 2`` (and ``snakemake --cores 2 atlas``
when the atlas tables are committed) has rebuilt every published file: the report(s)
exactly, each figure table column within the tolerance of its quantity and each README
preview by its pixels, as stated in ``config/reproduction.yaml``
(:mod:`nes_repro.pipeline.reproduction`).  Prints one line per difference (file, series,
point, committed value, fresh value, tolerance) and a summary; exits 1 if anything
differs, 2 on a bad argument, 0 otherwise.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from nes_repro.pipeline.reproduction import check_trees, load_config


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("committed", type=Path)
    p.add_argument("fresh", type=Path)
    p.add_argument("--config", type=Path, default=None, help="default: COMMITTED/config/reproduction.yaml")
    args = p.parse_args(argv)
    for d in (args.committed, args.fresh):
        if not d.is_dir():
            p.error(f"{d} is not a directory")
    conf = args.config or args.committed / "config" / "reproduction.yaml"
    try:
        cfg = load_config(conf, args.committed / "config" / "config.yaml")
    except (OSError, ValueError, KeyError) as exc:
        print(f"error: {conf}: {exc}", file=sys.stderr)
        return 2
    diffs, n = check_trees(args.committed, args.fresh, cfg)
    for d in diffs:
        print(d)
    verdict = "every published result reproduced" if not diffs else f"{len(diffs)} difference line(s)"
    print(
        f"reproduction check: compared {n} published files of {args.committed} with {args.fresh}: {verdict}"
    )
    return 1 if diffs else 0


if __name__ == "__main__":
    sys.exit(main())

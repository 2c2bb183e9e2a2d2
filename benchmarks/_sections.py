"""Command line of the benchmarks made of named sections (engine_tables, mechanism_eps_scan)."""

from __future__ import annotations

import sys
from collections.abc import Callable, Mapping


def run_sections(sections: Mapping[str, Callable[[], None]], argv: list[str]) -> int:
    """Run the sections named in ``argv`` (all when empty), each under a ``## name`` heading.

    An unknown name is refused with exit status 2 before anything runs.
    """
    names = argv or list(sections)
    unknown = [n for n in names if n not in sections]
    if unknown:
        print(f"unknown section(s) {unknown}; choose from {list(sections)}", file=sys.stderr)
        return 2
    for n in names:
        print(f"\n## {n}\n")
        sections[n]()
        sys.stdout.flush()
    return 0

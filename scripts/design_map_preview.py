"""PNG preview of a placement map for docs/design.md, drawn by the design tool's own writer.

Usage::

    nes-repro design --system config/systems/wing.yaml --eps 0.01 --vary delta=-1.5:1.5
    python scripts/design_map_preview.py results/design/design_wing_vary_delta.json \\
        docs/design/map_wing.png

The PNG is the first page of the map's PDF (:func:`nes_repro.design.report_map.write_map_pdf`)
at 110 dpi, drawn from the JSON the command wrote.
"""

from __future__ import annotations

import json
import sys

from nes_repro.design.report_map import write_map_pdf


def main(argv: list[str]) -> int:
    if len(argv) != 2 or not argv[1].endswith(".png"):
        print("usage: design_map_preview.py MAP.json OUT.png", file=sys.stderr)
        return 2
    with open(argv[0], encoding="utf-8") as fh:
        m = json.load(fh)
    write_map_pdf(m, argv[1], m.get("system", "structure"))
    print(f"wrote {argv[1]}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

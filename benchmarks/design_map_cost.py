"""Cost of a placement map: the bracketing mu search of each cell against a plain mu grid.

Runs ``nes-repro design --system config/systems/wing.yaml --eps E --vary delta=LO:HI``
(:func:`nes_repro.design.placement.placement_map`, ``--n`` placements, the map's search
options :data:`~nes_repro.design.placement.MAP_OPTIONS`), prints its wall time and the cost
per placement, then, on ``--n-plain`` of the simulated placements, the plain search the
map replaces: the limit on a grid of ``--n-grid`` mu with the same limit settings, its
best, and the cost ratio measured in the same run.

Run::

    NUMBA_NUM_THREADS=1 python benchmarks/design_map_cost.py [--n 20 --eps 0.01 --n-plain 3 --n-grid 12]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from nes_repro.design.optimise import DEFAULT_MU_RANGE
from nes_repro.design.options import DesignOptions
from nes_repro.design.placement import MAP_OPTIONS, placement_map, placement_values
from nes_repro.design.simulated import simulated_limit
from nes_repro.model.structure_file import load_structure, with_constants
from nes_repro.theory.reduction import reduce_system


def _plain(spec, eps: float, n_grid: int) -> tuple[float, float, int, float]:
    """Best (mu, rho) of a plain mu grid, its simulations and seconds."""
    settings = DesignOptions.from_mapping(MAP_OPTIONS).settings()
    red = reduce_system(spec.primary, spec.nes(eps, 0.0))
    t0 = time.perf_counter()
    pts = [
        simulated_limit(spec.primary, red, float(m), red.nes, settings)
        for m in np.linspace(DEFAULT_MU_RANGE[0] + 0.04, DEFAULT_MU_RANGE[1], n_grid)
    ]
    ok = [p for p in pts if p["rho"] is not None]
    best = max(ok, key=lambda p: p["rho"])
    return best["mu"], best["rho"], sum(p["n_simulations"] for p in pts), time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=20)
    ap.add_argument("--eps", type=float, default=0.01)
    ap.add_argument("--n-plain", type=int, default=3)
    ap.add_argument("--n-grid", type=int, default=12)
    args = ap.parse_args()
    spec = load_structure("config/systems/wing.yaml")
    m = placement_map(
        spec, args.eps, "delta", placement_values(spec, "delta", -1.5, 1.5, args.n), {"progress": False}
    )
    cells = m["cells"]
    sim = [c for c in cells if c["source"] == "simulation"]
    print(f"wing, eps = {args.eps}, {len(cells)} placements of delta in [-1.5, 1.5]: {m['wall_s']:.1f} s")
    print(
        f"  {m['n_theory']} from theory, {m['n_simulated']} simulated, {m['n_limits']} limit searches, "
        f"{m['n_simulations']} runs"
    )
    print(
        f"  per simulated placement: {np.mean([c['n_limits'] for c in sim]):.1f} limit searches, "
        f"{np.mean([c['n_simulations'] for c in sim]):.0f} runs, {np.mean([c['wall_s'] for c in sim]):.1f} s"
    )
    print(
        f"plain search (grid of {args.n_grid} mu, same limit settings) on {args.n_plain} of the placements:"
    )
    print("   delta  map_mu  map_rho  runs     s   grid_mu grid_rho  runs     s   gap   cost ratio (runs)")
    for c in sim[:: max(1, len(sim) // args.n_plain)][: args.n_plain]:
        mu_g, rho_g, n_g, t_g = _plain(with_constants(spec, {"delta": c["value"]}), args.eps, args.n_grid)
        gap = (rho_g - c["rho_limit_answer"]) / rho_g
        print(
            f"{c['value']:+8.3f} {c['mu_design']:7.4f} {c['rho_limit_answer']:8.4f} {c['n_simulations']:5d} "
            f"{c['wall_s']:5.1f}   {mu_g:7.4f} {rho_g:8.4f} {n_g:5d} {t_g:5.1f} {gap:+6.2%}   "
            f"{n_g / c['n_simulations']:.2f}"
        )


if __name__ == "__main__":
    main()

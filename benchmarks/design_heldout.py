"""Held-out check of the simulated optimum: the recommended mu against a fine mu grid.

Placements are drawn where the design was not tuned, by a Latin hypercube with a fixed seed
(:class:`scipy.stats.qmc.LatinHypercube`, so the draw is deterministic and stratified: each
of ``n`` equal slices of every parameter's range holds exactly one draw):

* the paper's wing: NES offset delta in [-1.5, 1.5], m_h in [0.5, 3], xi_h in [1, 10]
  (uniform), eps in [1e-3, 3e-2] (log-uniform);
* ``chain3``: the joint carrying the NES (1, 2, 3: one stratum each) and eps in
  [1e-2, 3e-2] (log-uniform; m_h, xi_h of the file); a chain3 run costs ``1 / eps`` and its
  limit searches are longer than the wing's, so the range stops where one placement's fine
  grid stays within a minute or two.

A draw is kept only where the design optimises by simulation (the paper's mechanism fails
where it matters, :func:`nes_repro.design.optimise.needs_simulation`).  For each kept
placement ``design`` recommends mu; the full-order limit is then simulated on a grid of
``--n-grid`` mu over the same range with the same (default) limit settings, and the
recommendation's limit is compared with the grid's best: ``dev`` = how much better the
grid's best is (negative: the recommendation is better).  A case with ``dev`` above 2 % is
named on its own line at the end.

Resolution of the grid: ``grid_loss`` is the grid's own shortfall, the height of the
parabola through the grid's best point and its two neighbours above that best point.  Where
it is well below 2 % the grid resolves a 2 % shortfall of the recommendation; where the
grid's best is at an end of the grid the parabola is not defined (``--``).

Run::

    NUMBA_NUM_THREADS=1 python benchmarks/design_heldout.py [--n-wing 10 --n-chain 3 --n-grid 10]
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np
from scipy.stats import qmc

from nes_repro.design.optimise import DEFAULT_MU_RANGE, design_structure, needs_simulation
from nes_repro.design.options import DesignOptions
from nes_repro.design.simulated import simulated_limit
from nes_repro.design.theory_path import DesignError
from nes_repro.model.structure_file import load_structure, with_constants
from nes_repro.simulate.limit_search import LimitSettings
from nes_repro.theory.reduction import reduce_system

#: Seed of the Latin hypercubes (fixed: the held-out set is the same on every run).
SEED = 20211
#: Done-when bound of the check: the recommendation within 2 % of the grid's best.
BOUND = 0.02
#: Lowest mu of the fine grid: at mu -> 0 the time scales do not separate and a limit search
#: ends in an interleaving band; the design's own range starts at DEFAULT_MU_RANGE[0].
GRID_LO = DEFAULT_MU_RANGE[0] + 0.04


def _wing_draws(n: int) -> list[dict]:
    u = qmc.LatinHypercube(d=4, seed=SEED).random(n)
    return [
        {
            "delta": -1.5 + 3.0 * a,
            "m_h": 0.5 + 2.5 * b,
            "xi_h": 1.0 + 9.0 * c,
            "eps": float(10 ** (math.log10(1e-3) + d * math.log10(30.0))),
        }
        for a, b, c, d in u
    ]


def _chain_draws(n: int) -> list[dict]:
    u = qmc.LatinHypercube(d=2, seed=SEED).random(n)
    return [{"joint": 1 + min(2, int(3 * a)), "eps": float(10 ** (-2 + b * math.log10(3.0)))} for a, b in u]


def _kept(name: str, draws: list[dict]) -> tuple[list[dict], int]:
    """The draws where the design optimises by simulation, and how many were refused."""
    base = load_structure(f"config/systems/{name}.yaml")
    kept, refused = [], 0
    for p in draws:
        key = "delta" if "delta" in p else "joint"
        spec = with_constants(base, {key: p[key]})
        kw = {k: p[k] for k in ("m_h", "xi_h") if k in p}
        try:
            out = design_structure(spec, p["eps"], optimise="theory", **kw)
        except DesignError:
            refused += 1
            continue
        if needs_simulation(out.theory, "auto")[0]:
            kept.append({"structure": name, **p, "spec": spec, "kw": kw})
    return kept, refused


def _grid_loss(grid: np.ndarray, rho: np.ndarray) -> float | None:
    """Height of the parabola through the grid's best and its neighbours, relative to the best."""
    k = int(np.nanargmax(rho))
    if k == 0 or k == rho.size - 1 or not np.all(np.isfinite(rho[k - 1 : k + 2])):
        return None
    c2, c1, c0 = np.polyfit(grid[k - 1 : k + 2], rho[k - 1 : k + 2], 2)
    if c2 >= 0:
        return None
    top = c0 - c1 * c1 / (4.0 * c2)
    return float(top / rho[k] - 1.0)


def _case(p: dict, n_grid: int) -> tuple[str, float, str]:
    spec, kw = p["spec"], p["kw"]
    t0 = time.perf_counter()
    r = design_structure(spec, p["eps"], options=DesignOptions(progress=False), **kw)
    t_design = time.perf_counter() - t0
    so = r.simulated_optimum
    red = reduce_system(spec.primary, spec.nes(p["eps"], 0.0, **kw))
    grid = np.linspace(GRID_LO, DEFAULT_MU_RANGE[1], n_grid)
    t0 = time.perf_counter()
    pts, seed = [], None
    for m in grid:
        # seeded by the neighbour's limit (where the theory is off it is the better guess);
        # the seed only places the first bracket, the search tolerance is the same
        pts.append(simulated_limit(spec.primary, red, float(m), red.nes, LimitSettings(), seed=seed))
        seed = pts[-1]["rho"] if pts[-1]["rho"] is not None else seed
    t_grid = time.perf_counter() - t0
    rho = np.array([np.nan if q["rho"] is None else q["rho"] for q in pts])
    k = int(np.nanargmax(rho))
    rec = r.rho_limit_answer
    dev = (rho[k] - rec) / rho[k]
    loss = _grid_loss(grid, rho)
    if "delta" in p:
        where = f"d={p['delta']:+.3f} mh={p['m_h']:.2f} xi={p['xi_h']:4.1f}"
    else:
        where = f"joint={p['joint']}                "
    name = f"{p['structure']} {where.split('  ')[0]} eps={p['eps']:.4g}"
    line = (
        f"{p['structure']:7s} {where} eps={p['eps']:.5f} {r.mu_theory:7.4f} {r.mu_design:7.4f} "
        f"{rec:8.4f} {grid[k]:7.4f} {rho[k]:8.4f} {dev:+7.2%} "
        f"{'   --' if loss is None else f'{loss:5.2%}'} {so['n_limits']:3d} {so['n_simulations']:5d} "
        f"{t_design:6.1f} {sum(q['n_simulations'] for q in pts):5d} {t_grid:6.1f}"
    )
    return line, float(dev), name


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n-wing", type=int, default=10, help="wing draws (before keeping)")
    ap.add_argument("--n-chain", type=int, default=3, help="chain3 draws (before keeping)")
    ap.add_argument("--n-grid", type=int, default=10)
    ap.add_argument("--draw-only", action="store_true", help="print the kept draws and stop")
    args = ap.parse_args()
    t0 = time.perf_counter()
    wing, rw = _kept("wing", _wing_draws(args.n_wing))
    chain, rc = _kept("chain3", _chain_draws(args.n_chain))
    cases = wing + chain
    print(
        f"Latin hypercube (seed {SEED}): {args.n_wing} wing draws, {len(wing)} kept "
        f"({rw} refused: no design); {args.n_chain} chain3 draws, {len(chain)} kept ({rc} refused); "
        f"fine grid of {args.n_grid} mu on [{GRID_LO:.3f}, {DEFAULT_MU_RANGE[1]:.3f}]"
    )
    if args.draw_only:
        for p in cases:
            print({k: v for k, v in p.items() if k not in ("spec", "kw")})
        return
    print(
        "struct  placement                      eps       mu_theo  mu_rec  rho_rec  mu_grid rho_grid     dev "
        "g_loss lim  sims  des_s  gsims  grid_s"
    )
    outside = []
    for p in cases:
        line, dev, name = _case(p, args.n_grid)
        print(line, flush=True)
        if dev > BOUND:
            outside.append(f"outside {BOUND:.0%}: {name}: the grid's best is {dev:.2%} higher")
    for line in outside:
        print(line)
    print(f"{len(cases) - len(outside)} of {len(cases)} within {BOUND:.0%}; {time.perf_counter() - t0:.0f} s")


if __name__ == "__main__":
    main()

"""Held-out check of the simulated optimum: the recommended mu against a fine mu grid.

Placements are drawn by hypothesis (derandomised, so the run is deterministic) where the
design was not tuned: on the paper's wing (NES offset delta in [-1.5, 1.5], m_h in
[0.5, 3], xi_h in [1, 10], eps in [5e-3, 3e-2]) and on ``chain3`` (joint 1, 2 or 3,
m_h, xi_h as above, eps in [1e-2, 3e-2]; a run costs ``1 / eps``, so the ranges stop where
one placement's fine grid stays within a minute or two), kept only where the design optimises by
simulation (the paper's mechanism fails where it matters).  For each, ``design`` recommends
mu; the full-order limit is then simulated on a grid of ``--n-grid`` mu over the same
range, with the same search settings, and the recommendation's limit is compared with the
grid's best.  Also printed: the cost of the design's search and of the grid (simulations,
seconds), the plain search it replaces.

Run::

    NUMBA_NUM_THREADS=1 python benchmarks/design_heldout.py [--n-wing 3 --n-chain 2 --n-grid 10]
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from nes_repro.design.optimise import DEFAULT_MU_RANGE, _needs_simulation, design_structure
from nes_repro.design.theory_path import DesignError
from nes_repro.design.validate import _simulated_limit
from nes_repro.model.structure_file import load_structure, with_constants
from nes_repro.simulate.limit_search import LimitSettings
from nes_repro.theory.reduction import reduce_system

WING = st.fixed_dictionaries(
    {
        "delta": st.floats(-1.5, 1.5),
        "m_h": st.floats(0.5, 3.0),
        "xi_h": st.floats(1.0, 10.0),
        "eps": st.floats(5e-3, 3e-2),
    }
)
CHAIN = st.fixed_dictionaries(
    {
        "joint": st.sampled_from([1, 2, 3]),
        "m_h": st.floats(0.5, 3.0),
        "xi_h": st.floats(1.0, 10.0),
        "eps": st.floats(1e-2, 3e-2),
    }
)


def _draw(name: str, strategy: st.SearchStrategy, n: int) -> list[dict]:
    """``n`` placements where the design optimises by simulation (deterministic)."""
    base = load_structure(f"config/systems/{name}.yaml")
    found: list[dict] = []

    @settings(
        max_examples=400,
        derandomize=True,
        database=None,
        deadline=None,
        suppress_health_check=list(HealthCheck),
    )
    @given(strategy)
    def collect(p: dict) -> None:
        if len(found) >= n:
            return
        key = "delta" if "delta" in p else "joint"
        # the derandomised draw starts from the simplest examples: keep distinct placements
        sig = (round(p[key], 1), round(p["m_h"], 1), round(p["eps"], 3))
        if any(f["sig"] == sig for f in found):
            return
        spec = with_constants(base, {key: p[key]})
        try:
            out = design_structure(spec, p["eps"], m_h=p["m_h"], xi_h=p["xi_h"], optimise="theory")
        except DesignError:
            return
        if _needs_simulation(out, "auto")[0]:
            found.append({"structure": name, **p, "spec": spec, "sig": sig})

    collect()
    return found


def _case(p: dict, n_grid: int) -> str:
    spec = p["spec"]
    t0 = time.perf_counter()
    r = design_structure(spec, p["eps"], m_h=p["m_h"], xi_h=p["xi_h"], validation_options={"progress": False})
    t_design = time.perf_counter() - t0
    so = r["simulated_optimum"]
    red = reduce_system(spec.primary, spec.nes(p["eps"], 0.0, m_h=p["m_h"], xi_h=p["xi_h"]))
    grid = np.linspace(DEFAULT_MU_RANGE[0] + 0.04, DEFAULT_MU_RANGE[1], n_grid)
    t0 = time.perf_counter()
    pts = [_simulated_limit(spec.primary, red, float(m), red.nes, LimitSettings()) for m in grid]
    t_grid = time.perf_counter() - t0
    ok = [q for q in pts if q["rho"] is not None]
    best = max(ok, key=lambda q: q["rho"])
    rec = r["rho_limit_answer"]
    gap = (best["rho"] - rec) / best["rho"]
    where = f"d={p['delta']:+.2f}" if "delta" in p else f"joint={p['joint']}"
    return (
        f"{p['structure']:7s} {where:9s} mh={p['m_h']:.2f} xi={p['xi_h']:4.1f} eps={p['eps']:.4f} "
        f"{r['mu_theory']:7.4f} {r['mu_design']:7.4f} {rec:8.4f} {best['mu']:7.4f} {best['rho']:8.4f} "
        f"{gap:+7.2%} {so['n_limits']:3d} {so['n_simulations']:5d} {t_design:6.1f} "
        f"{sum(q['n_simulations'] for q in pts):5d} {t_grid:6.1f}"
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n-wing", type=int, default=3)
    ap.add_argument("--n-chain", type=int, default=2)
    ap.add_argument("--n-grid", type=int, default=10)
    args = ap.parse_args()
    t0 = time.perf_counter()
    cases = _draw("wing", WING, args.n_wing) + _draw("chain3", CHAIN, args.n_chain)
    lo = DEFAULT_MU_RANGE[0] + 0.04
    print(
        f"{len(cases)} held-out placements, fine grid of {args.n_grid} mu "
        f"on [{lo:.3f}, {DEFAULT_MU_RANGE[1]:.3f}]"
    )
    print(
        "struct  placement mh      xi      eps       mu_theo  mu_rec  rho_rec  mu_grid rho_grid     gap  "
        "lim  sims  des_s  gsims  grid_s"
    )
    for p in cases:
        print(_case(p, args.n_grid), flush=True)
    print(f"{time.perf_counter() - t0:.0f} s")


if __name__ == "__main__":
    main()

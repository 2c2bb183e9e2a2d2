"""Benchmark: cost of one RK4 step of the compiled kernel, against the constants of the estimate.

:mod:`nes_repro.simulate.cost` refuses runs estimated above 10 minutes from documented
per-step costs (``SLOW_STEP_S``, ``FULL_STEP_S``).  This script re-measures them on this
machine: one run (and a batch of 8) of each system kind for ``--steps`` steps in the
native fast time, after a warm-up that loads the compiled kernel, and prints the
measured ns/step and its ratio to the constant (ratio < 1: the estimate is
conservative here).  Run it with ``NUMBA_NUM_THREADS=1`` to measure the single-thread
cost the estimate assumes.

Usage::

    NUMBA_NUM_THREADS=1 python benchmarks/step_cost.py [--steps 2000000]
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

import numpy as np

from nes_repro.model.structure import NES
from nes_repro.model.structure_file import load_structure
from nes_repro.model.wing import wing_nes, wing_primary
from nes_repro.simulate.cost import step_cost_s
from nes_repro.simulate.full_order import FullOrderSystem
from nes_repro.simulate.integrate import simulate
from nes_repro.simulate.slow_flow import NormalFormSystem, SlowFlowSystem
from nes_repro.theory.reduction import hopf_point, reduce_system

SYSTEMS = Path(__file__).resolve().parents[1] / "config" / "systems"


def _ns_per_step(systems, y0, n_steps: int, dt: float = 0.05) -> float:
    t_end = n_steps * dt
    kw = dict(t_end=t_end, dt=dt, time="fast", sample_dt=t_end)
    simulate(systems, y0, **{**kw, "t_end": 100 * dt, "sample_dt": 100 * dt})  # warm-up
    t0 = time.perf_counter()
    res = simulate(systems, y0, **kw)
    wall = time.perf_counter() - t0
    if not np.all(res.status == 0):
        raise RuntimeError("a benchmark run stopped early: its cost per step is not measured")
    return wall / (n_steps * len(systems)) * 1e9


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=2_000_000)
    args = ap.parse_args()
    n = args.steps
    print(f"NUMBA_NUM_THREADS={os.environ.get('NUMBA_NUM_THREADS', '(unset)')}, {n} steps per run")
    rows = []
    primary = wing_primary()
    red = reduce_system(primary, wing_nes(0.005, 0.25), hopf_point(primary))
    for variant in ("complex", "radial"):
        s = SlowFlowSystem.from_reduction(red, 0.5, variant)
        y0 = s.initial_state(1e-3, 0.0)
        rows.append((f"slow flow ({variant})", "slow", 2, _ns_per_step([s], y0, n)))
        rows.append((f"slow flow ({variant}) x8", "slow", 2, _ns_per_step([s] * 8, y0, n // 8)))
    nf = NormalFormSystem(1e-6)  # near the attracting branch q = -sqrt(-v): no blow-up
    rows.append(("normal form", "normal-form", 2, _ns_per_step([nf], nf.initial_state(-10.0, -100.0), n)))
    for name in ("van_der_pol", "wing", "chain3"):
        spec = load_structure(SYSTEMS / f"{name}.yaml")
        p = spec.primary
        sh = hopf_point(p)
        nes = NES(eps=0.005, mass=spec.m_h, damping=0.2, stiffness=spec.xi_h, A=spec.A, B_tilde=spec.B_tilde)
        r = reduce_system(p, nes, sh)
        s = FullOrderSystem.from_model(p, nes, sh, r, with_nes=True, nonlinear=False)
        y0 = s.initial_state(1e-3)
        rows.append((f"full order {name} (N={p.n_dof})", "full", p.n_dof, _ns_per_step([s], y0, n)))
    print(f"{'system':34s} {'measured ns/step':>17s} {'constant':>9s} {'ratio':>6s}")
    for label, kind, ndof, ns in rows:
        c = step_cost_s(kind, ndof) * 1e9
        print(f"{label:34s} {ns:17.1f} {c:9.0f} {ns / c:6.2f}")
    worst = max(ns / (step_cost_s(k, d) * 1e9) for _, k, d, ns in rows)
    print(f"largest ratio measured/constant: {worst:.2f} (> 1: the estimate is optimistic here)")


if __name__ == "__main__":
    main()

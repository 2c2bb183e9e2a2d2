"""Lockstep lanes against the serial kernel: the same verdicts, the CPU-seconds of each.

    NUMBA_NUM_THREADS=1 python benchmarks/bench_lanes.py [--eps 0.005] [--repeat 3] [--design-map]

In one process, after both kernels are loaded, for the wing + NES of the Fig. 6 protocol
(``LimitSettings.for_system("full")``: horizon 100, bound 5 r^LF, dt 0.1):

1. batches of full-order runs, through :func:`nes_repro.simulate.integrate.escape` (lanes of
   four) and through :func:`~nes_repro.simulate.integrate.simulate` (the serial kernel), each
   timed as the median CPU time of ``--repeat`` interleaved repetitions: four harmless runs,
   and eight runs across the transition (a verification scan);
2. the Fig. 6 sweep over mu at ``--eps`` (15 mitigation limits), once with lanes and once
   with the serial kernel;
3. with ``--design-map``, the pipeline's placement map (config ``design_map``) the same way.

It prints the CPU-seconds and their ratio, and checks that every status and stop time, and
every limit and band of the sweep, are equal to the bit.
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path
from unittest import mock

import numpy as np
import yaml

from nes_repro.model.wing import wing_nes, wing_primary
from nes_repro.pipeline.config import nes_family_from_config
from nes_repro.pipeline.settings import search_settings
from nes_repro.pipeline.sweeps import limit_sweep_dataset
from nes_repro.simulate import integrate, lanes
from nes_repro.simulate.limit_search import FullOrderOracle, LimitSettings
from nes_repro.theory.reduction import reduce_system
from nes_repro.theory.scaling_law import rho_eps_U
from nes_repro.theory.zeroth_order import MU_MAX

ROOT = Path(__file__).resolve().parents[1]


def _cpu(fn) -> tuple[float, object]:
    t0 = time.process_time()
    out = fn()
    return time.process_time() - t0, out


def _serial():
    """Every batch through the serial kernel."""
    return mock.patch.object(integrate, "has_lanes", lambda *a: False)


def batches(eps: float, repeat: int) -> None:
    primary, nes = wing_primary(), wing_nes(eps, 0.25)
    red = reduce_system(primary, nes)
    st = LimitSettings.for_system("full")
    orc = FullOrderOracle(primary, nes, red, st)
    rho_eps = rho_eps_U(red.a, red.b, red.mu, red.alpha, eps)  # near the full-order limit (docs/engine.md)
    print(f"wing + NES, eps = {eps}, zeta_h = 0.25, mu = {red.mu:.4f}: CPU-s per batch (median of {repeat})")
    print("| batch | serial | lanes | ratio | verdicts |")
    print("|---|---|---|---|---|")
    cases = (("4 harmless", np.linspace(0.80, 0.95, 4)), ("8 across", np.linspace(0.95, 1.05, 8)))
    for label, factors in cases:
        systems = orc.systems(factors * rho_eps)
        y0 = np.array([s.initial_state(st.r0) for s in systems])

        def call(systems=systems, y0=y0):
            return integrate.escape(systems, y0, t_end=st.t_end, dt=st.dt, bound=orc.bound)

        ser, lan = [], []
        for _ in range(repeat):
            with _serial():
                t, ref = _cpu(call)
            ser.append(t)
            t, got = _cpu(call)
            lan.append(t)
        same = all(np.array_equal(a, b) for a, b in zip(ref, got))
        a, b = statistics.median(ser), statistics.median(lan)
        harmful = int(np.sum(got[0] == 1))
        print(f"| {label} | {a:.3f} | {b:.3f} | {a / b:.2f} | {harmful} harmful, equal to the bit: {same} |")


def sweep(eps: float) -> None:
    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    settings = search_settings(cfg["search"], "full")
    primary, fam = nes_family_from_config(cfg, eps)
    p = cfg["fig06"]
    mus = np.linspace(p["mu_min_sim"], (1 - p["mu_margin"]) * MU_MAX, p["n_mu_sim"])
    run = lambda: limit_sweep_dataset("full", primary, fam, mus, settings, progress=False)  # noqa: E731
    with _serial():
        t_ser, ref = _cpu(run)
    t_lan, got = _cpu(run)
    same = all(np.array_equal(ref[v].values, got[v].values) for v in ("rho_limit", "rho_lo", "rho_hi"))
    n = int(got.n_simulations.sum())
    print(f"\nFig. 6 sweep, full order, eps = {eps}, {len(mus)} limits, {n} runs:")
    print(f"serial {t_ser:.1f} CPU-s, lanes {t_lan:.1f} CPU-s, ratio {t_ser / t_lan:.2f}", end="")
    print(f"; limits and bands equal: {same}")


def design_map() -> None:
    from nes_repro.design.placement import map_options, parse_vary, placement_map, placement_values
    from nes_repro.model.structure_file import load_structure

    d = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["design_map"]
    spec = load_structure(ROOT / d["system"])
    name, lo, hi = parse_vary(d["vary"])
    values = placement_values(spec, name, lo, hi, d["n_vary"])
    opts = {**map_options(d["search"]), "progress": False}
    run = lambda: placement_map(spec, d["eps"], name, values, opts)  # noqa: E731
    with _serial():
        t_ser, ref = _cpu(run)
    t_lan, got = _cpu(run)
    same = [c["rho_limit_answer"] for c in ref["cells"]] == [c["rho_limit_answer"] for c in got["cells"]]
    print(f"\ndesign map, {len(values)} placements, {got['n_simulations']} runs:", end="")
    print(f" serial {t_ser:.1f} CPU-s,", end="")
    print(f" lanes {t_lan:.1f} CPU-s, ratio {t_ser / t_lan:.2f}; cells' limits equal: {same}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--eps", type=float, default=0.005)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--design-map", action="store_true", help="also the pipeline's placement map (~70 s)")
    args = ap.parse_args()
    lanes.compile_lanes()
    batches(args.eps, args.repeat)
    sweep(args.eps)
    if args.design_map:
        design_map()


if __name__ == "__main__":
    main()

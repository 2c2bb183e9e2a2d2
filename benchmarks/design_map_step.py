"""The pipeline's placement map at its RK4 step and at half of it: the evidence for its step.

    NUMBA_NUM_THREADS=1 python benchmarks/design_map_step.py [--config config/config.yaml]

Runs the map of config ``design_map`` (the rule ``design_map``: ``nes-repro design --system
SYSTEM --eps EPS --vary VARY --n-vary N_VARY`` with the overrides of ``design_map.search``)
at the step it runs with (``design_map.search.dt``, else the structure's own step,
:func:`nes_repro.design.step.full_order_step`) and again at half that step, and prints each
placement's answer (source, mu, rho and its uncertainty) at both steps, how many are
identical, the simulated points (each limit search of the map) whose value or band differs,
and the CPU seconds of each map. The step is converged for the map when every placement's
answer is identical: a map ranks placements, and its answers are what it publishes.
About a CPU-minute.
"""

from __future__ import annotations

import os

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import argparse  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import yaml  # noqa: E402

from nes_repro.design.options import DesignOptions  # noqa: E402
from nes_repro.design.placement import (  # noqa: E402
    map_options,
    map_search_options,
    parse_vary,
    placement_map,
    placement_values,
)
from nes_repro.model.structure_file import load_structure  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def run_map(spec, d: dict, dt: float) -> tuple[dict, float]:
    """The map of config block ``d`` at the step ``dt``: (map, CPU seconds)."""
    name, lo, hi = parse_vary(d["vary"])
    values = placement_values(spec, name, lo, hi, d["n_vary"])
    t0 = time.process_time()
    m = placement_map(
        spec, float(d["eps"]), name, values, {**map_options({**d["search"], "dt": dt}), "progress": False}
    )
    return m, time.process_time() - t0


def map_step(spec, d: dict) -> float:
    """The step the map runs with: ``design_map.search.dt``, else the structure's own."""
    opts = DesignOptions.from_mapping(map_options(d["search"]))
    return map_search_options(spec, float(d["eps"]), opts)[1].settings().dt


def _answer(c: dict) -> tuple:
    return (c["source"], c.get("mu_design"), c.get("rho_limit_answer"), c.get("rho_limit_answer_uncertainty"))


def _points(m: dict) -> dict:
    """Every simulated limit of the map by (placement, mu): (value, band, flags)."""
    out = {}
    for c in m["cells"]:
        for p in c.get("points") or []:
            flags = (p.get("non_monotone"), p.get("roundoff_sensitive"))
            out[(c["value"], round(p["mu"], 12))] = (p["rho"], p.get("uncertainty"), *flags)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default=str(ROOT / "config" / "config.yaml"))
    args = ap.parse_args()
    d = yaml.safe_load(open(args.config))["design_map"]
    spec = load_structure(ROOT / d["system"])
    dt = map_step(spec, d)
    (m1, t1), (m2, t2) = run_map(spec, d, dt), run_map(spec, d, dt / 2)
    print(
        f"{spec.name}, eps = {d['eps']}, {d['vary']}, {len(m1['cells'])} placements;",
        f"dt = {dt:g} and {dt / 2:g}",
    )
    print(f"{'value':>8} {'source':>10} {'mu':>8} {'rho':>8} {'+-':>8}   {'mu/2':>8} {'rho/2':>8}  same")
    same = 0
    for a, b in zip(m1["cells"], m2["cells"]):
        ok = _answer(a) == _answer(b)
        same += ok
        mu1, rho1, unc1 = (v if v is not None else float("nan") for v in _answer(a)[1:])
        mu2, rho2 = (v if v is not None else float("nan") for v in _answer(b)[1:3])
        print(
            f"{a['value']:8.3g} {a['source']:>10} {mu1:8.4f} {rho1:8.4f} {unc1:8.4f}",
            f"  {mu2:8.4f} {rho2:8.4f}  {'yes' if ok else 'NO'}",
        )
    print(f"placements answered identically at both steps: {same}/{len(m1['cells'])}")
    print(f"best: {m1['best'].get('value')} at dt, {m2['best'].get('value')} at dt/2")
    p1, p2 = _points(m1), _points(m2)
    common = sorted(set(p1) & set(p2))
    moved = [k for k in common if p1[k] != p2[k]]
    print(
        f"simulated limits at the same (placement, mu): {len(common)},",
        f"of which differ in value, band or flags: {len(moved)}",
    )
    for k in moved:
        print(f"  {k}: {p1[k]} | {p2[k]}")
    print(f"CPU s: {t1:.1f} at dt = {dt:g}, {t2:.1f} at dt = {dt / 2:g}")


if __name__ == "__main__":
    main()

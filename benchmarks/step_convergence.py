"""Convergence of the full-order mitigation limits in the RK4 step: the evidence for DEFAULT_DT.

    NUMBA_NUM_THREADS=1 python benchmarks/step_convergence.py [--eps 0.001 0.005 0.02 0.1]

The Fig. 6 full-order sweeps (config/config.yaml: fig06 mu grid, the shipped search settings)
are run at the step ``dt`` of ``--dt`` (default: DEFAULT_DT["full"]) and at ``dt / 2`` and
``dt / 4``; per eps it prints how many limits are identical and the largest move, in grid
cells (ratio ``1 + rtol``), of each class of limit (:func:`compare`), then the CPU seconds of
each step. A step is converged when, under halving, no clean limit moves by more than one
cell (the search's own tolerance) and no round-off sensitive one by more than two: what the
limits are known to across machines (``nes_repro.simulate.local_check.reproducible_band``).
About 4 CPU-minutes.
"""

from __future__ import annotations

import os

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import argparse  # noqa: E402
import time  # noqa: E402
from dataclasses import replace  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
import yaml  # noqa: E402

from nes_repro.pipeline.config import nes_family_from_config  # noqa: E402
from nes_repro.pipeline.settings import search_settings  # noqa: E402
from nes_repro.pipeline.sweeps import limit_sweep_dataset  # noqa: E402
from nes_repro.simulate.limit_search import DEFAULT_DT  # noqa: E402
from nes_repro.theory.zeroth_order import MU_MAX  # noqa: E402

CONFIG = Path(__file__).resolve().parents[1] / "config" / "config.yaml"


def sweep(cfg: dict, eps: float, dt: float):
    """The Fig. 6 full-order sweep at one eps with the step ``dt``: (dataset, CPU seconds)."""
    p = cfg["fig06"]
    settings = replace(search_settings(cfg["search"], "full"), dt=dt)
    primary, nes_for_mu = nes_family_from_config(cfg, eps)

    mus = np.linspace(p["mu_min_sim"], (1 - p["mu_margin"]) * MU_MAX, p["n_mu_sim"])
    t0 = time.process_time()
    ds = limit_sweep_dataset("full", primary, nes_for_mu, mus, settings, progress=False)
    return ds, time.process_time() - t0


def compare(a, b, rtol: float) -> str:
    """``identical at k/n; clean: max m cells; round-off sensitive: ...; interleaved: ...``.

    A limit is in the class of its flags at either step: *interleaved* (``non_monotone``: its
    band, not its value, is the answer), else *round-off sensitive* (an end whose verdict flips
    under round-off: known to two cells, ``nes_repro.simulate.local_check``), else *clean*
    (known to one cell, the search's tolerance).
    """
    cells = np.rint(np.log(b.rho_limit.values / a.rho_limit.values) / np.log1p(rtol)).astype(int)
    interleaved = (a.non_monotone.values != 0) | (b.non_monotone.values != 0)
    roundoff = ~interleaved & ((a.roundoff_sensitive.values != 0) | (b.roundoff_sensitive.values != 0))
    clean = ~interleaved & ~roundoff
    worst = np.abs(cells[clean]).max(initial=0)
    text = f"identical at {int((cells == 0).sum())}/{cells.size}; clean: max {worst}"
    for name, sel in (("round-off sensitive", roundoff), ("interleaved", interleaved)):
        if sel.any():
            text += f"; {name}: {int(sel.sum())} (max {np.abs(cells[sel]).max()})"
    return text


def main(argv=None) -> int:
    cfg = yaml.safe_load(CONFIG.read_text())
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--eps", type=float, nargs="+", default=cfg["fig06"]["eps"])
    ap.add_argument("--dt", type=float, default=DEFAULT_DT["full"])
    args = ap.parse_args(argv)
    rtol = search_settings(cfg["search"], "full").rtol
    dts = (args.dt, args.dt / 2, args.dt / 4)
    steps = ", ".join(f"{d:g}" for d in dts)
    print(f"| eps | dt {dts[0]:g} vs {dts[1]:g} | dt {dts[1]:g} vs {dts[2]:g} | CPU s at dt {steps} |")
    print("|---|---|---|---|")
    for eps in args.eps:
        runs = [sweep(cfg, eps, dt) for dt in dts]
        (a, ca), (b, cb), (c, cc) = runs
        print(
            f"| {eps:g} | {compare(a, b, rtol)} | {compare(b, c, rtol)} | {ca:.1f}, {cb:.1f}, {cc:.1f} |",
            flush=True,
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

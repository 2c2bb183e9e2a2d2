"""How late a harmful run escapes: the evidence a shorter search horizon needs.

    python benchmarks/escape_times.py ATLAS_DIR [--eps-max E]

ATLAS_DIR holds the atlas chunks of a build (``results/atlas/limits_<system>_eps<eps>.nc``).
For every chunk and every mu, the runs the search protocol makes at the first harmful
value of the search grid above the limit (``rho_harmful``) and at the top of the band
(``rho_hi``, where they differ) are repeated with the chunk's own settings, and the slow
time ``tau`` at which each escapes (``r`` crosses the amplitude bound) is printed: per
(system, eps) the largest escape time over mu, and over all chunks the largest one. A
horizon ``t_end`` is safe for the limits only above every escape time of the first
harmful grid value; the runs just above the limit are the slowest to escape.
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

import numpy as np
import xarray as xr
import yaml

from nes_repro.pipeline.config import nes_from_config, wing_from_config
from nes_repro.pipeline.settings import search_settings
from nes_repro.simulate.full_order import SlowFlowSystem
from nes_repro.simulate.integrate import simulate
from nes_repro.simulate.limit_search import FullOrderOracle, SlowFlowOracle
from nes_repro.simulate.rk4 import BLOWUP
from nes_repro.theory.reduction import critical_eigenpair, hopf_point, reduce_system

ROOT = Path(__file__).resolve().parents[1]


def escape_tau(system, primary, nes, red, settings, rhos) -> np.ndarray:
    """Slow time of escape of each run at ``rhos`` (``nan``: did not escape)."""
    if system == "full":
        orc = FullOrderOracle(primary, nes, red, settings)
        systems = orc.systems(rhos)
        y0 = np.array([s.initial_state(settings.r0) for s in systems])
    else:
        systems = [SlowFlowSystem.from_reduction(red, float(r), settings.variant) for r in rhos]
        y0 = systems[0].initial_state(settings.r0, settings.s0)
        orc = SlowFlowOracle(red, settings)  # its amplitude bound
    res = simulate(
        systems, y0, t_end=settings.t_end, dt=settings.dt, sample_dt=settings.t_end, bound=orc.bound
    )
    tau = res.t_stop * res.slow_time_factor
    return np.where(res.status == BLOWUP, tau, np.nan)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("atlas_dir", type=Path)
    ap.add_argument("--eps-max", type=float, default=math.inf)
    args = ap.parse_args()
    cfg = yaml.safe_load((ROOT / "config/config.yaml").read_text())
    primary = wing_from_config(cfg)
    th = hopf_point(primary)
    omega = critical_eigenpair(primary, th)[0].imag
    worst = 0.0
    print("| system | eps | largest escape tau at rho_harmful | at rho_hi | mu of the largest | runs |")
    print("|---|---|---|---|---|---|")
    for f in sorted(args.atlas_dir.glob("limits_*_eps*.nc")):
        ds = xr.open_dataset(f)
        system, eps = ds.attrs["system"], float(ds.attrs["eps"])
        if eps > args.eps_max:
            continue
        settings = search_settings(cfg["search"], system)
        assert json.loads(ds.attrs["search"])["t_end"] == settings.t_end, f
        taus_h, taus_hi = [], []
        for mu, rh, rhi in zip(ds.mu.values, ds.rho_harmful.values, ds.rho_hi.values, strict=True):
            nes = nes_from_config(cfg, eps, float(mu) * omega)
            red = reduce_system(primary, nes, th)
            rhos = [float(rh)] + ([float(rhi)] if rhi != rh else [])
            t = escape_tau(system, primary, nes, red, settings, rhos)
            taus_h.append(t[0])
            taus_hi.append(t[-1])
        th_h, th_hi = np.array(taus_h), np.array(taus_hi)
        k = int(np.nanargmax(th_h)) if np.any(np.isfinite(th_h)) else 0
        worst = max(worst, float(np.nanmax(th_h)))
        print(
            f"| {system} | {eps:g} | {np.nanmax(th_h):.3g} | {np.nanmax(th_hi):.3g} | "
            f"{ds.mu.values[k]:.3g} | {th_h.size} (not escaping: {int(np.sum(np.isnan(th_h)))}) |"
        )
    print(f"\nlargest escape time at the first harmful grid value: tau = {worst:.3g}")


if __name__ == "__main__":
    main()

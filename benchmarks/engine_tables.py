"""The tables of docs/engine.md that are not speed measurements: slow flow vs full order, limit invariance.

    NUMBA_NUM_THREADS=1 python benchmarks/engine_tables.py                 # both sections
    NUMBA_NUM_THREADS=1 python benchmarks/engine_tables.py slow_vs_full    # one of them

``slow_vs_full``: the complex slow flow with ``red.a``, ``red.b`` started from the full-order
state mapped through the projections, against the full-order wing + NES (zeta_h = 0.25), as
``tests/test_systems.py`` runs them at eps = 0.005 (periodic at rho = 0.5: mean ``r`` over
``tau > 40``; relaxation at rho = 1.845: mean period between jumps and mean landing ``r``).

``invariance``: the mitigation limits of the slow flow and of the full-order system
(``LimitSettings.for_system`` defaults, each system with its step, zeta_h = 0.25) and their
change under a doubled horizon, a doubled initial amplitude, a doubled amplitude bound and a
halved step.  About 5 minutes.
"""

from __future__ import annotations

import math
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import yaml

from nes_repro.model.wing import wing_nes, wing_primary
from nes_repro.simulate.full_order import full_order_system
from nes_repro.simulate.integrate import simulate
from nes_repro.simulate.jumps import detect_jumps
from nes_repro.simulate.limit_search import LimitSettings
from nes_repro.simulate.limits import mitigation_limit
from nes_repro.simulate.slow_flow import SlowFlowSystem
from nes_repro.theory.reduction import reduce_system

#: The RK4 step of the claims' paired runs, which these runs repeat (config claims_data.paired.dt).
PAIRED_DT = yaml.safe_load((Path(__file__).resolve().parents[1] / "config/config.yaml").read_text())[
    "claims_data"
]["paired"]["dt"]


def _paired_runs(eps: float, rho: float, t_end: float = 60.0):
    primary = wing_primary()
    nes = wing_nes(eps, 0.25)
    red = reduce_system(primary, nes)
    full = full_order_system(primary, nes, red.sigma(rho), red)
    sample = 2 * math.pi * eps
    dt = PAIRED_DT
    rf = simulate(full, full.initial_state(0.05), t_end=t_end, dt=dt, sample_dt=sample, bound=10.0).run(0)
    phi1, phi2 = full.slow_flow_phases(rf["y"][:1], rf["t"][:1])
    slow = SlowFlowSystem.from_reduction(red, rho)
    y0 = np.array([phi1[0].real, phi1[0].imag, phi2[0].real, phi2[0].imag])
    rs = simulate(slow, y0, t_end=t_end, dt=dt, sample_dt=sample, bound=10.0).run(0)
    return red, rf, rs


def section_slow_vs_full() -> None:
    print(
        "| eps | periodic (rho = 0.5): mean r, full/slow - 1 | relaxation (rho = 1.845): period | landing r |"
    )
    print("|---|---|---|---|")
    for eps in (0.01, 0.005, 0.0025, 0.00125):
        _, rf, rs = _paired_runs(eps, 0.5)
        periodic = np.mean(rf["r"][rf["tau"] > 40]) / np.mean(rs["r"][rs["tau"] > 40]) - 1
        red, rf, rs = _paired_runs(eps, 1.845)
        ef = detect_jumps(rf["tau"], rf["r"], rf["s_env"], red.mu, red.alpha)
        es = detect_jumps(rs["tau"], rs["r"], rs["s"], red.mu, red.alpha)
        period = np.mean(np.diff([e.tau_jump for e in ef])) / np.mean(np.diff([e.tau_jump for e in es])) - 1
        land = np.mean([e.r_land for e in ef[1:]]) / np.mean([e.r_land for e in es[1:]]) - 1
        print(f"| {eps:g} | {periodic:+.1%} | {period:+.1%} | {land:+.1%} |".replace("%", " %"))
        sys.stdout.flush()


VARIATIONS = {
    "horizon x2": lambda st: replace(st, t_end=2 * st.t_end),
    "r0 x2": lambda st: replace(st, r0=2 * st.r0),
    "bound x2": lambda st: replace(st, bound_factor=2 * st.bound_factor),
    "dt / 2": lambda st: replace(st, dt=st.dt / 2),
}


def _limit(system: str, eps: float, settings: LimitSettings) -> float:
    primary = wing_primary()
    nes = wing_nes(eps, 0.25)
    red = reduce_system(primary, nes)
    return mitigation_limit(system, primary, nes, settings, red, progress=False).rho_limit


def section_invariance() -> None:
    # each system with its own default step (DEFAULT_DT): the settings every search uses
    base = {s: LimitSettings.for_system(s) for s in ("slow", "full")}
    names = list(VARIATIONS)
    for s, st in base.items():
        print(f"LimitSettings.for_system({s!r}) = {st}")
    print("\n| eps | slow flow rho_lim | full order rho_lim | " + " | ".join(names) + " |")
    print("|---" * (3 + len(names)) + "|")
    for eps in (0.001, 0.005, 0.02, 0.1):
        lims = {s: _limit(s, eps, base[s]) for s in ("slow", "full")}
        cells = []
        for n in names:
            ch = [_limit(s, eps, VARIATIONS[n](base[s])) / lims[s] - 1 for s in ("slow", "full")]
            cells.append(f"slow {ch[0]:+.1e}, full {ch[1]:+.1e}")
        print(f"| {eps:g} | {lims['slow']:.4f} | {lims['full']:.4f} | " + " | ".join(cells) + " |")
        sys.stdout.flush()


SECTIONS = {"slow_vs_full": section_slow_vs_full, "invariance": section_invariance}


if __name__ == "__main__":
    from _sections import run_sections

    sys.exit(run_sections(SECTIONS, sys.argv[1:]))

"""Benchmark: full-order mitigation-limit search, engine vs a plain scipy loop.

Runs the *same* search (:func:`nes_repro.simulate.limits.mitigation_limit`: identical scan grid,
bisection, horizon, initial condition and amplitude bound) with two oracles per value of
mu, in one process (the engine search is timed as the median of 3 repetitions, after a
warm-up that loads the compiled kernel; the scipy search once):

* with the engine oracle (compiled RK4 batch kernel, dt = 0.05);
* with a plain per-simulation loop over ``scipy.integrate.solve_ivp`` (RK45,
  rtol = 1e-8, atol = 1e-10, terminal event on the bound,
  :class:`scipy_baseline.ScipyFullOrderOracle`) on a plain numpy right-hand side
  (``--rhs compiled`` gives scipy the engine's compiled vector field instead, which
  isolates the integrators from the cost of the right-hand side).

Full mode: eps = 0.005, five values of mu (0.1 ... 0.5), 16-point scan, bisection.
``--quick``: one mu (0.3) and an 8-point scan (about 2 minutes).
``--points-per-round k`` refines with k simulations per round on both sides (the
engine runs them in one parallel batch, scipy in its loop).  Both end with the line
``speedup: <ratio>x, max |delta rho|: <value>``.

Usage::

    python benchmarks/bench_sweep.py [--quick] [--eps 0.005] [--json results.json]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time

from scipy_baseline import ScipyFullOrderOracle

from nes_repro.model.wing import wing_nes, wing_primary
from nes_repro.simulate.integrate import simulate
from nes_repro.simulate.limit_search import LimitSettings
from nes_repro.simulate.limits import mitigation_limit
from nes_repro.theory.reduction import critical_eigenpair, hopf_point, reduce_system


def _warm_up(primary, nes, red) -> None:
    from nes_repro.simulate.full_order import full_order_system

    s = full_order_system(primary, nes, red.sigma(1.0), red)
    simulate(s, s.initial_state(1e-3), t_end=0.1, dt=0.05)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="one mu, coarse scan (< 5 min)")
    ap.add_argument("--eps", type=float, default=0.005)
    ap.add_argument(
        "--points-per-round",
        type=int,
        default=1,
        help="simulations per refinement round, for both (1 = bisection)",
    )
    ap.add_argument(
        "--rhs",
        choices=("numpy", "compiled"),
        default="numpy",
        help="right-hand side given to solve_ivp (default numpy)",
    )
    ap.add_argument("--json", default=None, help="write the results to this JSON file")
    args = ap.parse_args(argv)

    primary = wing_primary()
    th = hopf_point(primary)
    omega = critical_eigenpair(primary, th)[0].imag
    if args.quick:
        mus = [0.3]
        settings = LimitSettings(n_scan=8, n_verify=0, points_per_round=args.points_per_round)
    else:
        mus = [0.1, 0.2, 0.3, 0.4, 0.5]
        settings = LimitSettings(n_verify=0, points_per_round=args.points_per_round)
    print(f"# eps={args.eps}, mu={mus}, scipy rhs={args.rhs}, settings={settings}", flush=True)
    print(f"# python {platform.python_version()}, {os.cpu_count()} cpu(s)", flush=True)

    rows = []
    t_eng = t_ref = 0.0
    for mu in mus:
        nes = wing_nes(args.eps, mu * omega)
        red = reduce_system(primary, nes, th)
        _warm_up(primary, nes, red)
        walls = []
        for _ in range(3):  # median of 3: the engine run is short and noise-sensitive
            t0 = time.perf_counter()
            eng = mitigation_limit("full", primary, nes, settings, red, progress=False)
            walls.append(time.perf_counter() - t0)
        te = sorted(walls)[1]
        oracle = ScipyFullOrderOracle(primary, nes, red, settings, rhs=args.rhs)
        t0 = time.perf_counter()
        ref = mitigation_limit("full", primary, nes, settings, red, progress=False, oracle=oracle)
        tr = time.perf_counter() - t0
        t_eng += te
        t_ref += tr
        d = abs(eng.rho_limit - ref.rho_limit)
        rows.append(
            dict(
                mu=mu,
                rho_engine=eng.rho_limit,
                rho_scipy=ref.rho_limit,
                delta_rho=d,
                tolerance=eng.tolerance,
                n_sim_engine=eng.n_simulations,
                n_sim_scipy=ref.n_simulations,
                wall_engine_s=te,
                wall_scipy_s=tr,
            )
        )
        print(
            f"mu={mu:.3f}  engine rho={eng.rho_limit:.6f} ({eng.n_simulations} sims, "
            f"{te:.2f} s)  scipy rho={ref.rho_limit:.6f} ({ref.n_simulations} sims, "
            f"{tr:.1f} s)  |delta|={d:.2e}  tol={eng.tolerance:.2e}",
            flush=True,
        )
    speed = t_ref / t_eng
    dmax = max(r["delta_rho"] for r in rows)
    print(f"engine wall time: {t_eng:.2f} s")
    print(f"scipy  wall time: {t_ref:.1f} s")
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(
                dict(
                    eps=args.eps,
                    quick=args.quick,
                    rhs=args.rhs,
                    rows=rows,
                    points_per_round=args.points_per_round,
                    wall_engine_s=t_eng,
                    wall_scipy_s=t_ref,
                    speedup=speed,
                    max_delta_rho=dmax,
                    settings=str(settings),
                ),
                fh,
                indent=2,
            )
    print(f"speedup: {speed:.0f}x, max |delta rho|: {dmax:.3g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

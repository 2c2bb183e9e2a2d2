"""Benchmark: cost per mitigation limit before/after, the kernel vs a bare loop, compile, atlas total.

Everything is measured in one run, on the same points, one thread (``NUMBA_NUM_THREADS=1``
is set here before numba loads):

1. **Limits** -- for each system (slow flow eq:slowRealSlow2, full order eq:airfiolnodim2a),
   each eps of ``--eps`` and the mu values of ``--mu``, the limits of a sweep over mu
   (:func:`nes_repro.pipeline.sweeps.limit_sweep_dataset`, as the Fig. 6 and atlas jobs
   run it) with

   * *before*: the unseeded coarse scan + bisection (``seeded=False``) and the slow-flow
     step 0.05 (the unseeded baseline; ``--before-only`` runs it alone);
   * *after*: the seeded search (``rho^U_eps`` for the first mu, the previous mu's limit for
     the next; fixed geometric grid) and the slow-flow step ``--dt-slow`` (0.5).

   Printed: simulations per limit, seconds per limit, and the largest relative change of
   the limits (expected <= rtol except inside interleaved bands, which are named).
2. **Kernel** -- the engine (:func:`nes_repro.simulate.integrate.integrate_batch`, envelopes
   on, 8 runs x 400 000 steps of the full-order wing + NES) against its own bare numba RK4
   loop of the same right-hand side (:func:`nes_repro.simulate.rhs.rhs_kernel`, no
   amplitudes, envelopes, early stop or output), compiled with the same options; best of
   ``--repeat`` timings of each, interleaved.
3. **Compile** -- cold compile of the kernel in a fresh process with an empty numba cache,
   then the load from that cache in a second process.
4. **Atlas projection** -- ``seconds per limit = c0 + c1/eps`` fitted per system to the
   measured points (the horizon is 100 slow-time units, i.e. ~1/eps steps), summed over
   the atlas grid (24 log-spaced eps in [5e-4, 0.2] x 20 mu x 2 systems) and divided by
   the 2 cores.

The machine is shared: timings move with the load of other processes (printed); before and
after are interleaved per point so that both see the same load.

Usage::

    python benchmarks/bench_atlas.py [--quick] [--before-only] [--json out.json]
"""

from __future__ import annotations

import os

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import argparse  # noqa: E402
import json  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from dataclasses import replace  # noqa: E402

import numpy as np  # noqa: E402

from nes_repro.model.wing import wing_nes, wing_primary  # noqa: E402
from nes_repro.pipeline.sweeps import limit_sweep_dataset  # noqa: E402
from nes_repro.simulate.limit_search import LimitSettings  # noqa: E402
from nes_repro.theory.reduction import critical_eigenpair, hopf_point, reduce_system  # noqa: E402

BEFORE = dict(seeded=False, dt_slow=0.05)
ATLAS_EPS = np.geomspace(5e-4, 0.2, 24)
ATLAS_N_MU = 20


def _load() -> str:
    try:
        return "load average {:.1f} {:.1f} {:.1f}".format(*os.getloadavg())
    except OSError:
        return "load average unavailable"


def bench_limits(eps_values, mus, dt_slow: float, before_only: bool) -> list[dict]:
    primary = wing_primary()
    th = hopf_point(primary)
    omega = critical_eigenpair(primary, th)[0].imag
    rows = []
    for system in ("slow", "full"):
        for eps in eps_values:

            def nes_for_mu(mu, eps=eps):
                nes = wing_nes(eps, mu * omega)
                return nes, reduce_system(primary, nes, th)

            runs = {
                "before": replace(
                    LimitSettings(), seeded=False, dt=BEFORE["dt_slow"] if system == "slow" else 0.05
                )
            }
            if not before_only:
                runs["after"] = replace(
                    LimitSettings(), seeded=True, dt=dt_slow if system == "slow" else 0.05
                )
            out = {"system": system, "eps": eps}
            for name, st in runs.items():
                t0 = time.perf_counter()
                ds = limit_sweep_dataset(system, primary, nes_for_mu, mus, st, progress=False)
                out[name] = {
                    "wall_s": time.perf_counter() - t0,
                    "sims_per_limit": float(ds.n_simulations.mean()),
                    "s_per_limit": float(ds.wall_s.mean()),
                    "rho_limit": ds.rho_limit.values.tolist(),
                    "rho_harmful": ds.rho_harmful.values.tolist(),
                    "non_monotone": ds.non_monotone.values.astype(bool).tolist(),
                }
            rows.append(out)
            b = out["before"]
            line = (
                f"  {system:4s} eps={eps:<7g} before: {b['sims_per_limit']:5.1f} sims/limit"
                f" {b['s_per_limit']:7.3f} s/limit"
            )
            if "after" in out:
                a = out["after"]
                rel = np.abs(np.array(a["rho_limit"]) / np.array(b["rho_limit"]) - 1)
                cons = (np.array(a["rho_limit"]) < np.array(b["rho_harmful"])) & (
                    np.array(b["rho_limit"]) < np.array(a["rho_harmful"])
                )
                inter = [f"{m:.3g}" for m, c in zip(mus, cons) if not c]
                line += (
                    f" | after: {a['sims_per_limit']:5.1f} sims/limit {a['s_per_limit']:7.3f} s/limit"
                    f" | x{b['s_per_limit'] / a['s_per_limit']:.1f} | max |d rho|/rho {rel.max():.1e}"
                    + (f" (interleaved at mu={', '.join(inter)})" if inter else "")
                )
            print(line, flush=True)
    return rows


def bench_kernel(repeat: int, n_steps: int = 400_000, n_runs: int = 8) -> dict:
    from numba import njit

    from nes_repro.simulate.full_order import FullOrderSystem
    from nes_repro.simulate.integrate import integrate_batch
    from nes_repro.simulate.rhs import FULL_ORDER, rhs_kernel
    from nes_repro.simulate.rk4 import _SERIAL_PARALLEL_PASSES

    def bare_py(kind, params, y0, h, n):
        nb, ns = y0.shape
        out = np.empty_like(y0)
        for b in range(nb):
            p = params[b]
            y = y0[b].copy()
            k1 = np.empty(ns)
            k2 = np.empty(ns)
            k3 = np.empty(ns)
            k4 = np.empty(ns)
            tmp = np.empty(ns)
            for _ in range(n):
                rhs_kernel(kind, y, p, k1)
                for j in range(ns):
                    tmp[j] = y[j] + 0.5 * h * k1[j]
                rhs_kernel(kind, tmp, p, k2)
                for j in range(ns):
                    tmp[j] = y[j] + 0.5 * h * k2[j]
                rhs_kernel(kind, tmp, p, k3)
                for j in range(ns):
                    tmp[j] = y[j] + h * k3[j]
                rhs_kernel(kind, tmp, p, k4)
                for j in range(ns):
                    y[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
            out[b] = y
        return out

    bare = njit(nogil=True, fastmath={"contract"}, parallel=_SERIAL_PARALLEL_PASSES)(bare_py)
    bare_plain = njit(fastmath={"contract"})(bare_py)
    primary = wing_primary()
    nes = wing_nes(0.005, 0.25)
    red = reduce_system(primary, nes)
    systems = [
        FullOrderSystem.from_model(primary, nes, red.sigma(1.5 + 0.01 * i), red, nonlinear=False)
        for i in range(n_runs)
    ]
    y0 = np.array([s.initial_state(1e-3) for s in systems])
    params = np.array([s.param_vector() for s in systems])
    proj = np.array([s.projections() for s in systems])
    integrate_batch(FULL_ORDER, params, proj, y0, 0.05, 10, 5)
    bare(FULL_ORDER, params, y0, 0.05, 10)
    bare_plain(FULL_ORDER, params, y0, 0.05, 10)
    te, tb, tp = [], [], []
    peaks_ok = True
    max_dev = 0.0
    for _ in range(repeat):
        t = time.perf_counter()
        res = integrate_batch(FULL_ORDER, params, proj, y0, 0.05, n_steps, 1000)
        te.append(time.perf_counter() - t)
        t = time.perf_counter()
        yb = bare(FULL_ORDER, params, y0, 0.05, n_steps)
        tb.append(time.perf_counter() - t)
        t = time.perf_counter()
        bare_plain(FULL_ORDER, params, y0, 0.05, n_steps)
        tp.append(time.perf_counter() - t)
        # same trajectory, and the envelopes bound every stored state
        last = np.array([res.run(b)["y"][-1] for b in range(n_runs)])
        # FMA contraction may differ between the two compiled loops: rounding-level drift
        max_dev = max(max_dev, float(np.max(np.abs(last - yb)) / np.max(np.abs(yb))))
        nv = int(res.n_valid.min())
        peaks_ok &= bool(np.all(res.env[:, 1:nv, 0] >= res.amp[:, 1:nv, 0]))
        peaks_ok &= bool(np.all(res.peak[:, 1:nv] >= np.abs(res.y[:, 1:nv])))
    steps = n_steps * n_runs
    out = {
        "engine_Msteps_s": steps / min(te) / 1e6,
        "bare_Msteps_s": steps / min(tb) / 1e6,
        "bare_plain_njit_Msteps_s": steps / min(tp) / 1e6,
        "final_state_rel_dev_vs_bare": max_dev,
        "envelopes_bound_samples": peaks_ok,
    }
    out["engine_over_bare"] = out["engine_Msteps_s"] / out["bare_Msteps_s"]
    return out


_COMPILE_SNIPPET = """
import time
t0 = time.perf_counter()
from nes_repro.simulate.integrate import simulate
from nes_repro.simulate.slow_flow import SlowFlowSystem
t1 = time.perf_counter()
sf = SlowFlowSystem(1 + 0j, 1 + 0j, 0.3, 1.0, 0.01, 0.0)
simulate(sf, sf.initial_state(1e-3), t_end=0.01, dt=0.005, time="fast")
print(t1 - t0, time.perf_counter() - t1)
"""


def bench_compile() -> dict:
    with tempfile.TemporaryDirectory() as d:
        env = dict(os.environ, NUMBA_CACHE_DIR=d)
        out = {}
        for name in ("cold", "cached"):
            r = subprocess.run(
                [sys.executable, "-c", _COMPILE_SNIPPET], env=env, capture_output=True, text=True, check=True
            )
            imp, first = (float(x) for x in r.stdout.split())
            out[name] = {"import_s": imp, "first_call_s": first}
        return out


def project_atlas(rows, key: str, n_cores: int = 2) -> dict:
    out = {}
    for system in ("slow", "full"):
        pts = [(r["eps"], r[key]["s_per_limit"]) for r in rows if r["system"] == system and key in r]
        eps = np.array([p[0] for p in pts])
        sec = np.array([p[1] for p in pts])
        A = np.column_stack([np.ones_like(eps), 1.0 / eps])
        c, *_ = np.linalg.lstsq(A, sec, rcond=None)
        c = np.maximum(c, 0.0)
        out[system] = float(np.sum(c[0] + c[1] / ATLAS_EPS) * ATLAS_N_MU)
    out["total_core_s"] = out["slow"] + out["full"]
    out[f"wall_s_on_{n_cores}_cores"] = out["total_core_s"] / n_cores
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="two eps, one mu, 3 kernel repeats")
    ap.add_argument("--before-only", action="store_true", help="only the old (unseeded, dt_slow 0.05) search")
    ap.add_argument("--eps", type=float, nargs="+", default=None)
    ap.add_argument("--mu", type=float, nargs="+", default=None)
    ap.add_argument("--dt-slow", type=float, default=0.5)
    ap.add_argument("--repeat", type=int, default=None)
    ap.add_argument("--kernel-only", action="store_true", help="only the kernel and compile parts")
    ap.add_argument("--json", default=None)
    args = ap.parse_args(argv)
    eps_values = args.eps or ([0.002, 0.05] if args.quick else [0.001, 0.01, 0.1])
    mus = args.mu or ([0.3] if args.quick else [0.15, 0.45])
    repeat = args.repeat or (3 if args.quick else 5)
    print(
        f"bench_atlas: eps={eps_values} mu={mus}, "
        f"NUMBA_NUM_THREADS={os.environ['NUMBA_NUM_THREADS']}, {_load()}"
    )
    report: dict = {"eps": eps_values, "mu": mus, "limits": []}
    if not args.kernel_only:
        print("limits (sweep over mu, seconds per limit include the theory seed):")
        report["limits"] = bench_limits(eps_values, mus, args.dt_slow, args.before_only)
    for key in ("before", "after"):
        if args.kernel_only:
            break
        if key == "after" and args.before_only:
            continue
        p = project_atlas(report["limits"], key)
        report[f"atlas_{key}"] = p
        print(
            f"atlas projection ({key}): slow {p['slow']:.0f} s + full {p['full']:.0f} s of one core"
            f" -> {p['wall_s_on_2_cores'] / 60:.1f} min on 2 cores (24 eps x 20 mu x 2 systems)"
        )
    small = [r for r in report["limits"] if r["eps"] == min(eps_values)]
    for key in ("before", "after"):
        if small and all(key in r for r in small):
            s, f = (next(r for r in small if r["system"] == x)[key]["s_per_limit"] for x in ("slow", "full"))
            print(f"slow/full cost per limit at eps={min(eps_values):g} ({key}): {s / f:.3f}")
    print(f"kernel (one thread, 8 runs x 400k steps, best of {repeat}); {_load()}:")
    k = bench_kernel(repeat)
    report["kernel"] = k
    print(
        f"  engine {k['engine_Msteps_s']:.1f} M steps/s, bare loop {k['bare_Msteps_s']:.1f} M steps/s"
        f" -> {100 * k['engine_over_bare']:.0f} % (plain-njit bare loop {k['bare_plain_njit_Msteps_s']:.1f});"
        f" final state vs bare loop: {k['final_state_rel_dev_vs_bare']:.1e} rel.;"
        f" envelopes >= samples: {k['envelopes_bound_samples']}"
    )
    c = bench_compile()
    report["compile"] = c
    print(
        f"compile: cold {c['cold']['first_call_s']:.1f} s (import {c['cold']['import_s']:.1f} s), "
        f"from cache {c['cached']['first_call_s']:.2f} s; {_load()}"
    )
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(report, fh, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())

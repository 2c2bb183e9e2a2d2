"""Simulated limits that do not depend on the units, against an independent ``solve_ivp`` bracket.

For each case ``nes-repro design --validate`` (:func:`nes_repro.design.design_structure`,
``validate=True``: the structure's step, the convergence rerun at half the step) gives the
recommended ``mu`` and its simulated limit; at that ``mu`` the limit is then bracketed
independently by ``solve_ivp`` (LSODA, ``rtol = 1e-9``, ``atol = 1e-12``: no fixed step at
all) with the same initial amplitude, horizon and amplitude bound (all three in the
structure's own scales), by bisection to the search tolerance; ``fixed`` is the engine's
limit at the same ``mu`` with the old fixed step ``dt = 0.05`` in the file's time unit.
``ok`` says whether the tool's limit lies in the LSODA bracket widened by the search
tolerance plus the tool's stated uncertainty.

Cases: the SI structures of ``config/systems/`` (``section_si``: omega = 27.4 rad/s,
``tower_si``: omega = 6.40 rad/s, ``helicopter_si``: omega = 16.0 rad/s, ``jeffcott_si``:
omega = 200 rad/s), the paper's wing (omega = 0.83) and copies of the wing with time rescaled
(:func:`nes_repro.design.units.scaled_copy`) to omega = 24.9 and omega = 0.040, and the
section written in milliseconds and millimetres (same ``U`` expected).

``--premise`` prints instead, for the same cases, the reduction's premises against the
theory's error: the other modes' decay ratio ``min -Re lambda_k / (eps omega)`` (information),
their separation ``min |lambda_k - lambda_1| / (eps omega)`` (the mechanism check asks for
20), the coefficient drift (at most 5 %), the theory's limit at its optimum, the drifted
limit, the converged full-order limit there, and its deviation from both: data for the
premises' thresholds.

Run::

    NUMBA_NUM_THREADS=1 python benchmarks/units_invariance.py [--only section_si] [--eps 0.02]
    NUMBA_NUM_THREADS=1 python benchmarks/units_invariance.py --premise
"""

from __future__ import annotations

import argparse
import math
import time
from dataclasses import dataclass, replace

from scipy_baseline import ScipyFullOrderOracle

from nes_repro.design import Design, design_structure
from nes_repro.design.options import DesignOptions
from nes_repro.design.units import scaled_copy
from nes_repro.model.structure_file import load_structure
from nes_repro.model.structure_spec import StructureSpec
from nes_repro.simulate.limit_search import LimitSettings
from nes_repro.simulate.limits import mitigation_limit
from nes_repro.theory.reduction import ModalReduction, reduce_system


@dataclass(frozen=True)
class Case:
    """A structure (file and units) and the mass ratios it is designed for."""

    label: str
    file: str
    time: float = 1.0
    length: float = 1.0
    eps: tuple[float, ...] = (0.005, 0.02)

    def spec(self) -> StructureSpec:
        s = load_structure(f"config/systems/{self.file}.yaml")
        return s if (self.time, self.length) == (1.0, 1.0) else scaled_copy(s, self.time, self.length)


CASES = (
    Case("section_si", "section_si"),
    Case("section ms mm", "section_si", time=1e-3, length=1e3, eps=(0.02,)),
    Case("tower_si", "tower_si", eps=(0.005,)),
    Case("helicopter_si", "helicopter_si", eps=(0.005, 0.02)),
    Case("jeffcott_si", "jeffcott_si", eps=(0.01,)),
    Case("wing", "wing", eps=(0.02,)),
    Case("wing x30", "wing", time=30.0, eps=(0.02,)),
    Case("wing x0.048", "wing", time=0.048, eps=(0.02,)),
)

LSODA = {"method": "LSODA", "rtol": 1e-9, "atol": 1e-12}


def _answer_settings(r: Design) -> LimitSettings:
    """The settings of the design's answer (its step, horizon and initial amplitude)."""
    conv = r.convergence or {}
    opts = {"dt": conv.get("dt") or r.step["dt"], "r0": r.step["r0"]}
    level = next((lv for lv in conv.get("levels", []) if lv["dt"] == opts["dt"]), None)
    if level is not None:
        opts["t_end"] = level["t_end"]
    return DesignOptions(limit=opts).settings()


def _uncertainty(r: Design) -> float:
    """The simulated limit's stated uncertainty: its band, at least its move at half the step."""
    point = next(p for p in r.validation["points"] if p["mu"] == r.mu_design)
    delta = (r.convergence or {}).get("delta")
    return max(point.get("uncertainty") or 0.0, abs(delta or 0.0))


def lsoda_bracket(
    spec, red: ModalReduction, nes, st: LimitSettings, guess: float
) -> tuple[float, float, int]:
    """``(last harmless, first harmful, runs)`` of LSODA runs, bisected to ``st.rtol``."""
    oracle = ScipyFullOrderOracle(spec.primary, nes, red, st, **LSODA)
    lo, hi = guess * 0.97, guess * 1.03
    while oracle([lo])[0]:
        lo *= 0.9
    while not oracle([hi])[0]:
        hi *= 1.1
    while hi - lo > st.rtol * lo:
        mid = 0.5 * (lo + hi)
        if oracle([mid])[0]:
            hi = mid
        else:
            lo = mid
    return lo, hi, oracle.n_simulations


def _row(case: Case, eps: float) -> str:
    spec = case.spec()
    t0 = time.perf_counter()
    r = design_structure(spec, eps, validate=True, validate_mu=(), options=DesignOptions(progress=False))
    mu, rho = r.mu_design, r.rho_limit_sim
    conv = r.convergence or {}
    nes = spec.nes(eps, mu * r.omega)
    red = reduce_system(spec.primary, nes, r.sigma_hopf)
    st = _answer_settings(r)
    head = f"{case.label:14s} {r.omega:8.4g} {eps:6.3g} {mu:7.4f}"
    if rho is None:
        return f"{head}  no converged simulated limit: {conv.get('reason')}"
    fixed = mitigation_limit("full", spec.primary, nes, replace(st, dt=0.05), red, progress=False)
    lo, hi, n = lsoda_bracket(spec, red, nes, st, rho)
    unc = _uncertainty(r)
    tol = st.rtol * rho + unc
    ok = lo - tol <= rho <= hi + tol
    # the former fixed step may be unstable on a fast structure: no limit, no sigma
    sig = [
        red.sigma(x) if x is not None and math.isfinite(x) else math.nan
        for x in (rho, fixed.rho_limit, lo, hi)
    ]
    return (
        f"{head} {st.dt:9.4g} {sig[0]:9.5g} {rho:7.4f} {unc:7.1e} {str(conv.get('converged')):5s} "
        f"{sig[1]:9.5g} {fixed.rho_limit:7.4f}  [{sig[2]:.5g}, {sig[3]:.5g}] [{lo:.4f}, {hi:.4f}] "
        f"{'yes' if ok else 'NO':3s} {n:3d} {time.perf_counter() - t0:6.0f}"
    )


def _finite(x: float) -> float | None:
    return x if math.isfinite(x) else None


def _premise_row(case: Case, eps: float) -> str:
    from nes_repro.theory.coefficient_drift import drifted_limit
    from nes_repro.theory.mechanism import check_reduction

    spec = case.spec()
    r = design_structure(
        spec, eps, validate=True, validate_mu=(), optimise="theory", options=DesignOptions(progress=False)
    )
    nes = spec.nes(eps, r.mu_theory * r.omega)
    red = reduce_system(spec.primary, nes, r.sigma_hopf)
    pred = r.rho_eps_U_max if r.rho_eps_U_max is not None else r.rho0_U_max
    chk = check_reduction(red, pred)
    drifted = drifted_limit(red, r.rho_eps_U_max)
    val = r.validation
    sim, dev = val["rho_simulated"], val["relative_deviation"]
    flags = [k for k, ok in chk.conditions.items() if not ok]

    def g(x: float | None, f: str) -> str:
        return "--" if x is None else format(x, f)

    dev_dr = None if sim is None or drifted is None else sim / drifted - 1.0
    return (
        f"{case.label:14s} {eps:6.3g} {chk.extra['mode_decay_ratio']:6.3g} "
        f"{chk.extra['mode_separation_ratio']:6.3g} {g(_finite(chk.extra['coefficient_drift']), '+7.1%'):>7} "
        f"{r.mu_theory:7.4f} {pred:8.4f} {g(drifted, '8.4f'):>8} {g(sim, '8.4f'):>8} "
        f"{g(dev, '+7.1%'):>7} {g(dev_dr, '+7.1%'):>7} "
        f"{str((r.convergence or {}).get('converged')):5s} {','.join(flags) or '-'}"
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", default=None, help="one case label")
    ap.add_argument("--eps", type=float, default=None, help="one mass ratio for every case")
    ap.add_argument("--premise", action="store_true", help="the premise's decay ratio vs the theory's error")
    args = ap.parse_args()
    if args.premise:
        cols = f"{'decay':>6s} {'sep':>6s} {'drift':>7s} {'mu_th':>7s} {'theory':>8s} {'drifted':>8s}"
        cols += f" {'sim':>8s} {'dev':>7s} {'dev_dr':>7s}"
        print(f"{'case':14s} {'eps':>6s} {cols} conv  failed")
        for case in CASES:
            if args.only is None or case.label == args.only:
                for eps in (args.eps,) if args.eps is not None else case.eps:
                    print(_premise_row(case, eps), flush=True)
        return
    print(
        f"{'case':14s} {'omega':>8s} {'eps':>6s} {'mu':>7s} {'dt':>9s} {'sigma':>9s} {'rho':>7s} "
        f"{'+-':>7s} {'conv':5s} {'fixed':>9s} {'rho':>7s}  LSODA bracket (sigma, rho) ok runs time_s"
    )
    for case in CASES:
        if args.only is not None and case.label != args.only:
            continue
        for eps in (args.eps,) if args.eps is not None else case.eps:
            print(_row(case, eps), flush=True)
    print("sigma: the limit in the file's parameter (U [m/s] or Theta); fixed: dt = 0.05 in the file's unit")


if __name__ == "__main__":
    main()

"""``design --validate`` on textbook follower-force structures, NES at each joint.

Structures (config/systems/): Ziegler's double pendulum (``ziegler.yaml``), the 3- and
4-link follower columns (``chain3.yaml``, ``chain4.yaml``), each with the NES at every
joint (the files' ``joint`` placement parameter), and the paper's wing for reference.  For
each case: the mechanism flag (:func:`nes_repro.theory.mechanism.check_reduction`), the
decay ratio of the other modes (``min -Re lambda_k / (eps omega)``), the theory's limit at
its optimum, the simulated full-order limit there, their deviation, and the design's answer
with its source.  Where the flag is True the deviation must stay within 5 %.

Run::

    NUMBA_NUM_THREADS=1 python benchmarks/design_textbook.py [--eps 0.005] [--only ziegler]
"""

from __future__ import annotations

import argparse
import time

from nes_repro.design.optimise import DesignError, design_structure
from nes_repro.model.structure_file import load_structure, with_constants
from nes_repro.theory.mechanism import check_reduction
from nes_repro.theory.reduction import reduce_system

CASES = [("wing", None), ("ziegler", 1), ("ziegler", 2)]
CASES += [("chain3", j) for j in (1, 2, 3)] + [("chain4", j) for j in (1, 2, 3, 4)]


def _row(name: str, joint: int | None, eps: float) -> str:
    spec = load_structure(f"config/systems/{name}.yaml")
    if joint is not None:
        spec = with_constants(spec, {"joint": joint})
    label = f"{name:8s} {'-' if joint is None else joint:>5}"
    try:
        r = design_structure(spec, eps, validate=True, validate_mu=(), validation_options={"progress": False})
    except DesignError as err:
        return f"{label}  refused: {str(err).split(': ', 1)[1][:90]}"
    red = reduce_system(spec.primary, spec.nes(eps, r["mu_theory"] * r["omega"]))
    ratio = check_reduction(red, r["rho_eps_U_max"]).extra["mode_decay_ratio"]
    v = r.get("validation") or {}
    pts = {round(p["mu"], 12): p for p in v.get("points", [])}
    at_theory = pts.get(round(r["mu_theory"], 12), {}).get("rho")
    pred = r["rho_eps_U_max"] if r["rho_eps_U_max"] is not None else r["rho0_U_max"]
    dev = "--" if at_theory is None or not pred else f"{(at_theory - pred) / pred:+.1%}"

    def g(x: float | None, f: str = ".4f") -> str:
        return "--" if x is None else format(x, f)

    return (
        f"{label} {r['sigma_hopf']:8.4f} {str(r['paper_mechanism']):>6} {ratio:7.1f} {r['mu_theory']:7.4f} "
        f"{g(pred):>8} {g(at_theory):>8} {dev:>7} {r['mu_design']:7.4f} {g(r['rho_limit_answer']):>8}  "
        f"{r['limit_source']}"
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--eps", type=float, default=0.005)
    ap.add_argument("--only", default=None, help="one structure of the list (e.g. ziegler)")
    args = ap.parse_args()
    t0 = time.perf_counter()
    print(f"eps = {args.eps}")
    print("structure joint    sig_H   flag   decay mu_theo  rho_th  sim@th     dev  mu_des  answer  source")
    for name, joint in CASES:
        if args.only not in (None, name):
            continue
        print(_row(name, joint, args.eps), flush=True)
    print(f"{time.perf_counter() - t0:.0f} s")


if __name__ == "__main__":
    main()

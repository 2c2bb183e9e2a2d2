"""``design --validate`` on textbook follower-force structures, NES at each joint.

Structures (config/systems/): Ziegler's double pendulum (``ziegler.yaml``), the 3- and
4-link follower columns (``chain3.yaml``, ``chain4.yaml``), each with the NES at every
joint (the files' ``joint`` placement parameter), and the paper's wing for reference.  For
each case: the mechanism flag (:func:`nes_repro.theory.mechanism.check_reduction`), the
decay ratio of the other modes (``min -Re lambda_k / (eps omega)``), the theory's limit at
its optimum, the simulated full-order limit there, their deviation, and the design's answer
with its source.  ``flag`` is the a priori mechanism check (``paper_mechanism``), ``holds``
the design's ``theory_holds`` (the flag, unless the simulation at the theory's optimum
refutes it): where ``holds`` is True the deviation must stay within 5 %.

``--gap`` instead measures, on ``chain4`` with the NES at joints 2 and 3 and on the 1-DOF
``van_der_pol`` (no other mode at all; mu = 0.3), the theory, the slow flow's and the full
order's limits against eps, and fits the full order's relative gap to the slow flow as
``g0 + g1 eps``: ``g0 != 0`` is a departure of the first-order averaged slow flow that
does not vanish with eps.  ``slow@th`` in the main table is the slow flow's limit at the
theory's optimum (the scaling law's own error, without the reduction's); ``drifted`` is
eq:defNewrhoml with the coefficients taken at the limit's own sigma
(:func:`nes_repro.theory.coefficient_drift.drifted_limit`) and ``dev_dr`` the simulation's
deviation from it.

Run::

    NUMBA_NUM_THREADS=1 python benchmarks/design_textbook.py [--eps 0.005] [--only ziegler]
    NUMBA_NUM_THREADS=1 python benchmarks/design_textbook.py --gap
"""

from __future__ import annotations

import argparse
import time

from nes_repro.design.optimise import DesignError, design_structure
from nes_repro.design.options import DesignOptions
from nes_repro.model.structure_file import load_structure, with_constants
from nes_repro.simulate.limit_search import LimitSettings
from nes_repro.simulate.limits import mitigation_limit
from nes_repro.theory.coefficient_drift import drifted_limit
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
        r = design_structure(spec, eps, validate=True, validate_mu=(), options=DesignOptions(progress=False))
    except DesignError as err:
        return f"{label}  refused: {str(err).split(': ', 1)[1][:90]}"
    nes = spec.nes(eps, r.mu_theory * r.omega)
    red = reduce_system(spec.primary, nes)
    ratio = check_reduction(red, r.rho_eps_U_max).extra["mode_decay_ratio"]
    slow = mitigation_limit("slow", spec.primary, nes, LimitSettings.for_system("slow"), red, progress=False)
    v = r.theory_validation or r.validation or {}
    pts = {round(p["mu"], 12): p for p in v.get("points", [])}
    at_theory = pts.get(round(r.mu_theory, 12), {}).get("rho")
    pred = r.rho_eps_U_max if r.rho_eps_U_max is not None else r.rho0_U_max
    drifted = drifted_limit(red, r.rho_eps_U_max)

    def dev(ref: float | None) -> str:
        return "--" if at_theory is None or not ref else f"{(at_theory - ref) / ref:+.1%}"

    def g(x: float | None, f: str = ".4f") -> str:
        return "--" if x is None else format(x, f)

    return (
        f"{label} {r.sigma_hopf:8.4f} {str(r.paper_mechanism):>6} {str(r.theory_holds):>6} "
        f"{ratio:7.1f} {r.mu_theory:7.4f} {g(pred):>8} {g(slow.rho_limit):>8} {g(drifted):>8} "
        f"{g(at_theory):>8} {dev(pred):>7} {dev(drifted):>7} {r.mu_design:7.4f} "
        f"{g(r.rho_limit_answer):>8}  {r.limit_source}"
    )


GAP_EPS = (0.0005, 0.001, 0.002, 0.005, 0.01)


GAP_CASES = (("chain4", 2), ("chain4", 3), ("van_der_pol", None))


def _gap(name: str, joint: int | None, mu: float = 0.3) -> None:
    """Theory, slow flow and full order against eps (the ``--gap`` table)."""
    import numpy as np

    from nes_repro.theory.scaling_law import rho_eps_U

    spec = load_structure(f"config/systems/{name}.yaml")
    if joint is not None:
        spec = with_constants(spec, {"joint": joint})
    label = name if joint is None else f"{name} joint {joint}"
    omega = reduce_system(spec.primary, spec.nes(GAP_EPS[0], 0.1)).omega
    gaps = []
    for eps in GAP_EPS:
        nes = spec.nes(eps, mu * omega)
        red = reduce_system(spec.primary, nes)
        pred = rho_eps_U(red.a, red.b, mu, red.alpha, eps)
        lim = {
            s: mitigation_limit(
                s, spec.primary, nes, LimitSettings.for_system(s), red, progress=False
            ).rho_limit
            for s in ("slow", "full")
        }
        gaps.append((lim["full"] - lim["slow"]) / lim["slow"])
        dev = {s: f"{v:.4f} ({(v - pred) / pred:+.2%})" for s, v in lim.items()}
        print(
            f"{label} mu={mu} eps={eps:<7g} theory {pred:.4f}  slow {dev['slow']}  "
            f"full {dev['full']}  full/slow {gaps[-1]:+.2%}",
            flush=True,
        )
    g1, g0 = np.polyfit(GAP_EPS, gaps, 1)
    print(f"{label}: full/slow gap = {g0:+.2%} {g1:+.2f} eps (least squares over eps)")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--eps", type=float, default=0.005)
    ap.add_argument("--only", default=None, help="one structure of the list (e.g. ziegler)")
    ap.add_argument("--gap", action="store_true", help="the full-order gap to the slow flow against eps")
    args = ap.parse_args()
    t0 = time.perf_counter()
    if args.gap:
        for name, joint in GAP_CASES:
            _gap(name, joint)
        print(f"{time.perf_counter() - t0:.0f} s")
        return
    print(f"eps = {args.eps}")
    head = "structure joint    sig_H   flag  holds   decay mu_theo  rho_th slow@th  drifted  sim@th"
    print(head + "     dev  dev_dr  mu_des  answer  source")
    for name, joint in CASES:
        if args.only not in (None, name):
            continue
        print(_row(name, joint, args.eps), flush=True)
    print(f"{time.perf_counter() - t0:.0f} s")


if __name__ == "__main__":
    main()

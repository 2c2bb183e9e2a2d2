"""The Fig. 4 table of docs/regimes.md: the four regimes of the full-order wing and their statistics.

    NUMBA_NUM_THREADS=1 python benchmarks/regimes_fig04.py [--t-end 400] [--r0 1e-2]

The setting of ``tests/test_regimes.py::fig4_regimes``: eps = 0.01, zeta_h = 0.3, xi_h = 4,
xi_x = 4, xi_phi = 8, m_h = 1, delta = -0.8; initial condition on the critical mode with
``|phi1| = r0``; every Theta with the NES and its no-NES reference in one batch (RK4,
dt = 0.05), classified by :func:`nes_repro.simulate.regimes.classify_run`.  About a minute.
"""

from __future__ import annotations

import argparse
import math
import sys

import numpy as np

from nes_repro.model.wing import WingParameters, wing_nes, wing_primary
from nes_repro.simulate.full_order import full_order_system
from nes_repro.simulate.integrate import simulate
from nes_repro.simulate.regimes import classify_run
from nes_repro.theory.reduction import reduce_system

THETAS = (0.94, 0.945, 0.97, 0.98)


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--t-end", type=float, default=400.0, help="horizon in slow time tau")
    ap.add_argument("--r0", type=float, default=1e-2, help="initial |phi1|")
    args = ap.parse_args(argv)
    eps = 0.01
    primary = wing_primary(WingParameters(xi_x=4, xi_phi=8))
    nes = wing_nes(eps, 0.3, xi_h=4, m_h=1, delta=-0.8)
    red = reduce_system(primary, nes)
    systems = [full_order_system(primary, nes, th, red, with_nes=w) for th in THETAS for w in (True, False)]
    y0 = np.array([s.initial_state(args.r0) for s in systems])
    res = simulate(systems, y0, t_end=args.t_end, dt=0.05, sample_dt=2 * 2 * math.pi * eps, bound=1e4)
    print(f"horizon {args.t_end:g}, r0 = {args.r0:g}\n")
    print("| Theta | rho (eps = 0.01) | regime | mean r (NES) | mean r (no NES) ", end="")
    print("| m_r | m_s | cycles | jump_fraction |")
    print("|---|---|---|---|---|---|---|---|---|")
    for k, th in enumerate(THETAS):
        ref = classify_run(res, 2 * k + 1)
        c = classify_run(res, 2 * k, reference_amplitude=ref.r_mean)
        jf = f"{c.jump_fraction:.2f}" if math.isfinite(c.jump_fraction) else "-"
        print(
            f"| {th:g} | {red.rho(th):.3f} | {c.regime} | {c.r_mean:.3g} | {ref.r_mean:.3g} | "
            f"{c.modulation_r:.3f} | {c.modulation_s:.3f} | {c.n_cycles} | {jf} |"
        )
    # the trivial solution of the averaged slow flow (eq:slowcomplex2) at the first Theta
    rho = red.rho(THETAS[0])
    J = np.array([[-eps * (red.a - rho), -eps * red.b], [-0.5, -0.5 * (red.mu + 1j)]])
    growth = float(np.max(np.linalg.eigvals(J).real)) / eps
    print(f"\ntrivial solution at rho = {rho:.3f}: largest Re of the eigenvalues {growth:.3f} (slow time)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

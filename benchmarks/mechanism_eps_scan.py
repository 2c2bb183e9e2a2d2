"""The eps scans of docs/mechanism.md: Hopf point of s^e_1, limits, fold exit, kappa.

Each section prints one Markdown table of docs/mechanism.md::

    NUMBA_NUM_THREADS=1 python benchmarks/mechanism_eps_scan.py            # every section
    NUMBA_NUM_THREADS=1 python benchmarks/mechanism_eps_scan.py hopf exit  # some of them

Sections: ``hopf`` (``rho_H(eps)``, section 2), ``limits`` (slow-flow limits of fold_A and
fold_B, section 2), ``exit`` (measured fold exit, section 3), ``offset`` (limits and kappa
of the offset placement, section 3), ``cusp`` (``|a2|^(1/3)/|a1|^(2/3)`` over mu, section 3),
``full005`` (full-order limits of fold_A and fold_B at eps = 0.005, section 2),
``offset_full`` (full-order limits of the offset placement, section 3), ``cycle`` (the
small cycles past ``rho_H``, section 2).  Every
number is computed here; only the placements and the rho of the fold-exit runs (near the
simulated limits) are inputs.  The slow-flow limits take 0.2-20 s each, ``full005`` about a
minute.
"""

from __future__ import annotations

import math
import sys
import time

import numpy as np
from scipy.optimize import brentq

from nes_repro.model.wing import wing_nes, wing_primary
from nes_repro.simulate.fold_passage import fold_exit
from nes_repro.simulate.limit_search import LimitSettings
from nes_repro.simulate.limits import mitigation_limit
from nes_repro.simulate.slow_flow import SlowFlowSystem
from nes_repro.theory.centre_manifold import centre_manifold_coefficients
from nes_repro.theory.mechanism import fold_passage_kappa, rho_fold_singular
from nes_repro.theory.reduction import reduce_system
from nes_repro.theory.zeroth_order import critical_manifold, critical_manifold_phase, fixed_points, rho0_U

#: (delta, m_h, xi_h, mu) of the placements of docs/mechanism.md (as in tests/test_mechanism.py)
PLACEMENTS = {
    "paper": (-0.8, 1.0, 5.0, None),  # the NES of Fig. 5: zeta_h = 0.25
    "offset": (0.5, 2.0, 3.0, None),  # zeta_h = 0.3
    "fold_A": (-1.381, 1.821, 5.134, 0.081),
    "fold_B": (1.066, 2.653, 8.889, 0.286),
}
ZETA_H = {"paper": 0.25, "offset": 0.3}

#: Settings of the slow-flow limits of section 2: 13-point scan on [0.3, 2] x max(rho^U_0, rho^F)
SLOW = dict(t_end=30.0, dt=0.05, rtol=2e-3, n_scan=13, seeded=False)


def nes_and_reduction(name: str, eps: float):
    d, mh, xi, mu = PLACEMENTS[name]
    primary = wing_primary()
    if mu is None:
        nes = wing_nes(eps, ZETA_H[name], xi_h=xi, m_h=mh, delta=d)
    else:
        nes = wing_nes(eps, mu=mu, xi_h=xi, m_h=mh, delta=d)
    return primary, nes, reduce_system(primary, nes)


def _row(cells) -> str:
    return "| " + " | ".join(str(c) for c in cells) + " |"


def _max_oscillatory_real(red, rho: float, h: float = 1e-7) -> float:
    """Largest real part of a complex eigenvalue of the slow flow's Jacobian at s^e_1."""
    a, b, mu, alpha = red.a, red.b, red.mu, red.alpha
    s1 = fixed_points(rho, a, b, mu, alpha)[0]
    r1, d1 = float(critical_manifold(s1, mu, alpha)), float(critical_manifold_phase(s1, mu, alpha))
    sys_ = SlowFlowSystem.from_reduction(red, rho, "radial")
    y0 = sys_.initial_state(r1, s1, d1)
    f0 = sys_.rhs(0.0, y0)
    if np.max(np.abs(f0)) > 1e-10:
        raise RuntimeError(f"not an equilibrium: |f| = {np.max(np.abs(f0)):.3g}")
    J = np.empty((4, 4))
    for k in range(4):
        e = np.zeros(4)
        e[k] = h
        J[:, k] = (sys_.rhs(0.0, y0 + e) - sys_.rhs(0.0, y0 - e)) / (2 * h)
    lam = np.linalg.eigvals(J)
    osc = lam[np.abs(lam.imag) > 1e-9]
    return float(np.max(osc.real)) if osc.size else -math.inf


def hopf_of_s_e1(red) -> float:
    """``rho_H``: the complex pair of the equilibrium s^e_1 crosses the imaginary axis."""
    rF = rho_fold_singular(red.a, red.b, red.mu, red.alpha)
    grid = np.linspace(0.5 * rF, rF * (1 - 1e-6), 200)
    vals = np.array([_max_oscillatory_real(red, x) for x in grid])
    k = int(np.flatnonzero(vals > 0)[0])
    return float(brentq(lambda x: _max_oscillatory_real(red, x), grid[k - 1], grid[k], xtol=1e-10))


def section_hopf() -> None:
    eps_list = (1e-2, 3e-3, 1e-3, 3e-4, 1e-4)
    print("rho_H(eps), Jacobian of eq:slowRealSlow2 at s^e_1 (central differences, h = 1e-7)\n")
    print(_row(["eps", *(f"{e:g}" for e in eps_list)]))
    print(_row(["---"] * (len(eps_list) + 1)))
    for name in ("offset", "fold_B"):
        red0 = nes_and_reduction(name, eps_list[0])[2]
        rF = rho_fold_singular(red0.a, red0.b, red0.mu, red0.alpha)
        cells = [f"{hopf_of_s_e1(nes_and_reduction(name, e)[2]):.4f}" for e in eps_list]
        print(_row([f"`rho_H`, {name} (`rho^F` = {rF:.4f})", *cells]))


def _slow_limit(name: str, eps: float) -> tuple[float, float]:
    primary, nes, red = nes_and_reduction(name, eps)
    top = max(rho0_U(red.a, red.b, red.mu), rho_fold_singular(red.a, red.b, red.mu, red.alpha))
    st = LimitSettings(**SLOW, rho_min=0.3 * top, rho_max=2.0 * top)
    t0 = time.perf_counter()
    res = mitigation_limit("slow", primary, nes, st, red, progress=False)
    return res.rho_limit, time.perf_counter() - t0


def section_limits() -> None:
    eps_list = (1e-2, 3e-3, 1e-3, 3e-4, 1e-4)
    print(f"slow-flow limits, mitigation_limit('slow', LimitSettings({SLOW}))\n")
    print(
        _row(
            ["placement (delta, m_h, xi_h, mu)", "`rho^U_0`", "`rho^F`", *(f"eps = {e:g}" for e in eps_list)]
        )
    )
    print(_row(["---"] * (len(eps_list) + 3)))
    kappas = {}
    for name in ("fold_A", "fold_B"):
        red = nes_and_reduction(name, eps_list[0])[2]
        cells, kappas[name] = [], []
        for e in eps_list:
            lim, wall = _slow_limit(name, e)
            cells.append(f"{lim:.3f}")
            red_e = nes_and_reduction(name, e)[2]
            kappas[name].append(f"{fold_passage_kappa(lim, red_e.a, red_e.b, red_e.mu, red_e.alpha, e):.2f}")
            print(f"  [{name} eps={e:g}: {wall:.1f} s]", file=sys.stderr)
        rF = rho_fold_singular(red.a, red.b, red.mu, red.alpha)
        print(
            _row([f"{name} {PLACEMENTS[name]}", f"{rho0_U(red.a, red.b, red.mu):.3f}", f"{rF:.3f}", *cells])
        )
    for name, ks in kappas.items():
        print(f"\nkappa at the slow-flow limit, {name}: " + ", ".join(ks))


def section_full005() -> None:
    print("full-order limits at eps = 0.005, mitigation_limit('full', LimitSettings(dt=0.05))\n")
    for name in ("fold_A", "fold_B"):
        primary, nes, red = nes_and_reduction(name, 0.005)
        # the step of the section's measurement (docs/mechanism.md), half the default step
        res = mitigation_limit("full", primary, nes, LimitSettings(dt=0.05), red, progress=False)
        rF = rho_fold_singular(red.a, red.b, red.mu, red.alpha)
        print(
            f"{name}: full-order limit {res.rho_limit:.3f}, rho^F / limit - 1 = {rF / res.rho_limit - 1:+.1%}"
        )


#: (placement, eps, rho) of the fold-exit runs: rho near the simulated limit at that eps
EXIT_RUNS = (
    ("paper", 1e-2, 2.03),
    ("paper", 5e-3, 2.19),
    ("paper", 2e-3, 2.40),
    ("paper", 1e-3, 2.50),
    ("offset", 1e-2, 1.40),
    ("offset", 5e-3, 1.44),
    ("offset", 2e-3, 1.38),
    ("offset", 1e-3, 1.28),
)


def section_exit() -> None:
    print("fold exit, simulate.fold_passage.fold_exit (r0 = 1e-3, dt = 0.02)\n")
    print(_row(["", "eps", "rho", "kappa", "`r^LF`", "`r^inf`", "`r_max`", "`r_exit`", "ratio"]))
    print(_row(["---"] * 9))
    for name, eps, rho in EXIT_RUNS:
        red = nes_and_reduction(name, eps)[2]
        k = fold_passage_kappa(rho, red.a, red.b, red.mu, red.alpha, eps)
        out = fold_exit(red, rho)
        cells = [f"{out[x]:.5f}" for x in ("r_LF", "r_inf", "r_max", "r_exit")]
        print(_row([name, f"{eps:g}", f"{rho:.2f}", f"{k:.3g}", *cells, f"{out['ratio']:.3f}"]))


def section_offset() -> None:
    eps_list = (1e-2, 3e-3, 1e-3, 3e-4, 1e-4)
    print("offset placement: slow-flow limits (settings of `limits`) and kappa\n")
    print(_row(["eps", *(f"{e:g}" for e in eps_list)]))
    print(_row(["---"] * (len(eps_list) + 1)))
    lims, k_lim, k_0 = [], [], []
    for e in eps_list:
        red = nes_and_reduction("offset", e)[2]
        lim, wall = _slow_limit("offset", e)
        print(f"  [offset eps={e:g}: {wall:.1f} s]", file=sys.stderr)
        r0 = rho0_U(red.a, red.b, red.mu)
        lims.append(f"{lim:.3f}")
        k_lim.append(f"{fold_passage_kappa(lim, red.a, red.b, red.mu, red.alpha, e):.2f}")
        k_0.append(f"{fold_passage_kappa(r0, red.a, red.b, red.mu, red.alpha, e):.2f}")
    print(_row(["slow-flow limit", *lims]))
    print(_row(["kappa at the slow-flow limit", *k_lim]))
    print(_row(["kappa at `rho^U_0`", *k_0]))
    red = nes_and_reduction("offset", 1e-2)[2]
    rF = rho_fold_singular(red.a, red.b, red.mu, red.alpha)
    print(f"\nrho^U_0 = {rho0_U(red.a, red.b, red.mu):.4f}, rho^F = {rF:.4f}")


def section_cusp() -> None:
    mus = (0.3, 0.45, 0.5, 0.542, 0.57)
    vals = []
    for m in mus:
        a1, a2, _ = centre_manifold_coefficients(m, 1.0)
        vals.append(f"{abs(a2) ** (1 / 3) / abs(a1) ** (2 / 3):.2f}")
    print(
        "|a2|^(1/3) / |a1|^(2/3) (alpha = 1) at mu =", ", ".join(f"{m:g}" for m in mus), ":", ", ".join(vals)
    )


def section_offset_full() -> None:
    print(
        "offset placement: full-order limits, mitigation_limit('full', LimitSettings(dt=0.05))"
        " (t_end = 100)\n"
    )
    for e in (1e-2, 5e-3, 2e-3):
        primary, nes, red = nes_and_reduction("offset", e)
        t0 = time.perf_counter()
        # the step of the section's measurement (docs/mechanism.md), half the default step
        res = mitigation_limit("full", primary, nes, LimitSettings(dt=0.05), red, progress=False)
        print(f"eps = {e:g}: full-order limit {res.rho_limit:.3f} ({time.perf_counter() - t0:.1f} s)")


def section_cycle() -> None:
    from nes_repro.simulate.integrate import simulate

    print("offset placement, eps = 0.01: the slow flow past rho_H (last half of tau in [0, 60])\n")
    red = nes_and_reduction("offset", 1e-2)[2]
    for rho in (1.2, 1.4):
        sys_ = SlowFlowSystem.from_reduction(red, rho, "radial")
        res = simulate(sys_, sys_.initial_state(1e-3), t_end=60.0, dt=0.02, sample_dt=0.002, time="slow")
        run = res.run(0)
        half = run["tau"] > 30.0
        s, r = np.abs(run["s"][half]), np.abs(run["r"][half])
        print(f"rho = {rho}: {s.min():.2f} < s < {s.max():.2f}, r <= {r.max():.3f}")


SECTIONS = {
    "hopf": section_hopf,
    "limits": section_limits,
    "exit": section_exit,
    "offset": section_offset,
    "cusp": section_cusp,
    "full005": section_full005,
    "offset_full": section_offset_full,
    "cycle": section_cycle,
}


if __name__ == "__main__":
    from _sections import run_sections

    sys.exit(run_sections(SECTIONS, sys.argv[1:]))

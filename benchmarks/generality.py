"""Generality benchmark: predicted against simulated full-order mitigation limits.

The paper's NES, a moved NES (delta = 0.5, m_h = 2, xi_h = 3, zeta_h = 0.3), random NES
placements on the paper's wing and random primary structures (N = 1..4 DOF,
polynomial damping/stiffness in the parameter, a Hopf point in range), all at
``eps = 0.005``, from a deterministic generator (:func:`wing_case`, :func:`random_case`;
seeds ``0..n-1``).  For each case:

* the predictions: ``rho^U_eps`` (eq:defNewrhoml, :func:`nes_repro.theory.scaling_law.rho_eps_U`),
  ``rho^*_0`` (eq:laidNES) and the generalised zeroth-order limit ``max(rho^*_0, rho^F)``
  (:func:`nes_repro.theory.mechanism.zeroth_order_limit`);
* the family: the paper's mechanism holds or not
  (:func:`nes_repro.theory.mechanism.check_mechanism`, judged at ``rho^U_eps``), with the
  failed conditions, the fold-passage parameter kappa at the prediction and at the
  simulated limit, the time-scale ratio ``eps |rho - a_R| / mu``, and the measured fold exit
  of the slow flow at the simulated limit, ``(r_exit - r^LF) / (K^inf eps^(2/3))``
  (:func:`nes_repro.simulate.fold_passage.fold_exit`; 1 where the Airy law holds);
* the single-mode checks: close modes, a second weakly damped mode, ``b_I <= 0``, a weakly
  coupled NES (``|b|`` small), a limit beyond the reachable rho;
* the simulated full-order limit (the search of
  :func:`nes_repro.simulate.limits.mitigation_limit`: :class:`FullOrderOracle` +
  :func:`search_limit`, linear primary, ``t_end = 100``, ``dt = 0.05``, ``rtol = 2e-3``,
  13-point scan on ``[0.2, 2.5] x`` the largest prediction, capped at 0.98 x the largest
  reachable rho (:func:`reachable_rho`), 4-point verification, no range extension).

It prints one row per case and, per family, the median, 90th percentile and maximum of
``|prediction / simulated - 1|``.  Runs in about 5 minutes on one thread
(``NUMBA_NUM_THREADS=1``).

Usage::

    NUMBA_NUM_THREADS=1 python benchmarks/generality.py [--n-wing 12] [--n-random 12] [--json out.json]
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time

import numpy as np

from nes_repro.model.errors import ParameterError
from nes_repro.model.structure import NES, PrimaryStructure, state_matrix
from nes_repro.model.wing import wing_nes, wing_primary
from nes_repro.simulate.fold_passage import fold_exit
from nes_repro.simulate.limit_search import FullOrderOracle, LimitSettings, search_limit
from nes_repro.theory.mechanism import check_mechanism, fold_passage_kappa, zeroth_order_limit
from nes_repro.theory.reduction import ModalReduction, growth_rate, reduce_system
from nes_repro.theory.scaling_law import rho_eps_U
from nes_repro.theory.zeroth_order import MU_MAX, mitigation_limit_zeroth_order

EPS = 0.005
#: Single-mode checks: another pair within this relative frequency distance is "close".
CLOSE_MODES = 0.25
#: Another pair whose decay rate is below this multiple of eps omega is "weakly damped".
WEAK_DAMPING = 5.0
#: |b| below this is a weakly coupled NES.
WEAK_COUPLING = 0.05


def named_cases() -> list[tuple[str, PrimaryStructure, NES]]:
    """The paper's NES (Fig. 5, zeta_h = 0.25) and a moved NES (delta = 0.5, m_h = 2, xi_h = 3)."""
    primary = wing_primary()
    return [
        ("wing paper NES zeta_h=0.25", primary, wing_nes(EPS, 0.25)),
        ("wing moved d=+0.5 mh=2 xi=3 zh=0.3 ", primary, wing_nes(EPS, 0.3, xi_h=3.0, m_h=2.0, delta=0.5)),
    ]


def wing_case(seed: int) -> tuple[str, PrimaryStructure, NES]:
    """NES placement ``seed`` on the paper's wing: delta, m_h, xi_h, mu uniform."""
    rng = np.random.default_rng(1000 + seed)
    primary = wing_primary()
    d = rng.uniform(-1.5, 1.5)
    mh = rng.uniform(0.5, 3.0)
    xi = rng.uniform(1.0, 10.0)
    mu = rng.uniform(0.05, 0.55)
    omega = 0.8293607061639237  # Im lambda_1 at the wing's Hopf point
    nes = wing_nes(EPS, mu * omega, xi_h=xi, m_h=mh, delta=d)
    return f"wing d={d:+.2f} mh={mh:.2f} xi={xi:.1f} mu={mu:.2f}", primary, nes


def _structure(rng: np.random.Generator, n: int) -> PrimaryStructure:
    # M SPD near I; K(sigma) = K0 + sigma K1 with a nonsymmetric (circulatory) K1 and
    # C(sigma) = C0 + sigma C1 with a random C1: flutter-type or negative-damping Hopf points
    q = rng.normal(size=(n, n)) * 0.2
    mass = np.eye(n) + 0.5 * (q + q.T)
    mass = mass @ mass.T / 2 + 0.5 * np.eye(n)
    w = np.sort(rng.uniform(0.5, 2.5, size=n))
    C0 = np.diag(2 * rng.uniform(0.005, 0.03, size=n) * w)
    C1 = rng.normal(size=(n, n)) * 0.15
    K0 = np.diag(w**2)
    K1 = rng.normal(size=(n, n)) * 0.4
    return PrimaryStructure(
        mass=mass,
        damping=(C0, C1),
        stiffness=(K0, K1),
        parameter_name="sigma",
        sigma_range=(0.0, 2.0),
        name=f"random N={n}",
    )


def random_case(seed: int) -> tuple[str, PrimaryStructure, NES]:
    """Random N-DOF structure ``seed`` (N = 1 + seed mod 4) with a Hopf point in (0, 2)."""
    n = 1 + seed % 4
    rng = np.random.default_rng(2000 + seed)
    for _ in range(500):
        primary = _structure(rng, n)
        a_vec = rng.normal(size=n)
        a_vec /= np.linalg.norm(a_vec)
        mh = rng.uniform(0.5, 3.0)
        kh = rng.uniform(1.0, 10.0)
        mu = rng.uniform(0.05, 0.55)
        try:
            red = reduce_system(primary, NES(EPS, mh, 1.0, kh, a_vec, a_vec))
        except ParameterError:
            continue
        if abs(red.b) < 1e-3:  # the NES does not see the mode at all: not a design case
            continue
        nes = NES(EPS, mh, mu * red.omega, kh, a_vec, a_vec)
        return f"N={n} sH={red.sigma_hopf:.2f} w={red.omega:.2f} mu={mu:.2f}", primary, nes
    raise RuntimeError(f"no structure with a Hopf point for seed {seed}")


def reachable_rho(red: ModalReduction, n_grid: int = 161) -> float:
    """Largest rho along the eigenvalue curve before it turns back or the mode is lost.

    Like :func:`nes_repro.simulate.limits.reachable_rho_max`, but a random structure may lose
    its oscillatory mode (divergence) past the Hopf point: the scan stops there.
    """
    lo, hi = red.primary.sigma_range
    grid = red.sigma_hopf + np.linspace(0.0, 4.0 * max(hi - lo, 1.0), n_grid)[1:]
    best = 0.0
    for g in grid:
        try:
            v = growth_rate(red.primary, g) / (red.eps * red.omega)
        except ParameterError:
            break
        if v < best:
            break
        best = v
    return best


def single_mode_flags(red: ModalReduction, rho_pred: float, rho_reach: float) -> tuple[list[str], list[str]]:
    """Reasons why the single-mode reduction should not hold, and notes (``b_I <= 0``).

    Flags: another oscillatory pair within :data:`CLOSE_MODES` in frequency or with a decay
    rate below :data:`WEAK_DAMPING` ``eps omega`` (it is not slaved on the slow scale),
    ``|b| <` :data:`WEAK_COUPLING` (the NES hardly sees the mode), the prediction beyond
    the reachable rho, mu outside (0, 1/sqrt 3).  Notes: ``b_I <= 0`` (eq:muopt0 has no
    real value; the limit at a given mu is not affected).
    """
    flags = []
    notes = []
    lam = np.linalg.eigvals(state_matrix(red.primary, red.sigma_hopf))
    others = [x for x in lam if x.imag > 1e-9 and abs(x - 1j * red.omega) > 1e-6]
    for x in others:
        if abs(x.imag / red.omega - 1) < CLOSE_MODES:
            flags.append(f"close mode w={x.imag:.3g} (w1={red.omega:.3g})")
        if -x.real < WEAK_DAMPING * red.eps * red.omega:
            flags.append(f"weakly damped mode Re={x.real:.2g}")
    if red.b.imag <= 0:  # eq:muopt0 has no real value; the limit itself is unaffected
        notes.append(f"b_I={red.b.imag + 0.0:.3g}<=0")
    if abs(red.b) < WEAK_COUPLING:
        flags.append(f"|b|={abs(red.b):.3g} small")
    if math.isfinite(rho_pred) and rho_pred > rho_reach:
        flags.append(f"prediction beyond reachable rho={rho_reach:.3g}")
    if not 0 < red.mu < MU_MAX:
        flags.append(f"mu={red.mu:.3g} outside (0, 1/sqrt 3)")
    return flags, notes


def run_case(label: str, primary: PrimaryStructure, nes: NES) -> dict:
    """Predictions, mechanism check and simulated limit of one case."""
    red = reduce_system(primary, nes)
    a, b, mu, alpha = red.a, red.b, red.mu, red.alpha
    r_eps = rho_eps_U(a, b, mu, alpha, EPS)
    r_star = mitigation_limit_zeroth_order(a, b, mu)
    g0, branch, _ = zeroth_order_limit(a, b, mu, alpha)
    chk = check_mechanism(a, b, mu, alpha, EPS, rho_pred=r_eps)
    rho_reach = reachable_rho(red)
    preds = [x for x in (r_eps, r_star, g0) if math.isfinite(x) and x > 0]
    ref = max(preds) if preds else 1.0
    st = LimitSettings(t_end=100.0, dt=0.05, rtol=2e-3, n_scan=13, n_verify=4, max_extend=0)
    lo, hi = 0.2 * ref, min(2.5 * ref, 0.98 * rho_reach)
    t0 = time.perf_counter()
    try:
        # the search of nes_repro.simulate.limits.mitigation_limit, on the range above
        for _ in range(30):  # sigma_of_rho must reach the top of the range
            try:
                red.sigma(hi)
                break
            except ParameterError:
                hi *= 0.95
        if not lo < hi:
            raise ParameterError(f"reachable rho={rho_reach:.4g} is below the scan start {lo:.4g}")
        out = search_limit(FullOrderOracle(primary, nes, red, st), lo, hi, st, progress=False)
        sim, msg, nonmono = out.rho_limit, out.message, out.non_monotone
    except ParameterError as err:
        sim, msg, nonmono = math.nan, str(err), False
    wall = time.perf_counter() - t0

    flags, notes = single_mode_flags(red, max(preds) if preds else math.nan, rho_reach)
    exit_ratio = math.nan
    if math.isfinite(sim) and 0 < red.mu < MU_MAX:
        try:  # slow-flow fold exit at the simulated limit, against the Airy excess
            exit_ratio = fold_exit(red, sim)["ratio"]
        except ParameterError:
            pass

    def rel(x):
        return x / sim - 1 if math.isfinite(x) and math.isfinite(sim) and sim > 0 else math.nan

    return {
        "label": label,
        "n_dof": primary.n_dof,
        "mu": mu,
        "b": [b.real, b.imag],
        "rho_eps_U": r_eps,
        "rho0_star": r_star,
        "rho_F": chk.rho_F,
        "rho0_general": g0,
        "rho0_branch": branch,
        "applies": chk.applies,
        "failed": [k for k, v in chk.conditions.items() if not v],
        "kappa": chk.kappa,
        "kappa_at_sim": fold_passage_kappa(sim, a, b, mu, alpha, EPS) if math.isfinite(sim) else math.nan,
        "rho_sim": sim,
        "non_monotone": nonmono,
        "message": msg,
        "err_eps_U": rel(r_eps),
        "err_rho0_star": rel(r_star),
        "err_general0": rel(g0),
        "sep": chk.sep,
        "exit_ratio": exit_ratio,
        "flags": flags,
        "notes": notes,
        "wall_s": wall,
    }


def _stats(xs) -> str:
    v = np.abs(np.array([x for x in xs if math.isfinite(x)]))
    if v.size == 0:
        return "n=0"
    return f"n={v.size:2d}  median {np.median(v):6.1%}  90% {np.percentile(v, 90):6.1%}  max {v.max():6.1%}"


def _f(x, spec="8.4f"):
    return format(x, spec) if isinstance(x, float) and math.isfinite(x) else "    --  "


def report(rows: list[dict]) -> str:
    """The text table and the per-family error distributions."""
    out = []
    hdr = (
        f"{'#':>2} {'case':36} {'fam':4} {'rho_sim':>8} {'rhoU_eps':>8} {'err':>7} {'rho*_0':>8} "
        f"{'err':>7} {'max(*,F)':>8} {'err':>7} {'kappa':>6} {'k@sim':>6} {'exit':>6} {'sep':>5}  "
        "failed; flags; notes"
    )
    out.append(hdr)
    for i, r in enumerate(rows):
        fam = "yes" if r["applies"] else "no"
        notes = ",".join(r["failed"])
        for extra in r["flags"] + r["notes"]:
            notes += ("; " if notes else "") + extra
        if r["non_monotone"]:
            notes += "; non-monotone"
        if not math.isfinite(r["rho_sim"]):
            notes += f"; sim: {r['message']}"
        out.append(
            f"{i:2d} {r['label'][:36]:36} {fam:4} {_f(r['rho_sim'])} {_f(r['rho_eps_U'])} "
            f"{_f(r['err_eps_U'], '+7.1%')} {_f(r['rho0_star'])} {_f(r['err_rho0_star'], '+7.1%')} "
            f"{_f(r['rho0_general'])} {_f(r['err_general0'], '+7.1%')} {_f(r['kappa'], '6.2f')} "
            f"{_f(r['kappa_at_sim'], '6.2f')} {_f(r['exit_ratio'], '6.2f')} {_f(r['sep'], '5.3f')}  {notes}"
        )
    out.append("")
    for fam, name in ((True, "paper mechanism holds"), (False, "paper mechanism does not hold")):
        sel = [r for r in rows if r["applies"] is fam]
        out.append(f"{name} ({len(sel)} cases), |relative error| against the simulated limit:")
        out.append(f"  rho^U_eps (eq:defNewrhoml)     {_stats(r['err_eps_U'] for r in sel)}")
        out.append(f"  rho^*_0   (eq:laidNES)         {_stats(r['err_rho0_star'] for r in sel)}")
        out.append(f"  max(rho^*_0, rho^F) (zeroth)   {_stats(r['err_general0'] for r in sel)}")
    sel = [r for r in rows if not r["applies"] and "fold_reached" in r["failed"]]
    out.append(f"  of which fold not reached (rho^F > rho^*_0): {len(sel)} cases")
    out.append(f"    max(rho^*_0, rho^F)          {_stats(r['err_general0'] for r in sel)}")
    sel = [r for r in rows if r["applies"] and not r["flags"]]
    out.append(f"paper mechanism holds and no single-mode flag ({len(sel)} cases):")
    out.append(f"  rho^U_eps (eq:defNewrhoml)     {_stats(r['err_eps_U'] for r in sel)}")
    flagged = [i for i, r in enumerate(rows) if r["flags"]]
    out.append(f"single-mode reduction flagged (reasons in the table): cases {flagged}")
    return "\n".join(out)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--n-wing", type=int, default=12)
    p.add_argument("--n-random", type=int, default=12)
    p.add_argument("--json", default=None)
    args = p.parse_args(argv)
    t0 = time.perf_counter()
    cases = named_cases() + [wing_case(i) for i in range(args.n_wing)]
    cases += [random_case(i) for i in range(args.n_random)]
    rows = []
    for label, primary, nes in cases:
        rows.append(run_case(label, primary, nes))
        print(f"{label}: sim {rows[-1]['rho_sim']:.4g} ({rows[-1]['wall_s']:.1f} s)", file=sys.stderr)
    print(f"eps = {EPS}, {len(rows)} cases, {time.perf_counter() - t0:.0f} s")
    print(report(rows))
    if args.json:
        from nes_repro._atomic import atomic_write_text

        def clean(x):
            if isinstance(x, float):
                return x if math.isfinite(x) else None
            if isinstance(x, dict):
                return {k: clean(v) for k, v in x.items()}
            if isinstance(x, list):
                return [clean(v) for v in x]
            return x

        atomic_write_text(args.json, json.dumps(clean(rows), indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""``nes-repro simulate {slow,normal-form,full}`` and ``nes-repro limit {slow,full}``.

Registered on the main parser by :func:`add_simulate_parser` and
:func:`add_limit_parser`; each leaf parser sets ``func``.  Bad input raises
:class:`~nes_repro.model.errors.ParameterError` naming the option and its value (the main
entry point prints it on one line and exits with status 2).

Time options (``--t-end``, ``--sample-dt``) are in slow time ``tau = eps omega t`` for
the slow flow and the full-order system, and in the normal form's own slow time.
"""

from __future__ import annotations

import argparse
import math
import os
from typing import Any

import numpy as np

from nes_repro.cli.common import (
    add_simulation_options,
    add_wing_options,
    cubic_wing_from_args,
    emit_summary,
    operating_point_from_args,
    parse_number,
)
from nes_repro.cli.common import require as _require
from nes_repro.cli.simulate_output import run_parameters, run_summary, write_run
from nes_repro.model.errors import ParameterError

__all__ = [
    "DT_MAX",
    "add_simulate_parser",
    "run_simulate",
]

#: Largest RK4 step accepted (native fast time, where the fast period is ~2 pi): beyond
#: it the fixed-step RK4 is no longer a resolved integration of the fast oscillation.
DT_MAX = 1.0

#: Defaults of the options that set the work of ``simulate`` (for naming the driver).
_DEFAULT_T_END = {"slow": 200.0, "normal-form": 1.0, "full": 200.0}


def _guard(args: argparse.Namespace, systems: list, n_dof: int = 2) -> None:
    """Refuse (one line, exit 2) a run estimated above 10 minutes unless ``--force``.

    See :mod:`nes_repro.simulate.cost`; also refuses a ``--sample-dt`` that would store
    more samples than fit in memory.
    """
    from nes_repro.simulate.cost import check_samples, check_work, estimate_runs

    stf = float(systems[0].slow_time_factor)
    defaults = {"--t-end": _DEFAULT_T_END[args.system], "--dt": 0.05}
    values = {"--t-end": args.t_end, "--dt": args.dt}
    if args.system == "normal-form" and getattr(args, "eps_hat", None) is not None:
        defaults["--eps-hat"], values["--eps-hat"] = 0.01, args.eps_hat
    else:
        defaults["--eps"], values["--eps"] = 0.005, args.eps
    est = estimate_runs(
        args.system,
        t_end=args.t_end,
        dt=args.dt,
        slow_time_factor=stf,
        n_runs=len(systems),
        n_dof=n_dof,
        defaults=defaults,
        values=values,
    )
    check_work(est, force=args.force)
    check_samples(est.steps_per_run, args.t_end, args.sample_dt)


def add_simulate_parser(subparsers) -> argparse.ArgumentParser:
    """Register ``simulate {slow,normal-form,full}`` on ``subparsers``.

    Returns
    -------
    argparse.ArgumentParser
        The ``simulate`` parser.
    """
    sim = subparsers.add_parser(
        "simulate",
        help="integrate one run (slow flow, normal form, full-order wing)",
        description="Integrate one run and write it to netCDF (--out) / print a summary.",
    )
    sub = sim.add_subparsers(dest="system", required=True, parser_class=type(sim))
    # slow flow
    p = sub.add_parser("slow", help="complex slow flow eq:slowcomplex2 / eq:slowRealSlow2")
    add_wing_options(p)
    add_simulation_options(p, 200.0)
    p.add_argument(
        "--variant",
        choices=("complex", "radial"),
        default="complex",
        help="complex slow flow or eq:slowRealSlow2 (default complex)",
    )
    p.add_argument("--r0", type=parse_number, default=1e-3, help="initial |phi1| (default 1e-3)")
    p.add_argument("--s0", type=parse_number, default=0.0, help="initial |phi2| (default 0)")
    p.add_argument(
        "--bound-factor", type=parse_number, default=5.0, help="harmful when |r| > factor * r^LF (default 5)"
    )
    p.set_defaults(func=run_simulate)
    # normal form
    p = sub.add_parser("normal-form", help="normal form eq:slowRealSlow3")
    add_wing_options(p)
    add_simulation_options(p, 1.0)
    p.add_argument(
        "--eps-hat",
        type=parse_number,
        default=None,
        help="eps_hat of eq:vepsh (default: from the wing at --theta/--rho)",
    )
    p.add_argument("--q0", type=parse_number, default=-1.0, help="initial q (default -1)")
    p.add_argument("--v0", type=parse_number, default=-0.5, help="initial v (default -0.5)")
    p.add_argument(
        "--q-bound", type=parse_number, default=1e3, help="stop when |q| exceeds this bound (default 1e3)"
    )
    p.set_defaults(func=run_simulate)
    # full order
    p = sub.add_parser("full", help="full-order rescaled wing + NES (eq:airfiolnodim2a)")
    add_wing_options(p)
    add_simulation_options(p, 200.0)
    p.add_argument(
        "--xi-x",
        type=parse_number,
        default=0.0,
        help="rescaled cubic heave stiffness xi_x (default 0: linear primary)",
    )
    p.add_argument(
        "--xi-phi", type=parse_number, default=0.0, help="rescaled cubic pitch stiffness xi_phi (default 0)"
    )
    p.add_argument(
        "--r0", type=parse_number, default=1e-3, help="initial modal amplitude |phi1| (default 1e-3)"
    )
    p.add_argument(
        "--bound-factor",
        type=parse_number,
        default=5.0,
        help="linear primary: harmful when |r| > factor * r^LF (default 5)",
    )
    p.add_argument("--no-nes", action="store_true", help="simulate the primary without NES")
    p.set_defaults(func=run_simulate)
    return sim


def _sim_slow(args, primary, nes, red):
    from nes_repro.simulate.integrate import simulate
    from nes_repro.simulate.regimes import classify_run
    from nes_repro.simulate.slow_flow import SlowFlowSystem
    from nes_repro.theory.zeroth_order import MU_MAX, fold_points

    theta, rho = operating_point_from_args(args, red)
    _require("--r0", args.r0, positive=True, magnitude=True)
    _require("--s0", args.s0, nonnegative=True, magnitude=True)
    _require("--bound-factor", args.bound_factor, positive=True)
    sys_ = SlowFlowSystem.from_reduction(red, rho, args.variant)
    r_scale = fold_points(red.mu, red.alpha)["r_LF"] if 0 < red.mu < MU_MAX else 1.0
    bound = args.bound_factor * max(r_scale, args.r0, args.s0)
    _guard(args, [sys_])
    res = simulate(
        sys_,
        sys_.initial_state(args.r0, args.s0),
        t_end=args.t_end,
        dt=args.dt,
        sample_dt=args.sample_dt or args.t_end / 4000,
        bound=bound,
    )
    run = res.run(0)
    reg = classify_run(res)
    y = run["y"]
    data = {
        "phi1": ("time", y[:, 0] + 1j * y[:, 1]),
        "phi2": ("time", y[:, 2] + 1j * y[:, 3]),
    }
    equation = (
        "eq:slowcomplex2 (sign of eq:slowReal)"
        if args.variant == "complex"
        else "eq:slowRealSlow2 (Cartesian, phase of phi1 frozen)"
    )
    return (
        res,
        run,
        reg,
        data,
        equation,
        dict(theta=theta, rho=rho, bound=bound, variant=args.variant, r0=args.r0, s0=args.s0),
    )


def _sim_normal_form(args, primary, nes, red):
    from nes_repro.simulate.integrate import simulate
    from nes_repro.simulate.rk4 import BLOWUP
    from nes_repro.simulate.slow_flow import NormalFormSystem
    from nes_repro.theory.centre_manifold import airy_zeros
    from nes_repro.theory.scaling_law import fold_scaling

    extra: dict[str, Any] = {}
    if args.eps_hat is not None:
        _require("--eps-hat", args.eps_hat, positive=True, below=1.0)
        eps_hat = float(args.eps_hat)
    else:
        theta, rho = operating_point_from_args(args, red)
        fs = fold_scaling(rho, red.a, red.b, red.mu, red.alpha, red.eps)
        if not (math.isfinite(fs.eps_hat) and fs.eps_hat > 0):
            raise ParameterError(
                f"f^LF = {fs.f_LF:.4g} <= 0 at rho={rho:g}: eps_hat undefined; give --eps-hat"
            )
        eps_hat = fs.eps_hat
        extra.update(theta=theta, rho=rho, f_LF=fs.f_LF, a1=fs.a1, a2=fs.a2)
    _require("--q0", args.q0)
    _require("--v0", args.v0, magnitude=True)
    _require("--q-bound", args.q_bound, positive=True, magnitude=True)
    if abs(args.q0) >= args.q_bound:
        raise ParameterError(f"--q0 {args.q0} is beyond --q-bound {args.q_bound}")
    sys_ = NormalFormSystem(eps_hat)
    _guard(args, [sys_])
    res = simulate(
        sys_,
        sys_.initial_state(args.q0, args.v0),
        t_end=args.t_end,
        dt=args.dt,
        sample_dt=args.sample_dt or args.t_end / 4000,
        bound=args.q_bound,
    )
    run = res.run(0)
    y = run["y"]
    data = {"q": ("time", y[:, 0]), "v": ("time", y[:, 1])}
    z_ai = airy_zeros()[1]
    extra.update(
        eps_hat=eps_hat,
        q0=args.q0,
        v0=args.v0,
        q_bound=args.q_bound,
        v_blowup=float(y[-1, 1]) if res.status[0] == BLOWUP else None,
        v_blowup_airy=z_ai * eps_hat ** (2.0 / 3.0),
    )
    return res, run, None, data, "eq:slowRealSlow3", extra


def _sim_full(args, primary, nes, red):
    from nes_repro.simulate.full_order import FullOrderSystem
    from nes_repro.simulate.integrate import simulate
    from nes_repro.simulate.regimes import classify_run
    from nes_repro.theory.zeroth_order import MU_MAX, fold_points

    theta, rho = operating_point_from_args(args, red)
    _require("--r0", args.r0, positive=True, magnitude=True)
    _require("--bound-factor", args.bound_factor, positive=True)
    nonlinear = primary.cubic is not None
    with_nes = not args.no_nes
    r_scale = fold_points(red.mu, red.alpha)["r_LF"] if 0 < red.mu < MU_MAX else 1.0
    # nonlinear primary: the LCO is bounded, the bound only guards against divergence
    bound = 1e3 / math.sqrt(red.eps) if nonlinear else args.bound_factor * max(r_scale, args.r0)
    systems = [FullOrderSystem.from_model(primary, nes, theta, red, with_nes=with_nes)]
    if nonlinear and with_nes:  # no-NES reference for the LCO criterion (Fig. 4)
        systems.append(FullOrderSystem.from_model(primary, nes, theta, red, with_nes=False))
    _guard(args, systems, primary.n_dof)
    y0 = np.array([s.initial_state(args.r0) for s in systems])
    fast_period_tau = 2 * math.pi * red.eps
    sample_dt = args.sample_dt or max(args.t_end / 4000, fast_period_tau)
    res = simulate(systems, y0, t_end=args.t_end, dt=args.dt, sample_dt=sample_dt, bound=bound)
    ref_amp = None
    extra: dict[str, Any] = dict(
        theta=theta,
        rho=rho,
        bound=bound,
        with_nes=with_nes,
        nonlinear=nonlinear,
        xi_x=getattr(args, "xi_x", 0.0),
        xi_phi=getattr(args, "xi_phi", 0.0),
        r0=args.r0,
    )
    if len(systems) == 2:
        ref = classify_run(res, 1)
        ref_amp = ref.r_mean
        extra["r_mean_without_nes"] = ref_amp
    reg = classify_run(res, 0, reference_amplitude=ref_amp)
    run = res.run(0)
    y = run["y"]
    n = primary.n_dof
    data: dict[str, Any] = {}
    for j, name in enumerate(primary.dof_names):
        data[name] = ("time", y[:, j])
        data[f"d{name}"] = ("time", y[:, n + j])
        data[f"{name}_env"] = ("time", run["peak"][:, j])
    data["h"] = ("time", y[:, 2 * n])
    data["dh"] = ("time", y[:, 2 * n + 1])
    if len(systems) == 2:
        ref_run = res.run(1)
        m = min(len(ref_run["t"]), len(run["t"]))
        for j, name in enumerate(primary.dof_names):
            col = np.full(len(run["t"]), np.nan)
            col[:m] = ref_run["y"][:m, j]
            data[f"{name}_without_nes"] = ("time", col)
        col = np.full(len(run["t"]), np.nan)
        col[:m] = ref_run["r_env"][:m]
        data["r_env_without_nes"] = ("time", col)
    eq = "eq:airfiolnodim2a" + (" + eps^2 M^-1 (xi o x^3) (eq:airfiolnodim)" if nonlinear else "")
    if not with_nes:
        eq += ", without NES"
    return res, run, reg, data, eq, extra


def run_simulate(args: argparse.Namespace) -> int:
    """``func`` of ``simulate {slow,normal-form,full}``."""
    from nes_repro.simulate.integrate import IntegrationError

    _check_run_options(args)
    primary, nes, red = cubic_wing_from_args(args)
    handler = {"slow": _sim_slow, "normal-form": _sim_normal_form, "full": _sim_full}[args.system]
    try:
        res, run, reg, data, equation, extra = handler(args, primary, nes, red)
    except IntegrationError as err:
        raise ParameterError(f"--dt {args.dt}: {err}") from None
    params = run_parameters(args, nes, red)
    params.update(extra)
    summary = run_summary(args, res, run, reg, params, extra)
    if args.out:
        write_run(args, run, reg, data, summary, params, equation)
        summary["out"] = str(args.out)
    emit_summary(summary, args.json)
    return 0


def _check_run_options(args: argparse.Namespace) -> None:
    """Refuse bad step sizes and an unusable ``--out`` before any work."""
    _require("--t-end", args.t_end, positive=True)
    _require("--dt", args.dt, positive=True)
    if args.dt > DT_MAX:
        raise ParameterError(
            f"--dt {args.dt} is too large: the RK4 step must be <= {DT_MAX:g} "
            "(fast oscillations of period ~2 pi in fast time)"
        )
    _require("--sample-dt", args.sample_dt, positive=True)
    if args.out:
        from pathlib import Path

        parent = Path(args.out).parent
        if not parent.is_dir():
            what = "is a file, not a directory" if parent.exists() else "does not exist"
            raise ParameterError(f"--out {args.out}: directory {str(parent)!r} {what}")
        if Path(args.out).is_dir():
            raise ParameterError(f"--out {args.out} is a directory; give a file name (FILE.nc)")
        if not os.access(parent, os.W_OK):
            raise ParameterError(f"--out {args.out}: directory {str(parent)!r} is not writable")

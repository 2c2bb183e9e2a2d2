"""``nes-repro simulate {slow,normal-form,full}`` and ``nes-repro limit {slow,full}``.

Registered on the main parser by :func:`add_simulate_parser` and
:func:`add_limit_parser`; each leaf parser sets ``func``.  Bad input raises
:class:`~nes_repro.model.ParameterError` naming the option and its value (the main
entry point prints it on one line and exits with status 2).

Time options (``--t-end``, ``--sample-dt``) are in slow time ``tau = eps omega t`` for
the slow flow and the full-order system, and in the normal form's own slow time.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from typing import Any

import numpy as np

from .cli import _num, require as _require
from .model import ParameterError, WingParameters

__all__ = ["add_simulate_parser", "add_limit_parser", "run_simulate", "run_limit"]


def _int(value: str) -> int:
    try:
        return int(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"invalid integer: {value!r}") from None


def _wing_options(p: argparse.ArgumentParser, operating_point: bool = True) -> None:
    from .cli import add_wing_options

    add_wing_options(p, operating_point=operating_point)


def _wing(args: argparse.Namespace):
    from .cli import wing_from_args

    xi_x = getattr(args, "xi_x", 0.0)
    xi_phi = getattr(args, "xi_phi", 0.0)
    _require("--xi-x", xi_x, nonnegative=True)
    _require("--xi-phi", xi_phi, nonnegative=True)
    params = WingParameters(xi_x=xi_x, xi_phi=xi_phi)
    return wing_from_args(args, params)


def _operating_point(args: argparse.Namespace, red) -> tuple[float, float]:
    """``(theta, rho)`` from ``--theta`` or ``--rho``."""
    if args.theta is None and args.rho is None:
        raise ParameterError("one of --theta or --rho is required")
    if args.theta is not None:
        theta = float(args.theta)
        if theta < 0:
            raise ParameterError(f"--theta must be >= 0, got {args.theta}")
        return theta, red.rho(theta)
    try:
        theta = red.sigma(args.rho)
    except ParameterError as err:
        raise ParameterError(f"--rho {args.rho}: {err}") from None
    return theta, float(args.rho)


def _emit(summary: dict[str, Any], as_json: bool) -> None:
    from .io import to_jsonable

    if as_json:
        print(json.dumps(to_jsonable(summary), indent=2, sort_keys=True))
        return
    for k, v in summary.items():
        if isinstance(v, dict):
            continue
        if isinstance(v, float):
            v = f"{v:.10g}"
        print(f"{k:>16} = {v}")


# --------------------------------------------------------------------------------------
# simulate
# --------------------------------------------------------------------------------------


def _common_sim_options(p: argparse.ArgumentParser, t_end: float) -> None:
    p.add_argument("--t-end", type=_num, default=t_end,
                   help=f"horizon in slow time tau (default {t_end:g})")
    p.add_argument("--dt", type=_num, default=0.05,
                   help="RK4 step in the native fast time (default 0.05)")
    p.add_argument("--sample-dt", type=_num, default=None,
                   help="output sampling interval in slow time (default: ~4000 samples)")
    p.add_argument("--out", default=None, metavar="FILE.nc", help="write the run to netCDF")


def add_simulate_parser(subparsers) -> argparse.ArgumentParser:
    """Register ``simulate {slow,normal-form,full}`` on ``subparsers``.

    Returns
    -------
    argparse.ArgumentParser
        The ``simulate`` parser.
    """
    sim = subparsers.add_parser(
        "simulate", help="integrate one run (slow flow, normal form, full-order wing)",
        description="Integrate one run and write it to netCDF (--out) / print a summary.",
    )
    sub = sim.add_subparsers(dest="system", required=True,
                             parser_class=type(sim))
    # slow flow
    p = sub.add_parser("slow", help="complex slow flow eq:slowcomplex2 / eq:slowRealSlow2")
    _wing_options(p)
    _common_sim_options(p, 200.0)
    p.add_argument("--variant", choices=("complex", "radial"), default="complex",
                   help="complex slow flow or eq:slowRealSlow2 (default complex)")
    p.add_argument("--r0", type=_num, default=1e-3, help="initial |phi1| (default 1e-3)")
    p.add_argument("--s0", type=_num, default=0.0, help="initial |phi2| (default 0)")
    p.add_argument("--bound-factor", type=_num, default=5.0,
                   help="harmful when |r| > factor * r^LF (default 5)")
    p.set_defaults(func=run_simulate)
    # normal form
    p = sub.add_parser("normal-form", help="normal form eq:slowRealSlow3")
    _wing_options(p)
    _common_sim_options(p, 1.0)
    p.add_argument("--eps-hat", type=_num, default=None,
                   help="eps_hat of eq:vepsh (default: from the wing at --theta/--rho)")
    p.add_argument("--q0", type=_num, default=-1.0, help="initial q (default -1)")
    p.add_argument("--v0", type=_num, default=-0.5, help="initial v (default -0.5)")
    p.add_argument("--q-bound", type=_num, default=1e3,
                   help="stop when |q| exceeds this bound (default 1e3)")
    p.set_defaults(func=run_simulate)
    # full order
    p = sub.add_parser("full", help="full-order rescaled wing + NES (eq:airfiolnodim2a)")
    _wing_options(p)
    _common_sim_options(p, 200.0)
    p.add_argument("--xi-x", type=_num, default=0.0,
                   help="rescaled cubic heave stiffness xi_x (default 0: linear primary)")
    p.add_argument("--xi-phi", type=_num, default=0.0,
                   help="rescaled cubic pitch stiffness xi_phi (default 0)")
    p.add_argument("--r0", type=_num, default=1e-3,
                   help="initial modal amplitude |phi1| (default 1e-3)")
    p.add_argument("--bound-factor", type=_num, default=5.0,
                   help="linear primary: harmful when |r| > factor * r^LF (default 5)")
    p.add_argument("--no-nes", action="store_true", help="simulate the primary without NES")
    p.set_defaults(func=run_simulate)
    return sim


def _sim_slow(args, primary, nes, red):
    from .integrate import simulate
    from .regimes import classify_run
    from .slowflow import MU_MAX, fold_points
    from .systems import SlowFlowSystem

    theta, rho = _operating_point(args, red)
    _require("--r0", args.r0, positive=True)
    _require("--s0", args.s0, nonnegative=True)
    _require("--bound-factor", args.bound_factor, positive=True)
    sys_ = SlowFlowSystem.from_reduction(red, rho, args.variant)
    r_scale = fold_points(red.mu, red.alpha)["r_LF"] if 0 < red.mu < MU_MAX else 1.0
    bound = args.bound_factor * max(r_scale, args.r0, args.s0)
    res = simulate(sys_, sys_.initial_state(args.r0, args.s0), t_end=args.t_end, dt=args.dt,
                   sample_dt=args.sample_dt or args.t_end / 4000, bound=bound)
    run = res.run(0)
    reg = classify_run(res)
    y = run["y"]
    data = {
        "phi1": ("time", y[:, 0] + 1j * y[:, 1]),
        "phi2": ("time", y[:, 2] + 1j * y[:, 3]),
    }
    equation = "eq:slowcomplex2 (sign of eq:slowReal)" if args.variant == "complex" \
        else "eq:slowRealSlow2 (Cartesian, phase of phi1 frozen)"
    return res, run, reg, data, equation, dict(theta=theta, rho=rho, bound=bound,
                                               variant=args.variant, r0=args.r0, s0=args.s0)


def _sim_normal_form(args, primary, nes, red):
    from .integrate import BLOWUP, simulate
    from .scaling import airy_zeros, fold_scaling
    from .systems import NormalFormSystem

    extra: dict[str, Any] = {}
    if args.eps_hat is not None:
        _require("--eps-hat", args.eps_hat, positive=True)
        eps_hat = float(args.eps_hat)
    else:
        theta, rho = _operating_point(args, red)
        fs = fold_scaling(rho, red.a, red.b, red.mu, red.alpha, red.eps)
        if not (math.isfinite(fs.eps_hat) and fs.eps_hat > 0):
            raise ParameterError(
                f"f^LF = {fs.f_LF:.4g} <= 0 at rho={rho:g}: eps_hat undefined; give --eps-hat"
            )
        eps_hat = fs.eps_hat
        extra.update(theta=theta, rho=rho, f_LF=fs.f_LF, a1=fs.a1, a2=fs.a2)
    _require("--q0", args.q0)
    _require("--v0", args.v0)
    _require("--q-bound", args.q_bound, positive=True)
    if abs(args.q0) >= args.q_bound:
        raise ParameterError(f"--q0 {args.q0} is beyond --q-bound {args.q_bound}")
    sys_ = NormalFormSystem(eps_hat)
    res = simulate(sys_, sys_.initial_state(args.q0, args.v0), t_end=args.t_end, dt=args.dt,
                   sample_dt=args.sample_dt or args.t_end / 4000, bound=args.q_bound)
    run = res.run(0)
    y = run["y"]
    data = {"q": ("time", y[:, 0]), "v": ("time", y[:, 1])}
    z_ai = airy_zeros()[1]
    extra.update(eps_hat=eps_hat, q0=args.q0, v0=args.v0, q_bound=args.q_bound,
                 v_blowup=float(y[-1, 1]) if res.status[0] == BLOWUP else None,
                 v_blowup_airy=z_ai * eps_hat ** (2.0 / 3.0))
    return res, run, None, data, "eq:slowRealSlow3", extra


def _sim_full(args, primary, nes, red):
    from .integrate import simulate
    from .regimes import classify_run
    from .slowflow import MU_MAX, fold_points
    from .systems import FullOrderSystem

    theta, rho = _operating_point(args, red)
    _require("--r0", args.r0, positive=True)
    _require("--bound-factor", args.bound_factor, positive=True)
    nonlinear = primary.cubic is not None
    with_nes = not args.no_nes
    r_scale = fold_points(red.mu, red.alpha)["r_LF"] if 0 < red.mu < MU_MAX else 1.0
    # nonlinear primary: the LCO is bounded, the bound only guards against divergence
    bound = 1e3 / math.sqrt(red.eps) if nonlinear else args.bound_factor * max(r_scale, args.r0)
    systems = [FullOrderSystem.from_model(primary, nes, theta, red, with_nes=with_nes)]
    if nonlinear and with_nes:  # no-NES reference for the LCO criterion (Fig. 4)
        systems.append(FullOrderSystem.from_model(primary, nes, theta, red, with_nes=False))
    y0 = np.array([s.initial_state(args.r0) for s in systems])
    fast_period_tau = 2 * math.pi * red.eps
    sample_dt = args.sample_dt or max(args.t_end / 4000, fast_period_tau)
    res = simulate(systems, y0, t_end=args.t_end, dt=args.dt, sample_dt=sample_dt, bound=bound)
    ref_amp = None
    extra: dict[str, Any] = dict(theta=theta, rho=rho, bound=bound, with_nes=with_nes,
                                 nonlinear=nonlinear, xi_x=getattr(args, "xi_x", 0.0),
                                 xi_phi=getattr(args, "xi_phi", 0.0), r0=args.r0)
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
    import xarray as xr

    from .integrate import BLOWUP

    _require("--t-end", args.t_end, positive=True)
    _require("--dt", args.dt, positive=True)
    _require("--sample-dt", args.sample_dt, positive=True)
    if args.out:
        from pathlib import Path

        parent = Path(args.out).parent
        if not parent.is_dir():
            raise ParameterError(f"--out {args.out}: directory {str(parent)!r} does not exist")
    primary, nes, red = _wing(args)
    handler = {"slow": _sim_slow, "normal-form": _sim_normal_form, "full": _sim_full}[
        args.system]
    res, run, reg, data, equation, extra = handler(args, primary, nes, red)
    params = {
        "system": args.system, "eps": red.eps, "zeta_h": nes.damping, "mu": red.mu,
        "xi_h": nes.stiffness, "alpha": red.alpha, "m_h": nes.mass, "delta": args.delta,
        "coupling": args.coupling, "t_end": args.t_end, "dt": args.dt,
        "theta_hopf": red.sigma_hopf, "omega": red.omega,
        "a": [red.a.real, red.a.imag], "b": [red.b.real, red.b.imag],
    }
    params.update(extra)
    status = int(res.status[0])
    summary: dict[str, Any] = {
        "system": args.system,
        "regime": reg.regime if reg is not None else None,
        "converged": reg.converged if reg is not None else None,
        "reason": reg.reason if reg is not None else "normal form: no regime (jump only)",
        "blew_up": status == BLOWUP,
        "t_stop": float(run["tau"][-1]),
        "r_max": float(res.r_max[0]),
        "r_final": float(run["r"][-1]),
        "s_final": float(run["s"][-1]),
        "n_samples": int(len(run["t"])),
        "wall_s": float(res.wall_s),
        "parameters": params,
    }
    if args.system == "normal-form":
        summary["v_blowup"] = extra["v_blowup"]
        summary["v_blowup_airy"] = extra["v_blowup_airy"]
    if args.out:
        ds = xr.Dataset(
            {
                "r": ("time", run["r"]),
                "s": ("time", run["s"]),
                "r_env": ("time", run["r_env"]),
                "s_env": ("time", run["s_env"]),
                **{k: v for k, v in data.items() if not np.iscomplexobj(v[1])},
            },
            coords={"time": run["t"], "tau": ("time", run["tau"])},
        )
        for k, v in data.items():
            if np.iscomplexobj(v[1]):
                ds[f"{k}_re"] = ("time", v[1].real)
                ds[f"{k}_im"] = ("time", v[1].imag)
        ds.attrs["regime"] = summary["regime"] or "none"
        ds.attrs["summary"] = {k: v for k, v in summary.items() if k != "parameters"}
        if reg is not None:
            ds.attrs["regime_details"] = reg.to_dict()
        units = {"time": {"slow": "T (fast time, omega t)", "normal-form": "sigma = tau/eps_hat",
                          "full": "t (wing time)"}[args.system], "tau": "tau (slow time)"}
        from .io import write_dataset

        write_dataset(ds, args.out, parameters=params, equation=equation, units=units)
        summary["out"] = str(args.out)
    _emit(summary, args.json)
    return 0


# --------------------------------------------------------------------------------------
# limit
# --------------------------------------------------------------------------------------


def add_limit_parser(subparsers) -> argparse.ArgumentParser:
    """Register ``limit {slow,full}`` on ``subparsers``.

    Returns
    -------
    argparse.ArgumentParser
        The ``limit`` parser.
    """
    from .limits import LimitSettings

    d = LimitSettings()
    lim = subparsers.add_parser(
        "limit", help="numerical mitigation limit (scan + bisection)",
        description="Largest harmless rho from a small perturbation of the trivial solution.",
    )
    sub = lim.add_subparsers(dest="system", required=True, parser_class=type(lim))
    for name, helptext in (("slow", "slow flow (eq:slowRealSlow2 by default)"),
                           ("full", "full-order linear wing + NES (eq:airfiolnodim2a)")):
        p = sub.add_parser(name, help=helptext)
        _wing_options(p, operating_point=False)
        p.add_argument("--rtol", type=_num, default=d.rtol,
                       help=f"relative tolerance on rho (default {d.rtol:g})")
        p.add_argument("--t-end", type=_num, default=d.t_end,
                       help=f"horizon in slow time tau (default {d.t_end:g})")
        p.add_argument("--r0", type=_num, default=d.r0,
                       help=f"initial |phi1| (default {d.r0:g})")
        p.add_argument("--bound-factor", type=_num, default=d.bound_factor,
                       help=f"harmful when |r| > factor * r^LF (default {d.bound_factor:g})")
        p.add_argument("--dt", type=_num, default=d.dt, help=f"RK4 step (default {d.dt:g})")
        p.add_argument("--n-scan", type=_int, default=d.n_scan,
                       help=f"coarse-scan points (default {d.n_scan})")
        p.add_argument("--n-verify", type=_int, default=d.n_verify,
                       help=f"verification-scan points (default {d.n_verify})")
        p.add_argument("--points-per-round", type=_int, default=d.points_per_round,
                       help="parallel simulations per refinement round (default 1)")
        p.add_argument("--rho-min", type=_num, default=None, help="scan start")
        p.add_argument("--rho-max", type=_num, default=None, help="scan end")
        if name == "slow":
            p.add_argument("--variant", choices=("radial", "complex"), default=d.variant,
                           help="slow-flow variant (default radial = eq:slowRealSlow2)")
        p.add_argument("--progress", action=argparse.BooleanOptionalAction, default=None,
                       help="progress bar (default: only on a terminal)")
        p.set_defaults(func=run_limit)
    return lim


def run_limit(args: argparse.Namespace) -> int:
    """``func`` of ``limit {slow,full}``."""
    from .limits import LimitSettings, mitigation_limit
    from .slowflow import MU_MAX

    for opt, val in (("--rtol", args.rtol), ("--t-end", args.t_end), ("--r0", args.r0),
                     ("--dt", args.dt)):
        _require(opt, val, positive=True)
    _require("--bound-factor", args.bound_factor, positive=True)
    if args.bound_factor <= 1:
        raise ParameterError(f"--bound-factor must be > 1, got {args.bound_factor}")
    if args.rtol >= 0.5:
        raise ParameterError(f"--rtol must be < 0.5, got {args.rtol}")
    if args.n_scan < 3:
        raise ParameterError(f"--n-scan must be >= 3, got {args.n_scan}")
    if args.n_verify < 0:
        raise ParameterError(f"--n-verify must be >= 0, got {args.n_verify}")
    if args.points_per_round < 1:
        raise ParameterError(f"--points-per-round must be >= 1, got {args.points_per_round}")
    _require("--rho-min", args.rho_min)
    _require("--rho-max", args.rho_max)
    if args.rho_min is not None and args.rho_max is not None and args.rho_min >= args.rho_max:
        raise ParameterError(f"--rho-min {args.rho_min} must be < --rho-max {args.rho_max}")
    primary, nes, red = _wing(args)
    if not 0 < red.mu < MU_MAX:
        opt = "--mu" if args.mu is not None else "--zeta-h"
        val = args.mu if args.mu is not None else nes.damping
        raise ParameterError(
            f"{opt} {val}: mu={red.mu:.6g} is outside (0, 1/sqrt(3)); no fold points, "
            "no relaxation oscillations to bound the response (eq:rocond)"
        )
    settings = LimitSettings(
        t_end=args.t_end, r0=args.r0, bound_factor=args.bound_factor, dt=args.dt,
        rtol=args.rtol, n_scan=args.n_scan, n_verify=args.n_verify,
        points_per_round=args.points_per_round, rho_min=args.rho_min, rho_max=args.rho_max,
        variant=getattr(args, "variant", "radial"),
    )
    res = mitigation_limit(args.system, primary, nes, settings, red, progress=args.progress)
    out = res.to_dict()
    summary = {
        "rho_limit": out["rho_limit"],
        "theta_limit": out["theta_limit"],
        "n_simulations": out["n_simulations"],
        "wall_s": out["wall_s"],
        "tolerance": out["tolerance"],
        "rho_harmful": out["rho_harmful"],
        "non_monotone": out["non_monotone"],
        "band": out["band"],
        "system": args.system,
        "eps": red.eps,
        "mu": red.mu,
        "zeta_h": nes.damping,
        "message": out["message"],
        "settings": out["settings"],
    }
    _emit(summary, args.json)
    return 0


if __name__ == "__main__":  # pragma: no cover
    from .cli import main

    sys.exit(main())

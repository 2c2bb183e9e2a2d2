"""``nes-repro limit {slow,full}``: the numerical mitigation limit of one operating point.

Time options are in slow time ``tau = eps omega t``; bad input raises
:class:`~nes_repro.model.errors.ParameterError` (exit status 2, one line).
"""

from __future__ import annotations

import argparse
import math
from dataclasses import replace

from nes_repro.cli.common import (
    add_force_option,
    add_wing_options,
    cubic_wing_from_args,
    emit_summary,
)
from nes_repro.cli.common import require as _require
from nes_repro.cli.options import add_field_options, flag_of, settings_from_options
from nes_repro.cli.simulate import DT_MAX
from nes_repro.model.errors import ParameterError

__all__ = [
    "LIMIT_OPTIONS",
    "add_limit_parser",
    "run_limit",
]

#: The :class:`~nes_repro.simulate.limit_search.LimitSettings` fields set by options of
#: ``limit {slow,full}``, in the order of the help (``variant``: ``slow`` only).
LIMIT_OPTIONS = (
    "rtol",
    "t_end",
    "r0",
    "bound_factor",
    "dt",
    "n_scan",
    "n_verify",
    "n_dense",
    "points_per_round",
    "rho_min",
    "rho_max",
    "variant",
)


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
    from nes_repro.simulate.limit_search import LimitSettings

    lim = subparsers.add_parser(
        "limit",
        help="numerical mitigation limit (scan + bisection)",
        description="Largest harmless rho from a small perturbation of the trivial solution.",
    )
    sub = lim.add_subparsers(dest="system", required=True, parser_class=type(lim))
    for name, helptext in (
        ("slow", "slow flow (eq:slowRealSlow2 by default)"),
        ("full", "full-order linear primary + NES (eq:airfiolnodim2a; --system FILE for any structure)"),
    ):
        d = LimitSettings.for_system(name)  # the library's defaults, the step per system
        p = sub.add_parser(name, help=helptext)
        add_wing_options(p, operating_point=False)
        p.add_argument(
            "--system",
            dest="structure_file",
            metavar="FILE",
            default=None,
            help="structure file (docs/design.md) instead of the paper's wing; needs --mu or --zeta-h, "
            "takes m_h and xi_h from the file unless --mh / --xi-h are given",
        )
        for action in p._actions:  # record which NES options were given (--system keeps the file's)
            if action.dest in _FILE_NES_OPTIONS:
                action.__class__ = _Given
        add_field_options(
            p,
            d,
            LIMIT_OPTIONS if name == "slow" else tuple(n for n in LIMIT_OPTIONS if n != "variant"),
            help_texts=_structure_help(d) if name == "full" else None,
            deferred=("dt", "r0"),  # resolved per structure after parsing (_step, _initial_amplitude)
        )
        p.add_argument(
            "--progress",
            action=argparse.BooleanOptionalAction,
            default=None,
            help="progress bar (default: only on a terminal)",
        )
        add_force_option(p)
        p.set_defaults(func=run_limit)
    return lim


def _structure_help(d) -> dict[str, str]:
    """Help of ``full``'s ``--dt`` and ``--r0``: the wing's default, else the structure's own
    (:mod:`nes_repro.design.step`); the slow flow keeps the fields' help texts."""
    return {
        "dt": f"RK4 step in the structure's time (default {d.dt:g} for the wing; with --system, "
        f"{d.dt:g} x 2^k, between 1/80 and 1/40 of the fastest period the run meets)",
        "r0": f"initial |phi1| (default {d.r0:g} for the wing; with --system, {d.r0:g} x 2^k, at most "
        "3.5e-3 of the structure's amplitude scale 1/sqrt(alpha))",
    }


def _check_scan_range(args: argparse.Namespace, red) -> None:
    """One of ``--rho-min``/``--rho-max`` against the default other end (named in the error)."""
    from nes_repro.simulate.limit_search import LimitSettings
    from nes_repro.simulate.limits import default_range

    if args.rho_min is None and args.rho_max is None:
        return
    lo, hi = default_range(red, LimitSettings(rho_min=None, rho_max=None))
    if args.rho_min is not None and args.rho_max is None and args.rho_min >= hi:
        raise ParameterError(f"--rho-min {args.rho_min} must be < the default scan end rho={hi:.6g}")
    if args.rho_max is not None and args.rho_min is None and args.rho_max <= lo:
        raise ParameterError(f"--rho-max {args.rho_max} must be > the default scan start rho={lo:.6g}")


def _guard(args: argparse.Namespace, settings, red, n_dof: int) -> None:
    """Refuse (one line, exit 2) a search estimated above 10 minutes unless ``--force``."""
    from nes_repro.simulate.cost import check_work, estimate_limit
    from nes_repro.simulate.limits import default_range

    lo, hi = default_range(red, settings)
    stf = red.eps if args.system == "slow" else red.eps * red.omega
    est = estimate_limit(args.system, settings, lo, hi, stf, n_dof=n_dof, values={"--eps": args.eps})
    check_work(est, force=args.force)


#: Options whose wing default gives way to the structure file's value under --system.
_FILE_NES_OPTIONS = ("xi_h", "mh", "delta")


class _Given(argparse._StoreAction):
    """``store`` that also records the option as given on the command line."""

    def __call__(self, parser, namespace, values, option_string=None):  # noqa: D102
        super().__call__(parser, namespace, values, option_string)
        namespace.given_options = (*getattr(namespace, "given_options", ()), self.dest)


def _primary_nes(args: argparse.Namespace):
    """``(primary, nes, reduction)`` of the wing, or of ``--system FILE``."""
    from nes_repro.model.structure_file import load_structure
    from nes_repro.simulate.cost import HOPF_EIGEN_SOLVES, EigenEstimate, check_work
    from nes_repro.theory.reduction import critical_eigenpair, hopf_point, reduce_system

    if args.structure_file is None:
        return cubic_wing_from_args(args)
    given = getattr(args, "given_options", ())
    if "delta" in given or args.coupling != "lagrangian":
        raise ParameterError("--delta and --coupling set the wing's NES; with --system the file's nes does")
    if args.mu is None and args.zeta_h is None:
        raise ParameterError("--system: give the NES damping, --mu or --zeta-h")
    _require("--eps", args.eps, positive=True, below=1.0)
    _require("--xi-h", args.xi_h, positive=True, magnitude=True)
    _require("--mh", args.mh, positive=True, magnitude=True)
    _require("--mu", args.mu, positive=True, magnitude=True)
    _require("--zeta-h", args.zeta_h, nonnegative=True, magnitude=True)
    spec = load_structure(args.structure_file)
    primary = spec.primary
    # the Hopf scan comes before the simulation's guard: a model with many DOF is dear already
    check_work(EigenEstimate(HOPF_EIGEN_SOLVES, primary.n_dof), force=args.force)
    sh = hopf_point(primary)
    zeta = args.zeta_h if args.mu is None else args.mu * critical_eigenpair(primary, sh)[0].imag
    nes = spec.nes(
        args.eps, zeta, m_h=args.mh if "mh" in given else None, xi_h=args.xi_h if "xi_h" in given else None
    )
    return primary, nes, reduce_system(primary, nes, sh)


def _parameter_limit(red, rho: float | None) -> tuple[float | None, str]:
    """The parameter at ``rho`` inside the structure's range, or why there is none."""
    from nes_repro.design.validate import limit_sigma

    notes: list[str] = []
    s = limit_sigma(red, rho, notes) if rho is not None else None
    return s, "; ".join(notes)


def _step(args: argparse.Namespace, red, r0: float) -> dict:
    """The RK4 step: ``--dt``, the structure's for ``full --system FILE``, else the default.

    The wing and the slow flow (in fast time ``T = omega t``, whatever the file's unit) keep
    :data:`~nes_repro.simulate.limit_search.DEFAULT_DT`.
    """
    from nes_repro.design.step import full_order_step
    from nes_repro.simulate.limit_search import DEFAULT_DT

    if args.dt is not None:
        return {"dt": float(args.dt), "source": "given"}
    if args.system == "full" and args.structure_file is not None:
        st = full_order_step(red, (red.mu,), args.bound_factor, r0)
        return {**st.to_dict(), "source": "structure"}
    return {"dt": DEFAULT_DT[args.system], "source": "default"}


def _initial_amplitude(args: argparse.Namespace, red) -> float:
    """``--r0``, the structure's for ``full --system FILE``, else the default 1e-3."""
    from nes_repro.design.step import initial_amplitude
    from nes_repro.simulate.limit_search import LimitSettings

    if args.r0 is not None:
        return float(args.r0)
    if args.system == "full" and args.structure_file is not None:
        return initial_amplitude(red)[0]
    return LimitSettings().r0


def _search_settings(args: argparse.Namespace):
    """The :class:`~nes_repro.simulate.limit_search.LimitSettings` of the options.

    ``LimitSettings`` checks every field (its error names the flag); ``--dt`` and ``--r0``
    not given stand at the system's defaults until :func:`run_limit` resolves them.  The
    command line adds its own bounds: magnitudes the model overflows beyond, and the RK4
    step of ``nes-repro simulate``.
    """
    from nes_repro.simulate.limit_search import LimitSettings

    settings = settings_from_options(LimitSettings.for_system(args.system), args, LIMIT_OPTIONS)
    for opt in ("r0", "bound_factor"):
        _require(flag_of(opt), getattr(args, opt), positive=True, magnitude=True)
    _require("--rho-min", args.rho_min, magnitude=True)
    _require("--rho-max", args.rho_max, magnitude=True)
    if args.dt is not None and args.dt > DT_MAX:
        raise ParameterError(f"--dt {args.dt} is too large: the RK4 step must be <= {DT_MAX:g}")
    return settings


def run_limit(args: argparse.Namespace) -> int:
    """``func`` of ``limit {slow,full}``."""
    from nes_repro.simulate.limits import mitigation_limit
    from nes_repro.theory.zeroth_order import MU_MAX

    checked = _search_settings(args)
    primary, nes, red = _primary_nes(args)
    _check_scan_range(args, red)
    if not 0 < red.mu < MU_MAX:
        opt = "--mu" if args.mu is not None else "--zeta-h"
        val = args.mu if args.mu is not None else nes.damping
        raise ParameterError(
            f"{opt} {val}: mu={red.mu:.6g} is outside (0, 1/sqrt(3)); no fold points, "
            "no relaxation oscillations to bound the response (eq:rocond)"
        )
    r0 = _initial_amplitude(args, red)
    step = _step(args, red, r0)
    settings = replace(checked, r0=r0, dt=step["dt"])
    _guard(args, settings, red, primary.n_dof)
    res = mitigation_limit(args.system, primary, nes, settings, red, progress=args.progress)
    if args.structure_file is None:  # the wing: Theta on the eigenvalue curve, under its name
        sigma, key, why = res.sigma_limit, "theta_limit", ""
    else:  # a structure: its parameter inside the file's range, or why there is none
        sigma, why = _parameter_limit(red, res.rho_limit if math.isfinite(res.rho_limit) else None)
        key = f"{primary.parameter_name}_limit"
    out = res.to_json()
    summary = {
        "structure": primary.name if args.structure_file else "wing",
        "parameter_name": primary.parameter_name,
        "sigma_limit": sigma,  # the same value under one name whatever the structure
        "rho_limit": res.rho_limit,
        key: sigma,
        "n_simulations": res.n_simulations,
        "wall_s": res.wall_s,
        "tolerance": res.tolerance,
        "rho_harmful": res.rho_harmful,
        "non_monotone": res.non_monotone,
        "roundoff_sensitive": res.roundoff_sensitive,
        "band": sorted(res.band),  # [low, high]
        "system": args.system,
        "eps": red.eps,
        "mu": red.mu,
        "zeta_h": nes.damping,
        "message": "; ".join(m for m in (res.message, why) if m),
        "settings": out["settings"],
        "step": {**step, "r0": r0},
    }
    emit_summary(summary, args.json)
    return 0

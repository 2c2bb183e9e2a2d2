"""Helpers shared by the subcommands: number parsing, required options, the wing options."""

from __future__ import annotations

import argparse
import json
import math
from typing import Any

from nes_repro.model.errors import ParameterError
from nes_repro.model.wing import WingParameters, wing_nes, wing_primary


class _Parser(argparse.ArgumentParser):
    """ArgumentParser whose errors are one line (status 2)."""

    def error(self, message: str) -> None:  # noqa: D401 - argparse API
        self.exit(2, f"nes-repro: error: {message}\n")


def _num(value: str) -> float:
    try:
        return float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"invalid number: {value!r}") from None


#: Largest magnitude accepted for a rescaled (dimensionless, O(1)) model parameter, and
#: the smallest for one that must be > 0: beyond them the fold amplitudes (~ 1/sqrt(xi_h))
#: and the coefficients b (~ m_h) overflow in double precision
#: (``predict --xi-h 1e-300`` overflowed in s**3, ``--mh 1e300`` in b_I**2).
MAGNITUDE_MAX = 1e12
MAGNITUDE_MIN = 1e-12


def require(
    name: str,
    value: float | None,
    *,
    positive: bool = False,
    nonnegative: bool = False,
    magnitude: bool = False,
    below: float | None = None,
) -> None:
    """Raise :class:`ParameterError` naming the option ``name`` if ``value`` is bad.

    ``magnitude``: ``|value| <= MAGNITUDE_MAX`` and, if ``positive``,
    ``value >= MAGNITUDE_MIN``; ``below``: ``value < below``.
    """
    if value is None:
        return
    if not math.isfinite(value):
        raise ParameterError(f"{name} must be finite, got {value}")
    if positive and value <= 0:
        raise ParameterError(f"{name} must be > 0, got {value}")
    if nonnegative and value < 0:
        raise ParameterError(f"{name} must be >= 0, got {value}")
    if below is not None and value >= below:
        raise ParameterError(f"{name} must be < {below:g}, got {value}")
    if magnitude:
        if abs(value) > MAGNITUDE_MAX:
            raise ParameterError(f"{name} {value} is out of range: |{name}| must be <= {MAGNITUDE_MAX:g}")
        if positive and value < MAGNITUDE_MIN:
            raise ParameterError(f"{name} {value} is out of range: {name} must be >= {MAGNITUDE_MIN:g}")


def check_theta(primary, theta: float, option: str = "--theta") -> None:
    """Raise :class:`ParameterError` unless ``theta`` is a physical flow speed of ``primary``.

    The reduced flow speed is >= 0 and the state matrix must be finite there (at
    ``--theta 1e308`` it overflows and numpy's eigenvalue solver fails).
    """
    import numpy as np

    from nes_repro.model.structure import state_matrix

    require(option, theta, nonnegative=True)
    with np.errstate(all="ignore"):
        try:
            ok = bool(np.all(np.isfinite(np.linalg.eigvals(state_matrix(primary, theta)))))
        except (np.linalg.LinAlgError, ValueError, OverflowError, ZeroDivisionError):
            ok = False
    if not ok:
        raise ParameterError(
            f"{option} {theta}: the eigenvalues of the structure are not finite there (overflow)"
        )


def add_wing_options(p: argparse.ArgumentParser, *, operating_point: bool = True) -> None:
    """Options shared by the wing-based subcommands (eq:airfoilpar, eq:NESpar)."""
    p.add_argument("--eps", type=_num, default=0.005, help="small parameter (default 0.005)")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--zeta-h", type=_num, default=None, help="NES damping zeta_h (default 0.25)")
    g.add_argument("--mu", type=_num, default=None, help="mu = zeta_h/omega (eq:parammualp)")
    p.add_argument("--xi-h", type=_num, default=5.0, help="NES cubic stiffness (default 5)")
    p.add_argument("--delta", type=_num, default=-0.8, help="NES offset (default -0.8)")
    p.add_argument("--mh", type=_num, default=1.0, help="rescaled NES mass (default 1)")
    p.add_argument(
        "--coupling",
        choices=("lagrangian", "paper_eq"),
        default="lagrangian",
        help="sign of the NES force in the pitch equation (docs/errata.md)",
    )
    if operating_point:
        h = p.add_mutually_exclusive_group()
        h.add_argument("--theta", type=_num, default=None, help="reduced flow speed Theta")
        h.add_argument("--rho", type=_num, default=None, help="rho (eq:rhodef)")
    p.add_argument("--json", action="store_true", help="print JSON")


def wing_from_args(args: argparse.Namespace, params: WingParameters | None = None):
    """Build (primary, nes, reduction) of the wing from parsed options."""
    from nes_repro.theory.reduction import hopf_point, reduce_system

    require("--eps", args.eps, positive=True, below=1.0)
    require("--xi-h", args.xi_h, positive=True, magnitude=True)
    require("--mh", args.mh, positive=True, magnitude=True)
    require("--delta", args.delta, magnitude=True)
    require("--zeta-h", args.zeta_h, nonnegative=True, magnitude=True)
    require("--mu", args.mu, positive=True, magnitude=True)
    for opt in ("theta", "rho"):
        require(f"--{opt}", getattr(args, opt, None))
    primary = wing_primary(params)
    if getattr(args, "theta", None) is not None:
        check_theta(primary, args.theta)
    th = hopf_point(primary)
    zeta = args.zeta_h
    if args.mu is not None:
        from nes_repro.theory.reduction import critical_eigenpair

        zeta = args.mu * critical_eigenpair(primary, th)[0].imag
    if zeta is None:
        zeta = 0.25
    nes = wing_nes(args.eps, zeta, xi_h=args.xi_h, m_h=args.mh, delta=args.delta, coupling=args.coupling)
    return primary, nes, reduce_system(primary, nes, th)


def _print_table(d: dict[str, Any]) -> None:
    for k, v in d.items():
        if k == "warnings":
            continue
        if isinstance(v, float):
            v = f"{v:.10g}"
        print(f"{k:>18} = {v}")
    for w in d.get("warnings", []):
        print(f"warning: {w}")


def _int(value: str) -> int:
    try:
        return int(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"invalid integer: {value!r}") from None


def _wing_options(p: argparse.ArgumentParser, operating_point: bool = True) -> None:
    add_wing_options(p, operating_point=operating_point)


def _wing(args: argparse.Namespace):
    xi_x = getattr(args, "xi_x", 0.0)
    xi_phi = getattr(args, "xi_phi", 0.0)
    require("--xi-x", xi_x, nonnegative=True, magnitude=True)
    require("--xi-phi", xi_phi, nonnegative=True, magnitude=True)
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
    from nes_repro.pipeline.io import to_jsonable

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
    p.add_argument("--t-end", type=_num, default=t_end, help=f"horizon in slow time tau (default {t_end:g})")
    p.add_argument("--dt", type=_num, default=0.05, help="RK4 step in the native fast time (default 0.05)")
    p.add_argument(
        "--sample-dt",
        type=_num,
        default=None,
        help="output sampling interval in slow time (default: ~4000 samples)",
    )
    p.add_argument("--out", default=None, metavar="FILE.nc", help="write the run to netCDF")
    add_force_option(p)


def add_force_option(p: argparse.ArgumentParser) -> None:
    """``--force``: run even when the work estimate exceeds 10 minutes (simulate.cost)."""
    p.add_argument(
        "--force",
        action="store_true",
        help="run even if the work estimate (RK4 steps x simulations x cost per step) exceeds 10 minutes",
    )

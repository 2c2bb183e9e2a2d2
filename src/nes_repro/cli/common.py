"""Helpers shared by the subcommands: number parsing, required options, the wing options."""

from __future__ import annotations

import argparse
import json
import math
from typing import Any

from nes_repro.model.errors import ParameterError
from nes_repro.model.wing import WingParameters, wing_nes, wing_primary

__all__ = [
    "MAGNITUDE_MAX",
    "MAGNITUDE_MIN",
    "OneLineParser",
    "add_force_option",
    "add_simulation_options",
    "add_wing_options",
    "check_theta",
    "cubic_wing_from_args",
    "emit_summary",
    "operating_point_from_args",
    "parse_integer",
    "parse_number",
    "print_table",
    "require",
    "wing_from_args",
]


class OneLineParser(argparse.ArgumentParser):
    """The parser of ``nes-repro`` and of each subcommand: an error is one line, status 2.

    argparse's own error prints the usage first; the command line's errors are one line
    naming the option (:mod:`nes_repro.cli.main`).
    """

    def error(self, message: str) -> None:  # noqa: D401 - argparse API
        self.exit(2, f"nes-repro: error: {message}\n")


def parse_number(value: str) -> float:
    """The ``type=`` of a numeric option: ``float(value)``, or argparse's one-line error.

    Parameters
    ----------
    value : str
        The option's text.

    Returns
    -------
    float

    Raises
    ------
    argparse.ArgumentTypeError
        ``invalid number: 'value'``.
    """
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
    p.add_argument("--eps", type=parse_number, default=0.005, help="small parameter (default 0.005)")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--zeta-h", type=parse_number, default=None, help="NES damping zeta_h (default 0.25)")
    g.add_argument("--mu", type=parse_number, default=None, help="mu = zeta_h/omega (eq:parammualp)")
    p.add_argument("--xi-h", type=parse_number, default=5.0, help="NES cubic stiffness (default 5)")
    p.add_argument("--delta", type=parse_number, default=-0.8, help="NES offset (default -0.8)")
    p.add_argument("--mh", type=parse_number, default=1.0, help="rescaled NES mass (default 1)")
    p.add_argument(
        "--coupling",
        choices=("lagrangian", "paper_eq"),
        default="lagrangian",
        help="sign of the NES force in the pitch equation (docs/errata.md)",
    )
    if operating_point:
        h = p.add_mutually_exclusive_group()
        h.add_argument("--theta", type=parse_number, default=None, help="reduced flow speed Theta")
        h.add_argument("--rho", type=parse_number, default=None, help="rho (eq:rhodef)")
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


def print_table(d: dict[str, Any]) -> None:
    """Print ``key = value`` lines (floats to 10 significant digits), then each warning.

    Parameters
    ----------
    d : dict
        A result; its ``"warnings"`` list, if any, is printed last as ``warning: ...``.
    """
    for k, v in d.items():
        if k == "warnings":
            continue
        if isinstance(v, float):
            v = f"{v:.10g}"
        print(f"{k:>18} = {v}")
    for w in d.get("warnings", []):
        print(f"warning: {w}")


def parse_integer(value: str) -> int:
    """The ``type=`` of an integer option: ``int(value)``, or argparse's one-line error.

    Parameters
    ----------
    value : str
        The option's text.

    Returns
    -------
    int

    Raises
    ------
    argparse.ArgumentTypeError
        ``invalid integer: 'value'``.
    """
    try:
        return int(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"invalid integer: {value!r}") from None


def cubic_wing_from_args(args: argparse.Namespace):
    """:func:`wing_from_args` with the primary's cubic stiffnesses ``--xi-x``, ``--xi-phi``.

    The primary's cubic terms of eq:airfiolnodim, 0 (a linear primary) when the subcommand
    has no such option (only ``simulate full`` has).

    Parameters
    ----------
    args : argparse.Namespace
        Parsed options of :func:`add_wing_options` (and ``--xi-x``, ``--xi-phi``).

    Returns
    -------
    (PrimaryStructure, NES, ModalReduction)
    """
    xi_x = getattr(args, "xi_x", 0.0)
    xi_phi = getattr(args, "xi_phi", 0.0)
    require("--xi-x", xi_x, nonnegative=True, magnitude=True)
    require("--xi-phi", xi_phi, nonnegative=True, magnitude=True)
    params = WingParameters(xi_x=xi_x, xi_phi=xi_phi)
    return wing_from_args(args, params)


def operating_point_from_args(args: argparse.Namespace, red) -> tuple[float, float]:
    """``(theta, rho)`` from ``--theta`` or ``--rho`` (eq:rhodef, either way).

    Parameters
    ----------
    args : argparse.Namespace
        Parsed options with ``theta`` and ``rho`` (one of them set).
    red : ModalReduction
        The reduction that converts between them.

    Returns
    -------
    (float, float)

    Raises
    ------
    ParameterError
        Neither is given, ``--theta`` < 0, or ``--rho`` is not reached on the eigenvalue curve.
    """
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


def emit_summary(summary: dict[str, Any], as_json: bool) -> None:
    """Print a run's summary: sorted indented JSON, or ``key = value`` lines of its scalars.

    Parameters
    ----------
    summary : dict
        The summary (numpy values are made JSON-safe); nested dicts are left out of the
        text form.
    as_json : bool
        ``--json``.
    """
    from nes_repro._json import to_jsonable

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


def add_simulation_options(p: argparse.ArgumentParser, t_end: float) -> None:
    """The options of ``nes-repro simulate``'s runs: ``--t-end``, ``--dt``, ``--sample-dt``,
    ``--out`` and ``--force``.

    Parameters
    ----------
    p : argparse.ArgumentParser
    t_end : float
        The default horizon (slow time) of the subcommand.
    """
    p.add_argument(
        "--t-end", type=parse_number, default=t_end, help=f"horizon in slow time tau (default {t_end:g})"
    )
    p.add_argument(
        "--dt", type=parse_number, default=0.05, help="RK4 step in the native fast time (default 0.05)"
    )
    p.add_argument(
        "--sample-dt",
        type=parse_number,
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

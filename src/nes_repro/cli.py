"""Command line: ``nes-repro predict | simulate | limit | design``.

Errors in the input exit with status 2 and one line on stderr naming the option and
its value; no traceback.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from typing import Any, Sequence

from .model import ParameterError, WingParameters, wing_nes, wing_primary

__all__ = ["main", "build_parser"]


class _Parser(argparse.ArgumentParser):
    """ArgumentParser whose errors are one line (status 2)."""

    def error(self, message: str) -> None:  # noqa: D401 - argparse API
        self.exit(2, f"nes-repro: error: {message}\n")


def _num(value: str) -> float:
    try:
        return float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"invalid number: {value!r}") from None


def require(name: str, value: float | None, *, positive: bool = False,
            nonnegative: bool = False) -> None:
    """Raise :class:`ParameterError` naming the option ``name`` if ``value`` is bad."""
    if value is None:
        return
    if not math.isfinite(value):
        raise ParameterError(f"{name} must be finite, got {value}")
    if positive and value <= 0:
        raise ParameterError(f"{name} must be > 0, got {value}")
    if nonnegative and value < 0:
        raise ParameterError(f"{name} must be >= 0, got {value}")


def add_wing_options(p: argparse.ArgumentParser, *, operating_point: bool = True) -> None:
    """Options shared by the wing-based subcommands (eq:airfoilpar, eq:NESpar)."""
    p.add_argument("--eps", type=_num, default=0.005, help="small parameter (default 0.005)")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--zeta-h", type=_num, default=None, help="NES damping zeta_h (default 0.25)")
    g.add_argument("--mu", type=_num, default=None, help="mu = zeta_h/omega (eq:parammualp)")
    p.add_argument("--xi-h", type=_num, default=5.0, help="NES cubic stiffness (default 5)")
    p.add_argument("--delta", type=_num, default=-0.8, help="NES offset (default -0.8)")
    p.add_argument("--mh", type=_num, default=1.0, help="rescaled NES mass (default 1)")
    p.add_argument("--coupling", choices=("lagrangian", "paper_eq"), default="lagrangian",
                   help="sign of the NES force in the pitch equation (docs/errata.md)")
    if operating_point:
        h = p.add_mutually_exclusive_group()
        h.add_argument("--theta", type=_num, default=None, help="reduced flow speed Theta")
        h.add_argument("--rho", type=_num, default=None, help="rho (eq:rhodef)")
    p.add_argument("--json", action="store_true", help="print JSON")


def wing_from_args(args: argparse.Namespace, params: WingParameters | None = None):
    """Build (primary, nes, reduction) of the wing from parsed options."""
    from .reduction import hopf_point, reduce_system

    require("--eps", args.eps, positive=True)
    require("--xi-h", args.xi_h, positive=True)
    require("--mh", args.mh, positive=True)
    require("--delta", args.delta)
    require("--zeta-h", args.zeta_h, nonnegative=True)
    require("--mu", args.mu, positive=True)
    for opt in ("theta", "rho"):
        require(f"--{opt}", getattr(args, opt, None))
    primary = wing_primary(params)
    th = hopf_point(primary)
    zeta = args.zeta_h
    if args.mu is not None:
        from .reduction import critical_eigenpair

        zeta = args.mu * critical_eigenpair(primary, th)[0].imag
    if zeta is None:
        zeta = 0.25
    nes = wing_nes(args.eps, zeta, xi_h=args.xi_h, m_h=args.mh, delta=args.delta,
                   coupling=args.coupling)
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


def _cmd_predict(args: argparse.Namespace) -> int:
    from .predict import predict

    primary, nes, red = wing_from_args(args)
    out = predict(primary, nes, sigma=args.theta, rho=args.rho, reduction=red)
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        _print_table(out)
    return 0


def _cmd_check_claims(args: argparse.Namespace) -> int:
    from pathlib import Path

    from .claims import check_verdicts

    if not Path(args.file).is_file():
        raise ParameterError(f"claims file {args.file!r} does not exist (run the pipeline first)")
    bad = check_verdicts(args.file)
    for line in bad:
        print(f"claim mismatch: {line}", file=sys.stderr)
    n = len(__import__("json").loads(Path(args.file).read_text()))
    print(f"claims: {n - len(bad)} passed, {len(bad)} failed")
    return 1 if bad else 0


def build_parser() -> argparse.ArgumentParser:
    """The ``nes-repro`` argument parser with every subcommand registered."""
    parser = _Parser(prog="nes-repro", description=__doc__.splitlines()[0])
    from . import __version__

    parser.add_argument("--version", action="version", version=f"nes-repro {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    p = sub.add_parser("predict", help="every analytic prediction at one point (wing)")
    add_wing_options(p)
    p.set_defaults(func=_cmd_predict)
    c = sub.add_parser("check-claims", help="fail unless every claim has its expected verdict")
    c.add_argument("file", nargs="?", default="results/claims.json")
    c.set_defaults(func=_cmd_check_claims)
    try:
        from .engine_cli import add_limit_parser, add_simulate_parser
    except ImportError:  # pragma: no cover - engine not installed in this tree
        pass
    else:
        add_simulate_parser(sub)
        add_limit_parser(sub)
    try:
        from .design import add_design_parser
    except ImportError:  # pragma: no cover
        pass
    else:
        add_design_parser(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``nes-repro`` console script."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except ParameterError as err:
        print(f"nes-repro: error: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())

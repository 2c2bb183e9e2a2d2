"""``nes-repro predict``: every analytic prediction of one operating point."""

from __future__ import annotations

import argparse
import json

from nes_repro.cli.common import add_wing_options, print_table, wing_from_args

__all__ = ["add_predict_parser"]


def add_predict_parser(sub: argparse._SubParsersAction) -> None:
    """Register ``nes-repro predict`` (the wing's options, eq:airfoilpar and eq:NESpar)."""
    p = sub.add_parser("predict", help="every analytic prediction at one point (wing)")
    add_wing_options(p)
    p.set_defaults(func=_cmd_predict)


def _cmd_predict(args: argparse.Namespace) -> int:
    from nes_repro.model.structure import check_light_nes
    from nes_repro.theory.equations import number_refs
    from nes_repro.theory.predict import predict

    primary, nes, red = wing_from_args(args)
    check_light_nes(primary, nes.A, nes.eps, nes.mass)
    out = predict(primary, nes, sigma=args.theta, rho=args.rho, reduction=red).to_json()
    # the messages name equations by label and by their number in the paper
    out["warnings"] = [number_refs(w) for w in out["warnings"]]
    out["reasons"] = {k: number_refs(v) for k, v in out["reasons"].items()}
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        # the reasons are repeated in the warnings printed after the table
        print_table({k: v for k, v in out.items() if k != "reasons"})
    return 0

"""``nes-repro design``: the argparse parser, the printed summary and the command."""

from __future__ import annotations

import argparse
import json
import os
from typing import Any

from nes_repro.cli.common import _num, add_force_option, require
from nes_repro.design.optimise import design_structure
from nes_repro.design.report import _complex_str, write_design_json, write_design_pdf
from nes_repro.model.structure_file import load_structure
from nes_repro.model.structure_spec import check_mu_range

__all__ = [
    "add_design_parser",
]


# --------------------------------------------------------------------------------------
# Command line
# --------------------------------------------------------------------------------------


def _summary_rows(r: dict[str, Any]) -> list[tuple[str, Any]]:
    """Rows of the printed summary: theory, simulation and the answer, each under its source."""
    p = r["parameter_name"]
    rows: list[tuple[str, Any]] = [
        (f"{p}_Hopf", r["sigma_hopf"]),
        ("omega", r["omega"]),
        ("a", _complex_str(r["a_re"], r["a_im"])),
        ("b", _complex_str(r["b_re"], r["b_im"])),
        ("coupling", r["coupling"]),
        ("-- theory", "eq:laidNES, eq:defNewrhoml"),
        ("mu_star", r["mu_star"]),
        ("mu0_opt", r["mu0_opt"]),
        ("rho0_U_max", r["rho0_U_max"]),
        ("mu_eps_opt", r["mu_eps_opt"]),
        ("optimum", r["optimum"]),
        ("mu_theory", r["mu_theory"]),
        ("rho_eps_U_max", r["rho_eps_U_max"]),
        (f"{p}_limit", r["sigma_limit"]),
        (f"{p}_margin", r["sigma_margin"]),
        ("margin_percent", r["sigma_margin_percent"]),
        ("paper_mechanism", r.get("paper_mechanism")),
    ]
    so = r.get("simulated_optimum")
    if so:
        rows += [
            ("-- simulation", "full order, maximum over mu"),
            ("mu_sim_opt", so.get("mu")),
            ("mu_bracket", "[" + ", ".join(f"{x:.4g}" for x in so["mu_bracket"]) + "]"),
            ("limit_searches", so["n_limits"]),
            ("simulations", so["n_simulations"]),
            ("time_s", round(so["wall_s"], 1)),
            ("stopped", so["stopped"]),
        ]
    elif r.get("validated"):
        rows += [
            ("-- simulation", "full order at mu_theory"),
            ("rho_limit_sim", r.get("rho_limit_sim")),
            (f"{p}_limit_sim", r.get("sigma_limit_sim")),
            ("verdict", (r.get("validation") or {}).get("verdict")),
        ]
    rows += [
        ("-- answer", r.get("limit_source") or "none"),
        ("mu_design", r["mu_design"]),
        ("zeta_h", r["zeta_h"]),
        ("c_h_tilde", r["c_h_tilde"]),
        ("rho_limit_answer", r.get("rho_limit_answer")),
        ("+- rho", r.get("rho_limit_answer_uncertainty")),
        (f"{p}_limit_answer", r.get("sigma_limit_answer")),
        (f"{p}_margin_answer", r.get("sigma_margin_answer")),
        ("margin_%_answer", r.get("sigma_margin_percent_answer")),
    ]
    return rows


def _print_summary(r: dict[str, Any]) -> None:
    for k, v in _summary_rows(r):
        if isinstance(v, float):
            v = f"{v:.10g}"
        if k.startswith("-- "):
            print(f"{k} ({v})")
        else:
            print(f"{k:>18} = {v}")
    for w in r["warnings"]:
        print(f"warning: {w}")


def _cmd_design(args: argparse.Namespace) -> int:
    require("--eps", args.eps, positive=True, below=1.0)
    require("--xi-h", args.xi_h, positive=True, magnitude=True)
    require("--mh", args.mh, positive=True, magnitude=True)
    mu_range = None
    if args.mu_range is not None:
        mu_range = check_mu_range(args.mu_range, "--mu-range")
    spec = load_structure(args.system)
    result = design_structure(
        spec,
        args.eps,
        m_h=args.mh,
        xi_h=args.xi_h,
        mu_range=mu_range,
        validate=args.validate,
        validation_options={"force": args.force, "progress": args.progress},
    )
    stem = f"design_{spec.name}"
    json_path = os.path.join(args.out, stem + ".json")
    pdf_path = os.path.join(args.out, stem + ".pdf")
    result["outputs"] = {"json": json_path, "pdf": pdf_path}
    write_design_json(result, json_path)
    write_design_pdf(result, pdf_path)
    if args.json:
        print(json.dumps(result, indent=2))
    else:
        _print_summary(result)
        print(f"wrote {pdf_path} and {json_path}")
    return 0


def add_design_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Register ``nes-repro design`` on an argparse subparsers object."""
    p = subparsers.add_parser(
        "design",
        help="optimal NES for a structure file (Hopf point, a, b, mu_opt, limits)",
        description="Design the NES of a structure file: Hopf point, slow-flow "
        "coefficients, zeroth-order and eps-corrected mitigation limits against "
        "mu, optimal NES damping; --validate adds full-order simulations.",
    )
    p.add_argument(
        "--system", required=True, metavar="FILE", help="structure YAML (see docs/design.md, config/systems/)"
    )
    p.add_argument("--eps", required=True, type=_num, metavar="E", help="small parameter")
    p.add_argument(
        "--mu-range",
        nargs=2,
        type=_num,
        metavar=("LO", "HI"),
        default=None,
        help="search interval of mu inside (0, 1/sqrt(3))",
    )
    p.add_argument(
        "--xi-h", type=_num, default=None, help="NES cubic stiffness k_h (default: the file's nes.xi_h)"
    )
    p.add_argument(
        "--mh", type=_num, default=None, help="rescaled NES mass m_h (default: the file's nes.m_h)"
    )
    p.add_argument(
        "--validate",
        action="store_true",
        help="full-order simulations of the mitigation limit at the optimum",
    )
    p.add_argument(
        "--progress",
        action=argparse.BooleanOptionalAction,
        default=None,
        help="--validate: progress bar on stderr (default: only on a terminal)",
    )
    add_force_option(p)
    p.add_argument("--json", action="store_true", help="print the JSON result")
    p.add_argument(
        "--out",
        default=os.path.join("results", "design"),
        metavar="DIR",
        help="output directory of design_<name>.pdf/.json (default results/design)",
    )
    p.set_defaults(func=_cmd_design)
    return p

"""``nes-repro design``: the argparse parser, the printed summary and the command."""

from __future__ import annotations

import argparse
import json
import os
from typing import Any

import numpy as np

from nes_repro._atomic import atomic_files, check_writable_dir
from nes_repro.cli.common import add_force_option, parse_number, require
from nes_repro.design.optimise import design_structure
from nes_repro.design.options import DesignOptions
from nes_repro.design.placement import N_PLACEMENTS, mass_curve, parse_vary, placement_map, placement_values
from nes_repro.design.report import complex_str, write_design_json, write_design_pdf
from nes_repro.design.report_map import write_map_pdf
from nes_repro.model.errors import ParameterError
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
        ("a", complex_str(r["a_re"], r["a_im"])),
        ("b", complex_str(r["b_re"], r["b_im"])),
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
    tv = r.get("theory_validation")
    if tv:
        rows += [("theory_at_mu_theory", f"simulated {tv['rho_simulated']:.6g}: {tv['verdict']}")]
    rows += [("theory_holds", r.get("theory_holds"))]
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
    if r.get("sigma_limit_answer_note"):
        rows.append((f"{p}_limit_note", r["sigma_limit_answer_note"]))
    return rows


def _verdict_line(val: dict[str, Any]) -> str:
    """``validation at mu = ...: simulated ... vs predicted ...: verdict (at dt = ...)``."""

    def g(x: Any) -> str:
        return "none" if x is None else f"{x:.6g}"

    at = f" (at dt = {val['dt']:.4g})" if val.get("dt") is not None else ""
    return (
        f"validation at mu = {val['mu']:.4g}: simulated rho {g(val.get('rho_simulated'))} vs predicted "
        f"{g(val.get('rho_predicted'))}: {val['verdict']}{at}"
    )


def _simulation_lines(r: dict[str, Any]) -> list[str]:
    """What the simulations found: the step, the validation's verdict, the convergence."""
    lines = []
    st = r.get("step")
    if st:
        why = (
            "given"
            if st["source"] == "given"
            else f"1/{1 / st['fraction']:.3g} of the fastest period 2 pi/{st['omega_fastest']:.4g}"
        )
        lines.append(f"step: dt = {st['dt']:.4g} ({why})")
    # the verdicts on the theory: the refuting one at mu_theory, then the answer's at mu_design
    for val in (r.get("theory_validation"), r.get("validation")):
        if val and val.get("verdict"):
            lines.append(_verdict_line(val))
    c = r.get("convergence")
    if c and c.get("converged") is not None:
        levels = ", ".join(
            f"dt {lv['dt']:.4g}: rho {lv['rho']:.6g}" for lv in c["levels"] if lv["rho"] is not None
        )
        state = f"converged at dt = {c['dt']:.4g}" if c["converged"] else f"NOT converged ({c['reason']})"
        lines.append(f"convergence: {state} [{levels}]")
    return lines


def _print_summary(r: dict[str, Any]) -> None:
    for k, v in _summary_rows(r):
        if isinstance(v, float):
            v = f"{v:.10g}"
        if k.startswith("-- "):
            print(f"{k} ({v})")
        else:
            print(f"{k:>18} = {v}")
    for line in _simulation_lines(r):
        print(line)
    for w in r["warnings"]:
        print(f"warning: {w}")


def _parse_vary(text: str) -> tuple[str, float, float]:
    """``NAME=LO:HI`` of ``--vary`` (:func:`~nes_repro.design.placement.parse_vary`, named as the option)."""
    try:
        return parse_vary(text)
    except ParameterError as err:
        raise ParameterError(f"--{err}") from None


def _write(result: dict[str, Any], out_dir: str, stem: str, pdf_writer: Any) -> tuple[str, str]:
    json_path = os.path.join(out_dir, stem + ".json")
    pdf_path = os.path.join(out_dir, stem + ".pdf")
    result["outputs"] = {"json": json_path, "pdf": pdf_path}
    # the JSON and the PDF are one answer: both appear, or neither changes
    with atomic_files([json_path, pdf_path]) as tmp:
        write_design_json(result, tmp[json_path])
        pdf_writer(result, tmp[pdf_path])
    return json_path, pdf_path


def _print_sweep(m: dict[str, Any], p: str) -> None:
    """One line per cell of a map or mass curve, then the recommendation."""
    name = m["parameter"]
    print(f"{name:>10} {'source':>10} {'mu':>8} {'rho':>9} {'+-':>8} {p + '_limit':>12} {'margin_%':>9}")
    for c in m["cells"]:
        if c["source"] == "no design":
            print(f"{c['value']:>10.4g} {'no design':>10}  {c['error']}")
            continue
        vals = [
            c["mu_design"],
            c["rho_limit_answer"],
            c["rho_limit_answer_uncertainty"],
            c["sigma_limit_answer"],
            c["sigma_margin_percent_answer"],
        ]
        txt = [f"{v:.4g}" if v is not None else "--" for v in vals]
        print(
            f"{c['value']:>10.4g} {c['source']:>10} {txt[0]:>8} {txt[1]:>9} {txt[2]:>8} "
            f"{txt[3]:>12} {txt[4]:>9}"
        )
    b = m["best"]
    cells = "cell" if m["n_theory"] == 1 else "cells"
    print(
        f"{m['n_theory']} {cells} from theory, {m['n_simulated']} simulated: {m['n_limits']} limit searches, "
        f"{m['n_simulations']} runs, {m['wall_s']:.1f} s"
    )
    if b is None:
        theory_only = m["cells"] and all(c["source"] == "theory" for c in m["cells"])
        why = (
            "the paper's mechanism fails in every cell, and --theory-only keeps the map from "
            "simulating: drop it for the simulated limits"
            if theory_only
            else "no cell has a limit"
        )
        print(f"best: none ({why})")
        return
    print(
        f"best: {name} = {b['value']:.6g}, mu = {b['mu_design']:.6g} ({b['limit_source']}): rho = "
        f"{b['rho_limit_answer']:.6g}, {p}_limit = {b['sigma_limit_answer']:.6g}, "
        f"margin {b['sigma_margin_percent_answer']:.4g} %"
    )
    conv = b.get("convergence")
    if conv is not None:
        rerun = "--" if conv["rho_check"] is None else f"{conv['rho_check']:.6g}"
        verdict = "converged" if conv["converged"] else "NOT converged: check it with nes-repro design there"
        print(
            f"best, rerun at half the step (dt {conv['dt']:.4g} -> {conv['dt_check']:.4g}): rho = {rerun}, "
            f"{verdict}"
        )
    for w in m.get("warnings", []):
        print(f"warning: {w}")


def _cmd_sweep(args: argparse.Namespace, spec: Any, kw: dict[str, Any], opts: dict[str, Any]) -> int:
    """``--vary`` or ``--eps-range``."""
    if args.vary is not None:
        name, lo, hi = _parse_vary(args.vary)
        vals = placement_values(spec, name, lo, hi, args.n_vary)
        m = placement_map(spec, args.eps, name, vals, opts, **kw)
        stem = f"design_{spec.name}_vary_{name}"
    else:
        lo, hi = args.eps_range
        require("--eps-range LO", lo, positive=True, below=1.0)
        require("--eps-range HI", hi, positive=True, below=1.0)
        if not lo < hi:
            raise ParameterError(f"--eps-range {lo} {hi}: expected LO < HI")
        m = mass_curve(spec, [float(x) for x in np.geomspace(lo, hi, args.n_vary)], opts, **kw)
        stem = f"design_{spec.name}_mass"
    m["system"] = spec.name
    m["warnings"] = []
    b = m["best"]
    ends = (m["cells"][0]["value"], m["cells"][-1]["value"]) if m["cells"] else ()
    if m["kind"] == "placement" and b is not None and b["value"] in ends:  # more mass always helps
        m["warnings"].append(f"the best {m['parameter']} is at the end of the range searched: widen it")
    json_path, pdf_path = _write(m, args.out, stem, lambda r, path: write_map_pdf(r, path, spec.name))
    if args.json:
        print(json.dumps(m, indent=2))
    else:
        _print_sweep(m, spec.primary.parameter_name)
        print(f"wrote {pdf_path} and {json_path}")
    return 0


def _cmd_design(args: argparse.Namespace) -> int:
    if args.eps is None and args.eps_range is None:
        raise ParameterError("--eps is required (or --eps-range LO HI for the mass curve)")
    if args.vary is not None and args.eps_range is not None:
        raise ParameterError("--vary and --eps-range: give one of them")
    # an option is honoured or refused, never ignored
    if args.eps_range is not None and args.eps is not None:
        raise ParameterError("--eps and --eps-range: give one of them (--eps-range sets every eps)")
    if args.validate and (args.vary is not None or args.eps_range is not None):
        raise ParameterError(
            "--validate applies to one design: a map's cells are simulated where the theory fails; "
            "run design --validate at the value the map chose"
        )
    require("--eps", args.eps, positive=True, below=1.0)
    require("--xi-h", args.xi_h, positive=True, magnitude=True)
    require("--mh", args.mh, positive=True, magnitude=True)
    if not (isinstance(args.n_vary, int) and 2 <= args.n_vary <= 200):
        raise ParameterError(f"--n-vary must be an integer in [2, 200], got {args.n_vary}")
    mu_range = None
    if args.mu_range is not None:
        mu_range = check_mu_range(args.mu_range, "--mu-range")
    spec = load_structure(args.system)
    try:  # before the work: a folder that cannot be written is said now, not after minutes
        check_writable_dir(args.out, "--out")
    except ValueError as err:
        raise ParameterError(str(err)) from None
    kw = {"m_h": args.mh, "xi_h": args.xi_h, "mu_range": mu_range}
    opts = {"force": args.force, "progress": args.progress}
    if args.dt is not None:
        require("--dt", args.dt, positive=True, magnitude=True)
        opts["dt"] = args.dt
    optimise = "theory" if args.theory_only else "auto"
    if args.vary is not None or args.eps_range is not None:
        return _cmd_sweep(args, spec, {**kw, "optimise": optimise}, opts)
    options = DesignOptions.from_mapping(opts)
    result = design_structure(
        spec, args.eps, validate=args.validate, options=options, optimise=optimise, **kw
    ).to_json()
    json_path, pdf_path = _write(result, args.out, f"design_{spec.name}", write_design_pdf)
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
    p.add_argument(
        "--eps", type=parse_number, metavar="E", default=None, help="NES mass ratio (small parameter)"
    )
    p.add_argument(
        "--vary",
        metavar="NAME=LO:HI",
        default=None,
        help="map the limit over a placement parameter of the file x mu and recommend the best",
    )
    p.add_argument(
        "--eps-range",
        nargs=2,
        type=parse_number,
        metavar=("LO", "HI"),
        default=None,
        help="the limit at the optimal mu against the mass ratio eps (geometric grid)",
    )
    p.add_argument(
        "--n-vary",
        type=int,
        default=N_PLACEMENTS,
        help=f"points of --vary / --eps-range (default {N_PLACEMENTS})",
    )
    p.add_argument(
        "--theory-only",
        action="store_true",
        help="never simulate the optimum (the theory's optimum even where its mechanism fails)",
    )
    p.add_argument(
        "--mu-range",
        nargs=2,
        type=parse_number,
        metavar=("LO", "HI"),
        default=None,
        help="search interval of mu inside (0, 1/sqrt(3))",
    )
    p.add_argument(
        "--xi-h",
        type=parse_number,
        default=None,
        help="NES cubic stiffness k_h (default: the file's nes.xi_h)",
    )
    p.add_argument(
        "--mh", type=parse_number, default=None, help="rescaled NES mass m_h (default: the file's nes.m_h)"
    )
    p.add_argument(
        "--validate",
        action="store_true",
        help="full-order simulations of the mitigation limit at the optimum",
    )
    p.add_argument(
        "--dt",
        type=parse_number,
        default=None,
        help="RK4 step of the full-order runs, in the file's time unit (default: 0.05 x 2^k, between "
        "1/80 and 1/40 of the fastest period the runs meet; 0.05 for the wing)",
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

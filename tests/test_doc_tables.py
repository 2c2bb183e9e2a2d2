"""Rows of the benchmark tables in docs/design.md, recomputed: the docs show what the code gives.

The whole tables take minutes (their commands are in the docs); one cheap row of each is
rerun here and must appear in the docs byte for byte (the runs are deterministic).
"""

import importlib.util
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DESIGN_MD = (ROOT / "docs" / "design.md").read_text(encoding="utf-8")


def _benchmark(name):
    spec = importlib.util.spec_from_file_location(name, ROOT / "benchmarks" / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.slow
def test_textbook_table_wing_row_is_what_the_benchmark_prints():
    row = _benchmark("design_textbook")._row("wing", None, 0.005)
    assert row in DESIGN_MD.splitlines()


@pytest.mark.slow
def test_hoffmann_numbers_in_the_docs_are_the_design_tool_s():
    from nes_repro.design import design_structure
    from nes_repro.model.structure_file import load_structure

    r = design_structure(load_structure(ROOT / "config" / "systems" / "hoffmann.yaml"), 0.005)
    so = r.simulated_optimum
    text = (
        f"mu = {r.mu_design:.4f}, rho = {r.rho_limit_answer:.3f} +- "
        f"{r.rho_limit_answer_uncertainty:.3f} (`mu_f` = {r.sigma_limit_answer:.4f}, a margin of\n"
        f"{r.sigma_margin_answer:.4f} = {r.sigma_margin_percent_answer:.2f} %), from "
        f"{so['n_limits']} limit searches ({so['n_simulations']} runs"
    )
    assert text in DESIGN_MD
    reason = r.paper_mechanism_reason
    ratio = re.search(r"another eigenvalue lies only ([0-9.]+) eps omega", reason)
    assert f"another eigenvalue lies only {ratio.group(1)} eps omega" in DESIGN_MD
    drift = re.search(r"moves the limit by ([-+0-9.]+%)", reason)
    assert f"moves the limit by {drift.group(1)}" in DESIGN_MD

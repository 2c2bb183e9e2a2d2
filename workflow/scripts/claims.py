"""Reproduction check: measure every claim of config/claims.yaml, write claims.json + REPORT.md."""

from nes_repro.claims.registry import ClaimInputs
from nes_repro.claims.report import evaluate_claims, load_registry, write_report
from nes_repro.pipeline.config import logged

with logged(snakemake.log[0]) as log:  # noqa: F821
    inp = snakemake.input  # noqa: F821
    keys = ("model", "limits", "optimal_damping", "law05", "fig04", "fig05", "jump_scaling")
    paths = {k: getattr(inp, k) for k in keys} | {"sweeps": list(inp.sweeps)}
    results = evaluate_claims(load_registry(inp.registry), ClaimInputs(paths))
    for r in results:
        log.info("%s: %s (expected %s) %s", r["id"], r["verdict"], r["expected_verdict"], r["measured"])
    profile = "quick" if snakemake.config["fig06"]["n_mu_sim"] < 10 else "full"  # noqa: F821
    write_report(results, snakemake.output.json, snakemake.output.report, profile)  # noqa: F821

"""Reproduction check: measure every claim of config/claims.yaml, write claims.json + REPORT.md."""

from nes_repro.claims.registry import INPUT_FILES, ClaimInputs
from nes_repro.claims.report import evaluate_claims, load_registry, write_report
from nes_repro.pipeline.config import logged

with logged(snakemake.log[0]) as log:  # noqa: F821
    inp = snakemake.input  # noqa: F821
    paths = {k: getattr(inp, k) for k in INPUT_FILES if k != "sweeps"} | {"sweeps": list(inp.sweeps)}
    # the quick profile (CI) simulates 4 mu; the registry records its expected verdicts apart
    profile = "quick" if snakemake.config["fig06"]["n_mu_sim"] < 10 else "full"  # noqa: F821
    results = evaluate_claims(load_registry(inp.registry), ClaimInputs(paths), profile)
    for r in results["claims"]:
        log.info("%s: %s (expected %s) %s", r["id"], r["verdict"], r["expected_verdict"], r["summary"])
    write_report(results, snakemake.output.json, snakemake.output.report)  # noqa: F821

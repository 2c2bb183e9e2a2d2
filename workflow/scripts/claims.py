"""Reproduction check: measure every claim of config/claims.yaml, write claims.json + REPORT.md."""

import os

from nes_repro.claims.registry import INPUT_FILES, ClaimInputs
from nes_repro.claims.report import evaluate_claims, load_registry, write_report
from nes_repro.claims.run_config import describe_config, shipped_configs, shown_files
from nes_repro.pipeline.job import logged

with logged(snakemake.log[0]) as log:  # noqa: F821
    inp = snakemake.input  # noqa: F821
    paths = {k: getattr(inp, k) for k in INPUT_FILES if k != "sweeps"} | {"sweeps": list(inp.sweeps)}
    # the configuration that ran, against the shipped ones: it picks the expected verdicts
    # (the quick profile, 4 simulated mu, has its own where they differ) and heads the report
    cfg = describe_config(
        snakemake.config,  # noqa: F821
        shipped_configs(inp.shipped_full, inp.shipped_quick),
        # named relative to the repository (workflow/scripts/..): the same in any output root
        shown_files(snakemake.params.configfiles, os.path.dirname(os.path.dirname(snakemake.scriptdir))),  # noqa: F821
    )
    results = evaluate_claims(load_registry(inp.registry), ClaimInputs(paths), config=cfg)
    for r in results["claims"]:
        log.info(
            "%s: %s (expected %s) %s",
            r["id"],
            r["verdict"],
            r["expected_verdict"],
            r.get("summary", r.get("reason")),
        )
    write_report(results, snakemake.output.json, snakemake.output.report)  # noqa: F821

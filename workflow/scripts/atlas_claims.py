"""Atlas claims (beyond the paper): measure config/claims_atlas.yaml on the merged atlas."""

from nes_repro.claims.atlas import evaluate_atlas_claims, load_atlas_registry, write_atlas_report
from nes_repro.pipeline.io import read_dataset
from nes_repro.pipeline.job import logged

cfg = snakemake.config  # noqa: F821
with logged(snakemake.log[0]) as log:  # noqa: F821
    inp = snakemake.input  # noqa: F821
    results = evaluate_atlas_claims(
        load_atlas_registry(inp.registry), read_dataset(inp.atlas), cfg["atlas"]["claims"]
    )
    for r in results:
        log.info("%s: %s (expected %s) %s", r["id"], r["verdict"], r["expected_verdict"], r["measured"])
    profile = "quick" if cfg["atlas"]["n_eps"] < 10 else "full"
    write_atlas_report(results, snakemake.output.json, snakemake.output.report, profile)  # noqa: F821

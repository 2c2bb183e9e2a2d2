# nes-repro: rebuild every figure of Bergeot (2021) from the equations.
#   snakemake --cores 2                      # everything (config/config.yaml)
#   snakemake --cores 2 --profile profiles/quick
#   snakemake --cores 2 atlas                # validity atlas over (eps, mu), beyond the paper
#   snakemake figures/fig05_slow_flow_scaling_law.pdf   # one figure and what it needs

from pathlib import Path


configfile: "config/config.yaml"


# Every output (results/, logs/, figures/, docs/figures/, REPORT.md) goes under the output root:
# "." for the full configuration, whose files are the published ones; a side build (the quick
# profile) has its own, so that it never overwrites them. Repository files (code, config,
# structure files) are read from the repository (REPO).
REPO = Path(workflow.basedir)


workdir: config.get("output_root", ".")


include: "workflow/rules/common.smk"
include: "workflow/rules/model.smk"
include: "workflow/rules/analytics.smk"
include: "workflow/rules/sweeps.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/claims.smk"
include: "workflow/rules/atlas.smk"
include: "workflow/rules/design.smk"


rule all:
    input:
        expand("figures/{fig}.pdf", fig=FIGURES),
        CLAIMS_OUTPUTS,
        DESIGN_MAP_OUTPUTS,


rule atlas:
    input:
        atlas_budget,
        ATLAS_OUTPUTS,

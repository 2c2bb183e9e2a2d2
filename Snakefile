# nes-repro: rebuild every figure of Bergeot (2021) from the equations.
#   snakemake --cores 2                      # everything (config/config.yaml)
#   snakemake --cores 2 --profile profiles/quick
#   snakemake --cores 2 atlas                # validity atlas over (eps, mu), beyond the paper
#   snakemake figures/fig05_slow_flow_scaling_law.pdf   # one figure and what it needs

configfile: "config/config.yaml"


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

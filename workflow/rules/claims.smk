# Stage 5: the reproduction check: every claim of the registry measured on the intermediates.

CLAIMS_OUTPUTS = ["results/claims.json", "REPORT.md"]


CLAIMS_DATA = {
    "fold_passage": "results/claims/fold_passage.nc",
    "fig04_theory": "results/claims/fig04_theory.nc",
    "fig04_nespar": "results/claims/fig04_nespar.nc",
    "paired_runs": "results/claims/paired_runs.nc",
    "smr_bound": "results/claims/smr_bound.nc",
    "eps_terms": "results/claims/eps_terms.nc",
    "se2_bound": "results/claims/se2_bound.nc",
    "slow_parts": "results/claims/slow_parts.nc",
    "limit_regimes": "results/claims/limit_regimes.nc",
}

# the Fig. 6 sweeps the claims data reads: the slow-flow and full-order limit bands
CLAIMS_DATA_SWEEPS = [
    f"results/sweeps/limits_{system}_eps{eps_tag(e)}.nc"
    for system, key in (("slow", "eps_terms"), ("full", "limit_regimes"))
    for e in config["claims_data"][key]["eps"]
]


rule claims_data:
    """Data the claims need and no figure does (nes_repro.claims.data)."""
    input:
        code("claims_data"),
        kernel="results/engine_kernel.txt",  # it simulates: the kernel compiled once, first
        sweeps=CLAIMS_DATA_SWEEPS,
    output:
        **CLAIMS_DATA,
    params:
        cfg=cfg_of("wing", "nes", "fig04", "fig05", "search", "claims_data"),
    log:
        "logs/claims_data.log",
    benchmark:
        "benchmarks/results/claims_data.tsv"
    script:
        "../scripts/claims_data.py"


rule claims:
    input:
        code("claims"),
        engine="results/engine_kernel.txt",  # its code imports the engine (it does not simulate)
        registry=REPO / "config/claims.yaml",
        shipped_full=REPO / "config/config.yaml",
        shipped_quick=REPO / "config/quick.yaml",
        model="results/model/wing_reduction.nc",
        limits="results/analytics/mitigation_limits.nc",
        optimal_damping="results/analytics/optimal_damping.nc",
        law05="results/analytics/scaling_law_fig05.nc",
        theta_rho="results/analytics/theta_rho.nc",
        normal_form="results/sims/normal_form.nc",
        fig04="results/sims/fig04_regimes.nc",
        fig05="results/sims/fig05_slow_flow.nc",
        jump_scaling="results/sims/jump_scaling.nc",
        sweeps=SWEEP_FILES,
        **CLAIMS_DATA,
        # the report links the PDFs, it does not read them: built first, not rerun with them
        figures=[ancient(f) for f in expand("figures/{fig}.pdf", fig=FIGURES)],
    output:
        json=report("results/claims.json", category="Claims"),
        report=report("REPORT.md", category="Claims"),
    params:
        cfg=cfg_of(*config.keys()),
        # the config files merged, in Snakemake's order: the Snakefile's, then --configfile's
        # (relative to the repository: `--configfile config/config.yaml` names the same file)
        configfiles=list(dict.fromkeys(repo_relative(f) for f in ["config/config.yaml", *workflow.overwrite_configfiles])),
    log:
        "logs/claims.log",
    benchmark:
        "benchmarks/results/claims.tsv"
    script:
        "../scripts/claims.py"

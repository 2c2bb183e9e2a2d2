# Validity atlas over (eps, mu), beyond the paper: `snakemake --cores 2 atlas` (not part of `all`).
# One job per (system, eps) so that a cluster spreads the searches; the merge adds the
# predictions, the relative errors with their uncertainty and the optimal-mu curves.
from nes_repro.pipeline.atlas import atlas_eps_grid
from nes_repro.pipeline.atlas import eps_tag as atlas_eps_tag

ATLAS_EPS = atlas_eps_grid(config["atlas"]["eps_min"], config["atlas"]["eps_max"], config["atlas"]["n_eps"])
ATLAS_CHUNKS = [
    f"results/atlas/limits_{system}_eps{atlas_eps_tag(e)}.nc"
    for system in config["atlas"]["systems"]
    for e in ATLAS_EPS
]
ATLAS_OUTPUTS = (
    [f"figures/{f}.pdf" for f in ATLAS_FIGURES]
    + [f"figures/data/{f}.csv" for f in ATLAS_FIGURES]
    + [f"docs/figures/{f}.png" for f in ATLAS_FIGURES]
    + ["results/atlas/claims.json", "results/atlas/REPORT_atlas.md"]
)
# What the simulations read: editing the claims block must not rerun them.
ATLAS_SIM_CFG = cfg_of("wing", "nes", "search", "atlas.mu_min", "atlas.n_mu", "atlas.mu_margin")
ATLAS_MERGE_CFG = cfg_of(
    "nes.xi_h", *(f"atlas.{k}" for k in ("eps_min", "eps_max", "n_eps", "mu_min", "n_mu", "mu_margin", "systems"))
)


def atlas_chunk_priority(wildcards):
    """The scheduler starts the longest chunks first (work_priority): the full order at
    eps = 5e-4 costs ~5000x the slow flow at eps = 0.2; started last, it would keep one core
    busy alone for minutes at the end of the atlas."""
    from nes_repro.pipeline.budget import search_seconds

    return work_priority(search_seconds(config, wildcards.system, wildcards.eps, config["atlas"]["n_mu"], HOPF_OMEGA))


rule atlas_chunk:
    input:
        code("atlas_chunk"),
        kernel="results/engine_kernel.txt",
    output:
        "results/atlas/limits_{system}_eps{eps}.nc",
    wildcard_constraints:
        system="slow|full",
    params:
        cfg=ATLAS_SIM_CFG,
    log:
        "logs/atlas_chunk_{system}_eps{eps}.log",
    benchmark:
        "benchmarks/results/atlas_chunk_{system}_eps{eps}.tsv"
    threads: 1
    priority: atlas_chunk_priority
    script:
        "../scripts/atlas_chunk.py"


rule atlas_merge:
    input:
        code("atlas_merge"),
        engine="results/engine_kernel.txt",  # its code imports the engine (it does not simulate)
        model="results/model/wing_reduction.nc",
        chunks=ATLAS_CHUNKS,
    output:
        "results/atlas/atlas.nc",
    params:
        cfg=ATLAS_MERGE_CFG,
    log:
        "logs/atlas_merge.log",
    benchmark:
        "benchmarks/results/atlas_merge.tsv"
    script:
        "../scripts/atlas_merge.py"


rule atlas_claims:
    input:
        code("atlas_claims"),
        engine="results/engine_kernel.txt",  # its code imports the engine (it does not simulate)
        registry=REPO / "config/claims_atlas.yaml",
        atlas="results/atlas/atlas.nc",
        figures=[ancient(f"figures/{f}.pdf") for f in ATLAS_FIGURES],  # linked, not read
    output:
        json=report("results/atlas/claims.json", category="Atlas"),
        report=report("results/atlas/REPORT_atlas.md", category="Atlas"),
    params:
        cfg=cfg_of("atlas"),
    log:
        "logs/atlas_claims.log",
    benchmark:
        "benchmarks/results/atlas_claims.tsv"
    script:
        "../scripts/atlas_claims.py"

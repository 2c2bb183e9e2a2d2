import re

# Stage 3: ODE simulations (the engine): Fig. 2, 4, 5 runs and the Fig. 6 limit sweeps.


# The engine's numba kernel is compiled once, before the simulation jobs, into the on-disk
# cache they all load (~0.3 s) -- otherwise every job started on a cold cache compiles it
# again, side by side (~6-10 s of CPU each).  Only a marker: a deleted cache costs time,
# never correctness (a job then compiles for itself).  The marker is kept (not temp): it is
# rebuilt only when the engine's source changes, which reruns its consumers anyway, so it
# never makes an unchanged simulation look out of date.
rule engine_kernel:
    input:
        code("engine_kernel"),
    output:
        "results/engine_kernel.txt",
    log:
        "logs/engine_kernel.log",
    benchmark:
        "benchmarks/results/engine_kernel.tsv"
    script:
        "../scripts/engine_kernel.py"


rule normal_form:
    input:
        code("normal_form"),
        kernel="results/engine_kernel.txt",
    output:
        "results/sims/normal_form.nc",
    params:
        cfg=cfg_of("fig02"),
    log:
        "logs/normal_form.log",
    benchmark:
        "benchmarks/results/normal_form.tsv"
    script:
        "../scripts/normal_form.py"


rule fig04_runs:
    input:
        code("fig04_runs"),
        kernel="results/engine_kernel.txt",
    output:
        "results/sims/fig04_regimes.nc",
    params:
        cfg=cfg_of("wing", "nes", "fig04"),
    log:
        "logs/fig04_runs.log",
    benchmark:
        "benchmarks/results/fig04_runs.tsv"
    script:
        "../scripts/fig04_runs.py"


rule fig05_slow_flow:
    input:
        code("fig05_slow_flow"),
        kernel="results/engine_kernel.txt",
    output:
        "results/sims/fig05_slow_flow.nc",
    params:
        cfg=cfg_of("wing", "nes", "fig05.eps", "fig05.zeta_h", "fig05.theta", "fig05.s0", "fig05.r0", "fig05.delta0", "fig05.tau_end", "fig05.dt"),
    log:
        "logs/fig05_slow_flow.log",
    benchmark:
        "benchmarks/results/fig05_slow_flow.tsv"
    script:
        "../scripts/fig05_slow_flow.py"


# Fig. 6 limits: a (system, eps) sweep whose work (RK4 steps of one full-horizon run,
# t_end / (eps dt) in fast time) is large is cut into contiguous mu chunks and merged, so
# that the eps = 0.001 full-order sweep, which dominates, does not keep one core busy while
# the other idles; the others stay one job each (a job costs ~2 s of Python start-up).  The
# merge writes the same dataset as one job would (the search grid is fixed, so the chunk
# seeds do not move the limits: nes_repro.simulate.seeded_search).
SWEEP_CHUNK_STEPS = 7e5


def sweep_chunks(system, eps):
    from nes_repro.simulate.cost import steps_per_run

    s = search_settings(config["search"], system)
    steps = steps_per_run(s.t_end, s.dt, float(eps))
    return max(1, min(config["fig06"]["n_mu_sim"], round(steps / SWEEP_CHUNK_STEPS)))


def sweep_priority(wildcards):
    """The longest sweeps start first (work_priority), the eps = 0.001 full order among the
    first: it is one of the longest chains of the build."""
    from nes_repro.pipeline.budget import search_seconds

    system, eps = wildcards.sweep.split("_eps")
    parts = int(getattr(wildcards, "n", 1))  # a chunk holds its share of the mu values
    return work_priority(search_seconds(config, system, eps, config["fig06"]["n_mu_sim"], HOPF_OMEGA) / parts)


def _sweep_names(chunked):
    names = [
        f"{system}_eps{eps_tag(e)}"
        for system in config["fig06"]["systems"]
        for e in config["fig06"]["eps"]
        if (sweep_chunks(system, e) > 1) == chunked
    ]
    # a pattern that matches nothing when the list is empty
    return "|".join(re.escape(n) for n in names) or "(?!)"


rule limit_sweep:
    input:
        code("limit_sweep"),
        kernel="results/engine_kernel.txt",
        model="results/model/wing_reduction.nc",
    output:
        "results/sweeps/limits_{sweep}.nc",
    wildcard_constraints:
        sweep=_sweep_names(chunked=False),
    params:
        cfg=cfg_of("wing", "nes", "search", "fig06.mu_min_sim", "fig06.mu_margin", "fig06.n_mu_sim"),
    log:
        "logs/limit_sweep_{sweep}.log",
    benchmark:
        "benchmarks/results/limit_sweep_{sweep}.tsv"
    threads: 1
    priority: sweep_priority
    script:
        "../scripts/limit_sweep.py"


rule limit_sweep_chunk:
    input:
        code("limit_sweep"),
        kernel="results/engine_kernel.txt",
        model="results/model/wing_reduction.nc",
    output:
        temp("results/sweeps/chunks/limits_{sweep}_part{part}of{n}.nc"),
    wildcard_constraints:
        sweep=_sweep_names(chunked=True),
        part=r"\d+",
        n=r"\d+",
    params:
        cfg=cfg_of("wing", "nes", "search", "fig06.mu_min_sim", "fig06.mu_margin", "fig06.n_mu_sim"),
    log:
        "logs/limit_sweep_{sweep}_part{part}of{n}.log",
    benchmark:
        "benchmarks/results/limit_sweep_{sweep}_part{part}of{n}.tsv"
    threads: 1
    priority: sweep_priority
    script:
        "../scripts/limit_sweep.py"


rule limit_sweep_merge:
    input:
        code("limit_sweep_merge"),
        chunks=lambda w: [
            f"results/sweeps/chunks/limits_{w.sweep}_part{k}of{n}.nc"
            for n in [sweep_chunks(*w.sweep.split("_eps"))]
            for k in range(n)
        ],
    output:
        "results/sweeps/limits_{sweep}.nc",
    wildcard_constraints:
        sweep=_sweep_names(chunked=True),
    params:
        cfg=cfg_of("wing", "nes", "search", "fig06.mu_min_sim", "fig06.mu_margin", "fig06.n_mu_sim"),
    log:
        "logs/limit_sweep_{sweep}.log",
    benchmark:
        "benchmarks/results/limit_sweep_{sweep}.tsv"
    script:
        "../scripts/limit_sweep_merge.py"


rule jump_scaling:
    input:
        code("jump_scaling"),
        kernel="results/engine_kernel.txt",
    output:
        "results/sims/jump_scaling.nc",
    params:
        cfg=cfg_of("wing", "nes", "jump_scaling"),
    log:
        "logs/jump_scaling.log",
    benchmark:
        "benchmarks/results/jump_scaling.tsv"
    script:
        "../scripts/jump_scaling.py"

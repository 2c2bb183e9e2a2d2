# Stage 3: ODE simulations (the engine): Fig. 2, 4, 5 runs and the Fig. 6 limit sweeps.


rule normal_form:
    input:
        ENGINE_SRC,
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
        ENGINE_SRC,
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
        ENGINE_SRC,
    output:
        "results/sims/fig05_slow_flow.nc",
    params:
        cfg=cfg_of("wing", "nes", "fig05"),
    log:
        "logs/fig05_slow_flow.log",
    benchmark:
        "benchmarks/results/fig05_slow_flow.tsv"
    script:
        "../scripts/fig05_slow_flow.py"


rule limit_sweep:
    input:
        ENGINE_SRC,
        model="results/model/wing_reduction.nc",
    output:
        "results/sweeps/limits_{system}_eps{eps}.nc",
    wildcard_constraints:
        system="slow|full",
    params:
        cfg=cfg_of("wing", "nes", "fig06"),
    log:
        "logs/limit_sweep_{system}_eps{eps}.log",
    benchmark:
        "benchmarks/results/limit_sweep_{system}_eps{eps}.tsv"
    threads: 1
    script:
        "../scripts/limit_sweep.py"


rule jump_scaling:
    input:
        ENGINE_SRC,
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

# Stage 1: model set-up and modal reduction of the wing.


rule model:
    input:
        code("model"),
    output:
        "results/model/wing_reduction.nc",
    params:
        cfg=cfg_of("wing", "nes", "model"),
    log:
        "logs/model.log",
    benchmark:
        "benchmarks/results/model.tsv"
    script:
        "../scripts/model.py"

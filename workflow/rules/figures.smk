# Stage 4: one PDF per paper figure, its plotted data as a tidy CSV (figures/data/<figure>.csv)
# and its README preview (docs/figures/<figure>.png, 900 px wide), all three drawn in one job
# from the same table; each rule's inputs are exactly the data it plots.


rule fig01_critical_manifold:
    input:
        code("fig01_critical_manifold"),
        cm="results/analytics/critical_manifold_fig01.nc",
    output:
        pdf=report("figures/fig01_critical_manifold.pdf", category="Figures"),
        csv="figures/data/fig01_critical_manifold.csv",
        png="docs/figures/fig01_critical_manifold.png",
    log:
        "logs/fig01_critical_manifold.log",
    benchmark:
        "benchmarks/results/fig01_critical_manifold.tsv"
    script:
        "../scripts/fig01_critical_manifold.py"


rule fig02_normal_form:
    input:
        code("fig02_normal_form"),
        nf="results/sims/normal_form.nc",
    output:
        pdf=report("figures/fig02_normal_form.pdf", category="Figures"),
        csv="figures/data/fig02_normal_form.csv",
        png="docs/figures/fig02_normal_form.png",
    log:
        "logs/fig02_normal_form.log",
    benchmark:
        "benchmarks/results/fig02_normal_form.tsv"
    script:
        "../scripts/fig02_normal_form.py"


rule fig03_wing_sketch:
    input:
        code("fig03_wing_sketch"),
    output:
        pdf=report("figures/fig03_wing_sketch.pdf", category="Figures"),
        csv="figures/data/fig03_wing_sketch.csv",
        png="docs/figures/fig03_wing_sketch.png",
    log:
        "logs/fig03_wing_sketch.log",
    benchmark:
        "benchmarks/results/fig03_wing_sketch.tsv"
    script:
        "../scripts/fig03_wing_sketch.py"


rule fig04_full_system_regimes:
    input:
        code("fig04_full_system_regimes"),
        runs="results/sims/fig04_regimes.nc",
    output:
        pdf=report("figures/fig04_full_system_regimes.pdf", category="Figures"),
        csv="figures/data/fig04_full_system_regimes.csv",
        png="docs/figures/fig04_full_system_regimes.png",
    log:
        "logs/fig04_full_system_regimes.log",
    benchmark:
        "benchmarks/results/fig04_full_system_regimes.tsv"
    script:
        "../scripts/fig04_full_system_regimes.py"


rule fig05_slow_flow_scaling_law:
    input:
        code("fig05_slow_flow_scaling_law"),
        traj="results/sims/fig05_slow_flow.nc",
        law="results/analytics/scaling_law_fig05.nc",
        cm="results/analytics/critical_manifold_fig05.nc",
    output:
        pdf=report("figures/fig05_slow_flow_scaling_law.pdf", category="Figures"),
        csv="figures/data/fig05_slow_flow_scaling_law.csv",
        png="docs/figures/fig05_slow_flow_scaling_law.png",
    log:
        "logs/fig05_slow_flow_scaling_law.log",
    benchmark:
        "benchmarks/results/fig05_slow_flow_scaling_law.tsv"
    script:
        "../scripts/fig05_slow_flow_scaling_law.py"


rule fig06_mitigation_limits:
    input:
        code("fig06_mitigation_limits"),
        limits="results/analytics/mitigation_limits.nc",
        sweeps=SWEEP_FILES,
    output:
        pdf=report("figures/fig06_mitigation_limits.pdf", category="Figures"),
        csv="figures/data/fig06_mitigation_limits.csv",
        png="docs/figures/fig06_mitigation_limits.png",
    log:
        "logs/fig06_mitigation_limits.log",
    benchmark:
        "benchmarks/results/fig06_mitigation_limits.tsv"
    script:
        "../scripts/fig06_mitigation_limits.py"


rule fig07_theta_vs_rho:
    input:
        code("fig07_theta_vs_rho"),
        tr="results/analytics/theta_rho.nc",
    output:
        pdf=report("figures/fig07_theta_vs_rho.pdf", category="Figures"),
        csv="figures/data/fig07_theta_vs_rho.csv",
        png="docs/figures/fig07_theta_vs_rho.png",
    log:
        "logs/fig07_theta_vs_rho.log",
    benchmark:
        "benchmarks/results/fig07_theta_vs_rho.tsv"
    script:
        "../scripts/fig07_theta_vs_rho.py"


rule fig08_optimal_damping:
    input:
        code("fig08_optimal_damping"),
        od="results/analytics/optimal_damping.nc",
    output:
        pdf=report("figures/fig08_optimal_damping.pdf", category="Figures"),
        csv="figures/data/fig08_optimal_damping.csv",
        png="docs/figures/fig08_optimal_damping.png",
    log:
        "logs/fig08_optimal_damping.log",
    benchmark:
        "benchmarks/results/fig08_optimal_damping.tsv"
    script:
        "../scripts/fig08_optimal_damping.py"

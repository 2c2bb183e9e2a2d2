# Stage 2: analytic predictions (sections 4 and 5).

CRITICAL_MANIFOLD_KEYS = {
    "fig01": cfg_of("fig01.mu", "fig01.alpha", "fig01.n_s"),
    "fig05": cfg_of("wing", "nes", "fig05.eps", "fig05.zeta_h"),
}


rule critical_manifold:
    input:
        code("critical_manifold"),
    output:
        "results/analytics/critical_manifold_{which}.nc",
    wildcard_constraints:
        which="fig01|fig05",
    params:
        cfg=lambda w: CRITICAL_MANIFOLD_KEYS[w.which],
    log:
        "logs/critical_manifold_{which}.log",
    benchmark:
        "benchmarks/results/critical_manifold_{which}.tsv"
    script:
        "../scripts/critical_manifold.py"


rule analytic_limits:
    input:
        code("analytic_limits"),
        model="results/model/wing_reduction.nc",
    output:
        "results/analytics/mitigation_limits.nc",
    params:
        cfg=cfg_of("nes.xi_h", "fig06.eps", "fig06.n_mu_analytic", "fig06.mu_margin"),
    log:
        "logs/analytic_limits.log",
    benchmark:
        "benchmarks/results/analytic_limits.tsv"
    script:
        "../scripts/analytic_limits.py"


rule theta_rho:
    input:
        code("theta_rho"),
        model="results/model/wing_reduction.nc",
    output:
        "results/analytics/theta_rho.nc",
    params:
        cfg=cfg_of("wing", "fig06.eps", "fig07"),
    log:
        "logs/theta_rho.log",
    benchmark:
        "benchmarks/results/theta_rho.tsv"
    script:
        "../scripts/theta_rho.py"


rule optimal_damping:
    input:
        code("optimal_damping"),
        model="results/model/wing_reduction.nc",
    output:
        "results/analytics/optimal_damping.nc",
    params:
        cfg=cfg_of("nes.xi_h", "fig06.mu_margin", "fig08"),
    log:
        "logs/optimal_damping.log",
    benchmark:
        "benchmarks/results/optimal_damping.tsv"
    script:
        "../scripts/optimal_damping.py"


rule scaling_law:
    input:
        code("scaling_law"),
    output:
        "results/analytics/scaling_law_fig05.nc",
    params:
        cfg=cfg_of("wing", "nes", "fig05.eps", "fig05.zeta_h", "fig05.theta"),
    log:
        "logs/scaling_law.log",
    benchmark:
        "benchmarks/results/scaling_law.tsv"
    script:
        "../scripts/scaling_law.py"

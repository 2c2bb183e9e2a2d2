"""One plotting module per paper figure; each takes datasets and returns a Figure.

Module name = figure name (``fig05_slow_flow_scaling_law`` makes
``figures/fig05_slow_flow_scaling_law.pdf``).
"""

FIGURES = (
    "fig01_critical_manifold",
    "fig02_normal_form",
    "fig03_wing_sketch",
    "fig04_full_system_regimes",
    "fig05_slow_flow_scaling_law",
    "fig06_mitigation_limits",
    "fig07_theta_vs_rho",
    "fig08_optimal_damping",
)

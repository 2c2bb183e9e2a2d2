"""One plotting module per paper figure, each with one source: its table.

Every module has ``table(*datasets)`` (the plotted data as a tidy DataFrame, see
:mod:`nes_repro.figures.tables`), ``draw(table)`` (the Figure, every drawn coordinate read
from the table) and ``make_figure(*datasets) = draw(table(*datasets))``.  The figure rules
write the table to ``figures/data/<name>.csv``, the PDF to ``figures/<name>.pdf`` and the
README preview to ``docs/figures/<name>.png`` from that one table
(:func:`nes_repro.figures._style.write_outputs`), so the committed CSV is what the PDF
and the preview show.  Module name = figure name.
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

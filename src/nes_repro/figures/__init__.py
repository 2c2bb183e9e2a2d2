"""One plotting module per figure, each with one source: its table; and the registry of figures.

Every module has ``table(*datasets)`` (the plotted data as a tidy DataFrame, see
:mod:`nes_repro.figures.tables`), ``draw(table)`` (the Figure, every drawn coordinate read
from the table) and ``make_figure(*datasets) = draw(table(*datasets))``.  One figure rule
(``workflow/rules/figures.smk``, over the wildcard ``{figure}``) writes the table to
``figures/data/<name>.csv``, the PDF to ``figures/<name>.pdf`` and the README preview to
``docs/figures/<name>.png`` from that one table
(:func:`nes_repro.figures._style.write_outputs`), so the committed CSV is what the PDF and
the preview show.  Module name = figure name.

:data:`REGISTRY` is the one list of figures: the Snakefile reads it (which figure, from
which datasets), as do the tests (every figure drawn from its table, deterministic).  Adding
a figure is an entry here, its module, and its tolerance in ``config/reproduction.yaml``.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["FigureSpec", "REGISTRY", "FIGURES", "ATLAS_FIGURES", "SWEEPS", "figure_spec"]

#: The path of an input that is the list of the Fig. 6 sweeps (one file per system and eps
#: of the configuration): the workflow puts the list there, the figure gets a list of datasets.
SWEEPS = "<the fig06 sweeps>"


@dataclass(frozen=True)
class FigureSpec:
    """One figure of the pipeline.

    Attributes
    ----------
    name : str
        Figure name = module of :mod:`nes_repro.figures` = stem of its files.
    inputs : tuple of (str, str)
        The datasets its ``table`` takes, in order: (name in the rule, path in the output
        root, or :data:`SWEEPS`).
    group : {"paper", "atlas"}
        ``paper``: a figure of the paper, built by the target ``all``; ``atlas``: built by
        the target ``atlas`` (beyond the paper).
    """

    name: str
    inputs: tuple[tuple[str, str], ...] = ()
    group: str = "paper"

    @property
    def outputs(self) -> dict[str, str]:
        """``pdf``, ``csv`` (the table) and ``png`` (the README preview), in the output root."""
        return {
            "pdf": f"figures/{self.name}.pdf",
            "csv": f"figures/data/{self.name}.csv",
            "png": f"docs/figures/{self.name}.png",
        }


REGISTRY: tuple[FigureSpec, ...] = (
    FigureSpec("fig01_critical_manifold", (("cm", "results/analytics/critical_manifold_fig01.nc"),)),
    FigureSpec("fig02_normal_form", (("nf", "results/sims/normal_form.nc"),)),
    FigureSpec("fig03_wing_sketch"),
    FigureSpec("fig04_full_system_regimes", (("runs", "results/sims/fig04_regimes.nc"),)),
    FigureSpec(
        "fig05_slow_flow_scaling_law",
        (
            ("traj", "results/sims/fig05_slow_flow.nc"),
            ("law", "results/analytics/scaling_law_fig05.nc"),
            ("cm", "results/analytics/critical_manifold_fig05.nc"),
        ),
    ),
    FigureSpec(
        "fig06_mitigation_limits",
        (("limits", "results/analytics/mitigation_limits.nc"), ("sweeps", SWEEPS)),
    ),
    FigureSpec("fig07_theta_vs_rho", (("tr", "results/analytics/theta_rho.nc"),)),
    FigureSpec("fig08_optimal_damping", (("od", "results/analytics/optimal_damping.nc"),)),
    FigureSpec("atlas_error_maps", (("atlas", "results/atlas/atlas.nc"),), group="atlas"),
    FigureSpec("atlas_limits", (("atlas", "results/atlas/atlas.nc"),), group="atlas"),
)

#: The paper's figures, in the paper's order.
FIGURES = tuple(f.name for f in REGISTRY if f.group == "paper")
#: The atlas figures (beyond the paper).
ATLAS_FIGURES = tuple(f.name for f in REGISTRY if f.group == "atlas")


def figure_spec(name: str) -> FigureSpec:
    """The registry entry of figure ``name`` (``KeyError`` naming the known ones otherwise)."""
    for f in REGISTRY:
        if f.name == name:
            return f
    raise KeyError(f"no figure {name!r}; the registry has {', '.join(f.name for f in REGISTRY)}")

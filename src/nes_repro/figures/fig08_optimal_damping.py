"""Fig. 8: optimal NES damping against eps."""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr
from matplotlib.figure import Figure

from ._style import BLUE, GREEN, ORANGE, coefficient_text, eq, new_figure, parameters, rows
from .tables import fig08_table as table

__all__ = ["make_figure", "draw", "table"]

#: series of the table -> (legend label, line style)
_CURVES = {
    "mu^opt_0 (eq:muopt0)": (rf"$\mu^{{opt}}_0$ ({eq('eq:muopt0')})", dict(color=BLUE, lw=1.6)),
    "mu^opt_eps: max of solved rho^U_eps": (
        r"$\mu^{opt}_\epsilon$: max of solved $\rho^U_\epsilon$",
        dict(color=GREEN, lw=1.8),
    ),
    "mu^opt_eps asymptotic (eq:muoptEpsAs)": (
        rf"$\mu^{{opt}}_\epsilon$ asymptotic ({eq('eq:muoptEpsAs')}, sign corrected: errata E10)",
        dict(color=ORANGE, lw=1.6),
    ),
}


def make_figure(od: xr.Dataset) -> Figure:
    """Fig. 8 from the optimal-damping dataset: ``draw(table(od))``.

    Parameters
    ----------
    od : xarray.Dataset
        From :func:`nes_repro.pipeline.analytics.optimal_damping_dataset`.
    """
    return draw(table(od))


def draw(df: pd.DataFrame) -> Figure:
    """mu^opt_0 (blue), numeric mu^opt_eps (green) and eq:muoptEpsAs (orange) vs eps.

    The numeric optimum is drawn with a gap (hollow ends, a note) where it jumps between two
    local maxima of rho^U_eps(mu) (its ``maximum_branch`` changes); the orange formula is the sign-corrected
    one of docs/errata.md E10, and says so.

    Parameters
    ----------
    df : pandas.DataFrame
        The figure's table, :func:`nes_repro.figures.tables.fig08_table`.
    """
    fig = new_figure(5.2, 4.0)
    ax = fig.add_subplot()
    ax.set_title(
        f"wing {eq('eq:airfoilpar')}, NES {eq('eq:NESpar')}: " + coefficient_text(parameters(df)), fontsize=8
    )
    for series, (label, style) in _CURVES.items():
        x, y = rows(df, series, "eps [-]", "mu_opt [-]")
        jumps = np.array([], dtype=int)
        if series.startswith("mu^opt_eps: max"):
            (branch,) = rows(df, series, "maximum_branch [-]")
            jumps = np.flatnonzero(np.diff(branch) != 0)
        # a jump of the maximiser between two local maxima of rho^U_eps(mu) is a gap, not a line
        for part in np.split(np.arange(len(x)), jumps + 1):
            ax.plot(x[part], y[part], label=label if part[0] == 0 else None, **style)
        for j in jumps:
            ax.plot(x[j : j + 2], y[j : j + 2], "o", mfc="white", color=style["color"], ms=4)
            ax.annotate(
                "switch between\ntwo local maxima",
                (x[j + 1], y[j + 1]),
                xytext=(8, -22),
                textcoords="offset points",
                fontsize=6,
                color=style["color"],
            )
    eps, mu_max = rows(df, "1/sqrt(3)", "eps [-]", "mu_opt [-]")
    ax.axhline(mu_max[0], color="0.4", ls="--", lw=1, label=r"$1/\sqrt{3}$")
    ax.set_xlabel(r"$\epsilon$")
    ax.set_ylabel(r"$\mu^{opt}$")
    ax.set_xlim(0, eps.max())
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="lower right")
    return fig

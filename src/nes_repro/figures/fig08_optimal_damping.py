"""Fig. 8: optimal NES damping against eps."""

from __future__ import annotations

import pandas as pd
import xarray as xr
from matplotlib.figure import Figure

from ._style import BLUE, GREEN, ORANGE, eq, new_figure, rows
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
        rf"$\mu^{{opt}}_\epsilon$ asymptotic ({eq('eq:muoptEpsAs')})",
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

    Parameters
    ----------
    df : pandas.DataFrame
        The figure's table, :func:`nes_repro.figures.tables.fig08_table`.
    """
    fig = new_figure(5.2, 3.8)
    ax = fig.add_subplot()
    for series, (label, style) in _CURVES.items():
        ax.plot(*rows(df, series, "eps [-]", "mu_opt [-]"), label=label, **style)
    eps, mu_max = rows(df, "1/sqrt(3)", "eps [-]", "mu_opt [-]")
    ax.axhline(mu_max[0], color="0.4", ls="--", lw=1, label=r"$1/\sqrt{3}$")
    ax.set_xlabel(r"$\epsilon$")
    ax.set_ylabel(r"$\mu^{opt}$")
    ax.set_xlim(0, eps.max())
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="lower right")
    return fig

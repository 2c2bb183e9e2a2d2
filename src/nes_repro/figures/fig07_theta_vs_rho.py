"""Fig. 7: the physical parameter Theta against rho (eq:rhodef) for four eps."""

from __future__ import annotations

import pandas as pd
import xarray as xr
from matplotlib.figure import Figure

from ._style import BLACK, eq, new_figure
from .tables import fig07_table as table

__all__ = ["make_figure", "draw", "table"]


def make_figure(tr: xr.Dataset) -> Figure:
    """Fig. 7 from the Theta(rho) grid: ``draw(table(tr))``.

    Parameters
    ----------
    tr : xarray.Dataset
        From :func:`nes_repro.pipeline.analytics.theta_rho_dataset`.
    """
    return draw(table(tr))


def draw(df: pd.DataFrame) -> Figure:
    """One panel per eps: ``Theta(rho)``, with the Hopf point marked.

    Parameters
    ----------
    df : pandas.DataFrame
        The figure's table, :func:`nes_repro.figures.tables.fig07_table`; its third
        column names the physical parameter (``Theta [-]`` for the wing).
    """
    col = next(c for c in df.columns if c not in ("series", "eps [-]", "rho [-]"))
    name = col.removesuffix(" [-]")
    sym = r"\Theta" if name == "Theta" else name
    curve = df[df["series"] == f"{name}(rho) (eq:rhodef)"]
    hopf = float(df.loc[df["series"] == "Hopf point", col].iloc[0])
    eps = list(pd.unique(curve["eps [-]"]))
    n = len(eps)
    fig = new_figure(7.0, 5.4)
    fig.suptitle(f"wing {eq('eq:airfoilpar')}: the physical parameter at each $\\rho$", fontsize=9)
    axes = fig.subplots(2, (n + 1) // 2, squeeze=False).ravel()
    for k, ax in enumerate(axes):
        if k >= n:
            ax.set_visible(False)
            continue
        one = curve[curve["eps [-]"] == eps[k]]
        ax.plot(
            one["rho [-]"].to_numpy(float),
            one[col].to_numpy(float),
            color=BLACK,
            lw=1.6,
            label=f"${sym}(\\rho)$ ({eq('eq:rhodef')})",
        )
        ax.axhline(hopf, color="0.6", ls=":", lw=1, label=f"${sym}_{{Hopf}}={hopf:.5g}$ ($\\rho=0$)")
        if k == 0:
            ax.legend(fontsize=7, loc="upper left")
        ax.set_title(f"({'abcdefgh'[k]}) $\\epsilon={eps[k]:g}$", fontsize=10)
        ax.set_xlabel(r"$\rho$")
        ax.set_ylabel(f"${sym}$")
        ax.grid(alpha=0.3)
    return fig

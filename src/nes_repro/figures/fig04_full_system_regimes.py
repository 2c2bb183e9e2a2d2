"""Fig. 4: full-order wing+NES responses (eq:airfiolnodim) for four Theta, with and without NES."""

from __future__ import annotations

import pandas as pd
import xarray as xr
from matplotlib.figure import Figure

from ._style import BLUE, GREEN, new_figure
from .tables import fig04_table as table

__all__ = ["make_figure", "draw", "table"]

_NAMES = {
    "complete_suppression": "complete suppression",
    "periodic": "periodic response",
    "smr": "SMR",
    "no_mitigation": "no mitigation",
}


def make_figure(runs: xr.Dataset) -> Figure:
    """Fig. 4 from the full-order runs: ``draw(table(runs))``.

    Parameters
    ----------
    runs : xarray.Dataset
        Coordinates ``theta``, ``t``; variables ``x_nes``, ``x_bare`` (heave, rescaled
        variable x = x~/sqrt(eps)) and ``regime`` (one string per theta).
    """
    return draw(table(runs))


def draw(df: pd.DataFrame) -> Figure:
    """Heave x(t) with the NES (blue) and without (green); detected regime in each title.

    Parameters
    ----------
    df : pandas.DataFrame
        The figure's table, :func:`nes_repro.figures.tables.fig04_table`: one panel per
        ``Theta`` in table order.
    """
    thetas = list(pd.unique(df["Theta [-]"]))
    n = len(thetas)
    fig = new_figure(7.5, 5.6)
    axes = fig.subplots(2, (n + 1) // 2, squeeze=False).ravel()
    for k, ax in enumerate(axes):
        if k >= n:
            ax.set_visible(False)
            continue
        panel = df[df["Theta [-]"] == thetas[k]]
        for name, color in (("without NES", GREEN), ("with NES", BLUE)):
            run = panel[panel["series"] == name]
            ax.plot(
                run["t [-]"].to_numpy(float), run["x [-]"].to_numpy(float), color=color, lw=0.6, label=name
            )
        reg = str(panel["regime"].iloc[0])
        ax.set_title(f"({'abcdefgh'[k]}) $\\Theta={thetas[k]:g}$: {_NAMES.get(reg, reg)}", fontsize=10)
        ax.set_xlabel(r"$t$")
        ax.set_ylabel(r"heave $x$")
        t = panel["t [-]"].to_numpy(float)
        ax.set_xlim(float(t.min()), float(t.max()))
        if k == 0:
            ax.legend(fontsize=7, loc="upper left")
    return fig

"""Fig. 4: full-order wing+NES responses for four Theta, with and without NES."""

from __future__ import annotations

import xarray as xr
from matplotlib.figure import Figure

from ._style import BLUE, GREEN, new_figure

_NAMES = {
    "complete_suppression": "complete suppression",
    "periodic": "periodic response",
    "smr": "SMR",
    "no_mitigation": "no mitigation",
}


def make_figure(runs: xr.Dataset) -> Figure:
    """Heave x(t) with the NES (blue) and without (green); detected regime in each title.

    Parameters
    ----------
    runs : xarray.Dataset
        Coordinates ``theta``, ``t``; variables ``x_nes``, ``x_bare`` (heave, rescaled
        variable x = x~/sqrt(eps)) and ``regime`` (one string per theta).
    """
    n = runs.sizes["theta"]
    fig = new_figure(7.5, 5.6)
    axes = fig.subplots(2, (n + 1) // 2, squeeze=False).ravel()
    for k, ax in enumerate(axes):
        if k >= n:
            ax.set_visible(False)
            continue
        th = float(runs.theta[k])
        ax.plot(runs.t, runs.x_bare.isel(theta=k), color=GREEN, lw=0.6, label="without NES")
        ax.plot(runs.t, runs.x_nes.isel(theta=k), color=BLUE, lw=0.6, label="with NES")
        reg = str(runs.regime.values[k])
        ax.set_title(f"({'abcdefgh'[k]}) $\\Theta={th:g}$: {_NAMES.get(reg, reg)}", fontsize=10)
        ax.set_xlabel(r"$t$")
        ax.set_ylabel(r"heave $x$")
        ax.set_xlim(float(runs.t.min()), float(runs.t.max()))
        if k == 0:
            ax.legend(fontsize=7, loc="upper left")
    return fig

"""Fig. 8: optimal NES damping against eps."""

from __future__ import annotations

import numpy as np
import xarray as xr
from matplotlib.figure import Figure

from ._style import BLUE, GREEN, ORANGE, new_figure


def make_figure(od: xr.Dataset) -> Figure:
    """mu^opt_0 (blue), numeric mu^opt_eps (green) and eq:muoptEpsAs (orange) vs eps.

    Parameters
    ----------
    od : xarray.Dataset
        From :func:`nes_repro.pipeline.analytics.optimal_damping_dataset`.
    """
    fig = new_figure(5.2, 3.8)
    ax = fig.add_subplot()
    eps = od.eps.values
    ax.plot(
        eps, np.full_like(eps, float(od.mu0_opt)), color=BLUE, lw=1.6, label=r"$\mu^{opt}_0$ (eq. muopt0)"
    )
    ax.plot(
        eps,
        od.mu_eps_opt,
        color=GREEN,
        lw=1.8,
        label=r"$\mu^{opt}_\epsilon$: max of solved $\rho^U_\epsilon$",
    )
    ax.plot(
        eps,
        od.mu_eps_opt_asym,
        color=ORANGE,
        lw=1.6,
        label=r"$\mu^{opt}_\epsilon$ asymptotic (eq. muoptEpsAs)",
    )
    ax.axhline(od.attrs["mu_max"], color="0.4", ls="--", lw=1, label=r"$1/\sqrt{3}$")
    ax.set_xlabel(r"$\epsilon$")
    ax.set_ylabel(r"$\mu^{opt}$")
    ax.set_xlim(0, eps.max())
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="lower right")
    return fig

"""Fig. 7: the physical parameter Theta against rho (eq:rhodef) for four eps."""

from __future__ import annotations

import xarray as xr
from matplotlib.figure import Figure

from ._style import BLACK, new_figure


def make_figure(tr: xr.Dataset) -> Figure:
    """One panel per eps: ``Theta(rho)``, with the Hopf point marked.

    Parameters
    ----------
    tr : xarray.Dataset
        From :func:`nes_repro.pipeline.analytics.theta_rho_dataset`.
    """
    n = tr.sizes["eps"]
    fig = new_figure(7.0, 5.2)
    axes = fig.subplots(2, (n + 1) // 2, squeeze=False).ravel()
    name = tr.attrs.get("parameter_name", "Theta")
    sym = r"\Theta" if name == "Theta" else name
    for k, ax in enumerate(axes):
        if k >= n:
            ax.set_visible(False)
            continue
        e = float(tr.eps[k])
        ax.plot(tr.rho, tr.sigma.isel(eps=k), color=BLACK, lw=1.6)
        ax.axhline(tr.attrs["sigma_hopf"], color="0.6", ls=":", lw=1)
        ax.set_title(f"({'abcdefgh'[k]}) $\\epsilon={e:g}$", fontsize=10)
        ax.set_xlabel(r"$\rho$")
        ax.set_ylabel(f"${sym}$")
        ax.grid(alpha=0.3)
    return fig

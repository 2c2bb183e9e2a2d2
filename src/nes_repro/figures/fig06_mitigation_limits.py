"""Fig. 6: mitigation limits against mu, predicted and simulated, for four eps."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import xarray as xr
from matplotlib.figure import Figure

from ._style import BLACK, BLUE, GRAY, GREEN, ORANGE, new_figure


def make_figure(limits: xr.Dataset, sweeps: Sequence[xr.Dataset] = ()) -> Figure:
    """One panel per eps.

    Parameters
    ----------
    limits : xarray.Dataset
        From :func:`nes_repro.pipeline.analytics.analytic_limits_dataset`.
    sweeps : sequence of xarray.Dataset
        Simulated limits, one dataset per (system, eps) with coordinate ``mu`` and
        variables ``rho_limit``, ``rho_lo``, ``rho_hi`` (attrs ``system``, ``eps``).
        Where the harmless/harmful bracket is wider than the search tolerance the band is
        drawn as an error bar.
    """
    n = limits.sizes["eps"]
    fig = new_figure(7.5, 6.0)
    axes = fig.subplots(2, (n + 1) // 2, squeeze=False).ravel()
    mu = limits.mu.values
    for k, ax in enumerate(axes):
        if k >= n:
            ax.set_visible(False)
            continue
        e = float(limits.eps[k])
        ax.plot(mu, limits.rho0_star, color=BLUE, lw=1.5, label=r"$\rho^*_0$ (zeroth order)")
        ax.plot(mu, limits.rho_eps_U.isel(eps=k), color=GREEN, lw=1.8, label=r"$\rho^U_\epsilon$ solved")
        ax.plot(
            mu, limits.rho_eps_U_asym.isel(eps=k), color=ORANGE, lw=1.5, label=r"$\rho^U_\epsilon$ asymptotic"
        )
        lo_y = []
        for sw in sweeps:
            if not np.isclose(float(sw.attrs["eps"]), e):
                continue
            full = sw.attrs["system"] == "full"
            color, lab = (BLACK, "full order") if full else (GRAY, "slow flow")
            y = sw.rho_limit.values
            lo, hi = sw.rho_lo.values, sw.rho_hi.values
            yerr = np.vstack([y - lo, hi - y])
            ax.errorbar(
                sw.mu,
                y,
                yerr=yerr,
                fmt="o",
                ms=4 if full else 5,
                color=color,
                mfc=color,
                elinewidth=0.8,
                capsize=2,
                label=lab,
                zorder=4 if full else 3,
            )
            lo_y.append(np.nanmin(lo))
        top = max(np.nanmax(limits.rho0_star), np.nanmax(limits.rho_eps_U.isel(eps=k)))
        bottom = min([0.0] + [v for v in lo_y if np.isfinite(v)])
        ax.set_ylim(bottom, 1.1 * top)
        ax.set_xlim(0, 1 / np.sqrt(3))
        ax.set_title(f"({'abcdefgh'[k]}) $\\epsilon={e:g}$", fontsize=10)
        ax.set_xlabel(r"$\mu$")
        ax.set_ylabel(r"mitigation limit $\rho$")
        ax.grid(alpha=0.3)
        if k == 0:
            ax.legend(fontsize=7, loc="lower right")
    return fig

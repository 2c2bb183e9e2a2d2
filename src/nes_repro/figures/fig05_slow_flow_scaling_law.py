"""Fig. 5: slow-flow relaxation oscillations and the Airy scaling law at the left fold."""

from __future__ import annotations

import numpy as np
import xarray as xr
from matplotlib.figure import Figure

from ._style import BLACK, BLUE, GRAY, GREEN, MAGENTA, RED, new_figure


def make_figure(traj: xr.Dataset, law: xr.Dataset, cm: xr.Dataset) -> Figure:
    """(a) M_0, the slow-flow trajectory, s*(r), r^LF and r^inf; (b) s(tau), r(tau).

    Parameters
    ----------
    traj : xarray.Dataset
        Slow-flow trajectory, coordinate ``tau``, variables ``s``, ``r``; attr
        ``tau_cycle_end`` (end of the first relaxation cycle).
    law : xarray.Dataset
        From :func:`nes_repro.pipeline.analytics.airy_law_dataset`.
    cm : xarray.Dataset
        Critical manifold, from :func:`nes_repro.pipeline.analytics.critical_manifold_dataset`.
    """
    fig = new_figure(8.0, 3.8)
    gs = fig.add_gridspec(1, 2, width_ratios=[1.35, 1])
    ax, bx = fig.add_subplot(gs[0]), fig.add_subplot(gs[1])
    att = cm.attracting.values.astype(bool)
    ax.plot(cm.s, np.where(att, cm.r, np.nan), color=BLACK, lw=1.6, label=r"$\mathcal{M}_0$")
    ax.plot(cm.s, np.where(~att, cm.r, np.nan), color=BLACK, lw=1.0, ls=":")
    ax.plot(traj.s, traj.r, color=RED, lw=1.0, ls="--", label="slow flow (eq. slowRealSlow2)")
    ax.plot(law.s_star, law.r, color=BLUE, lw=1.8, label=r"scaling law $s^\star(r)$")
    rinf, rLF = float(law.r_inf), float(law.r_LF)
    smax = float(cm.s.max())
    s_right = float(law.s_star.max())
    ax.plot([s_right, smax], [rinf, rinf], color=BLUE, lw=1.2, ls="--")
    ax.axhline(rLF, color=MAGENTA, lw=1.1, label=r"$r^{LF}$")
    ax.axhline(rinf, color=GREEN, lw=1.1, label=r"$r^\infty = r^{LF} + K^\infty\epsilon^{2/3}$")
    ax.set_xlim(0, smax)
    ax.set_ylim(0, 1.25 * float(cm.r_LF) + 0.05)
    ax.set_xlabel(r"$s$")
    ax.set_ylabel(r"$r$")
    ax.set_title("(a)", fontsize=10)
    ax.legend(fontsize=7, loc="lower right")
    sel = traj.sel(tau=slice(0, traj.attrs["tau_cycle_end"]))
    bx.plot(sel.tau, sel.s, color=BLUE, lw=1.3, label=r"$s(\tau)$")
    bx.plot(sel.tau, sel.r, color=GREEN, lw=1.3, label=r"$r(\tau)$")
    bx.set_xlabel(r"$\tau$")
    bx.set_ylabel("amplitude")
    bx.set_title("(b) first relaxation cycle", fontsize=10)
    bx.legend(fontsize=8)
    bx.grid(alpha=0.3)
    ax.grid(alpha=0.3, color=GRAY)
    return fig

"""Fig. 2: the normal form of the dynamic saddle-node bifurcation (eq:slowRealSlow3)."""

from __future__ import annotations

import numpy as np
import xarray as xr
from matplotlib.figure import Figure

from ._style import BLACK, BLUE, GRAY, GREEN, ORANGE, RED, new_figure


def make_figure(nf: xr.Dataset) -> Figure:
    """Integrated trajectory (red dashed) vs the Airy law q_a*(v) (blue) in the (q_a, v) plane.

    Horizontal lines: first zero (orange) and first singularity (green) of q_a*; the
    dashed blue part is the asymptote v = 2.338 eps_hat^(2/3).  M_0: attracting branch
    q_a = -sqrt(-v) (black), repelling branch q_a = +sqrt(-v) (gray).

    Parameters
    ----------
    nf : xarray.Dataset
        Variables ``q`` (integration, coordinate ``v``), ``q_star`` on ``v_law``, attrs
        ``eps_hat``, ``v_zero``, ``v_sing``.
    """
    fig = new_figure(5.2, 4.0)
    ax = fig.add_subplot()
    vz, vs = nf.attrs["v_zero"], nf.attrs["v_sing"]
    vb = np.linspace(float(nf.v.min()), 0.0, 300)
    ax.plot(-np.sqrt(-vb), vb, color=BLACK, lw=1.6, label=r"$\mathcal{M}_{0,a}$ (attracting)")
    ax.plot(np.sqrt(-vb), vb, color=GRAY, lw=1.6, label=r"$\mathcal{M}_{0,r}$ (repelling)")
    ax.plot(nf.q_star, nf.v_law, color=BLUE, lw=2.0, label=r"$q_a^\star(v)$ (Airy law)")
    xmax = 1.2
    ax.plot([-1.2, xmax], [vs, vs], color=BLUE, lw=1.2, ls="--")
    ax.axhline(vz, color=ORANGE, lw=1.2, label=r"first zero, $v=1.01879\,\hat\epsilon^{2/3}$")
    ax.axhline(vs, color=GREEN, lw=1.0, ls=":", label=r"first singularity, $v=2.33811\,\hat\epsilon^{2/3}$")
    q = nf.q.values
    keep = np.abs(q) < 5
    ax.plot(q[keep], nf.v.values[keep], color=RED, ls="--", lw=1.6, label="integration")
    ax.set_xlim(-1.2, xmax)
    ax.set_ylim(float(nf.v.min()), max(float(nf.v.max()), 1.3 * vs))
    ax.set_xlabel(r"$q_a$")
    ax.set_ylabel(r"$v$")
    ax.set_title(
        rf"$\hat\epsilon={nf.attrs['eps_hat']:g}$, $(q_a, v)(0)=({nf.attrs['q0']:g}, {nf.attrs['v0']:g})$",
        fontsize=10,
    )
    ax.legend(fontsize=7, loc="lower right")
    ax.grid(alpha=0.3)
    return fig

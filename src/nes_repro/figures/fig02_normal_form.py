"""Fig. 2: the normal form of the dynamic saddle-node bifurcation (eq:slowRealSlow3)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr
from matplotlib.figure import Figure

from ._style import BLACK, BLUE, GRAY, GREEN, ORANGE, RED, new_figure, rows
from .tables import fig02_table as table

__all__ = ["make_figure", "draw", "table"]


def make_figure(nf: xr.Dataset) -> Figure:
    """Fig. 2 from the normal-form integration: ``draw(table(nf))``.

    Parameters
    ----------
    nf : xarray.Dataset
        Variables ``q`` (integration, coordinate ``v``), ``q_star`` on ``v_law``, attrs
        ``eps_hat``, ``v_zero``, ``v_sing``, ``q0``, ``v0``.
    """
    return draw(table(nf))


def draw(df: pd.DataFrame) -> Figure:
    """Integrated trajectory (red dashed) vs the Airy law q_a*(v) (blue) in the (q_a, v) plane.

    Horizontal lines: first zero (orange) and first singularity (green, wide, under the
    dashed blue asymptote v = 2.338 eps_hat^(2/3) of q_a*, which it coincides with).  M_0: attracting branch
    q_a = -sqrt(-v) (black), repelling branch q_a = +sqrt(-v) (gray).

    Parameters
    ----------
    df : pandas.DataFrame
        The figure's table, :func:`nes_repro.figures.tables.fig02_table`.
    """
    fig = new_figure(5.2, 4.0)
    ax = fig.add_subplot()
    ((vz,),) = rows(df, "first zero of q_a*", "v [-]")
    ((vs,),) = rows(df, "first singularity of q_a*", "v [-]")
    ax.plot(
        *rows(df, "M0 attracting", "q_a [-]", "v [-]"),
        color=BLACK,
        lw=1.6,
        label=r"$\mathcal{M}_{0,a}$ (attracting)",
    )
    ax.plot(
        *rows(df, "M0 repelling", "q_a [-]", "v [-]"),
        color=GRAY,
        lw=1.6,
        label=r"$\mathcal{M}_{0,r}$ (repelling)",
    )
    ax.plot(
        *rows(df, "Airy law q_a*", "q_a [-]", "v [-]"), color=BLUE, lw=2.0, label=r"$q_a^\star(v)$ (Airy law)"
    )
    xmax = 1.2
    # the first singularity and the asymptote of q_a* are one line: the green is drawn wide
    # underneath, the blue dashes on top of it, so that both stay visible
    ax.axhline(
        vs,
        color=GREEN,
        lw=4.0,
        alpha=0.55,
        zorder=1,
        label=r"first singularity, $v=2.33811\,\hat\epsilon^{2/3}$",
    )
    ax.plot([-1.2, xmax], [vs, vs], color=BLUE, lw=1.2, ls="--", zorder=2, label=r"asymptote of $q_a^\star$")
    ax.axhline(vz, color=ORANGE, lw=1.2, label=r"first zero, $v=1.01879\,\hat\epsilon^{2/3}$")
    q, v = rows(df, "integration", "q_a [-]", "v [-]")
    keep = np.abs(q) < 5  # the blow-up after the jump leaves the frame
    ax.plot(q[keep], v[keep], color=RED, ls="--", lw=1.6, label="integration")
    ax.set_xlim(-1.2, xmax)
    ax.set_ylim(float(v.min()), max(float(v.max()), 1.3 * vs))
    ax.set_xlabel(r"$q_a$")
    ax.set_ylabel(r"$v$")
    eps_hat, q0, v0 = (df[c].iloc[0] for c in ("eps_hat [-]", "q_a(0) [-]", "v(0) [-]"))
    ax.set_title(rf"$\hat\epsilon={eps_hat:g}$, $(q_a, v)(0)=({q0:g}, {v0:g})$", fontsize=10)
    ax.legend(fontsize=7, loc="lower right")
    ax.grid(alpha=0.3)
    return fig

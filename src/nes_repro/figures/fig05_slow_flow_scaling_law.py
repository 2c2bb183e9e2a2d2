"""Fig. 5: slow-flow relaxation oscillations and the Airy scaling law at the left fold."""

from __future__ import annotations

import pandas as pd
import xarray as xr
from matplotlib.figure import Figure

from ._style import BLACK, BLUE, GRAY, GREEN, MAGENTA, RED, eq, new_figure, parameter_text, parameters, rows
from .tables import fig05_table as table

__all__ = ["make_figure", "draw", "table"]


def make_figure(traj: xr.Dataset, law: xr.Dataset, cm: xr.Dataset) -> Figure:
    """Fig. 5 from the trajectory, the scaling law and M_0: ``draw(table(traj, law, cm))``.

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
    return draw(table(traj, law, cm))


def draw(df: pd.DataFrame) -> Figure:
    """(a) M_0, the slow-flow trajectory, s*(r), r^LF and r^inf; (b) s(tau), r(tau).

    The slow flow is a solid red line as in the paper; the asymptote of s*(r) at r^inf
    (blue dashes, over the whole width) is drawn over a wide pale r^inf line so that both
    stay visible.  The parameters are stated on top.

    Parameters
    ----------
    df : pandas.DataFrame
        The figure's table, :func:`nes_repro.figures.tables.fig05_table`.
    """
    par = parameters(df)
    fig = new_figure(8.0, 4.0)
    fig.suptitle(
        f"wing {eq('eq:airfoilpar')}, NES {eq('eq:NESpar')}: "
        + parameter_text(par, "eps", "zeta_h", "Theta")
        + " (slow flow: "
        + parameter_text(par, "rho", "mu", "alpha")
        + ")",
        fontsize=9,
    )
    gs = fig.add_gridspec(1, 2, width_ratios=[1.35, 1])
    ax, bx = fig.add_subplot(gs[0]), fig.add_subplot(gs[1])
    a = df[df["panel"] == "a"]
    s, r_att = rows(a, "M0 attracting", "s [-]", "r [-]")
    ax.plot(s, r_att, color=BLACK, lw=1.6, label=r"$\mathcal{M}_0$")
    ax.plot(*rows(a, "M0 repelling", "s [-]", "r [-]"), color=BLACK, lw=1.0, ls=":")
    ax.plot(
        *rows(a, "slow flow (eq:slowRealSlow2)", "s [-]", "r [-]"),
        color=RED,
        lw=0.8,
        label=f"slow flow ({eq('eq:slowRealSlow2')})",
    )
    s_star, r_law = rows(a, "scaling law s*(r) (eq:srAi1)", "s [-]", "r [-]")
    ax.plot(s_star, r_law, color=BLUE, lw=1.8, label=rf"scaling law $s^\star(r)$ ({eq('eq:srAi1')})")
    ((rinf,),) = rows(a, "r^inf", "r [-]")
    ((rLF,),) = rows(a, "r^LF", "r [-]")
    smax = float(s.max())
    ax.axhline(rLF, color=MAGENTA, lw=1.1, label=r"$r^{LF}$")
    ax.axhline(rinf, color=GREEN, lw=3.0, alpha=0.5, label=r"$r^\infty = r^{LF} + K^\infty\epsilon^{2/3}$")
    # the asymptote of s*(r) is the r^inf line itself: dashes over the whole width, on top
    ax.plot(
        [0.0, smax],
        [rinf, rinf],
        color=BLUE,
        lw=1.2,
        ls=(0, (4, 3)),
        zorder=4,
        label=r"asymptote of $s^\star(r)$",
    )
    ax.set_xlim(0, smax)
    ax.set_ylim(0, 1.25 * rLF + 0.05)
    ax.set_xlabel(r"$s$")
    ax.set_ylabel(r"$r$")
    ax.set_title("(a)", fontsize=10)
    ax.legend(fontsize=7, loc="lower right")
    b = df[df["panel"] == "b"]
    bx.plot(*rows(b, "s(tau)", "tau [-]", "s [-]"), color=BLUE, lw=1.3, label=r"$s(\tau)$")
    bx.plot(*rows(b, "r(tau)", "tau [-]", "r [-]"), color=GREEN, lw=1.3, label=r"$r(\tau)$")
    bx.set_xlabel(r"$\tau$")
    bx.set_ylabel("amplitude")
    bx.set_title("(b) first relaxation cycle", fontsize=10)
    bx.legend(fontsize=8)
    bx.grid(alpha=0.3)
    ax.grid(alpha=0.3, color=GRAY)
    return fig

"""Fig. 1: the critical manifold r = H(s) (eq:RealCMa) for mu = 0.25, alpha = 5."""

from __future__ import annotations

import pandas as pd
import xarray as xr
from matplotlib.figure import Figure

from ._style import BLACK, GRAY, new_figure, rows
from .tables import fig01_table as table

__all__ = ["make_figure", "draw", "table"]


def make_figure(cm: xr.Dataset) -> Figure:
    """Fig. 1 from the critical manifold: ``draw(table(cm))``.

    Parameters
    ----------
    cm : xarray.Dataset
        From :func:`nes_repro.pipeline.analytics.critical_manifold_dataset`.
    """
    return draw(table(cm))


def draw(df: pd.DataFrame) -> Figure:
    """Plot H(s), its attracting (black) and repelling (gray, dashed) parts and the folds.

    Parameters
    ----------
    df : pandas.DataFrame
        The figure's table, :func:`nes_repro.figures.tables.fig01_table`: every drawn
        coordinate is read from it.
    """
    fig = new_figure(5.0, 3.6)
    ax = fig.add_subplot()
    s, r_att = rows(df, "attracting", "s [-]", "r [-]")
    s_rep, r_rep = rows(df, "repelling", "s [-]", "r [-]")
    ax.plot(s, r_att, color=BLACK, lw=1.8, label=r"attracting ($d_sH>0$)")
    ax.plot(s_rep, r_rep, color=GRAY, lw=1.8, ls="--", label=r"repelling ($d_sH<0$)")
    (sLF, sRF), (rLF, rRF) = rows(df, "fold points", "s [-]", "r [-]")
    (sD, sU), _ = rows(df, "s^D, s^U", "s [-]", "r [-]")
    ax.plot([sLF, sRF], [rLF, rRF], "o", color="tab:red", ms=6, zorder=5, label="fold points")
    ax.plot([sD, sU], [rRF, rLF], "s", mfc="white", color="tab:blue", ms=6, zorder=5, label=r"$s^D$, $s^U$")
    ax.hlines([rLF], sLF, sU, colors="tab:red", linestyles=":", lw=1)
    ax.hlines([rRF], sD, sRF, colors="tab:red", linestyles=":", lw=1)
    for x, y, txt, dy in (
        (sLF, rLF, r"$(s^{LF}, r^{LF})$", 8),
        (sRF, rRF, r"$(s^{RF}, r^{RF})$", -14),
        (sD, rRF, r"$s^{D}$", 8),
        (sU, rLF, r"$s^{U}$", -14),
    ):
        ax.annotate(txt, (x, y), textcoords="offset points", xytext=(4, dy), fontsize=9)
    ax.set_xlabel(r"$s$")
    ax.set_ylabel(r"$r = H(s)$")
    ax.set_xlim(0, s[-1])
    ax.set_ylim(0, None)
    mu, alpha = df["mu [-]"].iloc[0], df["alpha [-]"].iloc[0]
    ax.set_title(rf"Critical manifold $\mathcal{{M}}_0$, $\mu={mu:g}$, $\alpha={alpha:g}$", fontsize=10)
    ax.legend(fontsize=8, loc="upper left")
    return fig

"""Fig. 6: mitigation limits against mu, predicted and simulated, for four eps."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd
import xarray as xr
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from ._style import BLACK, BLUE, GRAY, GREEN, ORANGE, coefficient_text, eq, new_figure, parameters
from .tables import fig06_table as table

__all__ = ["make_figure", "draw", "table"]

#: predicted series of the table -> (legend label, line style)
_PREDICTED = {
    "rho0* zeroth order (eq:laidNES)": (
        rf"$\rho^*_0$ zeroth order ({eq('eq:laidNES')})",
        dict(color=BLUE, lw=1.5),
    ),
    "rho^U_eps solved (eq:defNewrhoml)": (
        rf"$\rho^U_\epsilon$ solved ({eq('eq:defNewrhoml')})",
        dict(color=GREEN, lw=1.8),
    ),
    "rho^U_eps asymptotic (eq:mitlimEps)": (
        rf"$\rho^U_\epsilon$ asymptotic ({eq('eq:mitlimEps')})",
        dict(color=ORANGE, lw=1.5),
    ),
}
#: simulated series -> (colour, marker size, z-order); full order above the slow flow
_SIMULATED = {"full order": (BLACK, 4, 4), "slow flow": (GRAY, 5, 3)}


def make_figure(limits: xr.Dataset, sweeps: Sequence[xr.Dataset] = ()) -> Figure:
    """Fig. 6 from the analytic limits and the sweeps: ``draw(table(limits, sweeps))``.

    Parameters
    ----------
    limits : xarray.Dataset
        From :func:`nes_repro.pipeline.analytics.analytic_limits_dataset`.
    sweeps : sequence of xarray.Dataset
        Simulated limits, one dataset per (system, eps) with coordinate ``mu`` and
        variables ``rho_limit``, ``rho_lo``, ``rho_hi`` (attrs ``system``, ``eps``).
    """
    return draw(table(limits, sweeps))


def _simulated(ax: Axes, sim: pd.DataFrame) -> float:
    """Draw the simulated limits of one panel with their harmless/harmful band; lowest band edge."""
    lows = [0.0]
    for name, (color, ms, z) in _SIMULATED.items():
        one = sim[sim["series"] == name]
        if one.empty:
            continue
        y, lo, hi = (one[c].to_numpy(float) for c in ("rho [-]", "rho_lo [-]", "rho_hi [-]"))
        ax.errorbar(
            one["mu [-]"].to_numpy(float),
            y,
            yerr=np.vstack([y - lo, hi - y]),
            fmt="o",
            ms=ms,
            color=color,
            mfc=color,
            elinewidth=0.8,
            capsize=2,
            label=name,
            zorder=z,
        )
        if np.isfinite(lo).any():
            lows.append(float(np.nanmin(lo)))
    return min(lows)


def _clip_note(ax: Axes, here: pd.DataFrame, lo: float, hi: float) -> None:
    """Say where a predicted curve leaves the panel's rho range, instead of clipping silently."""
    notes = []
    for series, (label, _) in _PREDICTED.items():
        one = here[here["series"] == series]
        mu, y = one["mu [-]"].to_numpy(float), one["rho [-]"].to_numpy(float)
        out = np.isfinite(y) & ((y < lo) | (y > hi))
        if not out.any():
            continue
        # contiguous runs of clipped points, as mu intervals
        edges = np.flatnonzero(np.diff(np.concatenate([[0], out.astype(int), [0]])))
        spans = ", ".join(f"[{mu[i]:.2f}, {mu[j - 1]:.2f}]" for i, j in zip(edges[::2], edges[1::2]))
        notes.append(f"{label.split(' (')[0]} leaves the panel for $\\mu$ in {spans}")
    if notes:
        ax.text(0.02, 0.02, "\n".join(notes), transform=ax.transAxes, fontsize=6, va="bottom", color=ORANGE)


def draw(df: pd.DataFrame) -> Figure:
    """One panel per eps: the three predictions as lines, the simulations as points with bands.

    Where the harmless/harmful bracket of a simulated limit is wider than the search
    tolerance the band shows as an error bar.

    Parameters
    ----------
    df : pandas.DataFrame
        The figure's table, :func:`nes_repro.figures.tables.fig06_table`.
    """
    pred = df[df["series"].isin(list(_PREDICTED))]
    eps = list(pd.unique(pred["eps [-]"]))
    n = len(eps)
    par = parameters(df)
    fig = new_figure(7.5, 6.2)
    fig.suptitle(
        f"wing {eq('eq:airfoilpar')}, NES {eq('eq:NESpar')}; slow flow: " + coefficient_text(par),
        fontsize=9,
    )
    axes = fig.subplots(2, (n + 1) // 2, squeeze=False).ravel()
    for k, ax in enumerate(axes):
        if k >= n:
            ax.set_visible(False)
            continue
        here = df[np.isclose(df["eps [-]"].to_numpy(float), eps[k])]
        top = 0.0
        for series, (label, style) in _PREDICTED.items():
            one = here[here["series"] == series]
            y = one["rho [-]"].to_numpy(float)
            ax.plot(one["mu [-]"].to_numpy(float), y, label=label, **style)
            if "asymptotic" not in series:
                top = max(top, float(np.nanmax(y)))
        bottom = _simulated(ax, here[here["series"].isin(list(_SIMULATED))])
        ax.set_ylim(bottom, 1.1 * top)
        _clip_note(ax, here, bottom, 1.1 * top)
        ax.set_xlim(0, 1 / np.sqrt(3))
        ax.set_title(f"({'abcdefgh'[k]}) $\\epsilon={eps[k]:g}$", fontsize=10)
        ax.set_xlabel(r"$\mu$")
        ax.set_ylabel(r"mitigation limit $\rho$")
        ax.grid(alpha=0.3)
    # one legend for every series of every panel (a panel may lack a simulated series)
    seen: dict[str, object] = {}
    for ax in axes[:n]:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            seen.setdefault(lab, h)
    axes[0].legend(list(seen.values()), list(seen), fontsize=7, loc="lower right")
    return fig

"""Atlas (beyond the paper): relative error of the three predictions over (eps, mu).

Rows: reference = full-order system (eq:airfiolnodim2a), slow flow (eq:slowRealSlow2);
columns: zeroth order (eq:laidNES), solved eq:defNewrhoml, asymptotic eq:mitlimEps.
Colour: the signed relative error prediction / simulated limit - 1 on a symmetric log scale
(red: the prediction is above the simulation, unsafe; blue: below; white: within 0.1 %),
saturated at +-100 % (the colour bar's arrows); lines: the 2 %, 5 % and 10 % contours of its
magnitude, labelled on a white ground; hatched cells: the reference's limit search found
harmless and harmful rho interleaved (non-monotone band).
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr
from matplotlib.colors import SymLogNorm
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from ._atlas_common import cell_edges, grid_of, hatch_cells, label_contours
from ._style import eq, new_figure

_TITLES = {
    "zeroth": rf"zeroth order $\rho^*_0$ ({eq('eq:laidNES')})",
    "solved": rf"solved $\rho^U_\epsilon$ ({eq('eq:defNewrhoml')})",
    "asymptotic": rf"asymptotic $\rho^U_\epsilon$ ({eq('eq:mitlimEps')})",
}
_REF = {"full": "full order", "slow": "slow flow"}
#: the prediction's equation, by its LaTeX label (the table's ``equation`` column)
_EQ = {"zeroth": "eq:laidNES", "solved": "eq:defNewrhoml", "asymptotic": "eq:mitlimEps"}
_PRED = {"zeroth": "rho0_star", "solved": "rho_eps_U", "asymptotic": "rho_eps_U_asym"}
#: Contour levels of |relative error| (fractions).
LEVELS = (0.02, 0.05, 0.10)
_CONTOUR_COLORS = ("k", "tab:green", "tab:purple")
_COLORBAR_LABEL = (
    "relative error, prediction / simulation $-$ 1\n(red: above the simulation; saturates at $\\pm$100 %)"
)


def make_figure(atlas: xr.Dataset) -> Figure:
    """Error maps from the merged atlas: ``draw(table(atlas))``.

    Parameters
    ----------
    atlas : xarray.Dataset
        From :func:`nes_repro.pipeline.atlas.merge_atlas`.
    """
    return draw(table(atlas))


def draw(df: pd.DataFrame) -> Figure:
    """Error maps, one panel per (reference, law), from the table of :func:`table`.

    Parameters
    ----------
    df : pandas.DataFrame
        One row per (law, reference, eps, mu), as :func:`table` returns it.
    """
    # full order first: it is the reference a user's structure obeys
    refs = sorted(pd.unique(df["reference"]), key=lambda r: (r != "full", str(r)))
    laws = list(pd.unique(df["law"]))
    eps, mu = np.unique(df["eps [-]"].to_numpy(float)), np.unique(df["mu [-]"].to_numpy(float))
    ee, em = cell_edges(eps, mu)
    fig = new_figure(3.3 * len(laws) + 0.8, 2.9 * len(refs) + 0.3)
    axes = fig.subplots(len(refs), len(laws), squeeze=False, sharex=True, sharey=True)
    # signed: a sign change of the error is a white band, not a dark streak of |error|
    norm = SymLogNorm(linthresh=1e-3, linscale=0.3, vmin=-1.0, vmax=1.0, base=10)
    mesh = None
    for r, ref in enumerate(refs):
        for c, law in enumerate(laws):
            ax = axes[r, c]
            one = df[(df["law"] == law) & (df["reference"] == ref)]
            signed = grid_of(one, "rel_error [%]", eps, mu) / 100.0  # (eps, mu)
            err = np.abs(signed)
            nm = grid_of(one, "non_monotone [bool]", eps, mu) > 0
            ax.set_facecolor("0.55")  # undefined prediction (no root of eq:defNewrhoml)
            mesh = ax.pcolormesh(
                ee,
                em,
                np.clip(signed, -1.0, 1.0).T,
                norm=norm,
                cmap="RdBu_r",
                shading="flat",
                rasterized=True,
            )
            if eps.size > 1 and mu.size > 1 and np.isfinite(err).sum() > 3:
                cs = ax.contour(eps, mu, err.T, levels=LEVELS, colors=_CONTOUR_COLORS, linewidths=1.2)
                label_contours(ax, cs, lambda v: f"{100 * v:.0f} %", fontsize=8, alpha=0.85, pad=0.6)
            hatch_cells(ax, eps, mu, nm)
            ax.set_xscale("log")
            ax.set_xlim(ee[0], ee[-1])
            ax.set_ylim(em[0], em[-1])
            ax.set_title(
                f"({'abcdefghi'[r * len(laws) + c]}) {_TITLES.get(law, law)}\nvs {_REF.get(ref, ref)}",
                fontsize=8,
            )
            if r == len(refs) - 1:
                ax.set_xlabel(r"$\epsilon$")
            if c == 0:
                ax.set_ylabel(r"$\mu$")
    _legend(fig)
    ticks = [-1.0, -0.1, -0.01, 0.0, 0.01, 0.1, 1.0]
    cbar = fig.colorbar(
        mesh,
        ax=axes,
        extend="both",
        shrink=0.85,
        ticks=ticks,
        label=_COLORBAR_LABEL,
    )
    cbar.ax.set_yticklabels([f"{100 * t:+.0f} %" if t else "0" for t in ticks])
    return fig


def _legend(fig: Figure) -> None:
    handles = [
        Line2D([], [], color=c, lw=1.2, label=f"{100 * v:.0f} % contour")
        for v, c in zip(LEVELS, _CONTOUR_COLORS, strict=True)
    ]
    handles.append(
        Patch(fill=False, hatch="////", edgecolor="k", lw=0.0, label="non-monotone band of the reference")
    )
    handles.append(Patch(facecolor="0.55", edgecolor="k", lw=0.5, label="prediction undefined"))
    fig.legend(
        handles=handles,
        loc="outside lower center",
        ncol=len(handles),
        fontsize=8,
        framealpha=1.0,
    )


def table(atlas: xr.Dataset) -> pd.DataFrame:
    """Plotted data, one row per (law, reference, eps, mu), with the error's uncertainty band."""
    rows = []
    for law in atlas.law.values:
        pred = atlas[_PRED[law]]
        for ref in atlas.reference.values:
            e = atlas.sel(law=law, reference=ref)
            sim = atlas.sel(system=ref)
            for i, ev in enumerate(atlas.eps.values):
                for j, mv in enumerate(atlas.mu.values):
                    p = pred.values[j] if pred.ndim == 1 else pred.values[i, j]
                    rows.append(
                        {
                            "law": law,
                            "equation": _EQ[law],
                            "reference": ref,
                            "eps [-]": ev,
                            "mu [-]": mv,
                            "rho_predicted [-]": p,
                            "rho_simulated [-]": float(sim.rho_limit.values[i, j]),
                            "rho_simulated_lo [-]": float(sim.rho_lo.values[i, j]),
                            "rho_simulated_hi [-]": float(sim.rho_hi.values[i, j]),
                            "rel_error [%]": 100 * float(e.err.values[i, j]),
                            "rel_error_lo [%]": 100 * float(e.err_lo.values[i, j]),
                            "rel_error_hi [%]": 100 * float(e.err_hi.values[i, j]),
                            "non_monotone [bool]": bool(sim.non_monotone.values[i, j]),
                            "roundoff_sensitive [bool]": bool(sim.roundoff_sensitive.values[i, j])
                            if "roundoff_sensitive" in sim
                            else False,
                        }
                    )
    return pd.DataFrame(rows)

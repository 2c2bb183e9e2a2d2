"""Atlas (beyond the paper): the full-order mitigation limit over (eps, mu), rho and Theta.

Colour: the full-order limit (eq:airfiolnodim2a, last harmless value) in rho (a) and in
the physical parameter Theta (b); hatched cells: non-monotone band.  Curves: the optimal
damping of the theory -- mu^opt_0 (eq:muopt0), the maximiser of the solved
eq:defNewrhoml and eq:muoptEpsAs -- and of the simulations (maximiser over the mu grid of
the simulated limit, parabolic refinement; full order and slow flow).
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr
from matplotlib.figure import Figure

from ._atlas_common import cell_edges, grid_of, hatch_cells, label_contours
from ._style import BLACK, BLUE, GRAY, GREEN, ORANGE, eq, new_figure

SYSTEM = "full"


#: curve series of the table -> (legend label, line style)
_CURVES = {
    "mu_opt_zeroth": (rf"$\mu^{{opt}}_0$ ({eq('eq:muopt0')})", dict(color=BLUE, lw=1.5)),
    "mu_opt_solved": (r"max of solved $\rho^U_\epsilon$", dict(color=GREEN, lw=1.8)),
    "mu_opt_asym": (
        rf"$\mu^{{opt}}_\epsilon$ ({eq('eq:muoptEpsAs')}, sign corrected: errata E10)",
        dict(color=ORANGE, lw=1.5, ls="--"),
    ),
    "mu_opt_sim_full": (
        "max of simulated limit (full order)",
        dict(color=BLACK, marker="o", ms=4, lw=0.8, mfc="w"),
    ),
    "mu_opt_sim_slow": (
        "max of simulated limit (slow flow)",
        dict(color=GRAY, marker="s", ms=4, lw=0.8, mfc="w"),
    ),
}


def _curves(atlas: xr.Dataset) -> list[tuple[str, np.ndarray]]:
    """The optimal-mu curves of the atlas, by series name, in drawing order."""
    eps = atlas.eps.values
    out = [
        ("mu_opt_zeroth", np.full(eps.size, float(atlas.mu_opt_zeroth))),
        ("mu_opt_solved", atlas.mu_opt_solved.values),
        ("mu_opt_asym", atlas.mu_opt_asym.values),
    ]
    for s in ("full", "slow"):
        if s in list(atlas.system.values):
            out.append((f"mu_opt_sim_{s}", atlas.mu_opt_sim.sel(system=s).values))
    return out


def make_figure(atlas: xr.Dataset) -> Figure:
    """Limit maps from the merged atlas: ``draw(table(atlas))``.

    Parameters
    ----------
    atlas : xarray.Dataset
        From :func:`nes_repro.pipeline.atlas.merge_atlas` (must hold ``system="full"``).
    """
    return draw(table(atlas))


def draw(df: pd.DataFrame) -> Figure:
    """(a) full-order limit rho, (b) the same in Theta, with the optimal-mu curves.

    Parameters
    ----------
    df : pandas.DataFrame
        As :func:`table` returns it: the map cells (series ``full_order_limit``) and the
        points of each curve of ``_CURVES``.
    """
    cells = df[df["series"] == "full_order_limit"]
    eps, mu = np.unique(cells["eps [-]"].to_numpy(float)), np.unique(cells["mu [-]"].to_numpy(float))
    ee, em = cell_edges(eps, mu)
    theta_col = next(c for c in df.columns if c.endswith("_limit [-]") and c != "rho_limit [-]")
    name = theta_col.removesuffix("_limit [-]")
    sym = r"\Theta" if name == "Theta" else name
    fig = new_figure(10.0, 4.8)
    axes = fig.subplots(1, 2, sharey=True)
    for ax, col, lab, cmap in (
        (axes[0], "rho_limit [-]", r"full-order limit $\rho$", "magma"),
        (axes[1], theta_col, rf"full-order limit ${sym}$", "cividis"),
    ):
        z = grid_of(cells, col, eps, mu)
        ax.set_facecolor("0.8")
        mesh = ax.pcolormesh(ee, em, z.T, cmap=cmap, shading="flat", rasterized=True)
        if eps.size > 1 and mu.size > 1 and np.isfinite(z).sum() > 3:
            cs = ax.contour(eps, mu, z.T, levels=8, colors="w", linewidths=0.6, alpha=0.8)
            label_contours(ax, cs, "%.3g", fontsize=7, alpha=0.8, pad=0.4)
        nm = grid_of(cells, "non_monotone [bool]", eps, mu) > 0
        hatch_cells(ax, eps, mu, nm, label="non-monotone band")
        for key, (clab, kw) in _CURVES.items():
            curve = df[df["series"] == key]
            if curve.empty:
                continue
            y = curve["mu [-]"].to_numpy(float)
            # eq:muoptEpsAs leaves the admissible range at large eps: draw it only inside
            ax.plot(curve["eps [-]"].to_numpy(float), np.where(y < em[-1], y, np.nan), label=clab, **kw)
        fig.colorbar(mesh, ax=ax, label=lab, shrink=0.9)
        ax.set_xscale("log")
        ax.set_xlim(ee[0], ee[-1])
        ax.set_ylim(em[0], em[-1])
        ax.set_xlabel(r"$\epsilon$")
    axes[0].set_ylabel(r"$\mu$")
    axes[0].set_title(r"(a) mitigation limit in $\rho$", fontsize=10)
    axes[1].set_title(rf"(b) mitigation limit in ${sym}$", fontsize=10)
    h, lab = axes[0].get_legend_handles_labels()
    fig.legend(h, lab, loc="outside lower center", ncol=3, fontsize=8, frameon=False)
    return fig


def table(atlas: xr.Dataset) -> pd.DataFrame:
    """Plotted data: one row per map cell (series ``full_order_limit``) and per curve point.

    The limit in the physical parameter is the column ``<name>_limit [-]``, ``<name>``
    being the atlas's ``parameter_name`` (``Theta`` for the wing).
    """
    sim = atlas.sel(system=SYSTEM)
    name = atlas.attrs.get("parameter_name", "Theta")
    rows = []
    for i, ev in enumerate(atlas.eps.values):
        for j, mv in enumerate(atlas.mu.values):
            rows.append(
                {
                    "series": "full_order_limit",
                    "eps [-]": ev,
                    "mu [-]": mv,
                    "rho_limit [-]": float(sim.rho_limit.values[i, j]),
                    "rho_lo [-]": float(sim.rho_lo.values[i, j]),
                    "rho_hi [-]": float(sim.rho_hi.values[i, j]),
                    f"{name}_limit [-]": float(sim.theta_limit.values[i, j]),
                    "non_monotone [bool]": bool(sim.non_monotone.values[i, j]),
                    "roundoff_sensitive [bool]": bool(sim.roundoff_sensitive.values[i, j])
                    if "roundoff_sensitive" in sim
                    else False,
                }
            )
    for key, y in _curves(atlas):
        rows += [
            {"series": key, "eps [-]": ev, "mu [-]": float(m)}
            for ev, m in zip(atlas.eps.values, y, strict=True)
        ]
    return pd.DataFrame(rows)

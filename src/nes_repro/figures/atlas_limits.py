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

from ._atlas_common import cell_edges, hatch_cells
from ._style import BLACK, BLUE, GRAY, GREEN, ORANGE, new_figure

SYSTEM = "full"


def _curves(atlas: xr.Dataset) -> list[tuple[str, str, np.ndarray, dict]]:
    eps = atlas.eps.values
    out = [
        (
            "mu_opt_zeroth",
            r"$\mu^{opt}_0$ (eq. muopt0)",
            np.full(eps.size, float(atlas.mu_opt_zeroth)),
            dict(color=BLUE, lw=1.5),
        ),
        (
            "mu_opt_solved",
            r"max of solved $\rho^U_\epsilon$",
            atlas.mu_opt_solved.values,
            dict(color=GREEN, lw=1.8),
        ),
        (
            "mu_opt_asym",
            r"$\mu^{opt}_\epsilon$ (eq. muoptEpsAs)",
            atlas.mu_opt_asym.values,
            dict(color=ORANGE, lw=1.5, ls="--"),
        ),
    ]
    for s, (col, mk) in {"full": (BLACK, "o"), "slow": (GRAY, "s")}.items():
        if s in list(atlas.system.values):
            lab = "full order" if s == "full" else "slow flow"
            out.append(
                (
                    f"mu_opt_sim_{s}",
                    f"max of simulated limit ({lab})",
                    atlas.mu_opt_sim.sel(system=s).values,
                    dict(color=col, marker=mk, ms=4, lw=0.8, mfc="w"),
                )
            )
    return out


def make_figure(atlas: xr.Dataset) -> Figure:
    """(a) full-order limit rho, (b) the same in Theta, with the optimal-mu curves.

    Parameters
    ----------
    atlas : xarray.Dataset
        From :func:`nes_repro.pipeline.atlas.merge_atlas` (must hold ``system="full"``).
    """
    eps, mu = atlas.eps.values, atlas.mu.values
    ee, em = cell_edges(eps, mu)
    sim = atlas.sel(system=SYSTEM)
    fig = new_figure(10.0, 4.8)
    axes = fig.subplots(1, 2, sharey=True)
    name = atlas.attrs.get("parameter_name", "Theta")
    sym = r"\Theta" if name == "Theta" else name
    for ax, var, lab, cmap in (
        (axes[0], "rho_limit", r"full-order limit $\rho$", "magma"),
        (axes[1], "theta_limit", rf"full-order limit ${sym}$", "cividis"),
    ):
        z = sim[var].values
        ax.set_facecolor("0.8")
        mesh = ax.pcolormesh(ee, em, z.T, cmap=cmap, shading="flat", rasterized=True)
        if eps.size > 1 and mu.size > 1 and np.isfinite(z).sum() > 3:
            cs = ax.contour(eps, mu, z.T, levels=8, colors="w", linewidths=0.6, alpha=0.8)
            ax.clabel(cs, fmt="%.3g", fontsize=6)
        hatch_cells(ax, eps, mu, sim.non_monotone.values, label="non-monotone band")
        for _key, clab, y, kw in _curves(atlas):
            # eq:muoptEpsAs leaves the admissible range at large eps: draw it only inside
            ax.plot(eps, np.where(y < em[-1], y, np.nan), label=clab, **kw)
        fig.colorbar(mesh, ax=ax, label=lab, shrink=0.9)
        ax.set_xscale("log")
        ax.set_xlim(ee[0], ee[-1])
        ax.set_ylim(em[0], em[-1])
        ax.set_xlabel(r"$\epsilon$")
    axes[0].set_ylabel(r"$\mu$")
    axes[0].set_title(r"(a) mitigation limit in $\rho$", fontsize=10)
    axes[1].set_title(rf"(b) mitigation limit in ${sym}$", fontsize=10)
    h, lab = axes[0].get_legend_handles_labels()
    fig.legend(h, lab, loc="outside lower center", ncol=3, fontsize=7, frameon=False)
    return fig


def table(atlas: xr.Dataset) -> pd.DataFrame:
    """Plotted data: one row per map cell (series ``full_order_limit``) and per curve point."""
    sim = atlas.sel(system=SYSTEM)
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
                    "Theta_limit [-]": float(sim.theta_limit.values[i, j]),
                    "non_monotone [bool]": bool(sim.non_monotone.values[i, j]),
                }
            )
    for key, _lab, y, _kw in _curves(atlas):
        rows += [
            {"series": key, "eps [-]": ev, "mu [-]": float(m)}
            for ev, m in zip(atlas.eps.values, y, strict=True)
        ]
    return pd.DataFrame(rows)

"""Shared pieces of the two atlas figures: a table column on the (eps, mu) grid, cell edges,
hatching, contour labels."""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.axes import Axes
from matplotlib.contour import ContourSet
from matplotlib.patches import Rectangle

__all__ = [
    "cell_edges",
    "grid_of",
    "hatch_cells",
    "label_contours",
]


def grid_of(df: pd.DataFrame, column: str, eps: np.ndarray, mu: np.ndarray) -> np.ndarray:
    """One column of an atlas table on the (eps, mu) grid (NaN where the table has no row)."""
    piv = df.pivot(index="eps [-]", columns="mu [-]", values=column)
    return piv.reindex(index=eps, columns=mu).to_numpy(dtype=float)


def cell_edges(eps: np.ndarray, mu: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Cell edges: geometric midpoints in eps (log axis), arithmetic midpoints in mu."""
    le = np.log(np.asarray(eps, float))
    if le.size > 1:
        de = np.diff(le)
        ee = np.exp(np.concatenate([[le[0] - de[0] / 2], le[:-1] + de / 2, [le[-1] + de[-1] / 2]]))
    else:
        ee = np.exp(le[0] + np.array([-0.1, 0.1]))
    mu = np.asarray(mu, float)
    if mu.size > 1:
        dm = np.diff(mu)
        em = np.concatenate([[mu[0] - dm[0] / 2], mu[:-1] + dm / 2, [mu[-1] + dm[-1] / 2]])
    else:
        em = mu[0] + np.array([-0.01, 0.01])
    return ee, em


def hatch_cells(
    ax: Axes, eps: np.ndarray, mu: np.ndarray, flag: np.ndarray, label: str | None = None
) -> None:
    """Hatch every (eps, mu) cell where ``flag[eps, mu]`` is set (one rectangle per cell).

    Cells are drawn individually rather than as a smoothed contour so that each flagged
    grid point stays visible, by name, in the figure.
    """
    ee, em = cell_edges(eps, mu)
    first = True
    for i, j in zip(*np.nonzero(np.asarray(flag, bool)), strict=True):
        ax.add_patch(
            Rectangle(
                (ee[i], em[j]),
                ee[i + 1] - ee[i],
                em[j + 1] - em[j],
                fill=False,
                hatch="////",
                edgecolor="k",
                lw=0.0,
                label=label if first else None,
            )
        )
        first = False


def label_contours(ax: Axes, cs: ContourSet, fmt, fontsize: float, alpha: float, pad: float) -> None:
    """Contour labels in black on a white box, readable over any colour of the map."""
    for label in ax.clabel(cs, fmt=fmt, fontsize=fontsize, inline_spacing=2):
        label.set_color("k")
        label.set_bbox(dict(facecolor="white", edgecolor="none", alpha=alpha, pad=pad))

"""Drawing primitives of the Fig. 3 sketch: springs, dashpots, arrows, dimensions, joints.

Each takes the axes and positions in data units; springs and dashpots follow a local
(s, n) frame mapped onto a segment (:func:`straight`) or a circular arc (:func:`arc`).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
from matplotlib.axes import Axes
from matplotlib.patches import Circle, FancyArrowPatch, Wedge
from matplotlib.path import Path

__all__ = [
    "LW",
    "TEXT_KW",
    "arc",
    "arrow",
    "cg_symbol",
    "dashpot",
    "dimension",
    "extension",
    "ground",
    "joint",
    "spring",
    "straight",
]

LW = 1.1  # line width of the mechanical elements
FS = 12  # font size of the labels
# Times-like text matching the journal; set per artist (no rcParams changes).
TEXT_KW = {"fontsize": FS, "family": "STIXGeneral", "math_fontfamily": "stix"}

Mapper = Callable[[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]


def straight(p0: Sequence[float], p1: Sequence[float]) -> tuple[Mapper, float]:
    """Map local (s, n) coordinates onto the segment p0 -> p1; return (map, length)."""
    p0a, p1a = np.asarray(p0, float), np.asarray(p1, float)
    length = float(np.hypot(*(p1a - p0a)))
    t = (p1a - p0a) / length
    nrm = np.array([-t[1], t[0]])

    def mapper(s: np.ndarray, n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return p0a[0] + s * t[0] + n * nrm[0], p0a[1] + s * t[1] + n * nrm[1]

    return mapper, length


def arc(center: Sequence[float], radius: float, deg0: float, deg1: float) -> tuple[Mapper, float]:
    """Map local (s, n) coordinates onto a circular arc (n is radial)."""
    th0, th1 = np.radians(deg0), np.radians(deg1)
    sign = np.sign(th1 - th0)

    def mapper(s: np.ndarray, n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        th = th0 + sign * s / radius
        return center[0] + (radius + n) * np.cos(th), center[1] + (radius + n) * np.sin(th)

    return mapper, float(radius * abs(th1 - th0))


def spring(
    ax: Axes,
    geom: tuple[Mapper, float],
    n_peaks: int = 7,
    amp: float = 0.11,
    lead: float = 0.18,
) -> None:
    """Draw a zig-zag spring along ``geom`` (from :func:`straight` or :func:`arc`)."""
    mapper, length = geom
    m = n_peaks + 1
    s_zig = lead + (length - 2.0 * lead) * np.arange(m + 1) / m
    n_zig = np.zeros(m + 1)
    n_zig[1:-1] = amp * (-1.0) ** np.arange(n_peaks)
    s = np.concatenate([[0.0], s_zig, [length]])
    n = np.concatenate([[0.0], n_zig, [0.0]])
    # Refine the segments so that arc-mapped springs stay smooth.
    fine = np.linspace(0.0, len(s) - 1.0, 12 * (len(s) - 1) + 1)
    x, y = mapper(np.interp(fine, np.arange(len(s)), s), np.interp(fine, np.arange(len(n)), n))
    ax.plot(x, y, color="k", lw=LW, solid_joinstyle="miter", solid_capstyle="butt")


def dashpot(ax: Axes, geom: tuple[Mapper, float], width: float = 0.24) -> None:
    """Draw a dashpot (cylinder open towards the end, piston and rods) along ``geom``."""
    mapper, length = geom
    s_bottom, s_open, s_piston = 0.3 * length, 0.72 * length, 0.56 * length
    half, half_p = 0.5 * width, 0.36 * width

    def seg(s0: float, n0: float, s1: float, n1: float, k: int = 24) -> None:
        x, y = mapper(np.linspace(s0, s1, k), np.linspace(n0, n1, k))
        ax.plot(x, y, color="k", lw=LW, solid_capstyle="butt")

    seg(0.0, 0.0, s_bottom, 0.0)  # rod of the cylinder
    seg(s_bottom, -half, s_bottom, half, 2)  # bottom of the cylinder
    seg(s_bottom, -half, s_open, -half)  # walls
    seg(s_bottom, half, s_open, half)
    seg(s_piston, -half_p, s_piston, half_p, 2)  # piston
    seg(s_piston, 0.0, length, 0.0)  # piston rod


def ground(ax: Axes, x0: float, x1: float, y: float, n: int = 9, h: float = 0.14) -> None:
    """Hatched ceiling: a line at height ``y`` with short strokes above it."""
    ax.plot([x0, x1], [y, y], color="k", lw=1.4, solid_capstyle="butt")
    for xs in np.linspace(x0 + 0.02, x1 - h, n):
        ax.plot([xs, xs + h], [y, y + h], color="k", lw=0.8)


def arrow(
    ax: Axes,
    start: Sequence[float],
    end: Sequence[float] | None = None,
    *,
    path: Path | None = None,
    style: str = "-|>",
    lw: float = 1.0,
    scale: float = 11.0,
    color: str = "k",
    zorder: float = 4.0,
) -> None:
    """Straight arrow ``start -> end``, or an arrow along ``path``."""
    kw = {"arrowstyle": style, "mutation_scale": scale, "lw": lw, "color": color, "zorder": zorder}
    if path is not None:
        patch = FancyArrowPatch(path=path, **kw)
    else:
        patch = FancyArrowPatch(start, end, shrinkA=0.0, shrinkB=0.0, **kw)
    ax.add_patch(patch)


def dimension(ax: Axes, x0: float, x1: float, y: float, label: str) -> None:
    """Double-headed dimension line between abscissae x0 and x1 with a label below."""
    arrow(ax, (x0, y), (x1, y), style="<|-|>", lw=0.8, scale=9.0)
    ax.text(0.5 * (x0 + x1), y - 0.07, label, ha="center", va="top", **TEXT_KW)


def extension(ax: Axes, x: float, y0: float, y1: float) -> None:
    """Thin dashed extension line of a dimension."""
    ax.plot([x, x], [y0, y1], color="0.35", lw=0.6, ls=(0, (3, 2)))


def joint(ax: Axes, x: float, y: float, r: float = 0.035) -> None:
    """Small filled dot marking a rigid connection."""
    ax.add_patch(Circle((x, y), r, color="k", zorder=5))


def cg_symbol(ax: Axes, x: float, y: float, r: float = 0.075) -> None:
    """Centre-of-gravity symbol: circle with two opposite filled quadrants."""
    ax.add_patch(Circle((x, y), r, facecolor="w", edgecolor="k", lw=0.8, zorder=6))
    for theta in (0.0, 180.0):
        ax.add_patch(Wedge((x, y), r, theta, theta + 90.0, color="k", lw=0, zorder=6))

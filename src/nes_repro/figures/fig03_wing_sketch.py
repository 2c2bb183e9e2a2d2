"""Fig. 3: sketch of the two-DOF aircraft wing section coupled to one NES.

The original figure file of Bergeot (2021), section 5.1 (``fig:Airfoil``), is not
available, so the sketch is drawn programmatically from the model of
``eq:airfioldim``:

* a NACA 0012 wing section in a uniform flow :math:`U` coming from the left;
* the aerodynamic centre A (quarter chord), the elastic axis B and the centre of
  gravity G on the chord line;
* the heave :math:`z` and the pitch :math:`\\varphi` of the section, restrained at B
  by a heave spring :math:`K_z` (+ cubic :math:`K_z^{NL}`) with a damper :math:`C_z`
  and a torsional spring :math:`K_\\varphi` (+ cubic :math:`K_\\varphi^{NL}`) with a
  torsional damper :math:`C_\\varphi`;
* the NES, a small mass :math:`m_y` with displacement :math:`y`, attached at the
  offset :math:`d` from B through a cubic spring :math:`K_y^{NL}` and a damper
  :math:`C_y`;
* the distances :math:`e` (A from B, positive ahead of B) and :math:`d` (NES from B).

Sign conventions are those implied by ``eq:airfioldim``: :math:`z` and :math:`y` are
positive downwards and :math:`\\varphi` is positive nose-up (the lift enters the heave
equation with a ``+`` sign and the NES stretch is :math:`z - d\\varphi - y`).  The
points are placed to scale with the paper's values (``eq:airfoilpar`` and
``eq:NESpar``): :math:`e = \\eta b = 0.4\\,b`, :math:`BG = s_\\varphi b = 0.2\\,b` and
:math:`|d| = |\\delta| b = 0.8\\,b`, the NES lying behind B because
:math:`\\delta = -0.8 < 0` (``d`` is positive ahead of B, like ``e``).

Run ``python -m nes_repro.figures.fig03_wing_sketch out.pdf`` to write the PDF.
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Sequence

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Circle, FancyArrowPatch, Polygon, Rectangle, Wedge
from matplotlib.path import Path

__all__ = ["make_figure", "geometry", "main"]

# --------------------------------------------------------------------------- geometry
# Data units; the chord line lies on y = 0 with the leading edge at x = 0.
_CHORD = 5.0
_SEMICHORD = _CHORD / 2.0  # b = L/2
_ETA, _S_PHI, _DELTA = 0.4, 0.2, -0.8  # eta = e/b, s_phi = BG/b, delta = d/b
_X_A = 0.25 * _CHORD  # aerodynamic centre at the quarter chord
_X_B = _X_A + _ETA * _SEMICHORD  # e is positive ahead of B (towards the nose)
_X_G = _X_B + _S_PHI * _SEMICHORD  # G behind B (S_phi = m BG > 0)
_X_NES = _X_B - _DELTA * _SEMICHORD  # d positive ahead of B; delta < 0 -> aft

_Y_CEIL = 2.2  # heave support (ceiling)
_Y_CARRIAGE = 1.12  # bar joining K_z and C_z, linked to B
_R_TORSION = 0.74  # radius of the torsional spring / damper arcs around B
_Y_DIM = -0.62  # dimension lines e and d
_Y_NES_BAR = -0.98  # bar carrying K_y^NL and C_y
_Y_NES_MASS = -1.78  # top of the NES mass
_H_NES_MASS = 0.46

_LW = 1.1  # line width of the mechanical elements
_FS = 12  # font size of the labels
_XLIM = (-2.0, 5.55)
_YLIM = (-2.45, 2.42)

# Times-like text matching the journal; set per artist (no rcParams changes).
_TEXT_KW = {"fontsize": _FS, "family": "STIXGeneral", "math_fontfamily": "stix"}

_Mapper = Callable[[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]


# ---------------------------------------------------------------------------- helpers
def _naca00xx(thickness: float = 0.12, n: int = 201) -> tuple[np.ndarray, np.ndarray]:
    """Closed outline of a symmetric NACA 4-digit section of chord ``_CHORD``."""
    beta = np.linspace(0.0, np.pi, n)
    xc = 0.5 * (1.0 - np.cos(beta))  # cosine spacing, refined at both edges
    yt = _half_thickness(xc * _CHORD, thickness)
    x = np.concatenate([xc[::-1], xc[1:]]) * _CHORD
    y = np.concatenate([yt[::-1], -yt[1:]])
    return x, y


def _half_thickness(x: np.ndarray | float, thickness: float = 0.12) -> np.ndarray:
    """NACA 00xx half thickness at abscissa ``x`` (closed trailing edge)."""
    xc = np.clip(np.asarray(x, dtype=float) / _CHORD, 0.0, 1.0)
    poly = 0.2969 * np.sqrt(xc) - 0.1260 * xc - 0.3516 * xc**2 + 0.2843 * xc**3 - 0.1036 * xc**4
    return 5.0 * thickness * _CHORD * poly


def _straight(p0: Sequence[float], p1: Sequence[float]) -> tuple[_Mapper, float]:
    """Map local (s, n) coordinates onto the segment p0 -> p1; return (map, length)."""
    p0a, p1a = np.asarray(p0, float), np.asarray(p1, float)
    length = float(np.hypot(*(p1a - p0a)))
    t = (p1a - p0a) / length
    nrm = np.array([-t[1], t[0]])

    def mapper(s: np.ndarray, n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return p0a[0] + s * t[0] + n * nrm[0], p0a[1] + s * t[1] + n * nrm[1]

    return mapper, length


def _arc(center: Sequence[float], radius: float, deg0: float, deg1: float) -> tuple[_Mapper, float]:
    """Map local (s, n) coordinates onto a circular arc (n is radial)."""
    th0, th1 = np.radians(deg0), np.radians(deg1)
    sign = np.sign(th1 - th0)

    def mapper(s: np.ndarray, n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        th = th0 + sign * s / radius
        return center[0] + (radius + n) * np.cos(th), center[1] + (radius + n) * np.sin(th)

    return mapper, float(radius * abs(th1 - th0))


def _spring(
    ax: Axes,
    geom: tuple[_Mapper, float],
    n_peaks: int = 7,
    amp: float = 0.11,
    lead: float = 0.18,
) -> None:
    """Draw a zig-zag spring along ``geom`` (from :func:`_straight` or :func:`_arc`)."""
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
    ax.plot(x, y, color="k", lw=_LW, solid_joinstyle="miter", solid_capstyle="butt")


def _dashpot(ax: Axes, geom: tuple[_Mapper, float], width: float = 0.24) -> None:
    """Draw a dashpot (cylinder open towards the end, piston and rods) along ``geom``."""
    mapper, length = geom
    s_bottom, s_open, s_piston = 0.3 * length, 0.72 * length, 0.56 * length
    half, half_p = 0.5 * width, 0.36 * width

    def seg(s0: float, n0: float, s1: float, n1: float, k: int = 24) -> None:
        x, y = mapper(np.linspace(s0, s1, k), np.linspace(n0, n1, k))
        ax.plot(x, y, color="k", lw=_LW, solid_capstyle="butt")

    seg(0.0, 0.0, s_bottom, 0.0)  # rod of the cylinder
    seg(s_bottom, -half, s_bottom, half, 2)  # bottom of the cylinder
    seg(s_bottom, -half, s_open, -half)  # walls
    seg(s_bottom, half, s_open, half)
    seg(s_piston, -half_p, s_piston, half_p, 2)  # piston
    seg(s_piston, 0.0, length, 0.0)  # piston rod


def _ground(ax: Axes, x0: float, x1: float, y: float, n: int = 9, h: float = 0.14) -> None:
    """Hatched ceiling: a line at height ``y`` with short strokes above it."""
    ax.plot([x0, x1], [y, y], color="k", lw=1.4, solid_capstyle="butt")
    for xs in np.linspace(x0 + 0.02, x1 - h, n):
        ax.plot([xs, xs + h], [y, y + h], color="k", lw=0.8)


def _arrow(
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


def _dimension(ax: Axes, x0: float, x1: float, y: float, label: str) -> None:
    """Double-headed dimension line between abscissae x0 and x1 with a label below."""
    _arrow(ax, (x0, y), (x1, y), style="<|-|>", lw=0.8, scale=9.0)
    ax.text(0.5 * (x0 + x1), y - 0.07, label, ha="center", va="top", **_TEXT_KW)


def _extension(ax: Axes, x: float, y0: float, y1: float) -> None:
    """Thin dashed extension line of a dimension."""
    ax.plot([x, x], [y0, y1], color="0.35", lw=0.6, ls=(0, (3, 2)))


def _joint(ax: Axes, x: float, y: float, r: float = 0.035) -> None:
    """Small filled dot marking a rigid connection."""
    ax.add_patch(Circle((x, y), r, color="k", zorder=5))


def _cg_symbol(ax: Axes, x: float, y: float, r: float = 0.075) -> None:
    """Centre-of-gravity symbol: circle with two opposite filled quadrants."""
    ax.add_patch(Circle((x, y), r, facecolor="w", edgecolor="k", lw=0.8, zorder=6))
    for theta in (0.0, 180.0):
        ax.add_patch(Wedge((x, y), r, theta, theta + 90.0, color="k", lw=0, zorder=6))


# -------------------------------------------------------------------------- the sketch
def make_figure() -> Figure:
    """Draw the sketch of the two-DOF wing section coupled to one NES (Fig. 3).

    Returns
    -------
    matplotlib.figure.Figure
        A new 7 x 4 inch figure with a single axis-free, equal-aspect axes holding
        the NACA 0012 section, the points A, B and G, the dimensions e and d, the
        heave z, pitch phi and NES displacement y arrows, the springs and dampers
        (K_z, C_z, K_phi, C_phi, K_y^NL, C_y), the NES mass m_y and the flow U.

    Notes
    -----
    The figure is built with the object-oriented API only (no pyplot state and no
    rcParams changes); font settings are passed to each text artist.
    """
    fig = Figure(figsize=(7.0, 4.0))
    ax = fig.add_axes((0.0, 0.0, 1.0, 1.0))
    ax.set_xlim(*_XLIM)
    ax.set_ylim(*_YLIM)
    ax.set_aspect("equal", adjustable="box")
    ax.set_axis_off()

    # --- wing section, chord line and points A, B, G
    xw, yw = _naca00xx()
    ax.add_patch(
        Polygon(np.column_stack([xw, yw]), closed=True, facecolor="0.9", edgecolor="k", lw=1.4, zorder=2)
    )
    ax.plot([0.0, _CHORD], [0.0, 0.0], color="0.45", lw=0.6, ls=(0, (8, 2, 1.5, 2)), zorder=3)
    ax.add_patch(Circle((_X_A, 0.0), 0.045, color="k", zorder=6))
    _cg_symbol(ax, _X_G, 0.0)
    ax.text(_X_A + 0.07, -0.04, "A", ha="left", va="top", zorder=7, **_TEXT_KW)
    ax.text(_X_B + 0.09, -0.04, "B", ha="left", va="top", zorder=7, **_TEXT_KW)
    ax.text(_X_G + 0.09, -0.04, "G", ha="left", va="top", zorder=7, **_TEXT_KW)

    # --- heave suspension at B: K_z (+K_z^NL) and C_z hanging from the ceiling
    x_kz, x_cz = _X_B - 0.36, _X_B + 0.36
    _ground(ax, _X_B - 0.75, _X_B + 0.75, _Y_CEIL)
    _spring(ax, _straight((x_kz, _Y_CARRIAGE), (x_kz, _Y_CEIL)), n_peaks=7, amp=0.1)
    _dashpot(ax, _straight((x_cz, _Y_CEIL), (x_cz, _Y_CARRIAGE)))
    ax.plot([x_kz, x_cz], [_Y_CARRIAGE, _Y_CARRIAGE], color="k", lw=2.0, solid_capstyle="round")
    y_mid = 0.5 * (_Y_CARRIAGE + _Y_CEIL)
    ax.text(x_kz - 0.2, y_mid + 0.02, "$K_z$", ha="right", va="bottom", **_TEXT_KW)
    ax.text(x_kz - 0.2, y_mid - 0.02, "$K_z^{NL}$", ha="right", va="top", **_TEXT_KW)
    ax.text(x_cz + 0.22, y_mid, "$C_z$", ha="left", va="center", **_TEXT_KW)

    # heave z (positive downwards), next to the moving carriage
    x_z = _X_B + 1.25
    ax.plot([x_z - 0.12, x_z + 0.12], [y_mid + 0.3, y_mid + 0.3], color="k", lw=0.8)
    _arrow(ax, (x_z, y_mid + 0.3), (x_z, y_mid - 0.4))
    ax.text(x_z + 0.1, y_mid - 0.05, "$z$", ha="left", va="center", **_TEXT_KW)

    # --- link carriage -> B, torsional spring and damper around B
    y_top = _R_TORSION
    ax.plot([_X_B, _X_B], [_Y_CARRIAGE, 0.0], color="k", lw=2.0, zorder=4)
    _joint(ax, _X_B, y_top)
    deg_k, deg_c = 148.0, 32.0  # ends of the arcs, on the upper surface
    _spring(ax, _arc((_X_B, 0.0), _R_TORSION, 90.0, deg_k), n_peaks=5, amp=0.09, lead=0.1)
    _dashpot(ax, _arc((_X_B, 0.0), _R_TORSION, 90.0, deg_c), width=0.22)
    for deg in (deg_k, deg_c):  # short rigid stubs down to the wing surface
        xe = _X_B + _R_TORSION * np.cos(np.radians(deg))
        ye = _R_TORSION * np.sin(np.radians(deg))
        ys = float(_half_thickness(xe))
        ax.plot([xe, xe], [ye, ys], color="k", lw=_LW)
        _joint(ax, xe, ys)
    ax.add_patch(
        Circle((_X_B, 0.0), 0.065, facecolor="w", edgecolor="k", lw=1.2, zorder=6)
    )  # pin at the elastic axis
    xk = _X_B + (_R_TORSION + 0.28) * np.cos(np.radians(130.0))
    yk = (_R_TORSION + 0.28) * np.sin(np.radians(130.0))
    ax.text(xk, yk + 0.02, r"$K_\varphi$", ha="right", va="bottom", **_TEXT_KW)
    ax.text(xk, yk - 0.02, r"$K_\varphi^{NL}$", ha="right", va="top", **_TEXT_KW)
    xc = _X_B + (_R_TORSION + 0.18) * np.cos(np.radians(58.0))
    yc = (_R_TORSION + 0.18) * np.sin(np.radians(58.0))
    ax.text(xc, yc, r"$C_\varphi$", ha="left", va="center", **_TEXT_KW)

    # pitch phi (positive nose-up = clockwise here), arc about B on the nose side,
    # passing behind the section
    r_phi = 1.62
    th = np.radians(np.linspace(199.0, 161.0, 40))
    _arrow(ax, None, path=Path(np.column_stack([_X_B + r_phi * np.cos(th), r_phi * np.sin(th)])), zorder=1.0)
    ax.text(
        _X_B + r_phi * np.cos(np.radians(158.0)) - 0.08,
        r_phi * np.sin(np.radians(158.0)) + 0.08,
        r"$\varphi$",
        ha="right",
        va="bottom",
        **_TEXT_KW,
    )

    # --- dimensions e (A from B) and d (NES from B)
    _extension(ax, _X_A, 0.0, _Y_DIM - 0.12)
    _extension(ax, _X_B, 0.0, _Y_DIM - 0.12)
    _dimension(ax, _X_A, _X_B, _Y_DIM, "$e$")
    _dimension(ax, _X_B, _X_NES, _Y_DIM, "$d$")

    # --- NES: mass m_y hanging at d from B through K_y^NL and C_y
    y_low = -float(_half_thickness(_X_NES))
    x_ky, x_cy = _X_NES - 0.3, _X_NES + 0.3
    ax.plot([_X_NES, _X_NES], [y_low, _Y_NES_BAR], color="k", lw=_LW)
    _joint(ax, _X_NES, y_low)
    ax.plot([x_ky, x_cy], [_Y_NES_BAR, _Y_NES_BAR], color="k", lw=2.0, solid_capstyle="round")
    _spring(ax, _straight((x_ky, _Y_NES_BAR), (x_ky, _Y_NES_MASS)), n_peaks=5, amp=0.1, lead=0.14)
    _dashpot(ax, _straight((x_cy, _Y_NES_BAR), (x_cy, _Y_NES_MASS)), width=0.22)
    ax.add_patch(
        Rectangle(
            (_X_NES - 0.5, _Y_NES_MASS - _H_NES_MASS),
            1.0,
            _H_NES_MASS,
            facecolor="#d6e4f2",
            edgecolor="k",
            lw=1.2,
            zorder=3,
        )
    )
    ax.text(_X_NES, _Y_NES_MASS - 0.5 * _H_NES_MASS, "$m_y$", ha="center", va="center", zorder=4, **_TEXT_KW)
    y_nes_mid = 0.5 * (_Y_NES_BAR + _Y_NES_MASS)
    ax.text(x_ky - 0.2, y_nes_mid, "$K_y^{NL}$", ha="right", va="center", **_TEXT_KW)
    ax.text(x_cy + 0.22, y_nes_mid, "$C_y$", ha="left", va="center", **_TEXT_KW)
    # NES displacement y (positive downwards)
    x_y = _X_NES + 0.8
    y_ref = _Y_NES_MASS - 0.05
    ax.plot([x_y - 0.12, x_y + 0.12], [y_ref, y_ref], color="k", lw=0.8)
    _arrow(ax, (x_y, y_ref), (x_y, y_ref - 0.5))
    ax.text(x_y + 0.1, y_ref - 0.25, "$y$", ha="left", va="center", **_TEXT_KW)

    # --- uniform flow U from the left
    x0, x1 = -1.85, -0.35
    for yf in (-0.32, 0.0, 0.32):
        _arrow(ax, (x0, yf), (x1, yf), lw=1.0, scale=10.0, color="0.25")
    ax.text(0.5 * (x0 + x1), 0.42, "$U$", ha="center", va="bottom", **_TEXT_KW)
    return fig


def geometry():
    """The drawn geometry as a table: section outline and named points, in semichords b.

    Returns
    -------
    pandas.DataFrame
        Columns ``series`` (``outline`` or ``point``), ``label``, ``x [b]`` (from the
        leading edge, towards the trailing edge) and ``y [b]`` (chord line at 0).
    """
    import pandas as pd

    xw, yw = _naca00xx()
    pts = {
        "A (aerodynamic centre)": _X_A,
        "B (elastic axis)": _X_B,
        "G (centre of gravity)": _X_G,
        "NES attachment": _X_NES,
        "leading edge": 0.0,
        "trailing edge": _CHORD,
    }
    outline = pd.DataFrame(
        {"series": "outline", "label": "NACA 0012", "x [b]": xw / _SEMICHORD, "y [b]": yw / _SEMICHORD}
    )
    points = pd.DataFrame(
        {
            "series": "point",
            "label": list(pts),
            "x [b]": np.array(list(pts.values())) / _SEMICHORD,
            "y [b]": 0.0,
        }
    )
    return pd.concat([outline, points], ignore_index=True)


def main(out: str) -> None:
    """Write Fig. 3 to ``out`` (PDF), byte-identical from one run to the next.

    Parameters
    ----------
    out : str
        Output path, normally ending in ``.pdf``.

    Notes
    -----
    Matplotlib's PDF backend writes a ``CreationDate`` (the current time, or
    ``SOURCE_DATE_EPOCH`` if set) and a version-dependent ``Producer``; setting them
    to ``None`` drops them from the info dictionary, and the backend writes no
    ``/ID``.  The remaining content (zlib-compressed streams, object order, Type 3
    font subsets) only depends on the figure, so no ``SOURCE_DATE_EPOCH`` or
    ``pdf.compression`` setting is needed.
    """
    fig = make_figure()
    fig.savefig(
        out,
        metadata={"CreationDate": None, "ModDate": None, "Producer": None, "Creator": "nes-repro"},
    )


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "fig03_wing_sketch.pdf")

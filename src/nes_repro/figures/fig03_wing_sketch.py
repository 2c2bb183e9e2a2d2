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

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Circle, Polygon, Rectangle
from matplotlib.path import Path

from ._sketch_parts import LW as _LW
from ._sketch_parts import TEXT_KW as _TEXT_KW
from ._sketch_parts import arc as _arc
from ._sketch_parts import arrow as _arrow
from ._sketch_parts import cg_symbol as _cg_symbol
from ._sketch_parts import dashpot as _dashpot
from ._sketch_parts import dimension as _dimension
from ._sketch_parts import extension as _extension
from ._sketch_parts import ground as _ground
from ._sketch_parts import joint as _joint
from ._sketch_parts import spring as _spring
from ._sketch_parts import straight as _straight

__all__ = ["make_figure", "draw", "geometry", "table", "main"]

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

_XLIM = (-2.0, 5.55)
_YLIM = (-2.45, 2.42)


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


# -------------------------------------------------------------------------- the sketch
def make_figure() -> Figure:
    """Draw the sketch of the two-DOF wing section coupled to one NES (Fig. 3).

    Returns
    -------
    matplotlib.figure.Figure
        ``draw(geometry())``: a new 7 x 4 inch figure with a single axis-free,
        equal-aspect axes holding the NACA 0012 section, the points A, B and G, the
        dimensions e and d, the heave z, pitch phi and NES displacement y arrows, the
        springs and dampers (K_z, C_z, K_phi, C_phi, K_y^NL, C_y), the NES mass m_y and
        the flow U.

    Notes
    -----
    The figure is built with the object-oriented API only (no pyplot state and no
    rcParams changes); font settings are passed to each text artist.
    """
    return draw(geometry())


def draw(df) -> Figure:
    """Draw Fig. 3 from its table: the section outline and the named points come from ``df``.

    Parameters
    ----------
    df : pandas.DataFrame
        As :func:`geometry` returns it (coordinates in semichords b); the mechanical
        elements are placed around the points it holds.
    """
    fig = Figure(figsize=(7.0, 4.0))
    ax = fig.add_axes((0.0, 0.0, 1.0, 1.0))
    ax.set_xlim(*_XLIM)
    ax.set_ylim(*_YLIM)
    ax.set_aspect("equal", adjustable="box")
    ax.set_axis_off()
    pts = df[df["series"] == "point"].set_index("label")["x [b]"] * _SEMICHORD
    outline = df[df["series"] == "outline"]
    x_a, x_b = float(pts["A (aerodynamic centre)"]), float(pts["B (elastic axis)"])
    x_nes = float(pts["NES attachment"])
    _section(ax, outline, x_a, x_b, float(pts["G (centre of gravity)"]), float(pts["trailing edge"]))
    _heave_suspension(ax, x_b)
    _torsion(ax, x_b)
    _dimension(ax, x_a, x_b, _Y_DIM, "$e$")
    _dimension(ax, x_b, x_nes, _Y_DIM, "$d$")
    _extension(ax, x_a, 0.0, _Y_DIM - 0.12)
    _extension(ax, x_b, 0.0, _Y_DIM - 0.12)
    _nes(ax, x_nes)
    _flow(ax)
    return fig


def _section(ax: Axes, outline, x_a: float, x_b: float, x_g: float, x_te: float) -> None:
    """Wing section (outline from the table), chord line and the points A, B, G."""
    xy = outline[["x [b]", "y [b]"]].to_numpy(float) * _SEMICHORD
    ax.add_patch(Polygon(xy, closed=True, facecolor="0.9", edgecolor="k", lw=1.4, zorder=2))
    ax.plot([0.0, x_te], [0.0, 0.0], color="0.45", lw=0.6, ls=(0, (8, 2, 1.5, 2)), zorder=3)
    ax.add_patch(Circle((x_a, 0.0), 0.045, color="k", zorder=6))
    _cg_symbol(ax, x_g, 0.0)
    for x, name in ((x_a, "A"), (x_b, "B"), (x_g, "G")):
        ax.text(x + (0.07 if name == "A" else 0.09), -0.04, name, ha="left", va="top", zorder=7, **_TEXT_KW)


def _heave_suspension(ax: Axes, x_b: float) -> None:
    """K_z (+K_z^NL) and C_z hanging from the ceiling, the carriage and the heave arrow z."""
    x_kz, x_cz = x_b - 0.36, x_b + 0.36
    _ground(ax, x_b - 0.75, x_b + 0.75, _Y_CEIL)
    _spring(ax, _straight((x_kz, _Y_CARRIAGE), (x_kz, _Y_CEIL)), n_peaks=7, amp=0.1)
    _dashpot(ax, _straight((x_cz, _Y_CEIL), (x_cz, _Y_CARRIAGE)))
    ax.plot([x_kz, x_cz], [_Y_CARRIAGE, _Y_CARRIAGE], color="k", lw=2.0, solid_capstyle="round")
    y_mid = 0.5 * (_Y_CARRIAGE + _Y_CEIL)
    ax.text(x_kz - 0.2, y_mid + 0.02, "$K_z$", ha="right", va="bottom", **_TEXT_KW)
    ax.text(x_kz - 0.2, y_mid - 0.02, "$K_z^{NL}$", ha="right", va="top", **_TEXT_KW)
    ax.text(x_cz + 0.22, y_mid, "$C_z$", ha="left", va="center", **_TEXT_KW)
    # heave z (positive downwards), next to the moving carriage
    x_z = x_b + 1.25
    ax.plot([x_z - 0.12, x_z + 0.12], [y_mid + 0.3, y_mid + 0.3], color="k", lw=0.8)
    _arrow(ax, (x_z, y_mid + 0.3), (x_z, y_mid - 0.4))
    ax.text(x_z + 0.1, y_mid - 0.05, "$z$", ha="left", va="center", **_TEXT_KW)


def _torsion(ax: Axes, x_b: float) -> None:
    """Link carriage -> B, torsional spring and damper around B and the pitch arrow phi."""
    ax.plot([x_b, x_b], [_Y_CARRIAGE, 0.0], color="k", lw=2.0, zorder=4)
    _joint(ax, x_b, _R_TORSION)
    deg_k, deg_c = 148.0, 32.0  # ends of the arcs, on the upper surface
    _spring(ax, _arc((x_b, 0.0), _R_TORSION, 90.0, deg_k), n_peaks=5, amp=0.09, lead=0.1)
    _dashpot(ax, _arc((x_b, 0.0), _R_TORSION, 90.0, deg_c), width=0.22)
    for deg in (deg_k, deg_c):  # short rigid stubs down to the wing surface
        xe = x_b + _R_TORSION * np.cos(np.radians(deg))
        ye = _R_TORSION * np.sin(np.radians(deg))
        ys = float(_half_thickness(xe))
        ax.plot([xe, xe], [ye, ys], color="k", lw=_LW)
        _joint(ax, xe, ys)
    ax.add_patch(
        Circle((x_b, 0.0), 0.065, facecolor="w", edgecolor="k", lw=1.2, zorder=6)
    )  # elastic axis pin
    xk = x_b + (_R_TORSION + 0.28) * np.cos(np.radians(130.0))
    yk = (_R_TORSION + 0.28) * np.sin(np.radians(130.0))
    ax.text(xk, yk + 0.02, r"$K_\varphi$", ha="right", va="bottom", **_TEXT_KW)
    ax.text(xk, yk - 0.02, r"$K_\varphi^{NL}$", ha="right", va="top", **_TEXT_KW)
    xc = x_b + (_R_TORSION + 0.18) * np.cos(np.radians(58.0))
    yc = (_R_TORSION + 0.18) * np.sin(np.radians(58.0))
    ax.text(xc, yc, r"$C_\varphi$", ha="left", va="center", **_TEXT_KW)
    # pitch phi (positive nose-up = clockwise here), arc about B on the nose side,
    # passing behind the section
    r_phi = 1.62
    th = np.radians(np.linspace(199.0, 161.0, 40))
    _arrow(ax, None, path=Path(np.column_stack([x_b + r_phi * np.cos(th), r_phi * np.sin(th)])), zorder=1.0)
    ax.text(
        x_b + r_phi * np.cos(np.radians(158.0)) - 0.08,
        r_phi * np.sin(np.radians(158.0)) + 0.08,
        r"$\varphi$",
        ha="right",
        va="bottom",
        **_TEXT_KW,
    )


def _nes(ax: Axes, x_nes: float) -> None:
    """NES mass m_y hanging at d from B through K_y^NL and C_y, with its displacement y."""
    y_low = -float(_half_thickness(x_nes))
    x_ky, x_cy = x_nes - 0.3, x_nes + 0.3
    ax.plot([x_nes, x_nes], [y_low, _Y_NES_BAR], color="k", lw=_LW)
    _joint(ax, x_nes, y_low)
    ax.plot([x_ky, x_cy], [_Y_NES_BAR, _Y_NES_BAR], color="k", lw=2.0, solid_capstyle="round")
    _spring(ax, _straight((x_ky, _Y_NES_BAR), (x_ky, _Y_NES_MASS)), n_peaks=5, amp=0.1, lead=0.14)
    _dashpot(ax, _straight((x_cy, _Y_NES_BAR), (x_cy, _Y_NES_MASS)), width=0.22)
    ax.add_patch(
        Rectangle(
            (x_nes - 0.5, _Y_NES_MASS - _H_NES_MASS),
            1.0,
            _H_NES_MASS,
            facecolor="#d6e4f2",
            edgecolor="k",
            lw=1.2,
            zorder=3,
        )
    )
    ax.text(x_nes, _Y_NES_MASS - 0.5 * _H_NES_MASS, "$m_y$", ha="center", va="center", zorder=4, **_TEXT_KW)
    y_nes_mid = 0.5 * (_Y_NES_BAR + _Y_NES_MASS)
    ax.text(x_ky - 0.2, y_nes_mid, "$K_y^{NL}$", ha="right", va="center", **_TEXT_KW)
    ax.text(x_cy + 0.22, y_nes_mid, "$C_y$", ha="left", va="center", **_TEXT_KW)
    # NES displacement y (positive downwards)
    x_y = x_nes + 0.8
    y_ref = _Y_NES_MASS - 0.05
    ax.plot([x_y - 0.12, x_y + 0.12], [y_ref, y_ref], color="k", lw=0.8)
    _arrow(ax, (x_y, y_ref), (x_y, y_ref - 0.5))
    ax.text(x_y + 0.1, y_ref - 0.25, "$y$", ha="left", va="center", **_TEXT_KW)


def _flow(ax: Axes) -> None:
    """Uniform flow U from the left."""
    x0, x1 = -1.85, -0.35
    for yf in (-0.32, 0.0, 0.32):
        _arrow(ax, (x0, yf), (x1, yf), lw=1.0, scale=10.0, color="0.25")
    ax.text(0.5 * (x0 + x1), 0.42, "$U$", ha="center", va="bottom", **_TEXT_KW)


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


#: The figure's table (the common name of every figure module).
table = geometry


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

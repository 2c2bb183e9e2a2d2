"""Fig. 4: full-order wing+NES responses (eq:airfiolnodim) for four Theta, with and without NES."""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr
from matplotlib.figure import Figure

from ._style import BLUE, DARK_GREEN, GREEN, NAVY, eq, new_figure, parameter_text, parameters
from .tables import fig04_table as table

__all__ = ["make_figure", "draw", "table"]

_NAMES = {
    "complete_suppression": "complete suppression",
    "periodic": "periodic response",
    "smr": "SMR",
    "no_mitigation": "no mitigation",
}


def make_figure(runs: xr.Dataset) -> Figure:
    """Fig. 4 from the full-order runs: ``draw(table(runs))``.

    Parameters
    ----------
    runs : xarray.Dataset
        Coordinates ``theta``, ``t``; variables ``x_nes``, ``x_bare`` (heave, rescaled
        variable x = x~/sqrt(eps)) and ``regime`` (one string per theta).
    """
    return draw(table(runs))


#: Window of the drawn envelopes, in units of t: about five periods of the wing's flutter
#: mode (2 pi / omega = 7.6), short against the slow modulation of an SMR (hundreds of t).
ENVELOPE_WINDOW = 40.0


def envelope(t: np.ndarray, x: np.ndarray, window: float = ENVELOPE_WINDOW) -> tuple[np.ndarray, ...]:
    """``(t, lower, upper)``: the min and max of ``x`` over consecutive blocks of ``window``
    (the time of a block is its mean; a trailing partial block is dropped)."""
    # at least one window, even for a run shorter than the window
    n = min(max(1, int(round(window / float(np.median(np.diff(t)))))), len(x))
    m = (len(x) // n) * n
    blocks = x[:m].reshape(-1, n)
    return t[:m].reshape(-1, n).mean(axis=1), blocks.min(axis=1), blocks.max(axis=1)


def draw(df: pd.DataFrame) -> Figure:
    """Heave x(t) with the NES (blue) and without (green); detected regime in each title.

    Each run is drawn with its envelope on top (running min and max over
    :data:`ENVELOPE_WINDOW`), so that the bare wing's cycle stays visible where the NES does
    not change it (no mitigation).  The SMR panel has an inset with the NES run's envelope
    on its own scale: its slow modulation is a few hundredths of the bare amplitude.

    Parameters
    ----------
    df : pandas.DataFrame
        The figure's table, :func:`nes_repro.figures.tables.fig04_table`: one panel per
        ``Theta`` in table order.
    """
    par = parameters(df)
    df = df[df["series"] != "parameters"]
    thetas = list(pd.unique(df["Theta [-]"]))
    n = len(thetas)
    fig = new_figure(7.5, 5.9)
    fig.suptitle(
        f"wing {eq('eq:airfoilpar')} with NES: "
        + parameter_text(par, "eps", "zeta_h", "xi_h", "m_h", "xi_x", "xi_phi"),
        fontsize=9,
    )
    axes = fig.subplots(2, (n + 1) // 2, squeeze=False).ravel()
    for k, ax in enumerate(axes):
        if k >= n:
            ax.set_visible(False)
            continue
        panel = df[df["Theta [-]"] == thetas[k]]
        env = {}
        for name, color, edge in (("without NES", GREEN, DARK_GREEN), ("with NES", BLUE, NAVY)):
            run = panel[panel["series"] == name]
            t, x = run["t [-]"].to_numpy(float), run["x [-]"].to_numpy(float)
            ax.plot(t, x, color=color, lw=0.6, alpha=0.6, label=name)
            env[name] = envelope(t, x)
            te, lo, hi = env[name]
            ax.plot(te, hi, color=edge, lw=0.9, ls="--" if name == "without NES" else "-")
            ax.plot(te, lo, color=edge, lw=0.9, ls="--" if name == "without NES" else "-")
        reg = str(panel["regime"].iloc[0])
        ax.set_title(f"({'abcdefgh'[k]}) $\\Theta={thetas[k]:g}$: {_NAMES.get(reg, reg)}", fontsize=10)
        ax.set_xlabel(r"$t$")
        ax.set_ylabel(r"heave $x$")
        t = panel["t [-]"].to_numpy(float)
        ax.set_xlim(float(t.min()), float(t.max()))
        if reg == "smr":
            _modulation_inset(ax, *env["with NES"])
        if k == 0:
            ax.legend(fontsize=7, loc="upper left")
    return fig


def _modulation_inset(ax, t: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> None:
    """The NES run's envelope over the last third of the run, on its own scale."""
    keep = t >= t[0] + 2.0 / 3.0 * (t[-1] - t[0])
    ins = ax.inset_axes([0.52, 0.66, 0.45, 0.3])
    ins.plot(t[keep], hi[keep], color=NAVY, lw=0.8)
    ins.plot(t[keep], lo[keep], color=NAVY, lw=0.8)
    ins.set_title("with NES: envelope", fontsize=6, pad=2)
    ins.tick_params(labelsize=5)
    ins.set_facecolor("white")

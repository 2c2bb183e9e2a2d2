"""Writers of a design result: JSON (stable keys) and a one-page PDF report."""

from __future__ import annotations

import json
from typing import Any

import numpy as np

from nes_repro._atomic import atomic_write
from nes_repro.theory.zeroth_order import MU_MAX

__all__ = [
    "complex_str",
    "save_pdf",
    "write_design_pdf",
    "write_design_json",
]


# --------------------------------------------------------------------------------------
# Output: PDF and JSON
# --------------------------------------------------------------------------------------

#: Metadata that make the PDF byte-identical between runs.
PDF_METADATA = {"CreationDate": None, "ModDate": None, "Producer": None, "Creator": "nes-repro design"}


def write_design_json(result: dict[str, Any], path: str) -> None:
    """Write ``result`` as indented JSON (atomically)."""

    def w(tmp: str) -> None:
        with open(tmp, "w", encoding="utf-8") as fh:
            json.dump(result, fh, indent=2)
            fh.write("\n")

    atomic_write(path, w, make_parents=True)


def _fmt(x: Any, spec: str = ".6g") -> str:
    return "n/a" if x is None else format(x, spec)


def complex_str(re_: float, im: float) -> str:
    """``"a_re +a_im j"`` with six decimals, round-off zeros shown as 0 (no ``-0.000000``).

    How a design shows the slow-flow coefficients ``a``, ``b`` (eq:slowReal) in its report,
    its messages and the command line's table.

    Parameters
    ----------
    re_, im : float
        Real and imaginary parts; a part below ``1e-12`` times the larger one is shown as 0.

    Returns
    -------
    str
    """
    scale = max(abs(re_), abs(im), 1e-300)
    re_ = 0.0 if abs(re_) < 1e-12 * scale else re_
    im = 0.0 if abs(im) < 1e-12 * scale else im
    return f"{re_:.6f} {im:+.6f} j"


def _arr(c: dict[str, Any], key: str) -> np.ndarray:
    return np.array([np.nan if v is None else v for v in c[key]], dtype=float)


def _plot_optima(ax: Any, r: dict[str, Any], rho_axis: bool) -> None:
    """The theory's optima and the design point on one panel."""
    if r.get("mu0_opt") is not None:
        y0 = r["rho0_U_max"] if rho_axis else r["sigma0_limit"]
        if y0 is not None:
            ax.plot(
                [r["mu0_opt"]],
                [y0],
                "o",
                color="tab:blue",
                ms=6,
                mfc="white",
                label=rf"$\mu^{{opt}}_0$ = {r['mu0_opt']:.4f}",
            )
    yd = r["rho_eps_U_max"] if rho_axis else r["sigma_limit"]
    mt = r.get("mu_theory", r["mu_design"])
    if yd is not None:
        lab = (
            rf"$\mu^{{opt}}_\epsilon$ = {mt:.4f}"
            if r["optimum"] == "interior"
            else rf"boundary $\mu$ = {mt:.4f} (no interior optimum)"
        )
        ax.plot([mt], [yd], "o", color="tab:red", ms=7, label=lab)
    ya = r.get("rho_limit_answer") if rho_axis else r.get("sigma_limit_answer")
    if r.get("design_source") == "simulation" and ya is not None:
        ax.plot(
            [r["mu_design"]],
            [ya],
            "*",
            color="k",
            ms=14,
            zorder=6,
            label=rf"simulated optimum $\mu$ = {r['mu_design']:.4f}",
        )


def _plot_points(ax: Any, pts: list[dict[str, Any]], key_y: str) -> None:
    """Simulated limits with their brackets."""
    first = True
    for pt in pts:
        y = pt.get(key_y)
        lo_, hi_ = pt.get(key_y + "_bracket") or (None, None)
        if y is None:
            continue
        yerr = None
        if lo_ is not None and hi_ is not None:
            yerr = [[max(y - lo_, 0.0)], [max(hi_ - y, 0.0)]]
        ax.errorbar(
            [pt["mu"]],
            [y],
            yerr=yerr,
            fmt="s",
            color="k",
            ms=5,
            capsize=3,
            label="full-order simulation" if first else None,
            zorder=5,
        )
        first = False


def _mu_markers(ax: Any, r: dict[str, Any]) -> None:
    if r.get("mu_star") is not None:
        ax.axvline(r["mu_star"], color="0.3", lw=0.8, ls="-.")
        ax.annotate(
            r"$\mu^*$",
            (r["mu_star"], 0.97),
            xycoords=("data", "axes fraction"),
            xytext=(3, 0),
            textcoords="offset points",
            fontsize=10,
        )
    ax.axvline(MU_MAX, color="0.3", lw=0.8)
    ax.annotate(
        r"$1/\sqrt{3}$",
        (MU_MAX, 0.90),
        xycoords=("data", "axes fraction"),
        xytext=(-30, 0),
        textcoords="offset points",
        fontsize=10,
        va="top",
    )


def _panel(ax: Any, r: dict[str, Any], rho_axis: bool) -> None:
    """One limit-against-mu panel (rho or the physical parameter)."""
    p = r["parameter_name"]
    c = r["curve"]
    mu = np.array(c["mu"], dtype=float)
    k0, ke, ref = ("rho0", "rho_eps", 0.0) if rho_axis else ("sigma0", "sigma_eps", r["sigma_hopf"])
    ax.axhline(
        ref, color="0.55", lw=0.9, ls=":", label=f"bare structure: Hopf point ({p} = {r['sigma_hopf']:.5g})"
    )
    ax.plot(mu, _arr(c, k0), color="tab:blue", ls="--", lw=1.6, label="zeroth order (eq:laidNES)")
    ye = _arr(c, ke)
    ax.plot(mu, ye, color="tab:red", lw=2.0, label=r"$\epsilon$-corrected (eq:defNewrhoml)")
    bad = ~np.array(c.get("paper_mechanism", [True] * mu.size), dtype=bool)
    if bad.any():
        ax.plot(mu[bad], ye[bad], "x", color="tab:red", ms=4, label="paper's mechanism fails")
    _plot_optima(ax, r, rho_axis)
    _plot_points(ax, (r.get("validation") or {}).get("points", []), "rho" if rho_axis else "sigma")
    _mu_markers(ax, r)
    ax.set_xlim(0.0, MU_MAX * 1.01)
    ax.set_xlabel(r"NES damping $\mu = \eta_h / \omega$")
    ax.set_ylabel(r"mitigation limit ($\rho$)" if rho_axis else f"mitigation limit ({p})")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7.5, loc="lower right")


def _text_columns(r: dict[str, Any]) -> list[list[str]]:
    """The three summary columns; every number next to the answer is the answer's."""
    p = r["parameter_name"]
    val = r.get("validation") or {}
    col1 = [
        "bare structure",
        f"  {p}_Hopf   = {r['sigma_hopf']:.6f}",
        f"  omega      = {r['omega']:.6f}",
        f"  dRe(l)/d{p} = {r['growth_slope']:.4g}",
        f"  a = {complex_str(r['a_re'], r['a_im'])}",
        f"  b = {complex_str(r['b_re'], r['b_im'])}",
        f"  coupling: {r.get('coupling', 'lagrangian')}",
    ]
    col2 = [
        "theory (eq:laidNES, eq:defNewrhoml)",
        f"  mu0_opt = {_fmt(r['mu0_opt'], '.5f')}, rho0 = {_fmt(r['rho0_U_max'], '.4f')}",
        f"  mu_theory = {r.get('mu_theory', r['mu_design']):.5f} ({r['optimum']})",
        f"  rho_eps = {_fmt(r['rho_eps_U_max'], '.4f')}, {p} = {_fmt(r['sigma_limit'], '.5f')}",
        f"  margin {_fmt(r['sigma_margin'], '.5f')} ({_fmt(r['sigma_margin_percent'], '.3g')} %)",
        f"  paper's mechanism: {r.get('paper_mechanism')}",
        f"answer ({r.get('limit_source') or 'none'})",
        f"  mu_design = {r['mu_design']:.5f}",
        f"  rho = {_fmt(r.get('rho_limit_answer'), '.4f')} "
        f"+- {_fmt(r.get('rho_limit_answer_uncertainty'), '.2g')}",
        f"  {p} = {_fmt(r.get('sigma_limit_answer'), '.5f')}, margin "
        f"{_fmt(r.get('sigma_margin_answer'), '.5f')} "
        f"({_fmt(r.get('sigma_margin_percent_answer'), '.3g')} %)",
    ]
    if val.get("verdict") and r.get("design_source") != "simulation":
        col2.append(f"  simulated at mu_theory: {val['verdict']}")
    if r.get("theory_validation"):
        col2.append(f"  simulated at mu_theory: {r['theory_validation']['verdict'].split(',')[0]})")
    col3 = [
        "NES at mu_design (rescaled / unscaled)",
        f"  eta_h = zeta_h = mu omega = {r['zeta_h']:.5f}",
        f"  c~_h = eps m_h eta_h = {r['c_h_tilde']:.4g}",
        f"  m~_h = eps m_h = {r['m_h_tilde']:.4g}",
        f"  k_h = {r['xi_h']:.4g},  k~_h = m_h k_h = {r['k_h_tilde']:.4g}",
        f"  alpha = k_h/omega^2 = {r['alpha']:.4g}",
        f"  mu* = {_fmt(r['mu_star'], '.4f')}",
    ]
    so = r.get("simulated_optimum")
    if so:
        col3 += [
            "simulated optimum over mu",
            f"  mu in [{so['mu_bracket'][0]:.4f}, {so['mu_bracket'][1]:.4f}]",
            f"  {so['n_limits']} limit searches, {so['n_simulations']} runs, {so['wall_s']:.1f} s",
        ]
    return [col1, col2, col3]


def _notes(ax: Any, warnings: list[str]) -> None:
    import textwrap

    lines = []
    for w in list(warnings)[:3]:
        lines += textwrap.wrap("note: " + w, 170)
    if lines:
        ax.text(0.0, 1.0, "\n".join(lines[:6]), fontsize=7.5, va="top", color="0.25", transform=ax.transAxes)


def save_pdf(fig: Any, path: str, title: str) -> None:
    """Write ``fig`` as a deterministic PDF (or a PNG preview for a ``.png`` path), atomically."""

    def w(tmp: str) -> None:
        if path.endswith(".png"):
            fig.savefig(tmp, format="png", dpi=110, metadata={"Software": None})
        else:
            fig.savefig(tmp, format="pdf", metadata={**PDF_METADATA, "Title": title})

    atomic_write(path, w, make_parents=True)


def write_design_pdf(result: dict[str, Any], path: str) -> None:
    """One-page PDF: mitigation limit against mu (rho and sigma units) and a summary.

    Zeroth-order limit (eq:laidNES), eps-corrected limit (eq:defNewrhoml) with the mu
    where the paper's mechanism fails marked, the optima, the simulated limits with their
    brackets and the simulated optimum.  Deterministic output.
    """
    from matplotlib.figure import Figure

    r = result
    fig = Figure(figsize=(11.69, 8.27), layout="constrained")
    # the notes get a row of their own: the summary columns are up to 13 lines long
    gs = fig.add_gridspec(3, 2, height_ratios=[3.0, 1.45, 0.55])
    ax_r, ax_s = fig.add_subplot(gs[0, 0]), fig.add_subplot(gs[0, 1])
    ax_t, ax_n = fig.add_subplot(gs[1, :]), fig.add_subplot(gs[2, :])
    ax_t.axis("off")
    ax_n.axis("off")
    fig.suptitle(
        f"NES design for '{r['system']}' ({r['n_dof']} DOF), eps = {r['eps']:g}, "
        f"m_h = {r['m_h']:g}, xi_h = {r['xi_h']:g}",
        fontsize=13,
    )
    _panel(ax_r, r, True)
    _panel(ax_s, r, False)
    ax_r.set_title(r"generalised bifurcation parameter $\rho = \lambda_R / (\epsilon\omega)$", fontsize=10)
    ax_s.set_title(f"physical parameter {r['parameter_name']}", fontsize=10)
    for x, col in zip((0.0, 0.27, 0.66), _text_columns(r)):
        ax_t.text(
            x,
            1.0,
            "\n".join(col),
            family="monospace",
            fontsize=8.5,
            va="top",
            transform=ax_t.transAxes,
            linespacing=1.3,
        )
    _notes(ax_n, r.get("warnings", []))
    save_pdf(fig, path, f"NES design: {r['system']}")

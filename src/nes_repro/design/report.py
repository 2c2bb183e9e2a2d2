"""Writers of a design result: JSON (stable keys) and a one-page PDF report."""

from __future__ import annotations

import json
from typing import Any

import numpy as np

from nes_repro._atomic import atomic_write
from nes_repro.theory.zeroth_order import MU_MAX

__all__ = [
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


def _complex_str(re_: float, im: float) -> str:
    """``a_re +a_im j`` with round-off zeros shown as 0 (no ``-0.000000``)."""
    scale = max(abs(re_), abs(im), 1e-300)
    re_ = 0.0 if abs(re_) < 1e-12 * scale else re_
    im = 0.0 if abs(im) < 1e-12 * scale else im
    return f"{re_:.6f} {im:+.6f} j"


def write_design_pdf(result: dict[str, Any], path: str) -> None:
    """One-page PDF: mitigation limit against mu (rho and sigma units) and a summary.

    Zeroth-order limit (eq:laidNES), eps-corrected limit (eq:defNewrhoml), the optima and,
    when validated, the simulated limits with their brackets.  Deterministic output.
    """
    from matplotlib.figure import Figure

    r = result
    p = r["parameter_name"]
    c = r["curve"]
    mu = np.array(c["mu"], dtype=float)

    def arr(key: str) -> np.ndarray:
        return np.array([np.nan if v is None else v for v in c[key]], dtype=float)

    fig = Figure(figsize=(11.69, 8.27), layout="constrained")
    gs = fig.add_gridspec(2, 2, height_ratios=[3.1, 1.2])
    ax_r = fig.add_subplot(gs[0, 0])
    ax_s = fig.add_subplot(gs[0, 1])
    ax_t = fig.add_subplot(gs[1, :])
    ax_t.axis("off")
    fig.suptitle(
        f"NES design for '{r['system']}' ({r['n_dof']} DOF), eps = {r['eps']:g}, "
        f"m_h = {r['m_h']:g}, xi_h = {r['xi_h']:g}",
        fontsize=13,
    )
    val = r.get("validation") or {}
    pts = val.get("points", [])
    for ax, k0, ke, unit, ref in (
        (ax_r, "rho0", "rho_eps", r"$\rho$", 0.0),
        (ax_s, "sigma0", "sigma_eps", f"{p}", r["sigma_hopf"]),
    ):
        ax.axhline(
            ref,
            color="0.55",
            lw=0.9,
            ls=":",
            label=f"bare structure: Hopf point ({p} = {r['sigma_hopf']:.5g})",
        )
        ax.plot(mu, arr(k0), color="tab:blue", ls="--", lw=1.6, label="zeroth order (eq:laidNES)")
        ax.plot(mu, arr(ke), color="tab:red", lw=2.0, label=r"$\epsilon$-corrected (eq:defNewrhoml)")
        key_y = "rho" if ax is ax_r else "sigma"
        if r.get("mu0_opt") is not None:
            y0 = r["rho0_U_max"] if ax is ax_r else r["sigma0_limit"]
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
        yd = r["rho_eps_U_max"] if ax is ax_r else r["sigma_limit"]
        if yd is not None:
            lab = (
                rf"$\mu^{{opt}}_\epsilon$ = {r['mu_design']:.4f}"
                if r["optimum"] == "interior"
                else rf"boundary $\mu$ = {r['mu_design']:.4f} (no interior optimum)"
            )
            ax.plot([r["mu_design"]], [yd], "o", color="tab:red", ms=7, label=lab)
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
                ms=6,
                capsize=3,
                label="full-order simulation" if first else None,
                zorder=5,
            )
            first = False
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
        ax.set_xlim(0.0, MU_MAX * 1.01)
        ax.set_xlabel(r"NES damping $\mu = \eta_h / \omega$")
        ax.set_ylabel(f"mitigation limit ({unit})" if ax is ax_r else f"mitigation limit ({p})")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="lower right")
    ax_r.set_title(r"generalised bifurcation parameter $\rho = \lambda_R / (\epsilon\omega)$", fontsize=10)
    ax_s.set_title(f"physical parameter {p}", fontsize=10)

    col1 = [
        "bare structure",
        f"  {p}_Hopf   = {r['sigma_hopf']:.6f}",
        f"  omega      = {r['omega']:.6f}",
        f"  dRe(l)/d{p} = {r['growth_slope']:.4g}",
        f"  a = {_complex_str(r['a_re'], r['a_im'])}",
        f"  b = {_complex_str(r['b_re'], r['b_im'])}",
    ]
    col2 = [
        "mitigation limit",
        f"  zeroth order: mu0_opt = {_fmt(r['mu0_opt'], '.5f')}",
        f"    rho0 = {_fmt(r['rho0_U_max'], '.4f')},  {p} = {_fmt(r['sigma0_limit'], '.5f')}",
        (
            f"  eps-corrected: mu_eps_opt = {r['mu_design']:.5f}"
            if r["optimum"] == "interior"
            else f"  eps-corrected: boundary mu = {r['mu_design']:.5f}"
        ),
        f"    rho_eps = {r['rho_eps_U_max']:.4f},  {p} = {_fmt(r['sigma_limit'], '.5f')}",
        f"    margin over Hopf: {_fmt(r['sigma_margin'], '.5f')}"
        f" ({_fmt(r['sigma_margin_percent'], '.3g')} %)",
    ]
    if r.get("validated"):
        col2.append(
            f"  simulated: rho = {_fmt(r.get('rho_limit_sim'), '.4f')},  {p} = "
            f"{_fmt(r.get('sigma_limit_sim'), '.5f')}"
        )
        col2.append(f"    {val.get('verdict', '')}")
    else:
        col2.append("  simulated: not run (use --validate)")
    col3 = [
        "optimal NES (rescaled / unscaled)",
        f"  eta_h = zeta_h = mu omega = {r['zeta_h']:.5f}",
        f"  c~_h = eps m_h eta_h = {r['c_h_tilde']:.4g}",
        f"  m~_h = eps m_h = {r['m_h_tilde']:.4g}",
        f"  k_h = {r['xi_h']:.4g},  k~_h = m_h k_h = {r['k_h_tilde']:.4g}",
        f"  alpha = k_h/omega^2 = {r['alpha']:.4g}",
        f"  mu* = {_fmt(r['mu_star'], '.4f')}",
    ]
    for x, col in ((0.0, col1), (0.30, col2), (0.66, col3)):
        ax_t.text(
            x,
            1.0,
            "\n".join(col),
            family="monospace",
            fontsize=9,
            va="top",
            transform=ax_t.transAxes,
            linespacing=1.35,
        )
    notes = list(r.get("warnings", []))[:3]
    if notes:
        import textwrap

        lines = []
        for w in notes:
            lines += textwrap.wrap("note: " + w, 170)
        ax_t.text(
            0.0, 0.0, "\n".join(lines[:6]), fontsize=7.5, va="bottom", color="0.25", transform=ax_t.transAxes
        )

    def w(tmp: str) -> None:
        fig.savefig(tmp, format="pdf", metadata={**PDF_METADATA, "Title": f"NES design: {r['system']}"})

    atomic_write(path, w, make_parents=True)

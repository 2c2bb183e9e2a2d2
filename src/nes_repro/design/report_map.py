"""Writers of a placement x mu map and of a mass curve (:mod:`nes_repro.design.placement`)."""

from __future__ import annotations

from typing import Any

import numpy as np

from nes_repro.design.report import save_pdf

__all__ = ["write_map_pdf"]

_MARK = {"theory": "o", "simulation": "s"}


def _theory_field(cells: list[dict[str, Any]]) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Placement values, mu grid, the theory's limit and its validity (nan where no design)."""
    ok = [c for c in cells if c.get("curve")]
    mu = np.array(ok[0]["curve"]["mu"], dtype=float) if ok else np.zeros(0)
    vals = np.array([c["value"] for c in cells], dtype=float)
    rho = np.full((vals.size, mu.size), np.nan)
    valid = np.zeros((vals.size, mu.size), dtype=bool)
    for i, c in enumerate(cells):
        cv = c.get("curve")
        if not cv or len(cv["mu"]) != mu.size:
            continue
        key = "rho_eps" if any(v is not None for v in cv["rho_eps"]) else "rho0"
        rho[i] = [np.nan if v is None else v for v in cv[key]]
        valid[i] = cv["paper_mechanism"]
    return vals, mu, rho, valid


def _map_panel(ax: Any, fig: Any, m: dict[str, Any]) -> None:
    """Placement x mu: the theory's limit where its mechanism holds, simulated points elsewhere."""
    cells = m["cells"]
    vals, mu, rho, valid = _theory_field(cells)
    sim = [
        (c["value"], p["mu"], p["rho"]) for c in cells for p in c.get("points", []) if p["rho"] is not None
    ]
    all_r = [x for x in rho[np.isfinite(rho)]] + [s[2] for s in sim]
    vmin, vmax = (min(all_r), max(all_r)) if all_r else (0.0, 1.0)
    if mu.size and vals.size > 1:
        # the theory's field everywhere, faded where its mechanism fails
        ax.pcolormesh(mu, vals, rho, shading="nearest", cmap="viridis", vmin=vmin, vmax=vmax, alpha=0.3)
        shown = np.where(valid, rho, np.nan)
        im = ax.pcolormesh(mu, vals, shown, shading="nearest", cmap="viridis", vmin=vmin, vmax=vmax)
        ax.contourf(mu, vals, (~valid).astype(float), levels=[0.5, 1.5], colors="none", hatches=["//"])
        fig.colorbar(im, ax=ax, label=r"mitigation limit $\rho$")
    if sim:
        x = np.array(sim)
        ax.scatter(
            x[:, 1],
            x[:, 0],
            c=x[:, 2],
            cmap="viridis",
            vmin=vmin,
            vmax=vmax,
            marker="s",
            s=22,
            edgecolors="k",
            lw=0.5,
            label="simulated limit (where the mechanism fails)",
        )
    for src, mk in _MARK.items():
        pts = [
            (c["mu_design"], c["value"]) for c in cells if c["source"] == src and c["mu_design"] is not None
        ]
        if pts:
            x = np.array(pts)
            ax.plot(
                x[:, 0],
                x[:, 1],
                mk,
                mfc="white",
                mec="tab:red",
                ms=7,
                mew=1.5,
                ls="none",
                label=f"optimal mu ({src})",
            )
    b = m.get("best")
    if b:
        ax.plot([b["mu_design"]], [b["value"]], "*", color="tab:red", ms=16, mec="k", label="recommended")
    ax.set_xlabel(r"NES damping $\mu = \eta_h/\omega$")
    ax.set_ylabel(f"placement {m['parameter']}")
    ax.set_title("theory's limit (eq:defNewrhoml); faded and hatched where its mechanism fails", fontsize=10)
    ax.legend(fontsize=7, loc="upper left", framealpha=0.9)


def _best_panel(ax: Any, m: dict[str, Any], xkey: str, ykey: str, ylabel: str) -> None:
    """The limit at the optimal mu against the placement (or eps), marker by source."""
    for src, mk in _MARK.items():
        cs = [c for c in m["cells"] if c["source"] == src and c.get(ykey) is not None]
        if not cs:
            continue
        x = [c["value"] for c in cs]
        y = [c[ykey] for c in cs]
        err = (
            [c.get("rho_limit_answer_uncertainty") or 0.0 for c in cs] if ykey == "rho_limit_answer" else None
        )
        ax.errorbar(
            x,
            y,
            yerr=err,
            fmt=mk,
            ms=6,
            mfc="white" if src == "theory" else "k",
            color="k",
            capsize=2,
            ls="none",
            label=f"{src}",
        )
    b = m.get("best")
    if b and b.get(ykey) is not None:
        ax.plot(
            [b["value"]],
            [b[ykey]],
            "*",
            color="tab:red",
            ms=16,
            mec="k",
            label=f"best: {xkey} = {b['value']:.4g}, mu = {b['mu_design']:.4g}",
        )
    if xkey == "eps":
        ax.set_xscale("log")
    ax.set_xlabel(xkey)
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)


def write_map_pdf(m: dict[str, Any], path: str, system: str) -> None:
    """PDF (or PNG preview) of a placement map or a mass curve."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(11.69, 5.6), layout="constrained")
    if m["kind"] == "placement":
        ax_m, ax_b = fig.subplots(1, 2, width_ratios=[1.35, 1.0])
        _map_panel(ax_m, fig, m)
        _best_panel(
            ax_b, m, m["parameter"], "rho_limit_answer", r"mitigation limit $\rho$ at the optimal $\mu$"
        )
        head = f"placement map of '{system}' over {m['parameter']}, eps = {m['eps']:g}"
    else:
        ax_b, ax_mu = fig.subplots(1, 2)
        _best_panel(
            ax_b, m, "eps", "sigma_margin_answer", "parameter margin over the Hopf point at the optimal mu"
        )
        _best_panel(ax_mu, m, "eps", "mu_design", r"optimal $\mu$")
        head = f"mass curve of '{system}'"
    fig.suptitle(
        f"{head}: {m['n_theory']} cells from theory, {m['n_simulated']} simulated "
        f"({m['n_limits']} limit searches, {m['n_simulations']} runs)",  # no wall time: deterministic
        fontsize=11,
    )
    save_pdf(fig, path, f"NES {m['kind']} map: {system}")

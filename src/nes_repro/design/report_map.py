"""Writers of a placement x mu map and of a mass curve (:mod:`nes_repro.design.placement`).

A placement map is drawn from its table (:func:`map_table`): the theory's limit over
placement x mu with its validity flag, the simulated points, each placement's optimum with
its source and the recommended placement.  The command line draws its PDF from that
table, and the workflow (rule ``design_map``) writes the table
(``figures/data/design_map_<system>.csv``), the PDF and the README-width preview from it,
the preview recording :func:`map_source_hash` for the reproduction check.
"""

from __future__ import annotations

import io
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from nes_repro._sources import content_hash, drawing_code
from nes_repro.design.report import save_pdf

__all__ = [
    "map_code",
    "PREVIEW_PREFIX",
    "draw_map",
    "map_source_hash",
    "map_table",
    "write_map_outputs",
    "write_map_pdf",
]

_MARK = {"theory": "o", "simulation": "s"}

#: Previews named ``<PREVIEW_PREFIX><system>.png`` are placement maps.
PREVIEW_PREFIX = "design_map_"

_FLAG = "paper_mechanism [bool]"
#: The dense local check's flags of a simulated limit (nes_repro.simulate.local_check).
_LIMIT_FLAGS = ("non_monotone", "roundoff_sensitive")


def _f(x: Any) -> float:
    return np.nan if x is None else float(x)


def _upper(rho: Any, unc: Any) -> float:
    """Upper end of a simulated limit's uncertainty: the limit plus the width of its band."""
    return np.nan if rho is None or unc is None else float(rho) + float(unc)


def _cols(m: dict[str, Any]) -> dict[str, str]:
    lim = m.get("limit_parameter", "sigma")
    return {"value": f"{m['parameter']} [-]", "limit": f"{lim}_limit [-]"}


def _limit_flags(point: dict[str, Any] | None) -> dict[str, Any]:
    """The local check's flags of a simulated point as table cells ('' without a simulation)."""
    return {
        f"{k} [bool]": "" if point is None or point.get(k) is None else bool(point[k]) for k in _LIMIT_FLAGS
    }


def _answer_point(cell: dict[str, Any]) -> dict[str, Any] | None:
    """The simulated point a placement's answer is (None for a theory answer)."""
    if cell.get("source") != "simulation":
        return None
    mu = cell.get("mu_design")
    return next((p for p in cell.get("points") or [] if mu is not None and p["mu"] == mu), None)


def map_table(m: dict[str, Any], system: str) -> pd.DataFrame:
    """The tidy table of a placement map: one row per drawn point.

    Series ``theory`` (the theory's limit over mu for each placement: eq:defNewrhoml where
    it has a root, else eq:laidNES, ``source`` says which, with the mechanism flag),
    ``simulated`` (full-order limits of the simulated searches; ``rho_upper`` = limit +
    its uncertainty, the width of its band: the bracket, widened by the dense local check),
    ``optimum`` (each placement's answer: mu, limit, ``rho_upper``, the parameter limit
    and margin, ``source`` ``theory`` / ``simulation`` / ``no design``, limit searches and
    runs) and ``best`` (the recommended placement, a copy of its optimum row). A simulated
    limit carries the dense local check's ``non_monotone`` and ``roundoff_sensitive``.
    """
    c = _cols(m)
    rows: list[dict[str, Any]] = []

    def row(series: str, cell: dict[str, Any], **kw: Any) -> None:
        rows.append(
            {"series": series, "system": system, c["value"]: cell["value"], "eps [-]": m["eps"], **kw}
        )

    for cell in m["cells"]:
        cv = cell.get("curve")
        if cv:
            key = "rho_eps" if any(v is not None for v in cv["rho_eps"]) else "rho0"
            src = "theory, eq:defNewrhoml" if key == "rho_eps" else "theory, eq:laidNES"
            for mu, r, ok in zip(cv["mu"], cv[key], cv["paper_mechanism"], strict=True):
                row("theory", cell, **{"mu [-]": mu, "rho [-]": _f(r), "source": src, _FLAG: bool(ok)})
        for p in cell.get("points") or []:
            row(
                "simulated",
                cell,
                **{
                    "mu [-]": p["mu"],
                    "rho [-]": _f(p["rho"]),
                    "rho_upper [-]": _upper(p["rho"], p.get("uncertainty")),
                    "source": "simulated full order",
                    **_limit_flags(p),
                },
            )
    for series, cells in (("optimum", m["cells"]), ("best", [m["best"]] if m.get("best") else [])):
        for cell in cells:
            row(
                series,
                cell,
                **{
                    "mu [-]": _f(cell["mu_design"]),
                    "rho [-]": _f(cell["rho_limit_answer"]),
                    "rho_upper [-]": _upper(cell["rho_limit_answer"], cell["rho_limit_answer_uncertainty"]),
                    c["limit"]: _f(cell["sigma_limit_answer"]),
                    "margin [%]": _f(cell["sigma_margin_percent_answer"]),
                    "source": cell["source"],
                    _FLAG: "" if cell["paper_mechanism"] is None else bool(cell["paper_mechanism"]),
                    **_limit_flags(_answer_point(cell)),
                    "n_limits [-]": int(cell.get("n_limits") or 0),
                    "n_simulations [-]": int(cell.get("n_simulations") or 0),
                },
            )
    order = [
        "series",
        "system",
        c["value"],
        "eps [-]",
        "mu [-]",
        "rho [-]",
        "rho_upper [-]",
        c["limit"],
        "margin [%]",
        "source",
        _FLAG,
        *(f"{k} [bool]" for k in _LIMIT_FLAGS),
        "n_limits [-]",
        "n_simulations [-]",
    ]
    return pd.DataFrame(rows).reindex(columns=order)


def _names(df: pd.DataFrame) -> tuple[str, str, str]:
    """(placement column, parameter-limit column, placement name) of a map table."""
    value = str(df.columns[2])
    limit = str(df.columns[7])
    return value, limit, value.removesuffix(" [-]")


def _map_panel(ax: Any, fig: Any, df: pd.DataFrame) -> None:
    """Placement x mu: the theory's limit where its mechanism holds, simulated points elsewhere."""
    vcol, _, name = _names(df)
    th = df[df["series"] == "theory"]
    sim = df[(df["series"] == "simulated") & df["rho [-]"].notna()]
    vals = np.unique(th[vcol].to_numpy(float))
    mu = np.unique(th["mu [-]"].to_numpy(float))
    rho = np.full((vals.size, mu.size), np.nan)
    valid = np.zeros((vals.size, mu.size), dtype=bool)
    if len(th):
        i = np.searchsorted(vals, th[vcol].to_numpy(float))
        j = np.searchsorted(mu, th["mu [-]"].to_numpy(float))
        rho[i, j] = th["rho [-]"].to_numpy(float)
        valid[i, j] = th[_FLAG].astype(str).to_numpy() == "True"
    all_r = list(rho[np.isfinite(rho)]) + list(sim["rho [-]"].to_numpy(float))
    vmin, vmax = (min(all_r), max(all_r)) if all_r else (0.0, 1.0)
    if mu.size and vals.size > 1:
        # the theory's field everywhere, faded where its mechanism fails
        ax.pcolormesh(mu, vals, rho, shading="nearest", cmap="viridis", vmin=vmin, vmax=vmax, alpha=0.3)
        shown = np.where(valid, rho, np.nan)
        im = ax.pcolormesh(mu, vals, shown, shading="nearest", cmap="viridis", vmin=vmin, vmax=vmax)
        ax.contourf(mu, vals, (~valid).astype(float), levels=[0.5, 1.5], colors="none", hatches=["//"])
        fig.colorbar(im, ax=ax, label=r"mitigation limit $\rho$")
    if len(sim):
        ax.scatter(
            sim["mu [-]"],
            sim[vcol],
            c=sim["rho [-]"],
            cmap="viridis",
            vmin=vmin,
            vmax=vmax,
            marker="s",
            s=22,
            edgecolors="k",
            lw=0.5,
            label="simulated limit (where the mechanism fails)",
        )
    opt = df[(df["series"] == "optimum") & df["mu [-]"].notna()]
    for src, mk in _MARK.items():
        o = opt[opt["source"] == src]
        if len(o):
            ax.plot(
                o["mu [-]"],
                o[vcol],
                mk,
                mfc="white",
                mec="tab:red",
                ms=7,
                mew=1.5,
                ls="none",
                label=f"optimal mu ({src})",
            )
    b = df[df["series"] == "best"]
    if len(b):
        ax.plot(b["mu [-]"], b[vcol], "*", color="tab:red", ms=16, mec="k", label="recommended")
    ax.set_xlabel(r"NES damping $\mu = \eta_h/\omega$")
    ax.set_ylabel(f"placement {name}")
    ax.set_title("colour: theory (eq:defNewrhoml), faded and\nhatched where its mechanism fails", fontsize=8)


def _optimum_panel(ax: Any, df: pd.DataFrame) -> None:
    """The limit at the optimal mu against the placement, marker by source, the best starred."""
    vcol, lcol, name = _names(df)
    opt = df[(df["series"] == "optimum") & df["rho [-]"].notna()]
    for src, mk in _MARK.items():
        o = opt[opt["source"] == src]
        if len(o):
            ax.errorbar(
                o[vcol],
                o["rho [-]"],
                yerr=(o["rho_upper [-]"] - o["rho [-]"]).fillna(0.0),
                fmt=mk,
                ms=6,
                mfc="white" if src == "theory" else "k",
                color="k",
                capsize=2,
                ls="none",
                label=src,
            )
    b = df[df["series"] == "best"]
    if len(b):
        r = b.iloc[0]
        ax.plot(
            [r[vcol]],
            [r["rho [-]"]],
            "*",
            color="tab:red",
            ms=16,
            mec="k",
            label=f"best: {name} = {r[vcol]:.4g}, mu = {r['mu [-]']:.4g}, "
            f"{lcol.removesuffix('_limit [-]')}_limit = {r[lcol]:.4g}",
        )
    ax.set_xlabel(name)
    ax.set_ylabel(r"mitigation limit $\rho$ at the optimal $\mu$")
    ax.set_title("each placement's optimum", fontsize=8)
    ax.grid(alpha=0.3)


def draw_map(df: pd.DataFrame) -> Any:
    """Figure of a placement map from its table (:func:`map_table`): map and optimum panels."""
    from matplotlib.figure import Figure

    _, _, name = _names(df)
    opt = df[df["series"] == "optimum"]
    fig = Figure(figsize=(8.0, 4.8), layout="constrained")
    ax_m, ax_b = fig.subplots(1, 2, width_ratios=[1.45, 1.0])
    _map_panel(ax_m, fig, df)
    _optimum_panel(ax_b, df)
    # one legend under both panels, readable at the preview's width
    handles, labels = [], []
    for ax in (ax_m, ax_b):
        for h, lab in zip(*ax.get_legend_handles_labels()):
            if lab not in labels:
                handles.append(h)
                labels.append(lab)
    if handles:  # a map without labelled cells has no legend
        fig.legend(handles, labels, loc="outside lower center", ncol=3, fontsize=8, frameon=False)
    n_th = int((opt["source"] == "theory").sum())
    n_sim = int((opt["source"] == "simulation").sum())
    fig.suptitle(
        f"placement map of '{df['system'].iloc[0]}' over {name}, eps = {float(df['eps [-]'].iloc[0]):g}\n"
        f"{_cells(n_th)} from theory, {n_sim} simulated ({int(opt['n_limits [-]'].sum())} limit searches, "
        f"{int(opt['n_simulations [-]'].sum())} runs)",  # no wall time: deterministic
        fontsize=10,
    )
    return fig


def map_code(package_dir: str | Path | None = None) -> list[str]:
    """Code a map preview is drawn by (paths inside the ``nes_repro`` package): this module
    and the plotting modules it imports (:func:`nes_repro._sources.drawing_code`); its
    :func:`map_source_hash` covers them, as a figure preview's hash covers its figure code."""
    pkg = Path(package_dir) if package_dir is not None else Path(__file__).resolve().parents[1]
    return drawing_code(pkg / "design" / "report_map.py")


def map_source_hash(table_csv: str | Path, package_dir: str | Path | None = None) -> str:
    """SHA-256 of a written map table and of :func:`map_code` (file contents only).

    ``package_dir`` is the ``nes_repro`` directory whose code is hashed (default: this
    package), so that a committed tree can be checked without importing it.
    """
    pkg = Path(package_dir) if package_dir is not None else Path(__file__).resolve().parents[1]
    return content_hash(table_csv, pkg, map_code(pkg))


def write_map_outputs(m: dict[str, Any], system: str, output: Any) -> pd.DataFrame:
    """Table (``output.csv``), PDF (``output.pdf``) and README preview (``output.png``) of a map.

    All three from one table; the preview is :data:`~nes_repro.figures._style.PREVIEW_WIDTH_PX`
    wide and records :func:`map_source_hash` of the written table.
    """
    from nes_repro.figures._style import save_csv, save_png

    df = map_table(m, system)
    save_csv(df, output.csv)
    fig = draw_map(pd.read_csv(output.csv))  # drawn from the table as written
    save_pdf(fig, output.pdf, f"NES placement map: {system}")
    save_png(fig, output.png, source=map_source_hash(output.csv))
    return df


def _cells(n: int) -> str:
    return f"{n} cell" if n == 1 else f"{n} cells"


def _as_written(df: pd.DataFrame) -> pd.DataFrame:
    """The table as :func:`~nes_repro.figures._style.save_csv` writes it and a reader reads it."""
    return pd.read_csv(io.StringIO(df.to_csv(index=False, float_format="%.10g")))


def _mass_panel(ax: Any, m: dict[str, Any], ykey: str, ylabel: str) -> None:
    """A mass curve: ``ykey`` at the optimal mu against eps, marker by source."""
    for src, mk in _MARK.items():
        cs = [c for c in m["cells"] if c["source"] == src and c.get(ykey) is not None]
        if cs:
            ax.plot(
                [c["value"] for c in cs],
                [c[ykey] for c in cs],
                mk,
                ms=6,
                mfc="white" if src == "theory" else "k",
                color="k",
                ls="none",
                label=src,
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
            label=f"best: eps = {b['value']:.4g}, mu = {b['mu_design']:.4g}",
        )
    ax.set_xscale("log")
    ax.set_xlabel("eps")
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)


def write_map_pdf(m: dict[str, Any], path: str, system: str) -> None:
    """PDF of a placement map (drawn from its table) or of a mass curve."""
    from matplotlib.figure import Figure

    if m["kind"] == "placement":
        save_pdf(draw_map(_as_written(map_table(m, system))), path, f"NES placement map: {system}")
        return
    fig = Figure(figsize=(11.69, 5.6), layout="constrained")
    ax_b, ax_mu = fig.subplots(1, 2)
    _mass_panel(ax_b, m, "sigma_margin_answer", "parameter margin over the Hopf point at the optimal mu")
    _mass_panel(ax_mu, m, "mu_design", r"optimal $\mu$")
    fig.suptitle(
        f"mass curve of '{system}': {_cells(m['n_theory'])} from theory, {m['n_simulated']} simulated "
        f"({m['n_limits']} limit searches, {m['n_simulations']} runs)",  # no wall time: deterministic
        fontsize=11,
    )
    save_pdf(fig, path, f"NES mass map: {system}")

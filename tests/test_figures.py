"""Each figure module turns small datasets into a Figure with labelled axes; PDFs are deterministic."""

import importlib
import re
import warnings
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import xarray as xr

from nes_repro.figures import FIGURES, REGISTRY, _style, tables
from nes_repro.model.wing import wing_nes, wing_primary
from nes_repro.pipeline import analytics
from nes_repro.theory.reduction import reduce_system

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def red():
    return reduce_system(wing_primary(), wing_nes(0.005, 0.25))


def _labels(fig):
    return [(ax.get_xlabel(), ax.get_ylabel()) for ax in fig.axes if ax.get_visible()]


def test_fig01_deterministic_pdf(tmp_path):
    from nes_repro.figures.fig01_critical_manifold import make_figure

    fig = make_figure(analytics.critical_manifold_dataset(0.25, 5.0, 200))
    assert _labels(fig) == [("$s$", "$r = H(s)$")]
    _style.save_pdf(fig, tmp_path / "a.pdf")
    _style.save_pdf(make_figure(analytics.critical_manifold_dataset(0.25, 5.0, 200)), tmp_path / "b.pdf")
    assert (tmp_path / "a.pdf").read_bytes() == (tmp_path / "b.pdf").read_bytes()


def test_fig06_fig07_fig08(red):
    from nes_repro.figures import (
        fig06_mitigation_limits,
        fig07_theta_vs_rho,
        fig08_optimal_damping,
    )

    lim = analytics.analytic_limits_dataset(red.a, red.b, red.alpha, [0.005, 0.1], n_mu=12)
    sweep = xr.Dataset(
        {"rho_limit": ("mu", [1.8, 2.2]), "rho_lo": ("mu", [1.79, 2.1]), "rho_hi": ("mu", [1.81, 2.3])},
        coords={"mu": [0.2, 0.4]},
        attrs={"system": "full", "eps": 0.005},
    )
    fig = fig06_mitigation_limits.make_figure(lim, [sweep])
    assert len([a for a in fig.axes if a.get_visible()]) == 2
    assert all(lbl == ("$\\mu$", "mitigation limit $\\rho$") for lbl in _labels(fig))
    tr = analytics.theta_rho_dataset(red.primary, red.omega, red.sigma_hopf, [0.01], 2.0, 10)
    assert _labels(fig07_theta_vs_rho.make_figure(tr)) == [("$\\rho$", "$\\Theta$")]
    od = analytics.optimal_damping_dataset(red.a, red.b, red.alpha, [0.001, 0.05], n_grid=20)
    assert _labels(fig08_optimal_damping.make_figure(od)) == [("$\\epsilon$", "$\\mu^{opt}$")]


def test_fig02_and_fig05_from_engine(red):
    from nes_repro.figures import fig02_normal_form, fig05_slow_flow_scaling_law
    from nes_repro.pipeline.sweeps import (
        normal_form_dataset,
        slow_flow_trajectory_dataset,
    )

    nf = normal_form_dataset(0.01, -1.0, -0.5, 0.15, dt=0.02)
    assert nf.q.size > 100 and np.isfinite(nf.q_star).all()
    assert _labels(fig02_normal_form.make_figure(nf)) == [("$q_a$", "$v$")]
    rho = red.rho(0.95)
    traj = slow_flow_trajectory_dataset(red, rho, 0.15, 0.04, 0.0, 3.0, 0.05, n_out=3000)
    law = analytics.airy_law_dataset(red, rho, n_r=100)
    cm = analytics.critical_manifold_dataset(red.mu, red.alpha, 200)
    fig = fig05_slow_flow_scaling_law.make_figure(traj, law, cm)
    assert _labels(fig) == [("$s$", "$r$"), ("$\\tau$", "amplitude")]


#: The attrs of a Fig. 4 runs dataset (nes_repro.pipeline.sweeps.regime_runs_dataset).
RUN_ATTRS = {"eps": 0.01, "zeta_h": 0.3, "xi_h": 4.0, "m_h": 1.0, "xi_primary": np.array([4.0, 8.0])}


def test_fig04_titles_carry_regimes():
    from nes_repro.figures.fig04_full_system_regimes import make_figure

    t = np.linspace(0, 10, 50)
    ds = xr.Dataset(
        {
            "x_nes": (("theta", "t"), np.zeros((2, 50))),
            "x_bare": (("theta", "t"), np.ones((2, 50))),
            "regime": ("theta", np.array(["periodic", "smr"], dtype=object)),
        },
        coords={"theta": [0.945, 0.97], "t": t},
        attrs=RUN_ATTRS,
    )
    fig = make_figure(ds)
    titles = [a.get_title() for a in fig.axes if a.get_visible()]
    assert "periodic response" in titles[0] and "SMR" in titles[1]


# --------------------------------------------------------------------------- data tables

_UNIT = re.compile(r"^\S+ \[[^\]]+\]$")


def _check_table(df, n_min, tmp_path, name):
    """Tidy: named series, every numeric column carries a unit, CSV round trip is exact."""
    assert len(df) >= n_min
    for col in df.columns:
        if col in ("series", "panel", "label", "regime", "law", "equation", "reference"):
            continue
        assert _UNIT.match(col), col
    path = tmp_path / "data" / f"{name}.csv"
    _style.save_csv(df, path)
    back = pd.read_csv(path)
    assert list(back.columns) == list(df.columns) and len(back) == len(df)
    num = df.select_dtypes("number").columns
    np.testing.assert_allclose(back[num].to_numpy(float), df[num].to_numpy(float), rtol=1e-9, equal_nan=True)
    return back


def test_tables_cover_every_paper_figure():
    assert set(tables.TABLES) == set(FIGURES), "tables.TABLES lists the paper's figures (group 'paper')"


def test_fig01_fig07_fig08_tables(red, tmp_path):
    cm = analytics.critical_manifold_dataset(0.25, 5.0, 200)
    df = _check_table(tables.fig01_table(cm), 200, tmp_path, "fig01")
    att = df[df.series == "attracting"]
    mask = cm.attracting.values.astype(bool)
    assert len(att) == cm.s.size and att["r [-]"].notna().sum() == mask.sum()  # NaN: the other part
    np.testing.assert_allclose(att["r [-]"].to_numpy()[mask], cm.r.values[mask])
    folds = df[df.series == "fold points"]
    assert np.isclose(folds["r [-]"].iloc[0], float(cm.r_LF))
    tr = analytics.theta_rho_dataset(red.primary, red.omega, red.sigma_hopf, [0.01, 0.1], 2.0, 10)
    df = _check_table(tables.fig07_table(tr), 20, tmp_path, "fig07")
    np.testing.assert_allclose(df[df["eps [-]"] == 0.1]["Theta [-]"], tr.sigma.sel(eps=0.1).values)
    od = analytics.optimal_damping_dataset(red.a, red.b, red.alpha, [0.001, 0.05], n_grid=20)
    df = _check_table(tables.fig08_table(od), 8, tmp_path, "fig08")
    assert set(df.series) >= {"mu^opt_0 (eq:muopt0)", "mu^opt_eps asymptotic (eq:muoptEpsAs)"}


def test_fig06_table_has_predictions_and_bands(red, tmp_path):
    lim = analytics.analytic_limits_dataset(red.a, red.b, red.alpha, [0.005, 0.1], n_mu=12)
    sweep = xr.Dataset(
        {
            "rho_limit": ("mu", [1.8, 2.2]),
            "rho_lo": ("mu", [1.79, 2.1]),
            "rho_hi": ("mu", [1.81, 2.3]),
            "non_monotone": ("mu", np.array([0, 1], dtype="i1")),
        },
        coords={"mu": [0.2, 0.4]},
        attrs={"system": "full", "eps": 0.005},
    )
    df = _check_table(tables.fig06_table(lim, [sweep]), 3 * 2 * 12 + 2, tmp_path, "fig06")
    full = df[df.series == "full order"]
    assert list(full["rho_hi [-]"]) == [1.81, 2.3] and list(full["non_monotone [bool]"]) == [False, True]
    solved = df[(df.series == "rho^U_eps solved (eq:defNewrhoml)") & (df["eps [-]"] == 0.1)]
    np.testing.assert_allclose(solved["rho [-]"], lim.rho_eps_U.sel(eps=0.1).values, equal_nan=True)


def test_fig02_fig04_fig05_tables(red, tmp_path):
    from nes_repro.pipeline.sweeps import normal_form_dataset, slow_flow_trajectory_dataset

    nf = normal_form_dataset(0.01, -1.0, -0.5, 0.15, dt=0.02)
    df = _check_table(tables.fig02_table(nf), nf.q.size, tmp_path, "fig02")
    assert np.isclose(df[df.series == "first singularity of q_a*"]["v [-]"].item(), nf.attrs["v_sing"])
    rho = red.rho(0.95)
    traj = slow_flow_trajectory_dataset(red, rho, 0.15, 0.04, 0.0, 3.0, 0.05, n_out=500)
    law = analytics.airy_law_dataset(red, rho, n_r=50)
    cm = analytics.critical_manifold_dataset(red.mu, red.alpha, 100)
    df = _check_table(tables.fig05_table(traj, law, cm), 500, tmp_path, "fig05")
    assert set(df[df.series != "parameters"].panel) == {"a", "b"} and np.isclose(
        df[df.series == "r^inf"]["r [-]"].item(), float(law.r_inf)
    )
    t = np.linspace(0, 10, 50)
    runs = xr.Dataset(
        {
            "x_nes": (("theta", "t"), np.zeros((2, 50))),
            "x_bare": (("theta", "t"), np.ones((2, 50))),
            "regime": ("theta", np.array(["periodic", "smr"], dtype=object)),
        },
        coords={"theta": [0.945, 0.97], "t": t},
        attrs=RUN_ATTRS,
    )
    df = _check_table(tables.fig04_table(runs), 200, tmp_path, "fig04")
    assert len(df) == 2 * 2 * 50 + 1 and set(df.regime.dropna()) == {"periodic", "smr"}
    assert df[df.series == "parameters"][["eps [-]", "xi_phi [-]"]].values.tolist() == [[0.01, 8.0]]


def test_fig03_table_is_the_drawn_geometry(tmp_path):
    df = _check_table(tables.fig03_table(), 10, tmp_path, "fig03")
    pts = df[df.series == "point"].set_index("label")["x [b]"]
    # eq:airfoilpar / eq:NESpar: e = 0.4 b (A ahead of B), BG = 0.2 b, NES 0.8 b behind B
    assert np.isclose(pts["B (elastic axis)"] - pts["A (aerodynamic centre)"], 0.4)
    assert np.isclose(pts["G (centre of gravity)"] - pts["B (elastic axis)"], 0.2)
    assert np.isclose(pts["NES attachment"] - pts["B (elastic axis)"], 0.8)
    assert np.isclose(pts["trailing edge"], 2.0)


# --------------------------------------------------------------------------- atlas figures


@pytest.fixture(scope="module")
def synthetic_atlas(red):
    """A merged atlas on a 3 x 4 grid from synthetic chunks (no simulation): full = solved law x 0.97."""
    from nes_repro.pipeline.atlas import merge_atlas
    from nes_repro.theory.scaling_law import rho_eps_U

    eps, mus = np.array([0.001, 0.01, 0.1]), np.array([0.1, 0.2, 0.3, 0.4])
    chunks = []
    for system, factor in (("slow", 0.99), ("full", 0.97)):
        for e in eps:
            rho = np.array([rho_eps_U(red.a, red.b, m, red.alpha, e) for m in mus]) * factor
            chunks.append(
                xr.Dataset(
                    {
                        "rho_limit": ("mu", rho),
                        "rho_harmful": ("mu", rho * 1.001),
                        "rho_lo": ("mu", rho),
                        "rho_hi": ("mu", rho * 1.001),
                        "theta_limit": ("mu", [red.sigma(r) for r in rho]),
                        "non_monotone": ("mu", np.array([0, 0, 0, e == 0.1], dtype="i1")),
                        "roundoff_sensitive": ("mu", np.array([0, 0, e == 0.1, 0], dtype="i1")),
                        "n_simulations": ("mu", np.full(4, 30)),
                    },
                    coords={"mu": mus},
                    attrs={"system": system, "eps": float(e)},
                )
            )
    return merge_atlas(chunks, eps, mus, red.a, red.b, red.alpha)


def test_atlas_error_maps(synthetic_atlas, tmp_path):
    from nes_repro.figures import atlas_error_maps

    fig = atlas_error_maps.make_figure(synthetic_atlas)
    panels = [a for a in fig.axes if a.get_title()]
    assert len(panels) == 6 and "vs full order" in panels[0].get_title()
    # the one non-monotone cell of each reference is hatched in each of its three panels
    assert sum(len([p for p in a.patches if p.get_hatch()]) for a in panels) == 6
    _style.save_pdf(fig, tmp_path / "maps.pdf")
    df = _check_table(atlas_error_maps.table(synthetic_atlas), 3 * 2 * 3 * 4, tmp_path, "atlas_error_maps")
    row = df[(df.law == "solved") & (df.reference == "full")]
    np.testing.assert_allclose(row["rel_error [%]"], 100 * (1 / 0.97 - 1), rtol=1e-9)


def test_atlas_limits(synthetic_atlas, tmp_path):
    from nes_repro.figures import atlas_limits

    fig = atlas_limits.make_figure(synthetic_atlas)
    assert [a.get_xlabel() for a in fig.axes if a.get_title()] == ["$\\epsilon$", "$\\epsilon$"]
    _style.save_pdf(fig, tmp_path / "limits.pdf")
    df = _check_table(atlas_limits.table(synthetic_atlas), 12, tmp_path, "atlas_limits")
    assert set(df.series) >= {"full_order_limit", "mu_opt_solved", "mu_opt_sim_full", "mu_opt_zeroth"}
    cells = df[df.series == "full_order_limit"]
    assert len(cells) == 12 and cells["non_monotone [bool]"].sum() == 1
    assert cells["roundoff_sensitive [bool]"].sum() == 1


# ------------------------------------------------------------ one source: drawn from the table


def _drawn(fig):
    """Every number the figure draws: line and marker data, collection offsets, mesh values."""
    from matplotlib.collections import PathCollection, QuadMesh
    from matplotlib.lines import Line2D
    from matplotlib.patches import Polygon

    vals = [np.asarray(p.get_xy(), float).ravel() for p in fig.findobj(Polygon)]
    for ln in fig.findobj(Line2D):
        vals += [np.asarray(ln.get_xdata(), float).ravel(), np.asarray(ln.get_ydata(), float).ravel()]
    for c in fig.findobj(PathCollection):
        vals.append(np.asarray(c.get_offsets(), float).ravel())
    for m in fig.findobj(QuadMesh):
        vals.append(np.ma.filled(m.get_array(), np.nan).astype(float).ravel())
    return np.concatenate(vals)


def _no_latex_labels(fig):
    """Legends, titles and axis labels cite equations by number ("eq. 38"), not by LaTeX label."""
    from matplotlib.text import Text

    texts = [t.get_text() for t in fig.findobj(Text)]
    assert not [t for t in texts if re.search(r"eq[.:] ?[A-Za-z]", t)], texts


def _moves(module, df, series, column, where=None, new=None, scale=1.0):
    """Perturb one value of one series in the table: the drawn figure must show the new value."""
    sel = df.index[(df["series"] if "series" in df else df["law"]) == series]
    if where is not None:
        sel = [i for i in sel if where(df.loc[i])]
    i = next(i for i in sel if np.isfinite(df.loc[i, column]))
    if new is None:
        new = float(df.loc[i, column]) * 1.05 + 1.234567e-3  # a value no other point has
    fig = module.draw(df)
    _no_latex_labels(fig)
    before = _drawn(fig)
    moved = df.copy()
    moved.loc[i, column] = new
    after = _drawn(module.draw(moved))
    assert not np.isclose(before, new * scale, rtol=1e-12, atol=0).any()
    assert np.isclose(after, new * scale, rtol=1e-12, atol=0).any(), (series, column)


def test_figures_are_drawn_from_their_tables(red):
    from nes_repro.figures import (
        fig01_critical_manifold,
        fig06_mitigation_limits,
        fig07_theta_vs_rho,
        fig08_optimal_damping,
    )

    cm = analytics.critical_manifold_dataset(0.25, 5.0, 200)
    np.testing.assert_array_equal(
        _drawn(fig01_critical_manifold.make_figure(cm)),
        _drawn(fig01_critical_manifold.draw(tables.fig01_table(cm))),
    )
    _moves(fig01_critical_manifold, tables.fig01_table(cm), "attracting", "r [-]")
    lim = analytics.analytic_limits_dataset(red.a, red.b, red.alpha, [0.005, 0.1], n_mu=12)
    sweep = xr.Dataset(
        {"rho_limit": ("mu", [1.8, 2.2]), "rho_lo": ("mu", [1.79, 2.1]), "rho_hi": ("mu", [1.81, 2.3])},
        coords={"mu": [0.2, 0.4]},
        attrs={"system": "full", "eps": 0.1},
    )
    df = tables.fig06_table(lim, [sweep])
    for series in (
        "rho0* zeroth order (eq:laidNES)",
        "rho^U_eps solved (eq:defNewrhoml)",
        "rho^U_eps asymptotic (eq:mitlimEps)",
    ):
        _moves(fig06_mitigation_limits, df, series, "rho [-]", where=lambda r: r["eps [-]"] == 0.1)
    _moves(fig06_mitigation_limits, df, "full order", "rho [-]", new=1.8012345)  # inside its band
    _moves(fig06_mitigation_limits, df, "full order", "rho_hi [-]")
    tr = analytics.theta_rho_dataset(red.primary, red.omega, red.sigma_hopf, [0.01, 0.1], 2.0, 10)
    _moves(fig07_theta_vs_rho, tables.fig07_table(tr), "Theta(rho) (eq:rhodef)", "Theta [-]")
    od = analytics.optimal_damping_dataset(red.a, red.b, red.alpha, [0.001, 0.05], n_grid=20)
    for series in ("mu^opt_0 (eq:muopt0)", "mu^opt_eps asymptotic (eq:muoptEpsAs)"):
        _moves(fig08_optimal_damping, tables.fig08_table(od), series, "mu_opt [-]")


def test_engine_figures_and_sketch_are_drawn_from_their_tables(red):
    from nes_repro.figures import fig02_normal_form, fig03_wing_sketch, fig04_full_system_regimes
    from nes_repro.figures import fig05_slow_flow_scaling_law as fig05
    from nes_repro.pipeline.sweeps import normal_form_dataset, slow_flow_trajectory_dataset

    nf = normal_form_dataset(0.01, -1.0, -0.5, 0.15, dt=0.02)
    _moves(fig02_normal_form, tables.fig02_table(nf), "integration", "q_a [-]")
    _moves(fig02_normal_form, tables.fig02_table(nf), "Airy law q_a*", "q_a [-]")
    # the sketch is drawn in data units of 2.5 per semichord b
    _moves(fig03_wing_sketch, fig03_wing_sketch.table(), "outline", "y [b]", scale=2.5)
    rho = red.rho(0.95)
    traj = slow_flow_trajectory_dataset(red, rho, 0.15, 0.04, 0.0, 3.0, 0.05, n_out=500)
    law = analytics.airy_law_dataset(red, rho, n_r=50)
    cm = analytics.critical_manifold_dataset(red.mu, red.alpha, 100)
    df = tables.fig05_table(traj, law, cm)
    for series, col in (("slow flow (eq:slowRealSlow2)", "r [-]"), ("scaling law s*(r) (eq:srAi1)", "s [-]")):
        _moves(fig05, df, series, col)
    _moves(fig05, df, "r^inf", "r [-]")
    runs = xr.Dataset(
        {
            "x_nes": (("theta", "t"), np.sin(np.linspace(0, 3, 100)).reshape(2, 50)),
            "x_bare": (("theta", "t"), np.ones((2, 50))),
            "regime": ("theta", np.array(["periodic", "smr"], dtype=object)),
        },
        coords={"theta": [0.945, 0.97], "t": np.linspace(0, 10, 50)},
        attrs=RUN_ATTRS,
    )
    _moves(fig04_full_system_regimes, tables.fig04_table(runs), "with NES", "x [-]")


def test_atlas_figures_are_drawn_from_their_tables(synthetic_atlas):
    from nes_repro.figures import atlas_error_maps, atlas_limits

    df = atlas_limits.table(synthetic_atlas)
    _moves(atlas_limits, df, "full_order_limit", "rho_limit [-]")
    _moves(atlas_limits, df, "mu_opt_sim_full", "mu [-]")
    df = atlas_error_maps.table(synthetic_atlas)
    i = df.index[(df.law == "zeroth") & (df.reference == "full")][5]
    fig = atlas_error_maps.draw(df)
    _no_latex_labels(fig)
    moved = df.copy()
    moved.loc[i, "rel_error [%]"] = 12.345678
    assert np.isclose(_drawn(atlas_error_maps.draw(moved)), 0.12345678, rtol=1e-9).any()
    assert not np.isclose(_drawn(fig), 0.12345678, rtol=1e-9).any()


def test_no_legend_speaks_in_latex_labels(red):
    """Legends and titles cite equations by their number in the paper, never by a LaTeX label."""
    from matplotlib.text import Text

    from nes_repro.figures import fig05_slow_flow_scaling_law, fig08_optimal_damping
    from nes_repro.pipeline.sweeps import slow_flow_trajectory_dataset

    rho = red.rho(0.95)
    traj = slow_flow_trajectory_dataset(red, rho, 0.15, 0.04, 0.0, 3.0, 0.05, n_out=500)
    law = analytics.airy_law_dataset(red, rho, n_r=50)
    cm = analytics.critical_manifold_dataset(red.mu, red.alpha, 100)
    od = analytics.optimal_damping_dataset(red.a, red.b, red.alpha, [0.001, 0.05], n_grid=20)
    for fig in (
        fig05_slow_flow_scaling_law.make_figure(traj, law, cm),
        fig08_optimal_damping.make_figure(od),
    ):
        texts = [t.get_text() for t in fig.findobj(Text)]
        assert not [t for t in texts if re.search(r"eq[.:] ?[A-Za-z]", t)], texts
    legend = fig05_slow_flow_scaling_law.make_figure(traj, law, cm).axes[0].get_legend()
    (slow,) = [
        h
        for h, t in zip(legend.legend_handles, legend.get_texts(), strict=True)
        if "slow flow" in t.get_text()
    ]
    assert (
        slow.get_linestyle() == "-"
        and "eq. 38" in [t.get_text() for t in legend.get_texts() if "slow" in t.get_text()][0]
    )


def test_previews_are_900_px_deterministic_and_record_their_source(tmp_path):
    from types import SimpleNamespace

    from PIL import Image

    from nes_repro.figures import fig01_critical_manifold

    df = tables.fig01_table(analytics.critical_manifold_dataset(0.25, 5.0, 200))
    paths = []
    for k in (1, 2):
        out = SimpleNamespace(
            **{e: tmp_path / str(k) / f"fig01_critical_manifold.{e}" for e in ("pdf", "csv", "png")}
        )
        _style.write_outputs(df, fig01_critical_manifold.draw(df), out)
        paths.append(out.png)
    assert paths[0].read_bytes() == paths[1].read_bytes()
    with Image.open(paths[0]) as im:
        assert im.width == _style.PREVIEW_WIDTH_PX and "Software" not in im.info
        assert im.info[_style.SOURCE_KEY] == _style.source_hash(
            "fig01_critical_manifold", tmp_path / "1" / "fig01_critical_manifold.csv"
        )
    # a wide figure is laid out at PREVIEW_MAX_INCHES for its preview, then restored
    fig = _style.new_figure(10.0, 4.0)
    fig.add_subplot().set_xlabel("x")
    _style.save_png(fig, tmp_path / "wide.png")
    assert tuple(fig.get_size_inches()) == (10.0, 4.0)
    with Image.open(tmp_path / "wide.png") as im:
        assert im.size == (900, 360)


def test_fig08_is_sampled_where_the_optimum_moves_fast(red):
    from nes_repro.pipeline.analytics import _REFINE_ROUNDS, MU_OPT_STEP_MAX

    lo, hi = 0.001, 0.05
    od = analytics.optimal_damping_dataset(red.a, red.b, red.alpha, [lo, hi], n_grid=20)
    e, mu = od.eps.values, od.mu_eps_opt.values
    assert e[0] == lo and e[-1] == hi and e.size > 2 and np.all(np.diff(e) > 0)
    # every step is small, or its eps interval could not be halved further
    small = np.abs(np.diff(mu)) <= MU_OPT_STEP_MAX
    finest = np.diff(e) <= (hi - lo) / 2**_REFINE_ROUNDS * (1 + 1e-9)
    assert np.all(small | finest)
    assert np.all(od.n_maxima.values >= 1) and np.all(od.maximum_branch.values < od.n_maxima.values)


def test_local_maxima_and_the_branch_of_the_optimum():
    from nes_repro.theory.scaling_law import local_maxima

    two = np.array([0.0, 1.0, 0.5, 0.2, 0.9, 1.2, 0.3])
    assert local_maxima(two).tolist() == [1, 5]
    assert local_maxima(np.array([np.nan, 1.0, 2.0, 3.0])).tolist() == [3]  # an end counts
    assert local_maxima(np.array([np.nan, np.nan])).tolist() == []
    # the global maximum is the second local maximum: rank 1 from low mu
    assert int(np.searchsorted(local_maxima(two), int(np.nanargmax(two)))) == 1


def _signature(fig) -> tuple[np.ndarray, list[str]]:
    """What a reader sees of a figure: every drawn number and every text."""
    from matplotlib.text import Text

    return _drawn(fig), sorted(t.get_text() for t in fig.findobj(Text))


def _same(a, b) -> bool:
    return a[1] == b[1] and a[0].shape == b[0].shape and np.array_equal(a[0], b[0], equal_nan=True)


@pytest.mark.parametrize("spec", REGISTRY, ids=lambda s: s.name)
def test_every_series_of_a_committed_table_moves_its_figure(spec):
    # derived from the registry: a figure added there is checked here. Each series of the
    # committed table drawn 5 % high (one numeric column at a time) must change what the
    # figure shows; a series the figure ignores, or draws from elsewhere, fails by name
    path = ROOT / "figures" / "data" / f"{spec.name}.csv"
    if not any(path.parent.glob("*.csv")):
        pytest.skip("no figure table committed in this checkout")
    assert path.is_file(), (
        f"{spec.name} is in the registry without its table {path.name}: build and commit it"
    )
    module = importlib.import_module(f"nes_repro.figures.{spec.name}")
    df = pd.read_csv(path)
    key = "series" if "series" in df else "law"
    base = _signature(module.draw(df))
    for series in df[key].unique():
        rows = df.index[df[key] == series]
        moved_by = None
        for col in df.select_dtypes("number").columns:
            if not np.isfinite(df.loc[rows, col].to_numpy(float)).any():
                continue
            moved = df.copy()
            moved.loc[rows, col] = df.loc[rows, col] * 1.05 + 1.234567e-3
            try:
                with warnings.catch_warnings():
                    # a moved key column (Fig. 4's Theta) empties a panel's selection: its mean is NaN
                    warnings.simplefilter("ignore", RuntimeWarning)
                    sig = _signature(module.draw(moved))
            except Exception:  # noqa: BLE001 - a value the figure keys on (a panel's eps): not drawn
                continue
            if not _same(sig, base):
                moved_by = col
                break
        assert moved_by is not None, f"{spec.name}: series {series!r} drawn 5 % high changes nothing"


def test_a_preview_hash_covers_its_drawing_code_not_the_registry():
    # adding a figure to the registry must leave every other figure's preview as it is
    files = _style.code_files("fig07_theta_vs_rho")
    assert "fig07_theta_vs_rho.py" in files and "_style.py" in files
    assert "__init__.py" not in files

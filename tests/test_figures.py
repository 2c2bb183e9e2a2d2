"""Each figure module turns small datasets into a Figure with labelled axes; PDFs are deterministic."""

import numpy as np
import pytest
import xarray as xr

from nes_repro.figures import FIGURES, _style
from nes_repro.model.wing import wing_nes, wing_primary
from nes_repro.pipeline import analytics
from nes_repro.theory.reduction import reduce_system


@pytest.fixture(scope="module")
def red():
    return reduce_system(wing_primary(), wing_nes(0.005, 0.25))


def _labels(fig):
    return [(ax.get_xlabel(), ax.get_ylabel()) for ax in fig.axes if ax.get_visible()]


def test_figure_list_matches_issue():
    assert len(FIGURES) == 8 and FIGURES[0] == "fig01_critical_manifold"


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
    )
    fig = make_figure(ds)
    titles = [a.get_title() for a in fig.axes if a.get_visible()]
    assert "periodic response" in titles[0] and "SMR" in titles[1]

"""Every variable and coordinate of every dataset the pipeline writes has ``units`` and ``long_name``.

Each builder of :mod:`nes_repro.pipeline.analytics`, :mod:`nes_repro.pipeline.sweeps` and
:mod:`nes_repro.pipeline.atlas` is run on a small grid; a new builder must be added to
``BUILDERS`` (``test_every_builder_is_checked`` fails otherwise).
"""

import inspect

import numpy as np
import pytest
import xarray as xr

from nes_repro.model.wing import wing_nes, wing_primary
from nes_repro.pipeline import analytics, atlas, sweeps
from nes_repro.simulate.limit_search import LimitSettings
from nes_repro.theory.reduction import reduce_system


@pytest.fixture(scope="module")
def wing_case():
    primary = wing_primary()
    red = reduce_system(primary, wing_nes(0.01, 0.25))
    return primary, red


def _nes_for_mu(primary, eps):
    def f(mu):
        nes = wing_nes(eps, mu=mu)
        return nes, reduce_system(primary, nes)

    return f


_FAST = LimitSettings(t_end=30.0, rtol=2e-2, n_verify=0)


def _sweep(primary, system="slow", eps=0.1):
    return sweeps.limit_sweep_dataset(
        system, primary, _nes_for_mu(primary, eps), [0.2, 0.3], _FAST, progress=False
    )


def _merged(primary, red):
    chunks = []
    for system in ("slow", "full"):
        ds = atlas.atlas_chunk_dataset(system, primary, _nes_for_mu(primary, 0.1), 0.1, [0.2, 0.3], _FAST)
        chunks.append(ds)
    return atlas.merge_atlas(chunks, [0.1], [0.2, 0.3], red.a, red.b, red.alpha)


BUILDERS = {
    "reduction_dataset": lambda p, r: analytics.reduction_dataset(r),
    "critical_manifold_dataset": lambda p, r: analytics.critical_manifold_dataset(r.mu, r.alpha, n_s=20),
    "airy_law_dataset": lambda p, r: analytics.airy_law_dataset(r, 1.8, n_r=20),
    "analytic_limits_dataset": lambda p, r: analytics.analytic_limits_dataset(
        r.a, r.b, r.alpha, [0.01], n_mu=5
    ),
    "theta_rho_dataset": lambda p, r: analytics.theta_rho_dataset(p, r.omega, r.sigma_hopf, [0.01], n_rho=5),
    "optimal_damping_dataset": lambda p, r: analytics.optimal_damping_dataset(
        r.a, r.b, r.alpha, [0.01], n_grid=8
    ),
    "normal_form_dataset": lambda p, r: sweeps.normal_form_dataset(0.01, -1.0, -0.5, 0.5, dt=0.05, n_law=20),
    "regimes_dataset": lambda p, r: sweeps.regimes_dataset(
        p, wing_nes(0.01, 0.25), [0.9], 50.0, 0.05, 0.1, n_out=50
    ),
    "slow_flow_trajectory_dataset": lambda p, r: sweeps.slow_flow_trajectory_dataset(
        r, 1.8, 0.15, 0.04, 0.0, 20.0, 0.5, n_out=200
    ),
    "limit_sweep_dataset": lambda p, r: _sweep(p),
    "jump_scaling_dataset": lambda p, r: sweeps.jump_scaling_dataset(r, 1.845, [1e-2, 5e-3, 2.5e-3]),
    "atlas_chunk_dataset": lambda p, r: _sweep(p, "full"),
    "merge_atlas": lambda p, r: _merged(p, r),
}


def test_every_builder_is_checked():
    public = {
        name
        for mod in (analytics, sweeps, atlas)
        for name, f in inspect.getmembers(mod, inspect.isfunction)
        if f.__module__ == mod.__name__
        and not name.startswith("_")
        and "Dataset" in str(inspect.signature(f).return_annotation)
    }
    assert public == set(BUILDERS)


def _missing(ds: xr.Dataset) -> list[str]:
    out = []
    for name, var in {**ds.coords, **ds.data_vars}.items():
        need = ["long_name"] if var.dtype.kind in "OUS" else ["units", "long_name"]
        out += [f"{name}.{k}" for k in need if not str(var.attrs.get(k, "")).strip()]
    return out


@pytest.mark.parametrize("builder", sorted(BUILDERS))
def test_every_variable_has_units_and_long_name(builder, wing_case):
    ds = BUILDERS[builder](*wing_case)
    assert isinstance(ds, xr.Dataset) and ds.data_vars
    assert _missing(ds) == [], builder


def test_the_check_sees_a_missing_attribute():
    ds = xr.Dataset(
        {"x": ("t", np.zeros(2), {"units": "1"})}, coords={"t": ("t", [0.0, 1.0], {"long_name": "t"})}
    )
    assert _missing(ds) == ["t.units", "x.long_name"]

"""Atlas dataset code on tiny grids: grid, chunk, merge, error bounds, round trip through netCDF."""

import math

import numpy as np
import pytest
import xarray as xr

from nes_repro.model.errors import ParameterError
from nes_repro.model.structure import MU_MAX
from nes_repro.model.wing import wing_nes, wing_primary
from nes_repro.pipeline import atlas
from nes_repro.pipeline.io import read_dataset, write_dataset
from nes_repro.theory.reduction import critical_eigenpair, hopf_point, reduce_system
from nes_repro.theory.scaling_law import rho_eps_U

SEARCH = dict(
    rtol=0.01,
    n_scan=8,
    n_verify=4,
    t_end=100.0,
    bound_factor=5.0,
    r0=1e-3,
    slow={"dt": 0.05},
    full={"dt": 0.05},
)


def test_eps_grid_log_spaced_and_tags_round_trip():
    g = atlas.atlas_eps_grid(5e-4, 0.2, 24)
    assert g.size == 24 and g[0] == 5e-4 and g[-1] == 0.2
    ratios = g[1:] / g[:-1]
    assert np.allclose(ratios, ratios.mean(), rtol=0.01)  # log spacing survives 3-digit rounding
    assert all(float(atlas.eps_tag(e)) == e for e in g)
    with pytest.raises(ParameterError, match="eps_min"):
        atlas.atlas_eps_grid(0.2, 0.1, 5)


def test_mu_grid_strictly_inside():
    m = atlas.atlas_mu_grid(0.05, 20, 1e-3)
    assert m.size == 20 and m[0] == 0.05 and m[-1] < MU_MAX
    with pytest.raises(ParameterError, match="mu_min"):
        atlas.atlas_mu_grid(0.6, 5, 1e-3)


def test_error_bounds():
    lo, hi = atlas.relative_error_bounds(np.array([1.1, 0.9]), np.array([1.0, 0.95]), np.array([1.05, 1.0]))
    assert np.allclose(lo, [1.1 / 1.05 - 1, 0.9 - 1]) and np.allclose(hi, [0.1, 0.9 / 0.95 - 1])
    # a negative prediction (eq:mitlimEps at large eps) still gets ordered bounds
    lo, hi = atlas.relative_error_bounds(np.array([-0.5]), np.array([1.0]), np.array([2.0]))
    assert np.allclose([lo[0], hi[0]], [-1.5, -1.25])
    amin, amax = atlas.abs_error_bounds([-0.02, 0.03, np.nan], [0.01, 0.04, 0.1])
    assert np.allclose(amin[:2], [0.0, 0.03]) and np.allclose(amax[:2], [0.02, 0.04]) and np.isnan(amin[2])


def test_grid_argmax_parabola_and_ends():
    x = np.linspace(0, 1, 11)
    assert math.isclose(atlas.grid_argmax(x, -((x - 0.43) ** 2)), 0.43, abs_tol=1e-12)
    assert atlas.grid_argmax(x, x) == 1.0
    assert math.isnan(atlas.grid_argmax(x, np.full(11, np.nan)))


@pytest.fixture(scope="module")
def tiny_atlas(tmp_path_factory):
    primary = wing_primary()
    th = hopf_point(primary)
    omega = critical_eigenpair(primary, th)[0].imag
    eps_grid, mus = np.array([0.05, 0.1]), atlas.atlas_mu_grid(0.1, 3, 1e-3)
    chunks = []
    for system in ("slow", "full"):
        for e in eps_grid:

            def nes_for_mu(mu, e=e):
                nes = wing_nes(float(e), mu * omega)
                return nes, reduce_system(primary, nes, th)

            st = atlas.search_settings(SEARCH, system)
            ds = atlas.atlas_chunk_dataset(system, primary, nes_for_mu, e, mus, st, progress=False)
            path = tmp_path_factory.mktemp("atlas") / f"limits_{system}_eps{atlas.eps_tag(e)}.nc"
            write_dataset(ds, path)
            chunks.append(read_dataset(path))
    red = reduce_system(primary, wing_nes(0.05, 0.2), th)
    merged = atlas.merge_atlas(chunks, eps_grid, mus, red.a, red.b, red.alpha)
    return merged, red


def test_merge_shapes_and_errors(tiny_atlas, tmp_path):
    ds, red = tiny_atlas
    assert ds.rho_limit.shape == (2, 2, 3) and ds.err.shape == (3, 2, 2, 3)
    assert np.isfinite(ds.rho_limit).all()
    # the limit lies inside its own band, and the error bounds enclose the point error
    assert (ds.rho_lo <= ds.rho_limit).all() and (ds.rho_limit <= ds.rho_hi).all()
    assert (ds.err_lo <= ds.err + 1e-12).all() and (ds.err <= ds.err_hi + 1e-12).all()
    assert (ds.abs_err_min <= np.abs(ds.err) + 1e-12).all() and (
        np.abs(ds.err) <= ds.abs_err_max + 1e-12
    ).all()
    # the solved law of the merge is the library's, at the same (eps, mu)
    e, m = float(ds.eps[1]), float(ds.mu[2])
    assert ds.rho_eps_U.sel(eps=e, mu=m).item() == rho_eps_U(red.a, red.b, m, red.alpha, e)
    slow, full = ds.rho_limit.sel(system="slow"), ds.rho_limit.sel(system="full")
    assert np.allclose(ds.gap, slow / full - 1)
    assert (ds.abs_gap_min <= np.abs(ds.gap) + 1e-12).all()
    # full-order limits at eps = 0.1 sit above Theta = 1.1: the range comes from the eigenvalue curve
    assert (ds.theta_limit.sel(system="full", eps=0.1) > hopf_point(red.primary)).all()
    write_dataset(ds, tmp_path / "atlas.nc")
    back = read_dataset(tmp_path / "atlas.nc")
    xr.testing.assert_allclose(back.err, ds.err)


def test_merge_rejects_missing_or_duplicate_chunks(tiny_atlas):
    ds, red = tiny_atlas
    chunk = xr.Dataset(
        {k: ("mu", ds[k].sel(system="slow", eps=0.05).values) for k in atlas._CHUNK_VARS},
        coords={"mu": ds.mu.values},
        attrs={"system": "slow", "eps": 0.05},
    )
    with pytest.raises(ParameterError, match="missing"):
        atlas.merge_atlas([chunk], [0.05, 0.1], ds.mu.values, red.a, red.b, red.alpha, systems=["slow"])
    with pytest.raises(ParameterError, match="two atlas chunks"):
        atlas.merge_atlas([chunk, chunk], [0.05], ds.mu.values, red.a, red.b, red.alpha, systems=["slow"])
    with pytest.raises(ParameterError, match="mu grid"):
        atlas.merge_atlas([chunk], [0.05], ds.mu.values[:2], red.a, red.b, red.alpha, systems=["slow"])

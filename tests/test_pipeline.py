"""Config -> model glue and the provenance of the pipeline intermediates."""

import json
from pathlib import Path

import pytest
import yaml

from nes_repro.model.errors import ParameterError
from nes_repro.pipeline.analytics import (
    analytic_limits_dataset,
    critical_manifold_dataset,
    mu_grid,
    reduction_dataset,
)
from nes_repro.pipeline.config import model_coefficients, reduction_from_config
from nes_repro.pipeline.io import read_dataset
from nes_repro.pipeline.job import write_with_provenance

ROOT = Path(__file__).resolve().parents[1]
CFG = yaml.safe_load((ROOT / "config/config.yaml").read_text())


def test_reduction_from_config_is_the_wing(wing_red):
    red = reduction_from_config(CFG, 0.005, 0.25)
    assert red.a == pytest.approx(wing_red.a, rel=1e-12)
    assert red.omega == pytest.approx(wing_red.omega, rel=1e-14)


def test_written_intermediate_is_self_describing(tmp_path, wing_red):
    ds = critical_manifold_dataset(0.25, 5.0, 50)
    p = tmp_path / "cm.nc"
    write_with_provenance(ds, p, CFG, "fig01", "eq:RealCMa")
    back = read_dataset(p)
    assert back.attrs["equation"] == "eq:RealCMa (eq. 28a)"
    assert back.attrs["nes_repro_version"]
    assert "git_commit" in back.attrs
    cfg = back.attrs["config"]
    cfg = json.loads(cfg) if isinstance(cfg, str) else cfg
    assert cfg["fig01"]["mu"] == 0.25
    assert "s" in back.coords
    for name in list(back.data_vars) + list(back.coords):
        assert "units" in back[name].attrs, name
    assert back.r.attrs["equation"] == "eq:RealCMa (eq. 28a)"


def test_model_coefficients_roundtrip(tmp_path, wing_red):
    p = tmp_path / "m.nc"
    write_with_provenance(reduction_dataset(wing_red), p, CFG, "wing")
    a, b, omega, alpha = model_coefficients(read_dataset(p), CFG)
    assert a == pytest.approx(wing_red.a, rel=1e-14) and b == pytest.approx(wing_red.b, rel=1e-14)
    assert alpha == pytest.approx(CFG["nes"]["xi_h"] / omega**2)


def test_mu_grid_stays_inside_and_rejects_bad_sizes(wing_red):
    g = mu_grid(10, 1e-3)
    assert g[0] > 0 and g[-1] < 1 / 3**0.5
    with pytest.raises(ParameterError):
        mu_grid(1)
    lim = analytic_limits_dataset(wing_red.a, wing_red.b, wing_red.alpha, [0.005], n_mu=5)
    assert lim.rho_eps_U.dims == ("eps", "mu")
    assert lim.rho_eps_U.attrs["equation"] == "eq:defNewrhoml (eq. 58)"

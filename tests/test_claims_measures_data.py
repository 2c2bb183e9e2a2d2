import numpy as np
import pytest
import xarray as xr

from nes_repro.claims import measures_data, registry
from nes_repro.claims.pointwise import verdict_of
from nes_repro.pipeline.io import write_dataset


def _passage(tmp_path, eps, p):
    eps = np.asarray(eps, float)
    ds = xr.Dataset(
        {"s_cross": ("eps", 0.3 - 0.2 * eps**p), "s_law": ("eps", 0.3 - 0.2 * eps**p)},
        coords={"eps": eps},
        attrs={"s_LF": 0.3},
    )
    write_dataset(ds, tmp_path / f"fp{p}{eps.size}.nc")
    return registry.ClaimInputs({"fold_passage": str(tmp_path / f"fp{p}{eps.size}.nc")})


def test_exponent_fits_judge_the_exponent_and_need_enough_eps(tmp_path):
    eps = np.logspace(-4, -2, 7)
    ok, _ = measures_data.eps13_exponent(_passage(tmp_path, eps, 1 / 3))
    bad, _ = measures_data.eps13_exponent(_passage(tmp_path, eps, 0.5))
    assert verdict_of(ok) == "reproduced" and verdict_of(bad) == "not_reproduced"
    assert len(ok[0].detail["log_residuals"]) == 7 and ok[0].detail["ci95"][0] <= 1 / 3
    with pytest.raises(registry.NotEvaluated, match=">= 6 eps over >= 1.5 decades"):
        measures_data.eps13_exponent(_passage(tmp_path, np.logspace(-3, -2, 7), 1 / 3))


def _theory(tmp_path, rho_theta):
    ds = xr.Dataset(
        {
            "rho_T": ("xi_h", [0.4]),
            "rho_P": ("xi_h", [0.9]),
            "rho_U": ("xi_h", [2.1]),
            "rho_theta": (("xi_h", "theta"), [rho_theta]),
        },
        coords={"xi_h": [4.0], "theta": [0.94, 0.945, 0.97, 0.98]},
    )
    write_dataset(ds, tmp_path / "th.nc")
    return registry.ClaimInputs({"fig04_theory": str(tmp_path / "th.nc")})


def test_fig4_sequence_prediction_can_fail(tmp_path):
    good, _ = measures_data.fig4_sequence_predicted(_theory(tmp_path, [0.3, 0.6, 2.0, 2.6]))
    assert verdict_of(good) == "reproduced" and len(good) == 5
    wrong, _ = measures_data.fig4_sequence_predicted(_theory(tmp_path, [0.3, 1.0, 2.0, 2.6]))
    assert [p.status for p in wrong].count("fails") == 1  # Theta = 0.945 predicted SMR
    with pytest.raises(registry.NotEvaluated, match="xi_h = 5"):
        measures_data._sequence_points(_theory(tmp_path, [0.3, 0.6, 2.0, 2.6])["fig04_theory"], 5.0, "t")

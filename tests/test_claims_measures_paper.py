import numpy as np
import pytest
import xarray as xr

from nes_repro.claims import measures_paper, measures_series, registry
from nes_repro.claims.pointwise import verdict_of
from nes_repro.pipeline.io import write_dataset


@pytest.fixture(scope="module")
def inputs(tmp_path_factory):
    """The wing's reduced model and alpha, as the pipeline writes them."""
    from nes_repro.model.wing import wing_nes, wing_primary
    from nes_repro.pipeline.analytics import reduction_dataset
    from nes_repro.theory.reduction import reduce_system

    tmp = tmp_path_factory.mktemp("model")
    red = reduce_system(wing_primary(), wing_nes(0.005, 0.25))
    write_dataset(reduction_dataset(red), tmp / "m.nc")
    write_dataset(xr.Dataset(attrs={"alpha": 5.0 / red.omega**2}), tmp / "l.nc")
    return registry.ClaimInputs({"model": str(tmp / "m.nc"), "limits": str(tmp / "l.nc")})


@pytest.mark.parametrize(
    "name",
    [
        "critical_manifold_eq_RealCM",
        "fold_jacobian_entries",
        "K0_relation",
        "Kinf_relation",
        "normal_form_rescaling",
        "normal_form_branches",
        "normal_form_parabola",
        "se2_infinite_derivative",
    ],
)
def test_the_papers_algebra_holds_on_the_wing(inputs, name):
    pts, _ = measures_paper.MEASURES_PAPER[name](inputs)
    assert pts and verdict_of(pts) == "reproduced"


def test_polar_form_finds_the_cubic_sign_and_the_missing_factor_s(inputs):
    pts, _ = measures_paper.polar_form_f_g(inputs)
    status = {p.where["term"]: p.status for p in pts}
    # eq:slowcomplex2b as printed has the cubic sign opposite to the one eq:slowReal needs
    # (docs/errata.md E4), and the printed eps-term of g~2 lacks a factor s (E5)
    assert status == {
        "f": "holds",
        "g~1": "holds",
        "g~2 (eps = 0 part)": "fails",
        "g~2 (O(eps) bracket)": "fails",
    }
    assert verdict_of(pts) == "not_reproduced"  # two of four terms fail


def test_a_misprinted_jacobian_entry_fails(inputs, monkeypatch):
    good = measures_paper.fold_jacobian_printed

    def off(mu, alpha):
        J = good(mu, alpha).copy()
        J[0, 1] *= 1.01
        return J

    monkeypatch.setattr(measures_paper, "fold_jacobian_printed", off)
    pts, _ = measures_paper.fold_jacobian_entries(inputs)
    assert verdict_of(pts) == "not_reproduced"


def test_drho1_printed_fails_and_its_zero_is_the_optimum(inputs):
    pts, _ = measures_series.drho1_printed(inputs)
    assert verdict_of(pts) == "not_reproduced"  # docs/errata.md E9: the denominator
    pts, _ = measures_series.drho1_zero_gives_optimum(inputs)
    assert verdict_of(pts) == "reproduced"
    assert all(0.3 < p.detail["argmax"] < 0.5 for p in pts)


def test_series_next_term_is_judged_where_the_asymptotic_law_fails(inputs):
    pts, extra = measures_series.series_next_term(inputs)
    assert pts and all(p.detail["asym_error"] > 0.5 for p in pts)
    assert extra["nu"] == pytest.approx(0.1 ** (2 / 3))
    assert np.all([p.lo <= p.value <= p.hi for p in pts])

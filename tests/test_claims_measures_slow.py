"""The measures of the claims first listed as not checkable, on small synthetic datasets, and
the perturbation of each one's input that moves its verdict."""

import numpy as np
import pytest
import xarray as xr

from nes_repro.claims import measures_slow, registry
from nes_repro.claims.pointwise import verdict_of
from nes_repro.pipeline.io import write_dataset
from nes_repro.simulate.slow_flow import SlowFlowSystem, slow_flow_polar_rhs
from nes_repro.theory.zeroth_order import fixed_points


def _inputs(tmp_path, key: str, ds: xr.Dataset) -> registry.ClaimInputs:
    write_dataset(ds, tmp_path / f"{key}.nc")
    return registry.ClaimInputs({key: str(tmp_path / f"{key}.nc")})


def _labels(shape, value):
    return np.full(shape, value, dtype=object)


def _eps_terms(below="smr", above="no_mitigation") -> xr.Dataset:
    reg = _labels((2, 1, 2, 2, 2), below)
    reg[:, :, :, 1, :] = above
    return xr.Dataset(
        {
            "rho": (("eps", "mu", "side"), np.ones((1, 2, 2))),
            "regime": (("step", "eps", "mu", "side", "flow"), reg),
        },
        coords={
            "eps": [0.005],
            "mu": [0.15, 0.3],
            "side": ["below", "above"],
            "flow": ["dropped", "kept"],
            "step": [1.0, 0.5],
        },
    )


def test_eps_terms_same_regime_and_its_mutation(tmp_path):
    pts, _ = measures_slow.eps_terms_same_regime(_inputs(tmp_path, "eps_terms", _eps_terms()))
    assert verdict_of(pts) == "reproduced" and len(pts) == 4
    ds = _eps_terms()
    ds["regime"].loc[{"flow": "kept", "side": "below"}] = "no_mitigation"  # the mutation
    pts, _ = measures_slow.eps_terms_same_regime(_inputs(tmp_path, "eps_terms", ds))
    assert verdict_of(pts) == "not_reproduced"
    ds = _eps_terms()
    ds["regime"].loc[{"step": 0.5, "flow": "kept"}] = "periodic"  # a label that moves with the step
    pts, _ = measures_slow.eps_terms_same_regime(_inputs(tmp_path, "eps_terms", ds))
    assert {p.status for p in pts} == {"undecided"}


def test_slow_flow_fixed_point_is_a_root_near_M0(wing_red):
    a, b, mu, alpha = wing_red.a, wing_red.b, wing_red.mu, wing_red.alpha
    s2 = fixed_points(1.8, a, b, mu, alpha)[1]
    sys = SlowFlowSystem(a, b, mu, alpha, 0.005, 1.8)
    root, start = measures_slow.slow_flow_fixed_point(sys, s2)
    assert np.max(np.abs(slow_flow_polar_rhs(0.0, root, sys))) < 1e-12
    assert 1e-4 < np.hypot(*(root - start)[:2]) < 0.05


class _Model(registry.ClaimInputs):
    """ClaimInputs with the wing's a, b and alpha, without files."""

    def __init__(self, red):
        super().__init__({})
        self.red = red

    def ab(self):
        return self.red.a, self.red.b

    def alpha(self):
        return self.red.alpha


def test_fixed_points_near_M0_and_its_mutation(wing_red, monkeypatch):
    pts, _ = measures_slow.fixed_points_near_M0(_Model(wing_red))
    assert verdict_of(pts) == "reproduced" and len(pts) == 12
    # the mutation: zeroth-order points 1 % off s^e_i do not approach the eps > 0 roots
    shifted = lambda *args: tuple(1.01 * s for s in fixed_points(*args))  # noqa: E731
    monkeypatch.setattr(measures_slow, "fixed_points", shifted)
    pts, _ = measures_slow.fixed_points_near_M0(_Model(wing_red))
    assert verdict_of(pts) == "not_reproduced"


def _se2(reached, s_late) -> xr.Dataset:
    cond = np.array([[1, 0]])
    return xr.Dataset(
        {
            "rho": (("mu", "point"), [[1.0, 3.0]]),
            "condition": (("mu", "point"), cond),
            "s_e2": (("mu", "point"), [[0.5, 0.45]]),
            "s_U": (("mu", "point"), [[0.47, 0.47]]),
            "reached_bound": (("step", "mu", "point"), np.array(reached)[:, None, :]),
            "s_max_late": (("step", "mu", "point"), np.array(s_late)[:, None, :]),
        },
        coords={"mu": [0.3], "point": [0, 1], "step": [1.0, 0.5]},
        attrs={"eps": 0.001},
    )


def test_se2_stops_growth_and_its_mutation(tmp_path):
    ok = _se2([[0, 1], [0, 1]], [[0.48, np.nan], [0.48, np.nan]])
    pts, _ = measures_slow.se2_stops_growth(_inputs(tmp_path, "se2_bound", ok))
    assert verdict_of(pts) == "reproduced"
    past = _se2([[0, 1], [0, 1]], [[0.52, np.nan], [0.52, np.nan]])  # bounded but beyond s^e_2
    assert [p.status for p in measures_slow.se2_stops_growth(_inputs(tmp_path, "se2_bound", past))[0]] == [
        "fails",
        "holds",
    ]
    moved = _se2([[0, 1], [0, 0]], [[0.48, np.nan], [0.48, 0.6]])  # the growth depends on the step
    assert measures_slow.se2_stops_growth(_inputs(tmp_path, "se2_bound", moved))[0][1].status == "undecided"
    never = _se2([[0, 0], [0, 0]], [[0.48, 0.6], [0.48, 0.6]])  # the mutation: nothing reaches the bound
    pts, _ = measures_slow.se2_stops_growth(_inputs(tmp_path, "se2_bound", never))
    assert verdict_of(pts) == "not_reproduced"


def _parts(left, right) -> xr.Dataset:
    eps = np.array([0.00125, 0.0025, 0.005, 0.01])
    return xr.Dataset(
        {"distance": (("eps", "branch"), np.column_stack([left(eps), right(eps)]))},
        coords={"eps": eps, "branch": ["left", "right"]},
        attrs={"rho": 1.85},
    )


def test_slow_parts_near_M0_and_its_mutation(tmp_path):
    linear = _parts(lambda e: 1.1 * e, lambda e: 3 * e * (1 + 5 * e))
    pts, _ = measures_slow.slow_parts_near_M0(_inputs(tmp_path, "slow_parts", linear))
    assert verdict_of(pts) == "reproduced"
    assert pts[1].detail["local_exponents"][0] == pytest.approx(1.0, abs=0.03)
    flat = _parts(lambda e: 1.1 * e, lambda e: 0.03 + 0 * e)  # the right branch as measured: ~constant
    assert (
        verdict_of(measures_slow.slow_parts_near_M0(_inputs(tmp_path, "slow_parts", flat))[0])
        == "not_reproduced"
    )
    airy = _parts(lambda e: e ** (2 / 3), lambda e: e ** (2 / 3))  # the fold scaling is rejected
    assert (
        verdict_of(measures_slow.slow_parts_near_M0(_inputs(tmp_path, "slow_parts", airy))[0])
        == "not_reproduced"
    )


def _regimes(below="smr", above="no_mitigation") -> xr.Dataset:
    reg = _labels((1, 2, 2), below)
    reg[..., 1] = above
    return xr.Dataset(
        {
            "rho": (("eps", "mu", "side"), np.ones((1, 2, 2))),
            "theta": (("eps", "mu", "side"), np.ones((1, 2, 2))),
            "regime": (("eps", "mu", "side"), reg),
        },
        coords={"eps": [0.005], "mu": [0.15, 0.3], "side": ["below", "above"]},
        attrs={"rho_factor": [0.95, 1.05]},
    )


def test_limit_is_smr_to_no_mitigation_and_its_mutation(tmp_path):
    pts, _ = measures_slow.limit_is_smr_to_no_mitigation(_inputs(tmp_path, "limit_regimes", _regimes()))
    assert verdict_of(pts) == "reproduced"
    ds = _regimes()
    ds["regime"].loc[{"mu": 0.3, "side": "below"}] = "periodic"  # one exception: 'in general'
    assert verdict_of(
        measures_slow.limit_is_smr_to_no_mitigation(_inputs(tmp_path, "limit_regimes", ds))[0]
    ) == (
        "not_reproduced"  # 1 of 2 points: half, not a strict majority
    )
    pts, _ = measures_slow.limit_is_smr_to_no_mitigation(
        _inputs(tmp_path, "limit_regimes", _regimes(below="periodic"))  # the mutation
    )
    assert verdict_of(pts) == "not_reproduced"

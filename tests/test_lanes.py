"""Lockstep lanes of the full-order kernel (nes_repro.simulate.lanes) against the serial kernel."""

from __future__ import annotations

from pathlib import Path

import numba
import numpy as np
import pytest

from nes_repro.model.errors import ParameterError
from nes_repro.model.structure_file import load_structure
from nes_repro.model.wing import wing_nes, wing_primary
from nes_repro.simulate.full_order import FullOrderSystem
from nes_repro.simulate.integrate import escape, simulate
from nes_repro.simulate.lanes import has_lanes
from nes_repro.simulate.limit_search import FullOrderOracle, LimitSettings
from nes_repro.simulate.rk4 import BLOWUP, COMPLETED, NONFINITE
from nes_repro.theory.reduction import reduce_system

ROOT = Path(__file__).resolve().parents[1]
SHORT = 20.0  # slow-time horizon: long enough for the escapes near these limits


def _batch(primary, nes, rhos):
    red = reduce_system(primary, nes)
    orc = FullOrderOracle(primary, nes, red, LimitSettings.for_system("full"))
    systems = orc.systems(rhos)
    return systems, np.array([s.initial_state(1e-3) for s in systems]), orc.bound


def _serial(systems, y0, bound, t_end=SHORT, dt=0.1):
    res = simulate(systems, y0, t_end=t_end, dt=dt, sample_dt=t_end, bound=bound, raise_on_nonfinite=False)
    return res.status, res.t_stop


@pytest.mark.parametrize("eps, zeta_h", [(0.005, 0.15), (0.02, 0.25), (0.02, 0.4)])
@pytest.mark.parametrize("n_runs", [3, 4, 6, 9])
def test_lanes_give_the_serial_kernels_status_and_stop_time_to_the_bit(eps, zeta_h, n_runs):
    primary, nes = wing_primary(), wing_nes(eps, zeta_h)
    rhos = np.linspace(1.0, 2.6, n_runs)  # across the transition: harmless and harmful lanes
    systems, y0, bound = _batch(primary, nes, rhos)
    params = np.array([s.param_vector() for s in systems])
    assert has_lanes(
        systems[0].kind, params, np.full(n_runs, 0.1), np.full(n_runs, 7), np.full(n_runs, bound)
    )
    status, t_stop = escape(systems, y0, t_end=SHORT, dt=0.1, bound=bound)
    ref_status, ref_t_stop = _serial(systems, y0, bound)
    np.testing.assert_array_equal(status, ref_status)
    np.testing.assert_array_equal(t_stop, ref_t_stop)


def test_mixed_verdicts_in_one_group_and_a_multi_dof_structure():
    spec = load_structure(ROOT / "config" / "systems" / "chain3.yaml")
    nes = spec.nes(0.01, 0.3)
    rhos = np.linspace(0.3, 3.0, 8)
    systems, y0, bound = _batch(spec.primary, nes, rhos)
    status, t_stop = escape(systems, y0, t_end=SHORT, dt=0.05, bound=bound)
    ref = _serial(systems, y0, bound, dt=0.05)
    assert {COMPLETED, BLOWUP} <= set(ref[0].tolist())
    np.testing.assert_array_equal(status, ref[0])
    np.testing.assert_array_equal(t_stop, ref[1])


def test_a_step_failure_is_nonfinite_in_lanes_as_in_the_serial_kernel():
    systems, y0, _ = _batch(wing_primary(), wing_nes(0.02, 0.3), [1.0, 1.5, 2.0, 2.5])
    status, t_stop = escape(systems, y0, t_end=SHORT, dt=4.0, bound=np.inf)  # far beyond RK4's stability
    ref = _serial(systems, y0, np.inf, dt=4.0)
    assert set(ref[0].tolist()) == {NONFINITE}
    np.testing.assert_array_equal(status, ref[0])
    np.testing.assert_array_equal(t_stop, ref[1])


def test_a_batch_without_lanes_goes_through_the_serial_kernel():
    primary, nes = wing_primary(), wing_nes(0.02, 0.3)
    red = reduce_system(primary, nes)
    # no NES: the reference runs of Fig. 4, which the lanes do not cover
    bare = [
        FullOrderSystem.from_model(primary, nes, red.sigma(r), red, with_nes=False) for r in (1.0, 2.0, 3.0)
    ]
    y0 = np.array([s.initial_state(1e-3) for s in bare])
    params = np.array([s.param_vector() for s in bare])
    assert not has_lanes(bare[0].kind, params, np.full(3, 0.1), np.full(3, 7), np.full(3, 1.0))
    status, t_stop = escape(bare, y0, t_end=SHORT, dt=0.1, bound=1.0)
    ref = _serial(bare, y0, 1.0)
    np.testing.assert_array_equal(status, ref[0])
    np.testing.assert_array_equal(t_stop, ref[1])
    with pytest.raises(ParameterError, match="bound must be > 0"):
        escape(bare, y0, t_end=SHORT, dt=0.1, bound=0.0)


def test_lane_groups_on_threads_give_the_same_numbers(monkeypatch):
    systems, y0, bound = _batch(wing_primary(), wing_nes(0.02, 0.3), np.linspace(1.0, 2.6, 11))
    monkeypatch.setattr(numba.config, "NUMBA_NUM_THREADS", 1)
    one = escape(systems, y0, t_end=SHORT, dt=0.1, bound=bound)
    monkeypatch.setattr(numba.config, "NUMBA_NUM_THREADS", 2)
    two = escape(systems, y0, t_end=SHORT, dt=0.1, bound=bound)
    for a, b in zip(one, two):
        np.testing.assert_array_equal(a, b)

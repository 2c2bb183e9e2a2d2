import os
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

# the scipy baseline of the engine benchmark lives with the benchmark, not in the library
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))

from nes_repro.model.wing import wing_nes, wing_primary
from nes_repro.theory.reduction import hopf_point, reduce_system

# Property tests (tests/test_properties_*.py): a fast fixed-seed profile by default (CI);
# HYPOTHESIS_PROFILE=thorough for the long local run.
_SLOW_OK = [HealthCheck.too_slow, HealthCheck.filter_too_much, HealthCheck.data_too_large]
settings.register_profile(
    "ci", max_examples=10, derandomize=True, database=None, deadline=None, suppress_health_check=_SLOW_OK
)
settings.register_profile("thorough", max_examples=300, deadline=None, suppress_health_check=_SLOW_OK)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


@pytest.fixture(scope="session")
def wing():
    return wing_primary()


@pytest.fixture(scope="session")
def theta_hopf(wing):
    return hopf_point(wing)


@pytest.fixture(scope="session")
def wing_red(wing, theta_hopf):
    """Reduction of the wing with the NES of Fig. 5 (zeta_h = 0.25, eps = 0.005)."""
    return reduce_system(wing, wing_nes(0.005, 0.25), theta_hopf)

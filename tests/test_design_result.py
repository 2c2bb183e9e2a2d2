"""The typed design result: its JSON writes every documented key; its options are checked."""

from __future__ import annotations

import dataclasses
import json
import pickle
import re
from pathlib import Path

import pytest
from fakes import limit_point

from nes_repro.design.optimise import DESIGN_KEYS, Design, DesignOptions, design, design_structure
from nes_repro.design.result import VALIDATION_KEYS
from nes_repro.model.errors import ParameterError
from nes_repro.model.structure_file import load_structure
from nes_repro.model.wing import wing_nes, wing_primary

DESIGN_MD = (Path(__file__).resolve().parents[1] / "docs" / "design.md").read_text(encoding="utf-8")

#: Backticked words of the JSON-keys section that are values, not keys.
VALUES = {"interior", "boundary", "theory", "simulation", "null", "band", "a1", "a2"}


def _documented_keys() -> list[str]:
    """The keys the "JSON keys" section of docs/design.md names."""
    section = DESIGN_MD.split("### JSON keys", 1)[1].split("\n### ", 1)[0]
    words = re.findall(r"`([^`]+)`", section)
    return [w for w in dict.fromkeys(words) if re.fullmatch(r"[a-z][A-Za-z0-9_]*", w) and w not in VALUES]


def _fake_limit(primary, red, mu, nes0, settings, progress=False, seed=None):
    """A stand-in for the full-order search: the theory's limit at mu (fast)."""
    from nes_repro.theory.scaling_law import rho_eps_U

    rho = rho_eps_U(red.a, red.b, mu, red.alpha, red.eps)
    return limit_point(mu, rho, rho_predicted=rho, uncertainty=rho * 1e-3, n_simulations=1)


@pytest.fixture(scope="module")
def validated_design():
    import nes_repro.design.simulated as simulated

    mp = pytest.MonkeyPatch()
    mp.setattr(simulated, "simulated_limit", _fake_limit)
    try:
        spec = load_structure(Path(__file__).resolve().parents[1] / "config" / "systems" / "wing.yaml")
        yield design_structure(spec, 0.005, n_mu=11, validate=True, validate_mu=(), optimise="theory")
    finally:
        mp.undo()


def test_the_documented_keys_are_the_library_s():
    documented = _documented_keys()
    assert len(documented) > 40
    # every key of the library is documented (the structure file's two included)
    assert set(DESIGN_KEYS) | set(VALIDATION_KEYS) | {"reasons", "source", "placement"} <= set(documented)


def test_to_json_writes_every_documented_key(validated_design):
    out = validated_design.to_json()
    missing = [k for k in _documented_keys() if k not in out]
    assert not missing, missing
    assert set(DESIGN_KEYS) | set(VALIDATION_KEYS) | {"reasons", "source", "placement"} <= set(out)
    json.dumps(out, allow_nan=False)  # JSON-ready


def test_a_design_reads_its_parts_as_attributes_and_is_frozen(validated_design):
    d = validated_design
    out = d.to_json()
    for k in (*DESIGN_KEYS, *VALIDATION_KEYS):
        assert getattr(d, k) == (tuple(out[k]) if k == "warnings" else out[k]), k
    assert d.mu_design == d.simulated.mu_design and d.sigma_limit == d.theory.sigma_limit
    assert d.rho_limit_answer == d.answer.rho_limit_answer and d.zeta_h == d.nes.zeta_h
    with pytest.raises(dataclasses.FrozenInstanceError):
        d.answer = None
    with pytest.raises(AttributeError, match="no_such_key"):
        d.no_such_key  # noqa: B018
    out["curve"]["mu"].clear()
    assert isinstance(d, Design) and d.to_json()["curve"]["mu"]  # the JSON is a copy
    assert {"mu_design", "rho_limit_answer", "sigma_limit"} <= set(dir(d))
    assert pickle.loads(pickle.dumps(d)) == d


def test_a_theory_design_has_no_validation_keys():
    nes = wing_nes(0.005, 0.3)
    out = design(wing_primary(), nes.A, nes.B_tilde, eps=0.005, n_mu=11, optimise="theory").to_json()
    assert not set(VALIDATION_KEYS) & set(out) and out["validated"] is False
    assert "source" not in out and list(out)[-1] == "reasons"


@pytest.mark.parametrize(
    "kwargs, needle",
    [
        ({"tolerance": 0.0}, "tolerance must be a finite number > 0, got 0.0"),
        ({"tolerance": float("nan")}, "tolerance must be a finite number > 0, got nan"),
        ({"force": "yes"}, "force must be True or False, got 'yes'"),
        ({"progress": 1.5}, "progress must be True, False or None, got 1.5"),
        ({"n_limits_max": 2.5}, "n_limits_max must be an integer >= 1, got 2.5"),
        ({"mu_tolerance": -1.0}, "mu_tolerance must be a finite number > 0, got -1.0"),
        ({"limit": {"dt": -0.1}}, "dt must be a finite number > 0"),
        ({"limit": {"no_such_field": 1}}, "unknown design option(s) no_such_field"),
    ],
)
def test_design_options_refuse_a_bad_value_by_name(kwargs, needle):
    with pytest.raises(ParameterError, match=re.escape(needle)):
        DesignOptions(**kwargs)


def test_design_options_from_and_to_a_flat_mapping():
    opts = DesignOptions.from_mapping({"rtol": 3e-3, "n_limits_max": 8, "progress": False})
    assert opts.limit == {"rtol": 3e-3} and opts.n_limits_max == 8 and opts.progress is False
    assert opts.settings().rtol == 3e-3
    assert DesignOptions.from_mapping(opts.to_mapping()) == opts
    assert opts.with_limit(dt=0.01).limit == {"rtol": 3e-3, "dt": 0.01} and opts.limit == {"rtol": 3e-3}


def test_design_takes_design_options_only():
    nes = wing_nes(0.005, 0.3)
    with pytest.raises(ParameterError, match="options must be a DesignOptions, got dict"):
        design(wing_primary(), nes.A, nes.B_tilde, eps=0.005, options={"progress": False})

"""design: the limit reported as the answer follows the paper-mechanism check."""

import pytest
from fakes import limit_point

from nes_repro.design.answer import ANSWER_KEYS, limit_answer
from nes_repro.design.optimise import DESIGN_KEYS, DesignOptions, design
from nes_repro.model.wing import wing_nes, wing_primary


def _out(applies, validated=False, sim=None, eps_law=True):
    return {
        "at_optimum": {"paper_mechanism": applies, "paper_mechanism_reason": "why"},
        "rho_eps_U_max": 1.5 if eps_law else None,
        "sigma_limit": 0.96 if eps_law else None,
        "rho0_U_max": 1.8,
        "sigma0_limit": 0.97,
        "validated": validated,
        "rho_limit_sim": sim,
        "sigma_limit_sim": None if sim is None else 0.955,
    }


def test_answer_is_the_theory_where_the_mechanism_holds():
    a = limit_answer(_out(True, validated=True, sim=1.2))
    assert (a.limit_source, a.rho_limit_answer, a.sigma_limit_answer) == (
        "eq:defNewrhoml",
        1.5,
        0.96,
    )
    a = limit_answer(_out(None, eps_law=False))  # not assessed: the theory, zeroth order
    assert (a.limit_source, a.rho_limit_answer) == ("eq:laidNES", 1.8)


def test_answer_is_the_simulation_where_it_does_not():
    a = limit_answer(_out(False, validated=True, sim=1.2))
    assert (a.limit_source, a.rho_limit_answer, a.sigma_limit_answer) == (
        "simulated full order",
        1.2,
        0.955,
    )
    a = limit_answer(_out(False))
    assert a.limit_source is None and a.rho_limit_answer is None and a.paper_mechanism_reason == "why"


def test_answer_keys_are_design_keys():
    assert set(ANSWER_KEYS) <= set(DESIGN_KEYS)


def _offset_structure():
    # the offset placement: NES at delta = 0.5, m_h = 2, k_h = 3 on the paper's wing
    return wing_primary(), wing_nes(0.01, 0.3, xi_h=3.0, m_h=2.0, delta=0.5)


def test_offset_placement_says_the_paper_limit_does_not_apply():
    primary, nes = _offset_structure()
    out = design(primary, nes.A, nes.B_tilde, eps=0.01, m_h=2.0, xi_h=3.0, optimise="theory")
    assert out.paper_mechanism is False and "does not apply" in out.paper_mechanism_reason
    assert out.limit_source is None and out.rho_limit_answer is None
    assert any("--validate" in w for w in out.warnings)
    assert "rho_limit_answer" in out.reasons


@pytest.mark.slow
def test_offset_placement_validated_answer_is_the_simulated_limit():
    primary, nes = _offset_structure()
    out = design(
        primary,
        nes.A,
        nes.B_tilde,
        eps=0.01,
        m_h=2.0,
        xi_h=3.0,
        validate=True,
        options=DesignOptions(progress=False),
        optimise="theory",
    )
    assert out.limit_source == "simulated full order"
    assert out.rho_limit_answer == out.rho_limit_sim is not None


@pytest.mark.slow
def test_offset_placement_answer_is_the_simulated_optimum():
    primary, nes = _offset_structure()
    out = design(
        primary, nes.A, nes.B_tilde, eps=0.01, m_h=2.0, xi_h=3.0, options=DesignOptions(progress=False)
    )
    assert out.limit_source == "simulated full order, maximum over mu"
    assert out.rho_limit_answer == out.rho_limit_sim is not None
    assert out.rho_limit_answer >= max(p["rho"] for p in out.validation["points"] if p["rho"] is not None)
    assert out.rho_limit_answer_uncertainty is not None


def test_theory_holds_is_the_flag_unless_a_simulation_refutes_it():
    assert limit_answer(_out(True)).theory_holds is True
    assert limit_answer(_out(False)).theory_holds is False
    assert limit_answer(_out(None)).theory_holds is None
    refuted = dict(_out(True, validated=True, sim=1.2), theory_validation={"verdict": "refuted"})
    assert limit_answer(refuted).theory_holds is False


def _fake_limit(scale):
    """A stand-in for the full-order search: the theory's rho^U_eps times ``scale``."""
    from nes_repro.theory.scaling_law import rho_eps_U

    def sim(primary, red, mu, nes0, settings, progress=False, seed=None):
        rho = scale * rho_eps_U(red.a, red.b, mu, red.alpha, red.eps) * (1.0 - (mu - 0.3) ** 2)
        return limit_point(mu, rho, uncertainty=rho * 1e-3, n_simulations=10, wall_s=0.1)

    return sim


@pytest.mark.parametrize("scale, refuted", [(0.999, False), (0.9, True)])
def test_a_refuting_validation_sends_the_design_to_the_simulated_optimum(monkeypatch, scale, refuted):
    import nes_repro.design.simulated as simulated

    # every simulated limit of a design runs through design.simulated's name
    monkeypatch.setattr(simulated, "simulated_limit", _fake_limit(scale))
    nes = wing_nes(0.005, 0.3)
    out = design(wing_primary(), nes.A, nes.B_tilde, eps=0.005, validate=True, validate_mu=())
    assert out.paper_mechanism is True  # the a priori conditions hold on the wing
    assert out.theory_holds is (not refuted)
    assert (out.design_source == "simulation") is refuted
    if refuted:
        assert out.theory_validation["mu"] == out.mu_theory
        dev = scale * (1.0 - (out.mu_theory - 0.3) ** 2) - 1.0
        assert f"refutes the theory (deviation {dev:+.1%}, beyond 5%)" in " ".join(out.warnings)
        assert out.limit_source == "simulated full order, maximum over mu"
        assert out.rho_limit_answer == max(p["rho"] for p in out.validation["points"])
    else:
        assert out.limit_source == "eq:defNewrhoml" and out.theory_validation is None

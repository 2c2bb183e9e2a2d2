"""Every simulated answer of a design carries its convergence under step halving."""

import pytest

from nes_repro.design.answer import limit_answer
from nes_repro.design.convergence import MAX_HALVINGS, MU_LIGHT, converge, finer, points_agree
from nes_repro.design.options import DesignOptions
from nes_repro.design.result import SimulatedPart
from nes_repro.design.simulated import _with_convergence, refutation
from nes_repro.model.errors import ParameterError

RTOL = 1e-3


def _point(mu, rho, unc=None):
    return {"mu": mu, "rho": rho, "sigma": None if rho is None else 1.0 + rho, "uncertainty": unc}


def _fake(rho_of_dt, mu=0.3):
    """``solve`` and ``check`` of a limit that depends on the step as ``rho_of_dt``."""
    calls = []

    def solve(opts, known):
        calls.append(("solve", opts.limit["dt"], opts.limit.get("t_end")))
        main = known[0] if known else _point(mu, rho_of_dt(opts.limit["dt"]))
        return {"rho": main["rho"], "dt": opts.limit["dt"]}, main

    def check(opts, main):
        calls.append(("check", opts.limit["dt"], opts.limit.get("t_end")))
        return _point(main["mu"], rho_of_dt(opts.limit["dt"]))

    return solve, check, calls


def test_a_converged_limit_is_reported_at_its_step():
    solve, check, calls = _fake(lambda dt: 1.0 + 1e-3 * dt**4)
    result, opts, rec = converge(solve, check, DesignOptions(limit={"dt": 0.05}))
    assert rec["converged"] is True and rec["dt"] == 0.05 and result["dt"] == 0.05
    assert [c[0] for c in calls] == ["solve", "check"] and calls[1][1] == 0.025
    assert abs(rec["delta"]) <= rec["tolerance"] == pytest.approx(RTOL)


def test_a_step_dependent_limit_is_refined_until_it_settles():
    # moves by 0.8 % between 0.05 and 0.025, by 0.05 % between 0.025 and 0.0125
    solve, check, _ = _fake(lambda dt: 1.0 + 1365 * dt**4)
    result, opts, rec = converge(solve, check, DesignOptions(limit={"dt": 0.05}))
    assert rec["converged"] is True and rec["dt"] == 0.025 == opts.limit["dt"]
    assert result["rho"] == pytest.approx(1.0 + 1365 * 0.025**4)
    assert [lv["dt"] for lv in rec["levels"]] == [0.05, 0.025, 0.0125]


def test_a_limit_that_never_settles_is_unconverged():
    solve, check, _ = _fake(lambda dt: 1.0 + 0.01 * dt**-1)
    _, _, rec = converge(solve, check, DesignOptions(limit={"dt": 0.05}))
    assert rec["converged"] is False and f"{MAX_HALVINGS} halvings" in rec["reason"]


def test_the_horizon_of_a_light_nes_doubles_with_every_halving():
    solve, check, calls = _fake(lambda dt: 1.0 + 1e6 * dt**4, mu=0.5 * MU_LIGHT)
    converge(solve, check, DesignOptions(limit={"dt": 0.05, "t_end": 100.0}))
    assert [c[1:] for c in calls if c[0] == "check"] == [(0.025, 200.0), (0.0125, 400.0), (0.00625, 800.0)]
    assert finer(DesignOptions(limit={"dt": 0.05, "t_end": 100.0}), 0.3).limit == {
        "dt": 0.025,
        "t_end": 100.0,
    }


def test_a_refused_rerun_makes_the_limit_unconverged():
    solve, _, _ = _fake(lambda dt: 1.0)

    def check(opts, main):
        raise ParameterError("estimated 3 hours")

    _, _, rec = converge(solve, check, DesignOptions(limit={"dt": 0.05}))
    assert rec["converged"] is False and "3 hours" in rec["reason"]


def test_points_agree_within_the_band():
    assert points_agree(_point(0.3, 1.0), _point(0.3, 1.0009), RTOL)[0]
    assert not points_agree(_point(0.3, 1.0), _point(0.3, 1.002), RTOL)[0]
    assert points_agree(_point(0.3, 1.0, unc=0.005), _point(0.3, 1.004), RTOL)[0]
    assert not points_agree(_point(0.3, None), _point(0.3, 1.0), RTOL)[0]


def _validated_out(converged):
    val = {"mu": 0.2, "relative_deviation": 7.7, "tolerance": 0.05, "dt": 0.05}
    if converged is not None:
        val["converged"] = converged
    return {"mu_theory": 0.2, "validation": val}


def test_only_a_converged_simulation_refutes_the_theory():
    assert refutation(_validated_out(False)) == ""
    assert "refutes the theory" in refutation(_validated_out(True))
    assert "at dt=0.05" in refutation(_validated_out(True))
    assert "refutes the theory" in refutation(_validated_out(None))  # unchecked (a map's cell)


def test_an_unconverged_limit_is_no_answer():
    part = SimulatedPart(
        mu_design=0.2, rho_limit_sim=4.4, sigma_limit_sim=17.5, validation={"verdict": "refuted"}
    )
    rec = {"converged": False, "dt": 0.05, "reason": "it moves", "delta": 0.3, "levels": []}
    warnings = []
    out = _with_convergence(part, rec, warnings)
    assert out.rho_limit_sim is None and out.sigma_limit_sim is None
    assert out.validation["verdict"].startswith("inconclusive") and out.convergence is rec
    assert part.validation == {"verdict": "refuted"}  # the earlier part is not changed
    assert len(warnings) == 1 and "--dt" in warnings[0]


def test_the_answer_uncertainty_includes_the_step_error():
    out = {
        "at_optimum": {"paper_mechanism": False},
        "validated": True,
        "rho_limit_sim": 1.0,
        "sigma_limit_sim": 2.0,
        "rho_limit_sim_bracket": [1.0, 1.001],
        "sigma_hopf": 1.5,
        "convergence": {"converged": True, "delta": -0.004},
    }
    assert limit_answer(out).rho_limit_answer_uncertainty == pytest.approx(0.004)
    out["convergence"] = None
    assert limit_answer(out).rho_limit_answer_uncertainty == pytest.approx(0.001)


def test_the_console_shows_the_step_the_verdicts_and_the_convergence():
    from nes_repro.cli.design import _simulation_lines

    val = {"mu": 0.2, "rho_simulated": 4.44, "rho_predicted": 0.408, "verdict": "refuted (deviation +988.2%)"}
    r = {
        "step": {"dt": 0.0015625, "source": "structure", "fraction": 1 / 45.6, "omega_fastest": 88.1},
        "theory_validation": {**val, "dt": 0.0015625},
        "validation": {**val, "mu": 0.36, "verdict": "confirmed (|deviation| = 2.0% <= 5%)"},
        "convergence": {
            "converged": False,
            "dt": 0.0015625,
            "reason": "it moves",
            "levels": [{"dt": 0.0015625, "rho": 4.44}, {"dt": 0.00078125, "rho": 4.0}],
        },
    }
    lines = _simulation_lines(r)
    assert lines[0] == "step: dt = 0.001563 (1/45.6 of the fastest period 2 pi/88.1)"
    assert lines[1].startswith("validation at mu = 0.2: simulated rho 4.44 vs predicted 0.408: refuted")
    assert lines[1].endswith("(at dt = 0.001563)")
    assert lines[2].startswith("validation at mu = 0.36:") and "confirmed" in lines[2]
    assert lines[3] == "convergence: NOT converged (it moves) [dt 0.001563: rho 4.44, dt 0.0007813: rho 4]"


def _refusing(monkeypatch, rho):
    """design() whose theory refuses ("no mitigation") and whose simulation finds ``rho``."""
    import nes_repro.design.optimise as optimise
    import nes_repro.design.simulated as simulated
    from nes_repro.design.theory_path import DesignError

    def refuse(red, *args, **kw):
        raise DesignError(f"{red.primary.name}: no mitigation: rho^U_0=-0.1; the NES cannot delay it")

    calls = []

    def sim(primary, red, mu, nes0, settings, progress=False, seed=None):
        calls.append((mu, settings.dt))
        return {"mu": mu, "rho": rho, "sigma": None if rho is None else 1.3}

    monkeypatch.setattr(optimise, "theory_curves", refuse)
    monkeypatch.setattr(simulated, "simulated_limit", sim)
    return calls


@pytest.mark.parametrize("rho", [0.07, None])
def test_a_refusal_where_the_premise_fails_is_checked_by_simulation(monkeypatch, rho):
    from nes_repro.design.optimise import design_structure
    from nes_repro.design.theory_path import DesignError
    from nes_repro.model.structure_file import load_structure

    calls = _refusing(monkeypatch, rho)
    spec = load_structure("config/systems/hoffmann.yaml")  # other mode at 2.5 eps omega
    with pytest.raises(DesignError) as err:
        design_structure(spec, 0.005)
    msg = str(err.value)
    assert len(calls) == 1 and calls[0][1] == 0.025 and "premise fails" in msg and "\n" not in msg
    if rho is None:
        assert "cannot delay" in msg and "checked by a full-order simulation" in msg
    else:
        assert "cannot delay" not in msg and "does delay the instability: rho=0.07, mu_f=1.3" in msg


def test_a_refusal_where_the_premise_holds_or_theory_only_is_not_simulated(monkeypatch):
    from nes_repro.design.optimise import design_structure
    from nes_repro.design.theory_path import DesignError
    from nes_repro.model.structure_file import load_structure

    calls = _refusing(monkeypatch, 0.07)
    for name, kw in (("van_der_pol", {}), ("hoffmann", {"optimise": "theory"})):  # 1 DOF: no other mode
        with pytest.raises(DesignError, match="cannot delay"):
            design_structure(load_structure(f"config/systems/{name}.yaml"), 0.005, **kw)
    assert calls == []


def test_a_refusal_is_checked_by_a_real_simulation_where_the_premise_fails():
    # chain4 with the NES at the tip: the theory finds no mitigation (a_R < 0) at any eps; at
    # eps = 0.02 the second eigenvalue lies 16.9 eps omega from the critical one (premise
    # fails), at eps = 0.005 67.7 (premise holds: the refusal stands without a simulation)
    import re

    from nes_repro.design.optimise import design_structure
    from nes_repro.design.theory_path import DesignError
    from nes_repro.model.structure_file import load_structure, with_constants
    from nes_repro.theory.reduction import hopf_point

    spec = with_constants(load_structure("config/systems/chain4.yaml"), {"joint": 4})
    with pytest.raises(DesignError) as err:
        design_structure(spec, 0.02)
    msg = str(err.value)
    pattern = r"simulation at mu=([0-9.]+) does delay the instability: rho=([0-9.]+), P=([0-9.]+)"
    found = re.search(pattern, msg)
    assert "premise fails" in msg and found is not None, msg
    assert float(found.group(2)) > 0 and float(found.group(3)) > hopf_point(spec.primary)
    with pytest.raises(DesignError, match="cannot delay") as err:
        design_structure(spec, 0.005)
    assert "simulation" not in str(err.value)

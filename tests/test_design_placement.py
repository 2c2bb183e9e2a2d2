"""Placement x mu maps and mass curves (theory cells here: the simulated ones are benchmarked)."""

from __future__ import annotations

import json

import pytest

from nes_repro.cli.main import main
from nes_repro.design.options import DesignOptions
from nes_repro.design.placement import (
    MAP_OPTIONS,
    map_options,
    mass_curve,
    parse_vary,
    placement_map,
    placement_values,
)
from nes_repro.design.report_map import draw_map, map_table
from nes_repro.model.errors import ParameterError
from nes_repro.model.structure_file import load_structure


@pytest.fixture(scope="module")
def wing_spec():
    return load_structure("config/systems/wing.yaml")


def test_placement_values(wing_spec):
    assert placement_values(wing_spec, "delta", -1.5, 1.5, 4) == pytest.approx([-1.5, -0.5, 0.5, 1.5])
    chain = load_structure("config/systems/chain3.yaml")
    assert placement_values(chain, "joint", 1.5, 3) == [2.0, 3.0]
    with pytest.raises(ParameterError, match="--vary gamma: not a placement parameter.*placement: delta"):
        placement_values(wing_spec, "gamma", 0, 1)
    with pytest.raises(ParameterError, match=r"outside the declared range \[-1.5, 1.5\]"):
        placement_values(wing_spec, "delta", -2, 1)


def test_theory_map_labels_cells_and_picks_the_best(wing_spec):
    m = placement_map(
        wing_spec, 0.005, "delta", [-0.6, -0.4], {"progress": False}, optimise="theory", n_mu=21
    )
    assert [c["source"] for c in m["cells"]] == ["theory", "theory"]
    assert m["n_theory"] == 2 and m["n_simulations"] == 0
    best = max(m["cells"], key=lambda c: c["rho_limit_answer"])
    assert m["best"]["value"] == best["value"] == -0.6
    assert len(m["cells"][0]["curve"]["mu"]) == 21
    json.dumps(m)


def test_theory_map_table_and_figure(wing_spec):
    m = placement_map(
        wing_spec, 0.005, "delta", [-0.6, -0.4], {"progress": False}, optimise="theory", n_mu=21
    )
    df = map_table(m, "wing")
    assert list(df.columns[:3]) == ["series", "system", "delta [-]"] and "Theta_limit [-]" in df.columns
    assert (df["series"] == "theory").sum() == 2 * 21 and (df["series"] == "simulated").sum() == 0
    opt = df[df["series"] == "optimum"]
    assert list(opt["source"]) == ["theory", "theory"]
    assert list(df[df["series"] == "best"]["delta [-]"]) == [-0.6]
    fig = draw_map(df)
    assert "2 cells from theory, 0 simulated" in fig._suptitle.get_text()
    one = df[(df["series"] != "optimum") | (df["delta [-]"] == -0.6)]
    assert "1 cell from theory, 0 simulated" in draw_map(one)._suptitle.get_text()


def test_parse_vary_and_map_options():
    assert parse_vary("delta=-1.5:1.5") == ("delta", -1.5, 1.5)
    with pytest.raises(ParameterError, match="expected NAME=LO:HI"):
        parse_vary("delta=-1.5")
    assert map_options({"rtol": 1e-3}) == {**MAP_OPTIONS, "rtol": 1e-3}
    with pytest.raises(ParameterError, match="no_such_option"):
        map_options({"no_such_option": 1})
    with pytest.raises(ParameterError, match="n_limits_max must be an integer >= 1, got 0"):
        map_options({"n_limits_max": 0})


def test_mass_curve_ranks_by_the_physical_margin(wing_spec):
    m = mass_curve(wing_spec, [0.002, 0.004], {"progress": False}, optimise="theory", n_mu=21)
    margins = [c["sigma_margin_answer"] for c in m["cells"]]
    assert margins[1] > margins[0] > 0
    assert m["best"]["value"] == 0.004


def test_cli_vary_writes_the_map(tmp_path, capsys):
    code = main(
        [
            "design",
            "--system",
            "config/systems/chain3.yaml",
            "--eps",
            "0.005",
            "--vary",
            "joint=2:2.5",
            "--theory-only",
            "--out",
            str(tmp_path),
        ]
    )
    out = capsys.readouterr().out
    assert code == 0
    assert "best: joint = 2" in out
    d = json.loads((tmp_path / "design_chain3_vary_joint.json").read_text())
    assert d["best"]["value"] == 2.0 and (tmp_path / "design_chain3_vary_joint.pdf").stat().st_size > 0


@pytest.mark.parametrize(
    "args, needle",
    [
        (["--vary", "delta"], "expected NAME=LO:HI"),
        (["--vary", "offset=0:1"], "not a placement parameter"),
        (["--vary", "delta=0:1", "--eps-range", "0.001", "0.01"], "give one of them"),
        (["--eps-range", "0.01", "0.001"], "expected LO < HI"),
    ],
)
def test_cli_sweep_bad_input(tmp_path, capsys, args, needle):
    eps = [] if "--eps-range" in args else ["--eps", "0.01"]
    code = main(["design", "--system", "config/systems/wing.yaml", *eps, *args, "--out", str(tmp_path)])
    err = capsys.readouterr().err
    assert code == 2 and needle in err and len(err.strip().splitlines()) == 1


def test_a_cell_whose_search_fails_is_kept_with_its_reason_and_the_map_goes_on(monkeypatch):
    import nes_repro.design.placement as placement
    from nes_repro.model.errors import NumericalError, WorkLimitError

    real = placement.design_structure

    def failing_inside(spec, eps, **kw):
        delta = spec.constants["delta"]
        if delta == -0.4:
            raise ParameterError("rho=23.41 is not reached by Theta near the Hopf point")
        if delta == 0.0:
            raise NumericalError("no root in the bracket")
        return real(spec, eps, **kw)

    spec = load_structure("config/systems/wing.yaml")
    monkeypatch.setattr(placement, "design_structure", failing_inside)
    values = [-0.8, -0.4, 0.0]
    m = placement.placement_map(spec, 0.01, "delta", values, {"progress": False}, optimise="theory")
    errors = {c["value"]: c.get("error") for c in m["cells"]}
    assert errors[-0.8] is None and m["cells"][0]["rho_eps_U_max"] is not None  # finished, kept
    assert "not reached" in errors[-0.4] and "no root" in errors[0.0]
    assert all(c["source"] == "no design" for c in m["cells"][1:])

    def guard(spec, eps, **kw):
        raise WorkLimitError("--eps 1e-05 makes this run too long")

    monkeypatch.setattr(placement, "design_structure", guard)
    with pytest.raises(WorkLimitError):  # a cost guard refuses the command, not a cell
        placement.placement_map(spec, 0.01, "delta", [-0.5, 0.0], {"progress": False})


@pytest.mark.parametrize(
    ("extra", "said"),
    [
        (["--eps", "0.005", "--eps-range", "0.002", "0.02"], "--eps and --eps-range"),
        (["--eps", "0.005", "--vary", "delta=-0.8:0", "--validate"], "--validate applies to one design"),
        (["--eps-range", "0.002", "0.02", "--validate"], "--validate applies to one design"),
    ],
)
def test_options_a_map_cannot_honour_are_refused(capsys, tmp_path, extra, said):
    code = main(["design", "--system", "config/systems/wing.yaml", *extra, "--out", str(tmp_path)])
    err = capsys.readouterr().err
    assert code == 2 and said in err and len(err.strip().splitlines()) == 1


def test_theory_only_is_honoured_by_a_map(capsys, tmp_path):
    argv = ["design", "--system", "config/systems/wing.yaml", "--eps", "0.01", "--vary", "delta=-0.8:0"]
    code = main([*argv, "--n-vary", "2", "--theory-only", "--json", "--out", str(tmp_path)])
    m = json.loads(capsys.readouterr().out)
    assert code == 0 and m["n_simulations"] == 0 and m["n_simulated"] == 0


def test_a_mass_curve_is_guarded_at_its_dearest_eps(capsys, tmp_path):
    # a full-order run costs ~1/eps: the curve from 1e-5 is refused as --eps 1e-5 alone is,
    # not judged at its cheapest end (it ran silently for minutes)
    argv = ["design", "--system", "config/systems/hoffmann.yaml", "--out", str(tmp_path)]
    code = main([*argv, "--eps-range", "1e-5", "0.02", "--n-vary", "2"])
    err = capsys.readouterr().err
    assert code == 2 and "--eps-range LO 1e-05 makes this run too long" in err


def test_a_map_over_its_budget_names_the_option_that_sets_its_work(capsys, tmp_path):
    argv = ["design", "--system", "config/systems/wing.yaml", "--eps", "0.005", "--out", str(tmp_path)]
    code = main([*argv, "--vary", "delta=-0.8:0", "--n-vary", "200"])
    err = capsys.readouterr().err
    assert code == 2 and "--n-vary 200 makes this run too long" in err and "validation_options" not in err


def test_the_recommended_cell_is_rerun_at_half_the_step(wing_spec):
    from nes_repro.design.convergence import structure_step
    from nes_repro.design.placement import recommendation_convergence
    from nes_repro.design.simulated import limit_checker
    from nes_repro.design.theory_path import reduce_for_design

    opts = DesignOptions.from_mapping({**MAP_OPTIONS, "progress": False, "force": True})
    s = wing_spec
    red, _ = reduce_for_design(s.primary, s.A, s.B_tilde, 0.01, s.m_h, s.xi_h)
    cell_opts = structure_step(red, opts, (0.001, 0.577))[0]
    first = limit_checker(s.primary, red)(cell_opts, {"mu": 0.4, "rho": 2.1})
    best = {"source": "simulation", "mu_design": 0.4, "points": [first]}
    rec = recommendation_convergence(s, 0.01, best, opts, {"mu_range": (0.001, 0.577)})
    assert rec["converged"] is True and rec["dt_check"] == pytest.approx(0.5 * rec["dt"])
    assert abs(rec["rho_check"] - first["rho"]) <= rec["tolerance"]
    # a cell whose limit the finer step does not confirm is said to be unconverged
    off = {**first, "rho": 1.05 * first["rho"], "uncertainty": 0.0}
    rec = recommendation_convergence(s, 0.01, {**best, "points": [off]}, opts, {"mu_range": (0.001, 0.577)})
    assert rec["converged"] is False and rec["delta"] < -0.04 * off["rho"]
    # nothing simulated, nothing to check
    assert recommendation_convergence(s, 0.01, {"source": "theory", "mu_design": 0.4}, opts, {}) is None


def test_a_theory_only_map_without_answers_says_why(capsys, tmp_path):
    # delta = -1 and +1 at eps = 0.01: the mechanism fails at the theory's optimum of both
    argv = ["design", "--system", "config/systems/wing.yaml", "--eps", "0.01", "--vary", "delta=-1:1"]
    code = main([*argv, "--n-vary", "2", "--theory-only", "--out", str(tmp_path)])
    out = capsys.readouterr().out
    assert code == 0 and "best: none (the paper's mechanism fails in every cell" in out
    assert "drop it for the simulated limits" in out

"""``nes-repro limit {slow,full} --system FILE``: any structure file, not only the wing."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from nes_repro.cli.main import main


@pytest.mark.parametrize(
    "args, needle",
    [
        ([], "--mu or --zeta-h"),
        (["--mu", "0.3", "--delta", "0.5"], "--delta and --coupling set the wing's NES"),
    ],
)
def test_limit_system_bad_input(capsys, args, needle):
    code = main(["limit", "full", "--system", "config/systems/ziegler.yaml", "--eps", "0.005", *args])
    err = capsys.readouterr().err
    assert code == 2 and needle in err and len(err.strip().splitlines()) == 1


def test_limit_full_on_the_ziegler_pendulum_names_its_parameter(capsys):
    code = main(
        [
            "limit",
            "full",
            "--system",
            "config/systems/ziegler.yaml",
            "--eps",
            "0.005",
            "--mu",
            "0.408",
            "--rtol",
            "0.01",
            "--n-verify",
            "0",
            "--json",
            "--no-progress",
        ]
    )
    d = json.loads(capsys.readouterr().out)
    assert code == 0 and d["structure"] == "ziegler" and "theta_limit" not in d
    assert 1.4645 < d["P_limit"] <= 2.0  # inside the file's range, past the Hopf point
    assert d["rho_limit"] == pytest.approx(0.466, rel=0.02)
    assert d["band"] == sorted(d["band"])


@pytest.mark.parametrize(
    "extra, dt, r0",
    [([], 0.0015625, 0.0005), (["--dt", "0.003", "--r0", "0.001"], 0.003, 0.001)],
)
def test_limit_full_on_an_si_structure_runs_at_its_own_step(capsys, extra, dt, r0):
    base = ["limit", "full", "--system", "config/systems/section_si.yaml", "--eps", "0.05", "--mu", "0.3"]
    code = main([*base, "--n-verify", "0", "--json", *extra])
    out = json.loads(capsys.readouterr().out)
    assert code == 0 and out["step"]["dt"] == dt and out["step"]["r0"] == r0
    assert out["step"]["source"] == ("given" if extra else "structure")
    assert out["settings"]["dt"] == dt and out["settings"]["r0"] == r0
    assert 21.97 < out["U_limit"] < 40.0  # beyond the Hopf point, within the file's range


#: The keys of ``limit --json`` that README.md documents (the parameter's own key apart).
DOCUMENTED_KEYS = (
    "structure",
    "parameter_name",
    "sigma_limit",
    "rho_limit",
    "rho_harmful",
    "band",
    "tolerance",
    "non_monotone",
    "roundoff_sensitive",
    "n_simulations",
    "wall_s",
    "system",
    "eps",
    "mu",
    "zeta_h",
    "message",
    "settings",
    "step",
)


@pytest.mark.parametrize(
    "argv, own_key",
    [
        (["limit", "slow", "--eps", "0.005", "--zeta-h", "0.25"], "theta_limit"),
        (
            ["limit", "full", "--system", "config/systems/ziegler.yaml", "--eps", "0.005", "--mu", "0.408"],
            "P_limit",
        ),
    ],
    ids=["wing", "structure-file"],
)
def test_limit_json_writes_every_documented_key(capsys, argv, own_key):
    code = main([*argv, "--rtol", "0.01", "--n-verify", "0", "--json", "--no-progress"])
    d = json.loads(capsys.readouterr().out)
    assert code == 0
    assert set(d) == {*DOCUMENTED_KEYS, own_key}  # nothing missing, nothing undocumented
    assert d["sigma_limit"] == d[own_key] and d["sigma_limit"] is not None
    assert d["parameter_name"] == own_key.removesuffix("_limit").replace("theta", "Theta")
    readme = Path(__file__).resolve().parents[1].joinpath("README.md").read_text()
    assert all(f"`{k}`" in readme for k in (*DOCUMENTED_KEYS, "theta_limit", "<parameter_name>_limit"))

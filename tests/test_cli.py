import json
import subprocess
import sys

import pytest

from nes_repro.cli.main import main
from nes_repro.theory.predict import PREDICTION_KEYS


def run_cli(capsys, *argv):
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


def test_predict_json_contract(capsys):
    code, out, _ = run_cli(capsys, "predict", "--theta", "0.95", "--json")
    assert code == 0
    d = json.loads(out)
    assert set(PREDICTION_KEYS) <= set(d)
    assert d["warnings"] == []
    assert d["theta_hopf"] == pytest.approx(0.933, abs=5e-4)
    assert d["mu"] == pytest.approx(0.25 / d["omega"])
    assert d["r_LF"] < d["r_inf"]
    assert d["rho_eps_U"] < d["rho0_U"]


def test_predict_mu_option_and_rho_option(capsys):
    code, out, _ = run_cli(capsys, "predict", "--mu", "0.3", "--rho", "1.5", "--json")
    d = json.loads(out)
    assert code == 0 and d["mu"] == pytest.approx(0.3) and d["rho"] == 1.5


def test_predict_no_folds_gives_nulls_with_warning(capsys):
    code, out, _ = run_cli(capsys, "predict", "--mu", "0.6", "--theta", "0.95", "--json")
    d = json.loads(out)
    assert code == 0
    for k in ("s_LF", "r_LF", "rho0_U", "rho_eps_U", "Kinf", "r_inf"):
        assert d[k] is None
    assert any("1/sqrt(3)" in w for w in d["warnings"])


def test_predict_beyond_rho_S_has_no_fixed_points(capsys):
    code, out, _ = run_cli(capsys, "predict", "--rho", "10", "--json")
    d = json.loads(out)
    assert d["s_e1"] is None and d["s_e2"] is None
    assert any("rho^S" in w for w in d["warnings"])


@pytest.mark.parametrize(
    "argv, needle",
    [
        (["--eps", "0"], "--eps"),
        (["--eps", "-0.1"], "--eps"),
        (["--zeta-h", "-1"], "--zeta-h"),
        (["--xi-h", "nan"], "--xi-h"),
        (["--mh", "0"], "--mh"),
        (["--eps", "abc"], "--eps"),
    ],
)
def test_predict_bad_input_exits_2_one_line(capsys, argv, needle):
    with pytest.raises(SystemExit) as exc:
        code = main(["predict", *argv])
        raise SystemExit(code)
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert needle in err and len(err.strip().splitlines()) == 1
    assert "Traceback" not in err


def test_console_script_installed():
    res = subprocess.run(
        [sys.executable, "-m", "nes_repro.cli", "predict", "--eps", "-1"], capture_output=True, text=True
    )
    assert res.returncode == 2 and "--eps" in res.stderr and "Traceback" not in res.stderr

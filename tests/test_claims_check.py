"""The gate of ``nes-repro check-claims`` (nes_repro.claims.check): forged files fail, named."""

import json
import shutil
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml

from nes_repro.claims import check
from nes_repro.claims.atlas import load_atlas_registry
from nes_repro.claims.registry import ClaimInputs
from nes_repro.claims.report import evaluate_claims, expected_for, load_registry, write_report
from nes_repro.claims.run_config import describe_config, flatten, shipped_configs
from nes_repro.cli.main import main
from nes_repro.model.errors import ParameterError
from nes_repro.pipeline.io import write_dataset

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / "config"
SHIPPED = shipped_configs(CONFIG / "config.yaml", CONFIG / "quick.yaml")
FILES = {"full": ["config/config.yaml"], "quick": ["config/config.yaml", "config/quick.yaml"]}


def _config(profile="full", **changes):
    """The record the claims step writes for a shipped profile with dotted ``changes``."""
    cfg = json.loads(json.dumps(SHIPPED[profile]))
    for key, value in changes.items():
        *head, last = key.split(".")
        node = cfg
        for k in head:
            node = node[k]
        node[last] = value
    return describe_config(cfg, SHIPPED, FILES[profile] + (["edit.yaml"] if changes else []))


def _run(*args):
    return main(["check-claims", *map(str, args), "--config-dir", str(CONFIG)])


def _as_registered(profile="full"):
    """A claims file as a run whose every verdict is the registry's would write it."""
    reg = load_registry(CONFIG / "claims.yaml")["claims"]
    claims = [{"id": c["id"], "verdict": expected_for(c, profile), "summary": "s"} for c in reg]
    claims = [c | {"expected_verdict": c["verdict"]} for c in claims]
    return {"profile": profile, "config": _config(profile), "claims": claims}


def _write(tmp_path, doc, name="c.json"):
    p = tmp_path / name
    p.write_text(doc if isinstance(doc, str) else json.dumps(doc))
    return p


def _fails(capsys, tmp_path, doc, *expected, code=1):
    """Run the gate on ``doc``; each of ``expected`` must begin a failure line."""
    rc = _run(_write(tmp_path, doc))
    out, err = capsys.readouterr()
    assert rc == code, err
    lines = [line.split(": ", 1)[1] for line in err.splitlines()]
    for want in expected:
        assert any(line.startswith(want) for line in lines), (want, err)
    return out, err


@pytest.mark.parametrize("profile", ["full", "quick"])
def test_a_file_with_the_registered_verdicts_passes(tmp_path, capsys, profile):
    assert _run(_write(tmp_path, _as_registered(profile))) == 0
    assert capsys.readouterr().out.strip() == "claims: 78 passed, 0 failed"


def test_the_expected_verdicts_are_the_profiles(tmp_path, capsys):
    # three claims have their own quick expectation: quick verdicts under `full` fail
    doc = _as_registered("quick") | {"profile": "full", "config": _config("full")}
    for c in doc["claims"]:
        c.pop("expected_verdict")
    out, _ = _fails(
        capsys,
        tmp_path,
        doc,
        "fig8_premise_optimum: verdict 'not_reproduced', the registry",
        "fig6_closer_to_full_eps002: verdict 'reproduced', the registry",
        "fig6_eps01_qualitative: verdict 'partly', the registry",
    )
    assert out.strip() == "claims: 75 passed, 3 failed"


def test_empty_and_partial_files_fail_naming_the_missing_claims(tmp_path, capsys):
    doc = _as_registered()
    out, _ = _fails(
        capsys, tmp_path, doc | {"claims": []}, "hopf_point: missing from the file", "fig4_regimes: missing"
    )
    assert out.strip() == "claims: 0 passed, 78 failed"
    out, err = _fails(capsys, tmp_path, doc | {"claims": doc["claims"][:5]}, "hopf_point: missing")
    assert out.strip() == "claims: 5 passed, 73 failed" and err.count("missing") == 73


def test_duplicated_and_unknown_ids_fail(tmp_path, capsys):
    doc = _as_registered()
    doc["claims"] += [doc["claims"][3], {"id": "made_up", "verdict": "reproduced"}]
    _fails(capsys, tmp_path, doc, "projections_eq_N2: present 2 times", "made_up: not a claim of")


def test_a_verdict_flipped_with_its_recorded_expectation_fails(tmp_path, capsys):
    doc = _as_registered()
    c = next(c for c in doc["claims"] if c["id"] == "hopf_point")
    c["verdict"] = c["expected_verdict"] = "not_reproduced"
    _fails(
        capsys,
        tmp_path,
        doc,
        "hopf_point: verdict 'not_reproduced', the registry expects 'reproduced' (s); "
        "the file records expected_verdict 'not_reproduced'",
    )


def test_a_shipped_configuration_evaluates_every_claim(tmp_path, capsys):
    doc = _as_registered("quick")
    for c in doc["claims"]:
        c |= {"verdict": "not_evaluated", "reason": "no data"}
    out, err = _fails(capsys, tmp_path, doc, "hopf_point: not evaluated (no data), but the shipped `quick`")
    assert out.strip() == "claims: 0 passed, 78 failed"
    for c in doc["claims"]:
        c.pop("reason")
    _fails(capsys, tmp_path, doc, "hopf_point: not evaluated, without a reason")


def test_the_configuration_record_must_match_the_shipped_files(tmp_path, capsys):
    doc = _as_registered()
    _fails(
        capsys,
        tmp_path,
        {k: v for k, v in doc.items() if k != "config"},
        "configuration: the file records none",
    )
    stale = doc | {"config": doc["config"] | {"hash": "0123456789ab"}}
    _fails(capsys, tmp_path, stale, "configuration: hash '0123456789ab' is not the shipped `full`")
    # a change claimed (to excuse unevaluated claims) while the hash is the shipped one's
    forged = doc | {"config": doc["config"] | {"changed": {"fig06.eps": {"run": [0.1], "shipped": [0.1]}}}}
    _fails(
        capsys,
        tmp_path,
        forged,
        "configuration: 1 key(s) recorded as changed",
        "configuration: the shipped values",
    )
    _fails(capsys, tmp_path, doc | {"profile": "quick"}, "configuration: 'profile' 'quick' beside")


def _small_registry(tmp_path, ids):
    """A config dir whose registry holds only ``ids`` (as in config/claims.yaml)."""
    reg = load_registry(CONFIG / "claims.yaml")
    claims = [{k: v for k, v in c.items() if k != "part_of"} for c in reg["claims"] if c["id"] in ids]
    d = tmp_path / "config"
    d.mkdir()
    doc = {"verdict_rule": reg["verdict_rule"], "claims": claims, "unchecked": reg["unchecked"]}
    (d / "claims.yaml").write_text(yaml.safe_dump(doc))
    for f in ("config.yaml", "quick.yaml"):
        shutil.copy(CONFIG / f, d / f)
    return d


def _limits_without_eps01(tmp_path):
    lim = xr.Dataset(
        {"rho_eps_U": (("eps", "mu"), np.ones((1, 3)))},
        coords={"eps": [0.005], "mu": [0.1, 0.2, 0.3]},
        attrs={"alpha": 1.0},
    )
    write_dataset(lim, tmp_path / "l.nc")
    return ClaimInputs({"limits": str(tmp_path / "l.nc")})


def test_a_genuine_claims_file_passes_and_its_verdict_is_checked(tmp_path, capsys):
    d = _small_registry(tmp_path, {"airy_zeros"})
    res = evaluate_claims(load_registry(d / "claims.yaml"), ClaimInputs({}), config=_config("quick"))
    write_report(res, tmp_path / "c.json", tmp_path / "R.md")
    assert main(["check-claims", str(tmp_path / "c.json"), "--config-dir", str(d)]) == 0
    assert capsys.readouterr().out.strip() == "claims: 1 passed, 0 failed"
    # the registry, not the file, says what is expected
    text = (d / "claims.yaml").read_text().replace("expected_verdict: reproduced", "expected_verdict: partly")
    (d / "claims.yaml").write_text(text)
    assert main(["check-claims", str(tmp_path / "c.json"), "--config-dir", str(d)]) == 1
    assert "airy_zeros: verdict 'reproduced', the registry expects 'partly'" in capsys.readouterr().err


def test_unevaluated_claims_of_a_changed_configuration(tmp_path, capsys):
    d = _small_registry(tmp_path, {"airy_zeros", "fig6_no_interior_max_eps01", "fig4_regimes"})
    reg = load_registry(d / "claims.yaml")
    inputs = _limits_without_eps01(tmp_path)

    def gate(config):
        write_report(evaluate_claims(reg, inputs, config=config), tmp_path / "c.json", tmp_path / "R.md")
        rc = main(["check-claims", str(tmp_path / "c.json"), "--config-dir", str(d)])
        return rc, *capsys.readouterr()

    # fig06.eps without 0.1: the eps = 0.1 claim cannot be decided, and says so (fig06.eps)
    rc, out, err = gate(_config("full", **{"fig06.eps": [0.001, 0.005, 0.02]}))
    assert rc == 0 and out.strip() == "claims: 1 passed, 0 failed, 2 not evaluated here", err
    # the same reason, from a configuration that left fig06.eps as shipped: not excused
    rc, out, err = gate(_config("full", **{"fig01.n_s": 10}))
    assert rc == 1 and "fig6_no_interior_max_eps01: not evaluated for fig06.eps, which" in err
    assert "fig4_regimes" not in err  # its reason names no key: the changed configuration excuses it
    rc, out, err = gate(_config("full"))
    assert rc == 1 and out.strip() == "claims: 1 passed, 2 failed"


@pytest.mark.parametrize(
    ("text", "problem"),
    [
        ("{not json", "not JSON (Expecting property name"),
        (b"\xff\xfe{}", "is UTF-16 text, not UTF-8"),
        (b'{"claims": [\xc3\x28]}', "not UTF-8 text (byte 0xc3 at offset 12)"),
        ('"claims"', "not a claims file: the top level is a string"),
        ("3", "not a claims file: the top level is a number"),
        ("null", "not a claims file: the top level is null"),
        ('{"claims": {}}', "not a claims file: its 'claims' is an object, not a list"),
        ('{"results": []}', "not a claims file: its 'claims' is missing"),
        ('{"claims": [1]}', "claims[0] is a number, not an object"),
        ('{"claims": [{"verdict": "reproduced"}]}', "claims[0] has no 'id' string"),
        ('{"claims": [{"id": "hopf_point"}]}', "claims[0] (hopf_point) has no 'verdict'"),
        ('{"claims": [{"id": "hopf_point", "verdict": true}]}', "'verdict' is a boolean, not a string"),
        ('{"claims": [{"id": "x", "verdict": "not_evaluated", "reason": 3}]}', "'reason' is a number"),
        ('{"claims": [], "config": []}', "'config' is an array, not an object"),
        ('{"claims": [], "config": {"profile": "full", "hash": "h"}}', "config.changed is missing"),
        (
            '{"claims": [], "config": {"profile": "full", "hash": "h", "changed": {"a": 1}}}',
            "config.changed['a']",
        ),
        ('[{"id": "atlas_gap_exponent"}]', "claims[0] (atlas_gap_exponent) has no 'verdict'"),
    ],
)
def test_malformed_input_is_one_line_naming_the_file(tmp_path, capsys, text, problem):
    p = tmp_path / "c.json"
    p.write_bytes(text if isinstance(text, bytes) else text.encode())
    assert _run(p) == 2
    out, err = capsys.readouterr()
    assert err == f"nes-repro: error: {p}: {err.split(f'{p}: ', 1)[1]}" and err.count("\n") == 1, err
    assert problem in err and "Traceback" not in err and out == ""


def test_the_reference_replaces_the_registry_expectation(tmp_path, capsys):
    doc = _as_registered()
    ref = _write(tmp_path, doc, "ref.json")
    other = json.loads(json.dumps(doc))
    other["claims"][0]["verdict"] = "partly"
    run = _write(tmp_path, other, "run.json")
    assert _run(run, "--reference", ref) == 1
    assert (
        "attracting_where_H_increasing: verdict 'partly', the reference has 'reproduced'"
        in capsys.readouterr().err
    )
    assert _run(ref, "--reference", run) == 1  # the run's verdicts against the reference's
    capsys.readouterr()
    # claims the reference did not evaluate are counted, not compared; the run still complete
    thin = doc | {"claims": [c for c in doc["claims"] if c["id"] != "hopf_point"]}
    assert _run(ref, "--reference", _write(tmp_path, thin, "thin.json")) == 0
    assert capsys.readouterr().out.strip() == "claims: 77 passed, 0 failed, 1 not evaluated in the reference"
    assert _run(_write(tmp_path, thin, "thin.json"), "--reference", ref) == 1
    assert "hopf_point: missing" in capsys.readouterr().err
    atlas = _write(tmp_path, [], "atlas.json")
    assert _run(ref, "--reference", atlas) == 2
    assert "an atlas claims file, not a paper one" in capsys.readouterr().err


def test_an_atlas_claims_file_is_checked_against_the_atlas_registry(tmp_path, capsys):
    reg = load_atlas_registry(CONFIG / "claims_atlas.yaml")
    good = [
        {"id": c["id"], "verdict": c["expected_verdict"], "expected_verdict": c["expected_verdict"]}
        for c in reg
    ]
    assert _run(_write(tmp_path, good)) == 0
    assert capsys.readouterr().out.strip() == f"claims: {len(reg)} passed, 0 failed"
    flipped = [c | {"verdict": "not_reproduced", "expected_verdict": "not_reproduced"} for c in good]
    _fails(capsys, tmp_path, flipped, "atlas_gap_exponent: verdict 'not_reproduced', the registry expects")
    _fails(capsys, tmp_path, [], "atlas_gap_exponent: missing")
    unevaluated = [good[0] | {"verdict": "not_evaluated", "reason": "r"}, *good[1:]]
    _fails(capsys, tmp_path, unevaluated, f"{good[0]['id']}: not evaluated (r), but an atlas claim is always")


def test_read_claims_file_kinds(tmp_path):
    assert check.read_claims_file(_write(tmp_path, [])).kind == "atlas"
    f = check.read_claims_file(_write(tmp_path, _as_registered("quick")))
    assert f.kind == "paper" and f.config.profile == "quick" and len(f.entries) == 78
    with pytest.raises(ParameterError, match="not a claims file"):
        check.read_claims_file(_write(tmp_path, '"x"'))
    with pytest.raises(ParameterError, match="registry .* does not exist"):
        check.check_claims(_write(tmp_path, []), config_dir=tmp_path / "nowhere")


def test_shipped_quick_profile_changes_no_data_a_claim_needs():
    # the docstring's promise: quick evaluates every claim, as it keeps every eps and Theta
    full, quick = flatten(SHIPPED["full"]), flatten(SHIPPED["quick"])
    changed = {k for k in full if full[k] != quick.get(k)}
    kept = {"fig06.eps", "fig04.thetas", "jump_scaling.eps", "fig05.eps"}
    assert changed and not changed & kept
    assert not any(k.startswith("claims_data.") for k in changed)

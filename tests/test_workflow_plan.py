"""Reruns driven by what changed: the jobs Snakemake plans after a config edit, exactly.

One quick-profile build in a scratch copy of the tree, then a dry run per edit (merged on
top with --configfile): the planned jobs must be exactly those whose own parameters,
code or inputs' content the edit changes. The same build is the CI check of the quick
profile's claims: each verdict must be the registry's expectation for that profile. Slow
(one real build, ~1 min).
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = shutil.which("snakemake")
pytestmark = [pytest.mark.slow, pytest.mark.skipif(SNAKEMAKE is None, reason="snakemake not installed")]
QUICK = ["config/config.yaml", "config/quick.yaml"]


def _run(cwd: Path, *args: str) -> subprocess.CompletedProcess:
    env = {**os.environ, "NES_REPRO_VERBOSE": "1", "PYTHONPATH": str(cwd / "src")}
    return subprocess.run(
        [SNAKEMAKE, "--cores", "2", *args], cwd=cwd, env=env, capture_output=True, text=True, timeout=900
    )


@pytest.fixture(scope="module")
def built(tmp_path_factory) -> Path:
    files = subprocess.run(
        ["git", "ls-files", "-co", "--exclude-standard", "-z"], cwd=ROOT, capture_output=True, check=True
    ).stdout.split(b"\0")
    work = tmp_path_factory.mktemp("plan")
    for f in filter(None, files):
        src = ROOT / f.decode()
        if src.is_file():
            (work / f.decode()).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, work / f.decode())
    res = _run(work, "--configfile", *QUICK)
    assert res.returncode == 0, res.stderr[-3000:]
    return work


def planned(work: Path, edit: dict | None) -> set[str]:
    """Outputs of the jobs a dry run plans (the first output of each job)."""
    extra = []
    if edit is not None:
        (work / "edit.yaml").write_text(yaml.safe_dump(edit))
        extra = ["edit.yaml"]
    res = _run(work, "-n", "--configfile", *QUICK, *extra)
    assert res.returncode == 0, res.stderr[-3000:]
    out = res.stdout + res.stderr
    jobs = re.findall(r"^(?:local)?rule (\w+):\n(?:    .*\n)*?    output: ([^,\n]+)", out, flags=re.M)
    names = re.findall(r"^(?:local)?rule (\w+):", out, flags=re.M)
    assert len(jobs) == len([n for n in names if n != "all"]), out[-3000:]
    return {output for _, output in jobs}


def _quick(key: str, sub: str):
    return yaml.safe_load((ROOT / "config/config.yaml").read_text())[key][sub]


def test_quick_build_claims_have_their_expected_verdicts(built):
    from nes_repro.claims.check import check_claims

    # the gate of nes-repro check-claims: every claim there once, evaluated (the shipped
    # quick profile decides every claim), with the registry's quick expectation
    res = check_claims(built / "results" / "claims.json", config_dir=built / "config")
    assert res.failures == ()
    assert res.passed > 0 and res.not_evaluated == 0


def test_nothing_to_do_after_a_build(built):
    assert planned(built, None) == set()


def test_fig05_edit_reruns_fig05_and_the_claims_only(built):
    assert planned(built, {"fig05": {"eps": 0.01}}) == {
        "results/analytics/critical_manifold_fig05.nc",
        "results/analytics/scaling_law_fig05.nc",
        "results/sims/fig05_slow_flow.nc",
        "figures/fig05_slow_flow_scaling_law.pdf",
        "results/claims.json",
    }


def test_one_fig06_eps_replaced_reruns_that_eps_only(built):
    eps = list(_quick("fig06", "eps"))
    eps[eps.index(0.1)] = 0.05
    assert planned(built, {"fig06": {"eps": eps}}) == {
        "results/sweeps/limits_slow_eps0.05.nc",
        "results/sweeps/limits_full_eps0.05.nc",
        "results/analytics/mitigation_limits.nc",
        "results/analytics/theta_rho.nc",
        "figures/fig06_mitigation_limits.pdf",
        "figures/fig07_theta_vs_rho.pdf",
        "results/claims.json",
    }


def test_search_tolerance_reruns_the_sweeps_and_nothing_analytic(built):
    plan = planned(built, {"search": {"rtol": 0.002}})
    sweeps = {p for p in plan if p.startswith("results/sweeps/")}
    assert plan - sweeps == {"figures/fig06_mitigation_limits.pdf", "results/claims.json"}
    for system in _quick("fig06", "systems"):
        for e in _quick("fig06", "eps"):
            name = f"limits_{system}_eps{float(e):g}"
            assert any(name in p for p in sweeps), name
    assert not any(p.startswith("results/analytics/") for p in plan)

"""Reruns driven by what changed: the jobs Snakemake plans after an edit, exactly.

One build in a scratch copy of the tree, then a dry run per edit (a config edit merged on
top with --configfile, or a comment appended to a library module): the planned jobs must
be exactly those whose own parameters, code or inputs' content the edit changes. The same
build is the check of its profile's claims: each verdict must be the registry's
expectation for that profile.

The build is a quick-profile build of its own (~1 min), which also proves that a side build
writes under its own output root only; or, when ``NES_REPRO_BUILT_TREE`` names a tree
already built with the full configuration (scripts/test.sh passes its reproduction build,
after the reproduction check), that tree, so that the test command pays for one build.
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
pytestmark = [
    pytest.mark.slow,
    pytest.mark.plan,
    pytest.mark.skipif(SNAKEMAKE is None, reason="snakemake not installed"),
]
QUICK = ["config/config.yaml", "config/quick.yaml"]
#: the quick profile's own output root (config/quick.yaml: output_root)
OUT = Path(yaml.safe_load((ROOT / "config/quick.yaml").read_text())["output_root"])
#: a tree built with the full configuration, to plan in instead of a quick build
BUILT_TREE = os.environ.get("NES_REPRO_BUILT_TREE")
CONFIGS = ["config/config.yaml"] if BUILT_TREE else QUICK
ROOT_OUT = Path(".") if BUILT_TREE else OUT


def _run(cwd: Path, *args: str) -> subprocess.CompletedProcess:
    env = {**os.environ, "NES_REPRO_VERBOSE": "1", "PYTHONPATH": str(cwd / "src")}
    return subprocess.run(
        [SNAKEMAKE, "--cores", "2", *args], cwd=cwd, env=env, capture_output=True, text=True, timeout=900
    )


@pytest.fixture(scope="module")
def built(tmp_path_factory) -> Path:
    if BUILT_TREE:
        return Path(BUILT_TREE)
    files = subprocess.run(
        ["git", "ls-files", "-co", "--exclude-standard", "-z"], cwd=ROOT, capture_output=True, check=True
    ).stdout.split(b"\0")
    work = tmp_path_factory.mktemp("plan")
    for f in filter(None, files):
        src = ROOT / f.decode()
        if src.is_file():
            (work / f.decode()).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, work / f.decode())
    before = {p: p.read_bytes() for p in work.rglob("*") if p.is_file()}
    res = _run(work, "--configfile", *QUICK)
    assert res.returncode == 0, res.stderr[-3000:]
    # a side build writes under its output root only (and Snakemake's .snakemake/ beside it)
    after = {p for p in work.rglob("*") if p.is_file()}
    written = {p for p in after if p not in before or p.read_bytes() != before[p]}
    outside = {p.relative_to(work) for p in written if not p.is_relative_to(work / OUT)}
    assert {p for p in outside if p.parts[0] != ".snakemake"} == set()
    return work


def planned(work: Path, edit: dict | None) -> set[str]:
    """Outputs of the jobs a dry run plans (the first output of each job)."""
    extra = []
    if edit is not None:
        (work / "edit.yaml").write_text(yaml.safe_dump(edit))
        extra = ["edit.yaml"]
    res = _run(work, "-n", "--configfile", *CONFIGS, *extra)
    assert res.returncode == 0, res.stderr[-3000:]
    out = res.stdout + res.stderr
    jobs = re.findall(r"^(?:local)?rule (\w+):\n(?:    .*\n)*?    output: ([^,\n]+)", out, flags=re.M)
    names = re.findall(r"^(?:local)?rule (\w+):", out, flags=re.M)
    assert len(jobs) == len([n for n in names if n != "all"]), out[-3000:]
    return {output for _, output in jobs}


def _quick(key: str, sub: str):
    return yaml.safe_load((ROOT / "config/config.yaml").read_text())[key][sub]


def test_built_claims_have_their_expected_verdicts(built):
    from nes_repro.claims.check import check_claims

    # the gate of nes-repro check-claims: every claim there once, evaluated (each shipped
    # profile decides every claim), with the registry's expectation for the built profile
    res = check_claims(built / ROOT_OUT / "results" / "claims.json", config_dir=built / "config")
    assert res.failures == ()
    assert res.passed > 0 and res.not_evaluated == 0


def test_nothing_to_do_after_a_build(built):
    assert planned(built, None) == set()


def planned_after_edit(work: Path, rel: str) -> set[str]:
    """The dry run's jobs after a comment is appended to ``rel``; the file is then restored,
    with its time stamp, so that the other tests see the built tree."""
    path = work / rel
    text, st = path.read_bytes(), path.stat()
    try:
        path.write_bytes(text + b"# an edit that changes no number\n")
        return planned(work, None)
    finally:
        path.write_bytes(text)
        os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns))


def test_a_module_no_build_step_imports_plans_no_job(built):
    assert planned_after_edit(built, "src/nes_repro/pipeline/reproduction.py") == set()


def test_one_figure_module_edit_plans_that_figure_only(built):
    rel = "src/nes_repro/figures/fig07_theta_vs_rho.py"
    assert planned_after_edit(built, rel) == {"figures/fig07_theta_vs_rho.pdf"}


def test_a_formula_edit_plans_the_jobs_that_import_it(built):
    # the mechanism check (theory/mechanism.py) is run by the design tool's map only: the map
    # reruns, the Fig. 6 sweeps and analytic predictions, which do not import it, do not
    plan = planned_after_edit(built, "src/nes_repro/theory/mechanism.py")
    assert "figures/design_map_wing.pdf" in plan
    assert not any(p.startswith(("results/sweeps/", "results/analytics/")) for p in plan)


def test_fig05_edit_reruns_fig05_and_the_claims_only(built):
    # the claims data reruns too: its slow-parts runs are Fig. 5's run over eps
    assert planned(built, {"fig05": {"eps": 0.01}}) == {
        "results/analytics/critical_manifold_fig05.nc",
        "results/analytics/scaling_law_fig05.nc",
        "results/sims/fig05_slow_flow.nc",
        "figures/fig05_slow_flow_scaling_law.pdf",
        "results/claims/fold_passage.nc",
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
    # the claims data runs the slow-flow search's protocol and reads the sweeps' bands
    assert plan - sweeps == {
        "figures/fig06_mitigation_limits.pdf",
        "results/claims/fold_passage.nc",
        "results/claims.json",
    }
    for system in _quick("fig06", "systems"):
        for e in _quick("fig06", "eps"):
            name = f"limits_{system}_eps{float(e):g}"
            assert any(name in p for p in sweeps), name
    assert not any(p.startswith("results/analytics/") for p in plan)

"""The pipeline's structure: schema, rules, DAG, profiles, CI wrapper."""

import os
import re
import shutil
import subprocess
from pathlib import Path

import jsonschema
import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = shutil.which("snakemake")


def _schema():
    return yaml.safe_load((ROOT / "workflow/schemas/config.schema.yaml").read_text())


def _merge(a, b):
    out = dict(a)
    for k, v in b.items():
        out[k] = _merge(a[k], v) if isinstance(v, dict) and isinstance(a.get(k), dict) else v
    return out


def test_configs_validate_against_schema():
    cfg = yaml.safe_load((ROOT / "config/config.yaml").read_text())
    jsonschema.validate(cfg, _schema())
    quick = _merge(cfg, yaml.safe_load((ROOT / "config/quick.yaml").read_text()))
    jsonschema.validate(quick, _schema())


@pytest.mark.parametrize(
    "patch",
    [
        {"bogus_key": 1},
        {"fig06": {"eps": "abc"}},
        {"nes": {"m_h": -1.0, "delta": -0.8, "xi_h": 5.0, "coupling": "lagrangian"}},
        {"fig01": {"mu": 0.6, "alpha": 5.0, "n_s": 100}},
    ],
)
def test_schema_rejects_bad_config(patch):
    cfg = _merge(yaml.safe_load((ROOT / "config/config.yaml").read_text()), patch)
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(cfg, _schema())


def _rules():
    text = "\n".join(p.read_text() for p in sorted((ROOT / "workflow/rules").glob("*.smk")))
    blocks = re.split(r"\nrule (\w+):", "\n" + text)
    return dict(zip(blocks[1::2], blocks[2::2]))


def test_every_rule_has_log_and_benchmark_and_no_run_block():
    rules = _rules()
    assert len(rules) >= 15
    for name, body in rules.items():
        if name == "all":
            continue
        assert "    log:" in body, name
        assert "    benchmark:" in body, name
        assert "    run:" not in body, name
        assert "    script:" in body, name


def test_one_rule_draws_every_registered_figure_from_its_module():
    from nes_repro.figures import ATLAS_FIGURES, FIGURES, REGISTRY

    body = _rules()["figure"]
    for out in (
        '"figures/{figure}.pdf"',
        'csv="figures/data/{figure}.csv"',
        'png="docs/figures/{figure}.png"',
    ):
        assert out in body, out
    assert "scripts/figure.py" in body
    script = (ROOT / "workflow/scripts/figure.py").read_text()
    assert "write_outputs(df, figure.draw(df), snakemake.output)" in script
    for spec in REGISTRY:
        assert (ROOT / "src/nes_repro/figures" / f"{spec.name}.py").is_file(), spec.name
        assert spec.group in ("paper", "atlas"), spec.name
    # the paper's eight figures, in its order; the rest beyond the paper
    assert len(FIGURES) == 8 and FIGURES[0] == "fig01_critical_manifold", (
        "group 'paper' holds the paper's eight figures, in its order; a figure beyond the paper "
        "is in group 'atlas' (built by `snakemake atlas`)"
    )
    assert {"atlas_error_maps", "atlas_limits"} <= set(ATLAS_FIGURES)


needs_snakemake = pytest.mark.skipif(SNAKEMAKE is None, reason="snakemake not installed")


def _dry(*args):
    # NES_REPRO_VERBOSE: the console filter of common.smk otherwise hides the job blocks
    env = {**os.environ, "NES_REPRO_VERBOSE": "1"}
    return subprocess.run(
        [SNAKEMAKE, "-n", "--forceall", *args], cwd=ROOT, capture_output=True, text=True, timeout=120, env=env
    )


@needs_snakemake
def test_dry_run_builds_whole_dag():
    res = _dry()
    assert res.returncode == 0, res.stderr[-2000:]
    for rule in ("limit_sweep", "claims", "figure", "fig04_runs"):
        assert rule in res.stdout
    assert "figures/fig06_mitigation_limits.pdf" in res.stdout


@needs_snakemake
def test_unknown_config_key_fails_before_any_job():
    res = subprocess.run(
        [SNAKEMAKE, "-n", "--config", "bogus_key=1"], cwd=ROOT, capture_output=True, text=True, timeout=120
    )
    assert res.returncode != 0
    assert "bogus_key" in res.stdout + res.stderr


def _refused(*args):
    """A dry run's console, stdout and stderr in the order they were written."""
    return subprocess.run(
        [SNAKEMAKE, "-n", *args],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        timeout=120,
    )


def _first_error_line(res):
    lines = [ln for ln in res.stdout.splitlines() if ln.strip()]
    noise = ("Using ", "Config file ", "Building DAG", "Assuming unrestricted")
    return next(ln for ln in lines if not ln.startswith(noise))


@needs_snakemake
def test_config_typo_cause_on_the_first_line(tmp_path):
    (tmp_path / "typo.yaml").write_text("fig06: {n_mu_simm: 3}\n")
    res = _refused("--configfile", "config/config.yaml", str(tmp_path / "typo.yaml"))
    assert res.returncode != 0
    assert _first_error_line(res) == (
        "nes-repro: config fig06: Additional properties are not allowed ('n_mu_simm' was unexpected)"
    )
    assert len(res.stdout.splitlines()) < 12


@needs_snakemake
@pytest.mark.parametrize(
    ("edit", "target", "named"),
    [
        ("fig06: {n_mu_sim: 100000000}", "all", "config fig06.n_mu_sim"),
        ("atlas: {n_mu: 1000000}", "atlas", "config atlas.n_eps, atlas.eps_min, atlas.n_mu"),
    ],
)
def test_over_budget_refused_before_any_job(tmp_path, edit, target, named):
    (tmp_path / "big.yaml").write_text(edit + "\n")
    res = _refused(target, "--configfile", "config/config.yaml", str(tmp_path / "big.yaml"))
    assert res.returncode != 0
    first = _first_error_line(res)
    assert first.startswith(f"nes-repro: {named}") and "over budget.max_minutes = 30" in first, first


@needs_snakemake
def test_one_figure_needs_only_its_chain():
    res = _dry("figures/fig05_slow_flow_scaling_law.pdf")
    assert res.returncode == 0, res.stderr[-2000:]
    jobs = set(re.findall(r"^(?:local)?rule (\w+):", res.stdout, flags=re.M))
    assert jobs == {"engine_kernel", "fig05_slow_flow", "scaling_law", "critical_manifold", "figure"}, jobs
    assert len(re.findall(r"^(?:local)?rule figure:", res.stdout, flags=re.M)) == 1


@needs_snakemake
def test_slurm_profile_dry_run():
    res = _dry("--profile", "profiles/slurm")
    assert res.returncode == 0, (res.stdout + res.stderr)[-2000:]


@needs_snakemake
def test_slurm_quick_workflow_profile_overrides_account():
    # scripts/slurm-local.sh stacks the local cluster's profile over the user-facing one.
    res = _dry("--profile", "profiles/slurm", "--workflow-profile", "profiles/slurm-quick")
    assert res.returncode == 0, (res.stdout + res.stderr)[-2000:]
    assert "slurm_account=nesrepro" in res.stdout and "your_account" not in res.stdout


def test_github_workflow_wraps_ci_run():
    wf = yaml.safe_load((ROOT / ".github/workflows/reproduce.yml").read_text())
    steps = wf["jobs"]["reproduce"]["steps"]
    runs = [s.get("run", "") for s in steps]
    assert "bash .ci/run" in runs
    upload = [s for s in steps if "upload-artifact" in s.get("uses", "")][0]
    for item in ("REPORT.md", "claims.json", "figures/*.pdf"):
        assert item in upload["with"]["path"]
    ci = (ROOT / ".ci/run").read_text()
    assert "scripts/test.sh" in ci
    readme = (ROOT / "README.md").read_text()
    assert "bash scripts/test.sh" in readme


def test_every_rule_that_simulates_waits_for_the_compiled_kernel():
    # a job whose code runs the RK4 kernel takes results/engine_kernel.txt as an input, so that
    # numba compiles the kernel once, in its own job, instead of in whichever job starts first
    import re

    from nes_repro._sources import source_closure

    root = Path(__file__).resolve().parents[1]
    missing = []
    for smk in sorted((root / "workflow" / "rules").glob("*.smk")):
        for block in re.split(r"(?m)^(?=rule )", smk.read_text())[1:]:
            m = re.search(r'script:\s*\n\s*"\.\./scripts/(\w+)\.py"', block)
            if m is None or m.group(1) == "engine_kernel":
                continue
            closure = source_closure([root / "workflow" / "scripts" / f"{m.group(1)}.py"], root / "src")
            runs_kernel = any(p.endswith("simulate/rk4.py") for p in closure)
            if runs_kernel and "engine_kernel.txt" not in block:
                missing.append(block.split(":", 1)[0])
    assert missing == []

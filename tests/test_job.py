"""The plumbing of one workflow job (nes_repro.pipeline.job): its log and its CPU record."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

from nes_repro.model.errors import ParameterError
from nes_repro.pipeline.job import CPU_RECORD, logged

ROOT = Path(__file__).resolve().parents[1]


def _timing_module():
    path = ROOT / "benchmarks" / "pipeline_timing.py"
    spec = importlib.util.spec_from_file_location("pipeline_timing", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_a_job_that_succeeds_ends_its_log_with_its_cpu_which_the_timing_benchmark_reads(tmp_path):
    log = tmp_path / "logs" / "model.log"
    log.parent.mkdir()
    with logged(str(log)) as logger:
        logger.info("work")
        sum(i * i for i in range(200_000))  # some CPU after the start
    lines = log.read_text().splitlines()
    assert "work" in lines[0] and "job CPU" in lines[-1]
    cpu, start = _timing_module().job_cpu(tmp_path)["model"]
    assert 0 < start < cpu
    assert CPU_RECORD % (cpu, start) in lines[-1]


def test_a_failing_job_logs_its_reason_and_no_cpu_record(tmp_path, capsys):
    log = tmp_path / "job.log"
    with pytest.raises(SystemExit) as exc, logged(str(log)):
        raise ParameterError("eps must be > 0, got -1")
    assert exc.value.code == 1
    assert "eps must be > 0, got -1" in capsys.readouterr().err
    text = log.read_text()
    assert "job failed: eps must be > 0" in text and "job CPU" not in text


def test_the_timing_benchmark_files_each_job_record_under_its_rule_file(tmp_path):
    rules = tmp_path / "workflow" / "rules"
    rules.mkdir(parents=True)
    for rule_file, bench in (("model", "model.tsv"), ("sweeps", "limit_sweep_{sweep}.tsv")):
        (rules / f"{rule_file}.smk").write_text(f'    benchmark:\n        "benchmarks/results/{bench}"\n')
    (tmp_path / "logs").mkdir()
    for stem, cpu in (("model", 1.5), ("limit_sweep_full_eps0.1", 2.0), ("limit_sweep_slow_eps0.1", 0.5)):
        (tmp_path / "logs" / f"{stem}.log").write_text("x INFO " + CPU_RECORD % (cpu, 0.4) + "\n")
    assert _timing_module().stage_job_cpu(tmp_path) == {"model": 1.5, "sweeps": 2.5}


def test_cpu_is_compared_at_the_same_host_speed():
    # a command that ran while the host was twice as slow (its probe took twice as long)
    # counts half its CPU at the run's median speed
    rows = [{"cpu": 100.0, "probe": 1.0}, {"cpu": 200.0, "probe": 2.0}, {"cpu": 50.0, "probe": 1.0}]
    assert _timing_module().at_median_speed(rows) == [100.0, 100.0, 50.0]

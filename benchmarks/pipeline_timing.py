"""Wall and CPU time of the README's pipeline commands, from fresh clones of two commits.

    python benchmarks/pipeline_timing.py [--baseline REV] [--no-atlas] [--keep]

Clones the committed HEAD and a baseline commit (default ``HEAD~1``) into scratch folders
(so nothing of the work tree leaks in: no results/, no numba cache), then runs each of these
commands in HEAD's clone and then in the baseline's, before the next command:

1. ``snakemake --cores 2``                         (the main job: the full configuration)
2. ``snakemake --cores 2 atlas``                   (unless --no-atlas)
3. ``snakemake --cores 2 --profile profiles/quick`` (in a second fresh clone)

and prints, for HEAD, one markdown row per command: wall time, CPU time of the jobs
(children's rusage, Snakemake's own included), lines printed, whether every tracked file is
unchanged afterwards (``git status``: the committed results equal the fresh ones byte for
byte -- the builds run in the environment that made them, ``OPENBLAS_CORETYPE=Haswell`` --
and the quick profile writes under its own output root), and the baseline's wall and CPU
time; around each command a fixed workload (:data:`PROBE`) measures the host's speed, and
each command's CPU is also given scaled to the run's median speed, with the ratio of HEAD to
the baseline at equal speed. Then the CPU-seconds per stage (the sum of the
rules' Snakemake benchmark files, by rule file of ``workflow/rules/``: stable under load,
unlike wall time) of HEAD and of the baseline with their ratio, beside HEAD's exact CPU per
stage from its jobs' logs (the last record of every job, ``nes_repro.pipeline.job.CPU_RECORD``;
the benchmark files sample a job once a second, every 30 s after its first 30 s, and miss
up to one interval of each job). Then the job start-up: the CPU-seconds each job of HEAD's
full build spent before its work began (interpreter, Snakemake's preamble, the script's
imports), from the same records, and for both commits the CPU-seconds of importing what
each workflow script imports. The README's timing table is this script's output. Wall
times depend on the machine and its load.
"""

from __future__ import annotations

import argparse
import ast
import csv
import os
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
#: The numerical environment of the committed results (benchmarks/reproduction_environments.py).
PUBLISH_ENV = {"OPENBLAS_CORETYPE": "Haswell"}


def _clone(dest: Path, rev: str = "HEAD") -> Path:
    subprocess.run(["git", "clone", "--quiet", str(ROOT), str(dest)], check=True)
    subprocess.run(["git", "checkout", "--quiet", "--detach", rev], cwd=dest, check=True)
    return dest


def _children_cpu() -> float:
    """User + system CPU-seconds of every finished child process so far."""
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def _timed(cwd: Path, *args: str) -> dict:
    exe = shutil.which("snakemake")
    if exe is None:
        sys.exit("snakemake is not on PATH: activate the environment of scripts/install.sh first")
    # the environment that made the committed results (reproduction_environments.py, README):
    # there a fresh build leaves every tracked file as it is, byte for byte
    env = {**os.environ, "PYTHONPATH": str(cwd / "src"), **PUBLISH_ENV}
    before = _children_cpu()
    t0 = time.perf_counter()
    res = subprocess.run([exe, *args], cwd=cwd, env=env, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    cpu = _children_cpu() - before
    if res.returncode != 0:
        sys.exit(f"snakemake {' '.join(args)} failed in {cwd}:\n{res.stderr[-3000:]}")
    changed = subprocess.run(
        ["git", "status", "--porcelain", "--untracked-files=no"], cwd=cwd, capture_output=True, text=True
    ).stdout.split("\n")
    return {
        "command": "snakemake " + " ".join(args),
        "wall": wall,
        "cpu": cpu,
        "lines": len((res.stdout + res.stderr).splitlines()),
        "changed": [c[3:] for c in changed if c.strip()],
    }


#: A fixed single-core workload (eigen-solves of the size the theory does, and a Python loop),
#: timed in a fresh process before and after each command: its CPU-seconds measure the host's
#: speed at that moment, which drifts over minutes on a shared machine, whatever the code.
PROBE = """
import numpy as np
a = np.random.default_rng(0).standard_normal((6, 6))
for _ in range(20000):
    np.linalg.eig(a)
s = 0.0
for i in range(3_000_000):
    s += i * 0.5
"""


def host_probe(repeat: int = 2) -> float:
    """CPU-seconds of :data:`PROBE` in a fresh single-threaded process, the least of ``repeat``."""
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1", **PUBLISH_ENV}
    times = []
    for _ in range(repeat):
        before = _children_cpu()
        subprocess.run([sys.executable, "-c", PROBE], env=env, check=True)
        times.append(_children_cpu() - before)
    return min(times)


def _stage_of_benchmark(root: Path) -> list[tuple[str, str]]:
    """(benchmark file name prefix, stage) of every rule: the stage is its rule file."""
    out = []
    for smk in sorted((root / "workflow" / "rules").glob("*.smk")):
        for m in re.finditer(r'benchmarks/results/([^"{]*)', smk.read_text()):
            out.append((m.group(1), smk.stem))
    return sorted(out, key=lambda x: -len(x[0]))  # longest prefix first


def _figure_names(root: Path) -> set[str]:
    """The figures of the clone's registry (``nes_repro.figures.REGISTRY``; none in a commit
    from before it, whose figure rules name their benchmark files one by one)."""
    init = root / "src" / "nes_repro" / "figures" / "__init__.py"
    return set(re.findall(r'FigureSpec\(\s*"(\w+)"', init.read_text())) if init.is_file() else set()


def _stage_namer(root: Path):
    """``benchmark file stem -> stage`` (its rule file) for the clone ``root``."""
    prefixes = _stage_of_benchmark(root)
    figures = _figure_names(root)
    # a rule whose benchmark file is named by a variable alone takes the rest: the figure
    # rule (its {figure}, the names of the registry) and the design map
    rest = [s for p, s in prefixes if not p and not (figures and s == "figures")]
    fallback = rest[0] if len(rest) == 1 else "other"

    def stage(stem: str) -> str:
        found = next((s for p, s in prefixes if p and f"{stem}.tsv".startswith(p)), None)
        return found or ("figures" if stem in figures else fallback)

    return stage


def stage_cpu(root: Path) -> dict[str, float]:
    """CPU-seconds per stage: the ``cpu_time`` column of the rules' benchmark files."""
    stage = _stage_namer(root)
    totals: dict[str, float] = {}
    for f in sorted((root / "benchmarks" / "results").glob("*.tsv")):
        rows = list(csv.DictReader(f.open(), delimiter="\t"))
        totals[stage(f.stem)] = totals.get(stage(f.stem), 0.0) + sum(float(r["cpu_time"] or 0) for r in rows)
    return totals


#: A job's CPU record in its log (the format of nes_repro.pipeline.job.CPU_RECORD).
CPU_LINE = re.compile(r"job CPU ([0-9.]+) s, of which start-up ([0-9.]+) s")


def job_cpu(root: Path) -> dict[str, tuple[float, float]]:
    """``log stem -> (CPU-s of the job, CPU-s of its start-up)`` from the clone's job logs."""
    out = {}
    for log in sorted((root / "logs").glob("*.log")):
        found = CPU_LINE.findall(log.read_text())
        if found:
            out[log.stem] = (float(found[-1][0]), float(found[-1][1]))
    return out


def stage_job_cpu(root: Path) -> dict[str, float]:
    """Exact CPU-seconds per stage: the jobs' own records, by the stage of their benchmark file."""
    stage = _stage_namer(root)
    totals: dict[str, float] = {}
    # a log is named as its rule's benchmark file: logs/<stem>.log, benchmarks/results/<stem>.tsv
    for stem, (cpu, _) in job_cpu(root).items():
        totals[stage(stem)] = totals.get(stage(stem), 0.0) + cpu
    return totals


def startup_cpu(root: Path) -> list[tuple[str, float]]:
    """CPU-seconds of each workflow script's imports (``import`` lines only), one process each."""
    out = []
    for script in sorted((root / "workflow" / "scripts").glob("*.py")):
        tree = ast.parse(script.read_text())
        imports = "\n".join(ast.unparse(n) for n in tree.body if isinstance(n, (ast.Import, ast.ImportFrom)))
        env = {**os.environ, "PYTHONPATH": str(root / "src")}
        before = _children_cpu()
        subprocess.run([sys.executable, "-c", imports], cwd=root, env=env, check=True)
        out.append((script.stem, _children_cpu() - before))
    return out


def _run_pairs(clones: dict[str, tuple[Path, Path]], atlas: bool) -> dict[str, list[dict]]:
    """Each command in the clones of both commits, one commit after the other per command.

    The host's speed drifts over minutes; running HEAD and the baseline side by side, command
    by command, keeps a drift from landing on one commit only.
    """
    commands = [("main", ("--cores", "2"))]
    if atlas:
        commands.append(("main", ("--cores", "2", "atlas")))
    commands.append(("quick", ("--cores", "2", "--profile", "profiles/quick")))
    rows: dict[str, list[dict]] = {rev: [] for rev in clones}
    for which, cmd in commands:
        for rev, (main_clone, quick_clone) in clones.items():
            before = host_probe()
            row = _timed(main_clone if which == "main" else quick_clone, *cmd)
            rows[rev].append({**row, "probe": (before + host_probe()) / 2})
    return rows


def at_median_speed(rows: list[dict]) -> list[float]:
    """Each row's CPU-seconds scaled to the median host speed of the run: ``cpu * median / probe``.

    A row whose probe took longer ran on a slower host; scaled, HEAD and the baseline compare
    as if they had run at the same speed.
    """
    probes = sorted(r["probe"] for r in rows)
    median = probes[len(probes) // 2]
    return [r["cpu"] * median / r["probe"] for r in rows]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--baseline", default="HEAD~1", help="commit to compare with (default HEAD~1)")
    ap.add_argument("--no-atlas", action="store_true", help="skip the atlas target")
    ap.add_argument("--keep", action="store_true", help="keep the scratch clones")
    args = ap.parse_args(argv)
    scratch = Path(tempfile.mkdtemp(prefix="nes-repro-timing-"))
    try:
        head, base = _clone(scratch / "head"), _clone(scratch / "base", args.baseline)
        quick, quick_base = _clone(scratch / "head-quick"), _clone(scratch / "base-quick", args.baseline)
        runs = _run_pairs({"head": (head, quick), "base": (base, quick_base)}, not args.no_atlas)
        rows, rows_base = runs["head"], runs["base"]
        scaled = at_median_speed(rows + rows_base)
        for r, c in zip(rows + rows_base, scaled):
            r["scaled"] = c
        cpu_head, cpu_base, exact = stage_cpu(head), stage_cpu(base), stage_job_cpu(head)
        jobs = job_cpu(head)
        starts, starts_base = startup_cpu(head), startup_cpu(base)
    finally:
        if not args.keep:
            shutil.rmtree(scratch, ignore_errors=True)
    print(f"{os.cpu_count()} cores; load average over the last 15 min: {os.getloadavg()[2]:.1f}\n")
    print("| command (fresh clone of HEAD) | wall time | CPU time of jobs | lines printed", end="")
    print(
        f" | tracked files changed | {args.baseline}: wall, CPU | host probe, HEAD / {args.baseline}", end=""
    )
    print(" | CPU at the run's median host speed, HEAD / baseline: ratio |")
    print("|---|---|---|---|---|---|---|---|")
    for r, rb in zip(rows, rows_base):
        changed = ", ".join(r["changed"]) or "none"
        print(f"| `{r['command']}` | {r['wall']:.0f} s | {r['cpu']:.0f} s | {r['lines']} | {changed}", end="")
        print(f" | {rb['wall']:.0f} s, {rb['cpu']:.0f} s | {r['probe']:.2f} s / {rb['probe']:.2f} s", end="")
        print(f" | {r['scaled']:.0f} s / {rb['scaled']:.0f} s: {r['scaled'] / rb['scaled']:.2f} |")
    print(
        f"\n| stage (rule file) | CPU-s, HEAD | CPU-s, {args.baseline} | ratio | CPU-s, HEAD, jobs' records |"
    )
    print("|---|---|---|---|---|")
    for stage in sorted(set(cpu_head) | set(cpu_base)):
        a, b = cpu_head.get(stage, 0.0), cpu_base.get(stage, 0.0)
        ratio = a / b if b else float("nan")
        print(f"| {stage} | {a:.1f} | {b:.1f} | {ratio:.2f} | {exact.get(stage, 0.0):.1f} |")
    a, b = sum(cpu_head.values()), sum(cpu_base.values())
    print(f"| all | {a:.1f} | {b:.1f} | {a / b if b else float('nan'):.2f} | {sum(exact.values()):.1f} |")
    if jobs:
        up = sorted((u, stem) for stem, (_, u) in jobs.items())
        print(
            f"\njob start-up, measured ({len(up)} jobs of HEAD's builds): mean "
            f"{sum(u for u, _ in up) / len(up):.2f} CPU-s, median {up[len(up) // 2][0]:.2f}, "
            f"max {up[-1][0]:.2f} ({up[-1][1]})"
        )
    for rev, st in (("HEAD", starts), (args.baseline, starts_base)):
        sec = [x for _, x in st]
        print(
            f"imports of each of {len(sec)} workflow scripts, {rev}: mean {sum(sec) / len(sec):.2f} CPU-s, "
            f"max {max(sec):.2f} ({max(st, key=lambda x: x[1])[0]})"
        )
    return 1 if any(r["changed"] for r in rows) else 0


if __name__ == "__main__":
    raise SystemExit(main())

"""Wall and CPU time of the README's pipeline commands, from a fresh clone of this repository.

    python benchmarks/pipeline_timing.py [--no-atlas] [--keep]

Clones the committed HEAD into a scratch folder (so nothing of the work tree leaks in:
no results/, no numba cache), then runs there, one after the other:

1. ``snakemake --cores 2``                         (the main job: the full configuration)
2. ``snakemake --cores 2 atlas``                   (unless --no-atlas)
3. ``snakemake --cores 2 --profile profiles/quick`` (in a second fresh clone)

and prints one markdown row per command: wall time, CPU time of the jobs (children's
rusage), lines printed, and whether every tracked file is unchanged afterwards
(``git status``: the committed results equal the fresh ones byte for byte). The README's
timing table is this script's output. The numbers depend on the machine and on its load;
the ratio CPU / wall shows how much of the two cores the run used.
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _clone(dest: Path) -> Path:
    subprocess.run(["git", "clone", "--quiet", str(ROOT), str(dest)], check=True)
    return dest


def _timed(cwd: Path, *args: str) -> dict:
    exe = shutil.which("snakemake")
    if exe is None:
        sys.exit("snakemake is not on PATH: activate the environment of scripts/install.sh first")
    env = {**os.environ, "PYTHONPATH": str(cwd / "src")}
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    res = subprocess.run([exe, *args], cwd=cwd, env=env, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if res.returncode != 0:
        sys.exit(f"snakemake {' '.join(args)} failed in {cwd}:\n{res.stderr[-3000:]}")
    changed = subprocess.run(
        ["git", "status", "--porcelain", "--untracked-files=no"], cwd=cwd, capture_output=True, text=True
    ).stdout.split("\n")
    return {
        "command": "snakemake " + " ".join(args),
        "wall": wall,
        "cpu": (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime),
        "lines": len((res.stdout + res.stderr).splitlines()),
        "changed": [c[3:] for c in changed if c.strip()],
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--no-atlas", action="store_true", help="skip the atlas target")
    ap.add_argument("--keep", action="store_true", help="keep the scratch clones")
    args = ap.parse_args(argv)
    scratch = Path(tempfile.mkdtemp(prefix="nes-repro-timing-"))
    try:
        full = _clone(scratch / "full")
        rows = [_timed(full, "--cores", "2")]
        if not args.no_atlas:
            rows.append(_timed(full, "--cores", "2", "atlas"))
        rows.append(_timed(_clone(scratch / "quick"), "--cores", "2", "--profile", "profiles/quick"))
    finally:
        if not args.keep:
            shutil.rmtree(scratch, ignore_errors=True)
    print(f"{os.cpu_count()} cores; load average over the last 15 min: {os.getloadavg()[2]:.1f}\n")
    head = "| command (fresh clone) | wall time | CPU time of jobs | lines printed | tracked files changed |"
    print(head)
    print("|---|---|---|---|---|")
    for r in rows:
        changed = ", ".join(r["changed"]) or "none"
        print(f"| `{r['command']}` | {r['wall']:.0f} s | {r['cpu']:.0f} s | {r['lines']} | {changed} |")
    return 1 if any(r["changed"] for r in rows) else 0


if __name__ == "__main__":
    raise SystemExit(main())

"""SIGTERM at staggered moments of a running ``nes-repro design``: every run must end with 130.

    python benchmarks/stop_signals.py [--runs 20] [--delay 0.7] [--step 0.03]

Starts the design map of ``tests/test_cli_guards.py`` (the wing, 12 placements) ``--runs``
times; once its ``--out`` exists (the arguments are checked, the work begins) it waits
``delay + k step`` seconds in run ``k`` and sends SIGTERM, so that the signal lands in the
imports, the compile cache load, the theory and the simulations in turn. Prints each run
that does not end with exit status 130, no output and no traceback, then the count of exit
statuses. Run two at once to load the machine: a handler that raised its interrupt ended
about one run in twenty by SIGINT (-2) there.
"""

from __future__ import annotations

import argparse
import collections
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ARGV = ["design", "--system", str(ROOT / "config/systems/wing.yaml"), "--eps", "0.005"]
ARGV += ["--vary", "delta=-0.8:0.8", "--n-vary", "12", "--force", "--no-progress"]


def one(out: Path, delay: float) -> tuple[int, str, bool]:
    """Exit status, stderr and whether ``out`` holds a file, of one run stopped after ``delay`` s."""
    proc = subprocess.Popen(
        [sys.executable, "-m", "nes_repro.cli", *ARGV, "--out", str(out)],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    while not out.exists() and proc.poll() is None:
        time.sleep(0.02)
    time.sleep(delay)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=300)
    return proc.returncode, err, out.exists() and any(out.iterdir())


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=20)
    ap.add_argument("--delay", type=float, default=0.7)
    ap.add_argument("--step", type=float, default=0.03)
    args = ap.parse_args()
    counts: collections.Counter = collections.Counter()
    scratch = Path(tempfile.mkdtemp(prefix="nes-repro-stop-"))
    try:
        for k in range(args.runs):
            status, err, wrote = one(scratch / f"out{k}", args.delay + k * args.step)
            counts[status] += 1
            if status != 130 or wrote or "Traceback" in err:
                print(f"run {k}: exit {status}, output left: {wrote}\n{err[-800:]}")
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    print(f"exit statuses over {args.runs} runs: {dict(counts)}")


if __name__ == "__main__":
    main()

"""The published results rebuilt under three numerical environments, and how far they move.

    python benchmarks/reproduction_environments.py [--targets all atlas] [--work DIR] [--publish]
                                                   [--only NAME ...] [--reuse]

Each environment is a choice of OpenBLAS kernel family (``OPENBLAS_CORETYPE``) and of numba
compile target (``NUMBA_CPU_NAME``), the two things that make sums and FMAs round
differently on another processor (``../shared/notes`` of the project: invariance to the
machine). For each, a scratch copy of the tree (tracked and untracked files, as
``scripts/test.sh`` makes it, with the published results removed) is rebuilt with
``snakemake <targets> --cores 2``; then every published table of the other environments is
compared with the one of ``publish`` (the environment that made the committed results), and
one markdown row is printed per quantity of ``config/reproduction.yaml``: the largest
difference found, the tolerance, and their ratio (for a simulated limit, the largest
distance of one side's value outside the other side's band, in search-grid cells, and
whether every pair of bands overlaps). The tolerances of ``config/reproduction.yaml`` cite
this table (docs/reproduction.md). Finally ``scripts/check_reproduction.py`` is run on each
pair, so the table and the check's verdict are printed together.

``--publish`` copies the published files of the ``publish`` build into this tree (what the
repository commits). ``--reuse`` keeps builds already in ``--work``.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

ROOT = Path(__file__).resolve().parents[1]

#: name -> environment variables set for the build (absent = unset).
ENVIRONMENTS = {
    "publish": {"OPENBLAS_CORETYPE": "Haswell"},
    "ci": {"OPENBLAS_CORETYPE": "Sandybridge", "NUMBA_CPU_NAME": "generic"},
    "machine": {},
}
_VARS = ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE", "NUMBA_CPU_NAME")
#: The published (committed) results: what the reproduction check compares.
PUBLISHED = ("REPORT.md", "figures/data/*.csv", "docs/figures/*.png")


def _env(name: str) -> dict:
    env = {k: v for k, v in os.environ.items() if k not in _VARS}
    env.update(ENVIRONMENTS[name])
    return env


def _kernel(env: dict) -> str:
    """The OpenBLAS kernel numpy really uses in ``env`` (threadpoolctl)."""
    code = (
        "import numpy, threadpoolctl; i = [x for x in threadpoolctl.threadpool_info() "
        "if x.get('internal_api') == 'openblas']; print(i[0].get('architecture') if i else '?')"
    )
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    return out.stdout.strip() or "?"


def _scratch(dest: Path) -> None:
    files = subprocess.run(
        ["git", "ls-files", "-co", "--exclude-standard", "-z"], cwd=ROOT, capture_output=True, check=True
    ).stdout.split(b"\0")
    for f in filter(None, files):
        src = ROOT / f.decode()
        if src.is_file():
            (dest / f.decode()).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / f.decode())
    for pat in PUBLISHED:
        for p in dest.glob(pat):
            p.unlink()


def build(name: str, work: Path, targets: list[str], reuse: bool) -> Path:
    """Rebuild ``targets`` in a scratch copy under ``work/name`` in environment ``name``."""
    dest = work / name
    if reuse and (dest / "REPORT.md").is_file():
        return dest
    env = _env(name)
    env["PYTHONPATH"] = str(dest / "src")
    t0, log = time.perf_counter(), dest / "build.log"
    with open(log, "w") as fh:
        rc = subprocess.run(["snakemake", *targets, "--cores", "2"], cwd=dest, env=env, stdout=fh, stderr=fh)
    if rc.returncode != 0:
        sys.exit(f"build {name} failed, see {log}")
    print(
        f"- {name}: {ENVIRONMENTS[name] or 'nothing set'}, OpenBLAS kernel {_kernel(env)}, "
        f"{time.perf_counter() - t0:.0f} s"
    )
    return dest


def _rows(path: Path, key: list[str]) -> pd.DataFrame:
    df = pd.read_csv(path)
    df["_n"] = df.groupby(key, dropna=False).cumcount()
    return df.set_index([*key, "_n"])


def _cells_outside(v, lo, hi, q: float) -> np.ndarray:
    """How many cells ``v`` lies outside ``[lo, hi]`` (0 inside); a cell is ``q |x|`` at an end
    ``x``, as the check widens a band (``reproduction_bands.LimitBand.widened``), so values of
    either sign are measured."""
    with np.errstate(all="ignore"):
        below = (lo - v) / (q * np.abs(lo))
        above = (v - hi) / (q * np.abs(hi))
    return np.nan_to_num(np.fmax(np.fmax(below, above), 0.0), nan=0.0)


def _band_record(c, f, sel, band: dict, q: float, offset: float) -> dict:
    get = lambda df, k: df.loc[sel, band[k]].to_numpy(float) + offset if k in band else None  # noqa: E731
    cv, fv = get(c, "value"), get(f, "value")
    cl, fl = (get(c, "lo"), get(f, "lo")) if "lo" in band else (cv, fv)
    ch, fh = get(c, "hi"), get(f, "hi")
    cells = np.fmax(_cells_outside(fv, cl, ch, q), _cells_outside(cv, fl, fh, q))
    for a, b in ((cl, fl), (ch, fh)):  # each end in the other band, in cells
        cells = np.fmax(cells, _cells_outside(a, fl, fh, q))
        cells = np.fmax(cells, _cells_outside(b, cl, ch, q))
    return {
        "columns": ", ".join(band[k] for k in ("value", "lo", "hi") if k in band),
        "cells": float(cells.max()) if cells.size else 0.0,
        "disjoint": int(np.sum((fl > ch) | (cl > fh))),
        "max_rel": float(np.nanmax(np.abs(fv / cv - 1))) if cv.size else 0.0,
    }


def _cell(tol: dict, config: dict) -> float:
    src = tol.get("cell_from", "search.rtol")
    if src.startswith("design_map."):
        from nes_repro.design.placement import map_options

        return float(map_options((config.get("design_map") or {}).get("search"))["rtol"])
    return float((config.get("search") or {}).get("rtol", 1e-3))


def spread(committed: Path, fresh: Path, cfg: dict, config: dict) -> list[dict]:
    """One record per (table, quantity): the largest difference of ``fresh`` against ``committed``."""
    out = []
    for table, spec in cfg["tables"].items():
        c_path, f_path = committed / "figures/data" / f"{table}.csv", fresh / "figures/data" / f"{table}.csv"
        if not (c_path.is_file() and f_path.is_file()):
            continue
        c, f = _rows(c_path, spec["key"]), _rows(f_path, spec["key"])
        common = c.index.intersection(f.index)
        for qty in spec["quantities"]:
            sel = common
            if "series" in qty:
                sel = common[common.get_level_values("series").isin(qty["series"])]
            rec = {"table": table, "tolerance": qty["tolerance"], "rows": len(sel)}
            tol = cfg["tolerances"][qty["tolerance"]]
            if "band" in qty:
                q = _cell(tol, config)
                rec.update(_band_record(c, f, sel, qty["band"], q, float(tol.get("offset", 0.0))))
            else:
                cols = [x for x in qty["columns"] if x in c.columns and x in f.columns]
                a, b = c.loc[sel, cols].to_numpy(float), f.loc[sel, cols].to_numpy(float)
                with np.errstate(all="ignore"):
                    d = np.where(np.isnan(a) & np.isnan(b), 0.0, np.abs(b - a))
                    r = np.where(d == 0, 0.0, d / np.abs(a))
                rec.update(columns=", ".join(cols), max_abs=float(np.nanmax(d, initial=0.0)))
                rec["max_rel"] = float(np.nanmax(r, initial=0.0))
            out.append(rec)
        for col in [x for x in c.columns if x.endswith("[bool]") and x in f.columns]:
            n = int(np.sum(c.loc[common, col].to_numpy(bool) != f.loc[common, col].to_numpy(bool)))
            out.append(
                {"table": table, "tolerance": "exact", "columns": col, "rows": len(common), "flips": n}
            )
        extra = len(c.index.symmetric_difference(f.index))
        if extra:
            out.append({"table": table, "tolerance": "rows", "columns": "one side only", "rows": extra})
    return out


def _print(records: list[dict], name: str) -> None:
    print(f"\n### {name} against publish\n")
    print(
        "| table | quantity (tolerance) | rows | max abs diff | max rel diff "
        "| limit: cells outside the band | disjoint bands | flags flipped |"
    )
    print("|---|---|---|---|---|---|---|---|")
    fmt = lambda r, k, f: format(r[k], f) if k in r else ""  # noqa: E731
    for r in records:
        print(
            f"| {r['table']} | {r['columns']} ({r['tolerance']}) | {r['rows']} | "
            f"{fmt(r, 'max_abs', '.3g')} | "
            f"{fmt(r, 'max_rel', '.3g')} | {fmt(r, 'cells', '.2f')} | {fmt(r, 'disjoint', 'd')} | "
            f"{fmt(r, 'flips', 'd')} |"
        )


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--targets", nargs="+", default=["all", "atlas"])
    ap.add_argument(
        "--machine-targets",
        nargs="+",
        default=None,
        help="targets of the 'machine' build (default: --targets)",
    )
    ap.add_argument("--work", type=Path, default=Path(tempfile.gettempdir()) / "nes-repro-environments")
    ap.add_argument("--only", nargs="+", choices=list(ENVIRONMENTS), default=list(ENVIRONMENTS))
    ap.add_argument("--reuse", action="store_true")
    ap.add_argument("--publish", action="store_true")
    args = ap.parse_args(argv)
    names = ["publish", *[n for n in args.only if n != "publish"]]
    print(f"## Rebuilds: snakemake {' '.join(args.targets)} --cores 2\n")
    for n in names:  # every copy first: an edit of the tree during the builds changes none
        if not (args.reuse and (args.work / n / "REPORT.md").is_file()):
            shutil.rmtree(args.work / n, ignore_errors=True)
            (args.work / n).mkdir(parents=True)
            _scratch(args.work / n)
    trees = {
        n: build(
            n,
            args.work,
            (args.machine_targets or args.targets) if n == "machine" else args.targets,
            args.reuse,
        )
        for n in names
    }
    cfg = yaml.safe_load((ROOT / "config/reproduction.yaml").read_text())
    config = yaml.safe_load((ROOT / "config/config.yaml").read_text()) or {}
    rc = 0
    for n in names[1:]:
        _print(spread(trees["publish"], trees[n], cfg, config), n)
        chk = subprocess.run(
            [
                sys.executable,
                str(ROOT / "scripts/check_reproduction.py"),
                str(trees["publish"]),
                str(trees[n]),
                "--committed-worktree",
            ],
            capture_output=True,
            text=True,
        )
        print(f"\nscripts/check_reproduction.py publish {n}: exit {chk.returncode}")
        print("\n".join("    " + x for x in (chk.stdout + chk.stderr).strip().splitlines()[-15:]))
        rc |= chk.returncode
    if args.publish:
        _copy_published(trees["publish"])
    return rc


def _copy_published(src: Path) -> None:
    for pat in PUBLISHED:
        for p in src.glob(pat):
            dest = ROOT / p.relative_to(src)
            dest.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(p, dest)
    print(f"\npublished files of {src.name} copied into the tree")


if __name__ == "__main__":
    raise SystemExit(main())

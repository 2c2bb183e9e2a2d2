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
    """The OpenBLAS kernel numpy really uses in ``env`` (asked of numpy's own OpenBLAS)."""
    code = (
        "import ctypes, numpy\n"
        "libs = sorted({l.split()[-1] for l in open('/proc/self/maps') if 'openblas' in l.lower()})\n"
        "names = ('scipy_openblas_get_corename64_', 'scipy_openblas_get_corename', 'openblas_get_corename')\n"
        "for p in libs:\n"
        "    for n in names:\n"
        "        f = getattr(ctypes.CDLL(p), n, None)\n"
        "        if f:\n"
        "            f.restype = ctypes.c_char_p\n"
        "            print(f().decode())\n"
        "            raise SystemExit\n"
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
    zone = np.zeros(len(cv), dtype=bool)
    for col in band.get("flags", []):
        zone |= (
            c.loc[sel, col].astype(str).eq("True").to_numpy()
            | f.loc[sel, col].astype(str).eq("True").to_numpy()
        )
    ends = np.zeros(len(cv))  # each end of either band outside the other band, in cells
    for a, b in ((cl, fl), (ch, fh)):
        ends = np.fmax(ends, np.fmax(_cells_outside(a, fl, fh, q), _cells_outside(b, cl, ch, q)))
    values = np.fmax(_cells_outside(fv, cl, ch, q), _cells_outside(cv, fl, fh, q))
    plain = np.fmax(ends, values)[~zone]
    return {
        "columns": ", ".join(band[k] for k in ("value", "lo", "hi") if k in band),
        "cells": float(plain.max()) if plain.size else 0.0,
        "flagged": int(zone.sum()),
        "zone_cells": float(ends[zone].max()) if zone.any() else 0.0,
        "disjoint": int(np.sum((fl > ch) | (cl > fh))),
        "max_rel": float(np.nanmax(np.abs(fv / cv - 1))) if cv.size else 0.0,
    }


def _cell(tol: dict, config: dict) -> float:
    src = tol.get("cell_from", "search.rtol")
    if src.startswith("design_map."):
        from nes_repro.design.placement import map_options

        return float(map_options((config.get("design_map") or {}).get("search"))["rtol"])
    return float((config.get("search") or {}).get("rtol", 1e-3))


def _tables(committed: Path, fresh: Path, table: str, spec: dict):
    """Both versions of a table keyed as the check keys them: by ``key`` and order, the rows
    of a search path (``search_points``) by their abscissa instead of their order."""
    c_path, f_path = committed / "figures/data" / f"{table}.csv", fresh / "figures/data" / f"{table}.csv"
    if not (c_path.is_file() and f_path.is_file()):
        return None
    frames = []
    for path in (c_path, f_path):
        df = pd.read_csv(path)
        sp = spec.get("search_points")
        if sp:
            on = df["series"].astype(str).eq(sp["series"])
            df.loc[on, "series"] = df.loc[on, "series"] + " @" + df.loc[on, sp["by"]].map("{:.10g}".format)
        frames.append(_rows_of(df, spec["key"]))
    return frames


def _rows_of(df: pd.DataFrame, key: list[str]) -> pd.DataFrame:
    df["_n"] = df.groupby(key, dropna=False).cumcount()
    return df.set_index([*key, "_n"])


def _series(idx: pd.Index) -> np.ndarray:
    names = idx.get_level_values("series") if "series" in idx.names else np.full(len(idx), "-")
    return np.array([str(x).split(" @")[0] for x in names], dtype=object)


def spread(committed: Path, fresh: Path, cfg: dict, config: dict) -> list[dict]:
    """One record per (table, quantity): the largest difference of ``fresh`` against ``committed``,
    each column of a series judged by the first rule that covers it, as the check does."""
    out = []
    for table, spec in cfg["tables"].items():
        pair = _tables(committed, fresh, table, spec)
        if pair is None:
            continue
        c, f = pair
        common = c.index.intersection(f.index)
        covered: dict[str, set] = {}
        for qty in spec["quantities"]:
            ser = _series(common)
            sel = common[np.isin(ser, qty["series"])] if "series" in qty else common
            tol = cfg["tolerances"][qty["tolerance"]]
            rec = {"table": table, "tolerance": qty["tolerance"], "rows": len(sel)}
            if "band" in qty:
                rec.update(
                    _band_record(c, f, sel, qty["band"], _cell(tol, config), float(tol.get("offset", 0.0)))
                )
                for k in ("value", "lo", "hi"):
                    if k in qty["band"]:
                        covered.setdefault(qty["band"][k], set()).update(_series(sel))
                out.append(rec)
                continue
            cols = [x for x in qty["columns"] if x in c.columns and x in f.columns]
            d_max = r_max = 0.0
            n = 0
            for col in cols:
                rows = sel[~np.isin(_series(sel), list(covered.get(col, ())))]
                covered.setdefault(col, set()).update(_series(sel))
                a, b = c.loc[rows, col].to_numpy(float), f.loc[rows, col].to_numpy(float)
                with np.errstate(all="ignore"):
                    d = np.where(np.isnan(a) & np.isnan(b), 0.0, np.abs(b - a))
                    r = np.where(d == 0, 0.0, d / np.abs(a))
                d_max = max(d_max, float(np.nanmax(d, initial=0.0)))
                r_max = max(r_max, float(np.nanmax(r, initial=0.0)))
                n = max(n, len(rows))
            rec.update(columns=", ".join(cols), rows=n, max_abs=d_max, max_rel=r_max)
            out.append(rec)
        for col in [x for x in c.columns if x.endswith("[bool]") and x in f.columns]:
            k = int(np.sum(c.loc[common, col].to_numpy(bool) != f.loc[common, col].to_numpy(bool)))
            out.append(
                {"table": table, "tolerance": "exact", "columns": col, "rows": len(common), "flips": k}
            )
        extra = len(c.index.symmetric_difference(f.index))
        if extra:
            out.append({"table": table, "tolerance": "rows", "columns": "one side only", "rows": extra})
    return out


def _print(records: list[dict], name: str) -> None:
    print(f"\n### {name} against publish\n")
    print(
        "| table | quantity (tolerance) | rows | max abs diff | max rel diff "
        "| unflagged limit: cells outside the band | flagged limits | flagged: zone ends, cells "
        "| disjoint bands | flags flipped |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|")
    fmt = lambda r, k, f: format(r[k], f) if k in r else ""  # noqa: E731
    for r in records:
        print(
            f"| {r['table']} | {r['columns']} ({r['tolerance']}) | {r['rows']} | "
            f"{fmt(r, 'max_abs', '.3g')} | "
            f"{fmt(r, 'max_rel', '.3g')} | {fmt(r, 'cells', '.2f')} | {fmt(r, 'flagged', 'd')} | "
            f"{fmt(r, 'zone_cells', '.2f')} | {fmt(r, 'disjoint', 'd')} | "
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

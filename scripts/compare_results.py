"""Compare two pipeline output trees, variable by variable.

    python scripts/compare_results.py A B [--rtol 0] [--atol 0]

``A`` and ``B`` are repository roots (or ``results/`` folders) of two runs.  Compared:

* every netCDF file under ``results/``: the same files, the same variables and coordinates
  with the same dimensions, dtypes and values (exactly, or within ``--rtol``/``--atol``), the
  same variable attributes and the same global attributes except those that record *when* and
  *from which commit* a file was made (``created``, ``git_commit``); wall-clock timings
  (``wall_s``) are measurements of the run, not results, and are skipped;
* ``results/claims.json`` (and any other JSON under ``results/``): equal after parsing;
* every PDF under ``figures/``: byte-identical (the figures are written with fixed metadata);
* ``REPORT.md``: identical text (each differing line named, as in the reproduction check).

The published tables and previews (``figures/data``, ``docs/figures``) and their
tolerances are the reproduction check's (``scripts/check_reproduction.py``).

Prints one line per difference and a summary; exits 1 if anything differs, 0 otherwise.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import xarray as xr

from nes_repro.pipeline.reproduction import compare_text

#: attributes that legitimately differ between two runs of the same code and inputs
VOLATILE_ATTRS = ("created", "git_commit")
#: variables that measure the run itself (wall-clock seconds), not its results
VOLATILE_VARS = ("wall_s",)


def _root(p: Path) -> Path:
    return p.parent if p.name == "results" else p


def _files(root: Path, sub: str, pattern: str) -> set[str]:
    base = root / sub
    return {str(f.relative_to(root)) for f in base.rglob(pattern)} if base.is_dir() else set()


def _values_equal(a: xr.DataArray, b: xr.DataArray, rtol: float, atol: float) -> bool:
    if a.dims != b.dims or a.shape != b.shape or a.dtype != b.dtype:
        return False
    if a.dtype.kind in "fc":
        if rtol == 0 and atol == 0:
            return bool(np.array_equal(a.values, b.values, equal_nan=True))
        return bool(np.allclose(a.values, b.values, rtol=rtol, atol=atol, equal_nan=True))
    return bool(np.array_equal(a.values, b.values))


def compare_netcdf(fa: Path, fb: Path, rtol: float = 0.0, atol: float = 0.0) -> list[str]:
    """Differences between two netCDF files (empty list: identical up to volatile attrs)."""
    out = []
    with xr.open_dataset(fa, engine="h5netcdf") as a, xr.open_dataset(fb, engine="h5netcdf") as b:
        names_a = set(a.variables)
        names_b = set(b.variables)
        for n in sorted(names_a ^ names_b):
            out.append(f"variable {n!r} only in {'A' if n in names_a else 'B'}")
        for n in sorted((names_a & names_b) - set(VOLATILE_VARS)):
            if not _values_equal(a[n], b[n], rtol, atol):
                if a[n].shape == b[n].shape and a[n].dtype.kind in "fc":
                    d = np.nanmax(np.abs(a[n].values - b[n].values)) if a[n].size else 0.0
                    out.append(f"variable {n!r} differs (max |A - B| = {d:.3g})")
                else:
                    out.append(f"variable {n!r} differs (dims/shape/dtype/values)")
            if dict(a[n].attrs) != dict(b[n].attrs):
                out.append(f"attributes of {n!r} differ")
        ga = {k: v for k, v in a.attrs.items() if k not in VOLATILE_ATTRS}
        gb = {k: v for k, v in b.attrs.items() if k not in VOLATILE_ATTRS}
        for k in sorted(set(ga) | set(gb)):
            if str(ga.get(k)) != str(gb.get(k)):
                out.append(f"global attribute {k!r} differs")
    return out


def compare_trees(a: Path, b: Path, rtol: float = 0.0, atol: float = 0.0) -> tuple[list[str], int]:
    """All differences between two run trees, and the number of files compared."""
    a, b = _root(a), _root(b)
    diffs: list[str] = []
    n = 0
    for sub, pattern, kind in (
        ("results", "*.nc", "nc"),
        ("results", "*.json", "json"),
        ("figures", "*.pdf", "bytes"),
    ):
        fa, fb = _files(a, sub, pattern), _files(b, sub, pattern)
        for f in sorted(fa ^ fb):
            diffs.append(f"{f}: only in {'A' if f in fa else 'B'}")
        for f in sorted(fa & fb):
            n += 1
            if kind == "nc":
                diffs += [f"{f}: {d}" for d in compare_netcdf(a / f, b / f, rtol, atol)]
            elif kind == "json":
                if json.loads((a / f).read_text()) != json.loads((b / f).read_text()):
                    diffs.append(f"{f}: JSON content differs")
            elif (a / f).read_bytes() != (b / f).read_bytes():
                diffs.append(f"{f}: bytes differ")
    ra, rb = a / "REPORT.md", b / "REPORT.md"
    if ra.exists() or rb.exists():
        n += 1
        if not (ra.exists() and rb.exists()):
            diffs.append(f"REPORT.md: only in {'A' if ra.exists() else 'B'}")
        else:
            diffs += compare_text("REPORT.md", ra.read_text(), rb.read_text(), ("A", "B"))
    return diffs, n


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("a", type=Path)
    p.add_argument("b", type=Path)
    p.add_argument("--rtol", type=float, default=0.0, help="relative tolerance for float variables")
    p.add_argument("--atol", type=float, default=0.0, help="absolute tolerance for float variables")
    args = p.parse_args(argv)
    for d in (args.a, args.b):
        if not d.is_dir():
            p.error(f"{d} is not a directory")
    diffs, n = compare_trees(args.a, args.b, args.rtol, args.atol)
    for d in diffs:
        print(d)
    tol = "exactly" if args.rtol == 0 and args.atol == 0 else f"rtol={args.rtol:g}, atol={args.atol:g}"
    verdict = "identical" if not diffs else f"{len(diffs)} difference(s)"
    print(f"compared {n} files ({tol}): {verdict}")
    return 1 if diffs else 0


if __name__ == "__main__":
    sys.exit(main())

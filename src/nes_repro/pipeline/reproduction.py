"""Reproduction check: the published files of a committed tree against a freshly built one.

Published files are the report(s), the table of every figure (``figures/data/*.csv``) and
the README previews (``docs/figures/*.png``).  What is compared and how closely is stated
once in ``config/reproduction.yaml``:

* texts: exactly, line by line;
* tables: the same columns and the same row set (rows are identified by the table's key
  columns, then by their order among rows of equal key); non-numeric columns exactly;
  each numeric column within the tolerance of its quantity, ``|fresh - committed| <=
  atol + rtol * |committed|`` (NaN equals NaN only), a tolerance being given either as a
  number or as a key of ``config/config.yaml`` (``rtol_from``, ``atol_from``, times
  ``factor``) so that a search tolerance is written once;
* previews: each committed preview records the hash of the table and the figure code it
  was drawn from (for a design map, ``design_map_<system>.png``, the map code
  :data:`nes_repro.design.report_map.MAP_CODE`), which must be those of the committed tree (so a preview is as
  reproduced as its table); a fresh preview of the same hash must match its pixels
  within an RMS of ``previews.rms``.

Every difference is one line naming the file, the series, the point (row key), the
committed and the fresh value and the tolerance.
"""

from __future__ import annotations

import fnmatch
import math
import subprocess
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from nes_repro.design.report_map import PREVIEW_PREFIX, map_source_hash
from nes_repro.figures._style import SOURCE_KEY, source_hash

__all__ = [
    "Tolerance",
    "load_config",
    "compare_text",
    "compare_table",
    "compare_preview",
    "check_trees",
]

#: Columns of unit ``[bool]`` hold flags: compared exactly like text.
_FLAG_SUFFIX = "[bool]"
#: At most this many difference lines per file (then a count of the rest).
MAX_LINES_PER_FILE = 12


@dataclass(frozen=True)
class Tolerance:
    """``|fresh - committed| <= atol + rtol * |committed|``, with the reason for the bound."""

    name: str
    rtol: float
    atol: float
    reason: str

    def accepts(self, committed: np.ndarray, fresh: np.ndarray) -> np.ndarray:
        """Element-wise: within tolerance, or NaN on both sides."""
        both_nan = np.isnan(committed) & np.isnan(fresh)
        with np.errstate(invalid="ignore"):
            close = np.abs(fresh - committed) <= self.atol + self.rtol * np.abs(committed)
        return both_nan | (close & ~np.isnan(committed) & ~np.isnan(fresh))

    def __str__(self) -> str:
        return f"rtol={self.rtol:g}, atol={self.atol:g} [{self.name}]"


def _dotted(cfg: dict, key: str) -> float:
    if key.startswith("design_map.search."):
        # a search option of the design map's simulated cells: the library's MAP_OPTIONS
        # and LimitSettings with the config's overrides
        from nes_repro.design.placement import map_options
        from nes_repro.design.validate import validation_settings

        field = key.split(".", 2)[2]
        opts = map_options(cfg.get("design_map", {}).get("search", {}))
        if field in opts:
            return float(opts[field])
        try:
            return float(getattr(validation_settings(opts)[0], field))
        except AttributeError:
            raise ValueError(
                f"reproduction config: {key!r} is not a search option of the design map"
            ) from None
    if key.startswith("search."):
        # a limit-search setting: the config holds only overrides of the library's defaults
        from nes_repro.pipeline.config import search_settings

        field = key.split(".", 1)[1]
        try:
            return max(
                float(getattr(search_settings(cfg.get("search", {}), s), field)) for s in ("slow", "full")
            )
        except AttributeError:
            raise ValueError(f"reproduction config: {key!r} is not a limit-search setting") from None
    node = cfg
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            raise ValueError(f"reproduction config: {key!r} is not a key of the pipeline config")
        node = node[part]
    return float(node)


def _tolerance(name: str, spec: dict, pipeline_cfg: dict) -> Tolerance:
    if not str(spec.get("reason", "")).strip():
        raise ValueError(f"reproduction config: tolerance {name!r} states no reason")
    factor = float(spec.get("factor", 1.0))
    vals = {}
    for t in ("rtol", "atol"):
        if f"{t}_from" in spec:
            vals[t] = factor * _dotted(pipeline_cfg, spec[f"{t}_from"])
        else:
            vals[t] = float(spec.get(t, 0.0))
    return Tolerance(name, vals["rtol"], vals["atol"], " ".join(str(spec["reason"]).split()))


def load_config(path: str | Path, pipeline_config: str | Path) -> dict:
    """Read the check's config; tolerances resolved against the pipeline config.

    Returns
    -------
    dict
        ``texts`` (list of paths), ``previews`` (``pattern``, ``rms``, ``reason``),
        ``tolerances`` (name -> :class:`Tolerance`) and ``tables`` (name -> spec).
    """
    raw = yaml.safe_load(Path(path).read_text())
    pipe = yaml.safe_load(Path(pipeline_config).read_text())
    tols = {k: _tolerance(k, v, pipe) for k, v in raw["tolerances"].items()}
    for name, spec in raw["tables"].items():
        for rule in spec.get("quantities", []):
            if rule["tolerance"] not in tols:
                raise ValueError(
                    f"reproduction config: table {name!r} names no tolerance {rule['tolerance']!r}"
                )
    return {"texts": raw["texts"], "previews": raw["previews"], "tolerances": tols, "tables": raw["tables"]}


# ------------------------------------------------------------------------------ texts
def compare_text(
    name: str, committed: str, fresh: str, sides: tuple[str, str] = ("committed", "fresh")
) -> list[str]:
    """One line per differing line (the first few), naming the line number and both texts.

    ``sides`` names the two texts in the difference lines.
    """
    a, b = committed.splitlines(), fresh.splitlines()
    out = []
    for i in range(max(len(a), len(b))):
        la = a[i] if i < len(a) else "<no line>"
        lb = b[i] if i < len(b) else "<no line>"
        if la != lb:
            out.append(f"{name}: line {i + 1}: {sides[0]} {la!r}, {sides[1]} {lb!r} (text, compared exactly)")
    return _capped(name, out)


def _capped(name: str, lines: list[str]) -> list[str]:
    if len(lines) <= MAX_LINES_PER_FILE:
        return lines
    return lines[:MAX_LINES_PER_FILE] + [
        f"{name}: ... and {len(lines) - MAX_LINES_PER_FILE} more differences"
    ]


# ----------------------------------------------------------------------------- tables
def _text(col: pd.Series) -> np.ndarray:
    """A column as text, NaN as ``"nan"`` (pandas' string dtype keeps NaN through ``astype``)."""
    return np.array([str(v) for v in col], dtype=object)


def _keyed(df: pd.DataFrame, key: list[str]) -> pd.DataFrame:
    """Index the table by its key columns (as text) plus the order among rows of equal key."""
    k = pd.DataFrame({c: _text(df[c]) for c in key})
    k["#"] = k.groupby(key, sort=False).cumcount().astype(str)
    return df.set_index(pd.MultiIndex.from_frame(k))


def _point(key: list[str], idx: tuple) -> tuple[str, str]:
    """``(series, point)`` of a row key, for the difference line."""
    parts = dict(zip([*key, "#"], idx, strict=True))
    series = parts.pop("series", "-")
    n = parts.pop("#")
    coords = ", ".join(f"{k}={v}" for k, v in parts.items())
    point = f"{coords} #{n}" if coords else f"#{n}"
    return series, point


def _tolerance_of(spec: dict, tols: dict, series: str, column: str) -> Tolerance | None:
    """The first quantity rule of the table that covers (series, column)."""
    for rule in spec.get("quantities", []):
        if column in rule["columns"] and ("series" not in rule or series in rule["series"]):
            return tols[rule["tolerance"]]
    return None


def _is_numeric(col: pd.Series) -> bool:
    return not str(col.name).endswith(_FLAG_SUFFIX) and pd.api.types.is_numeric_dtype(col)


def compare_table(
    name: str, committed: pd.DataFrame, fresh: pd.DataFrame, spec: dict, tols: dict
) -> list[str]:
    """Differences between two versions of one figure table (see the module docstring).

    Parameters
    ----------
    name : str
        File name used in the difference lines.
    committed, fresh : pandas.DataFrame
        The table as committed and as rebuilt (read with :func:`read_table`).
    spec : dict
        The table's entry of the check config: ``key`` (columns identifying a row) and
        ``quantities`` (rules ``{columns, tolerance, [series]}``, first match wins).
    tols : dict
        Tolerance name -> :class:`Tolerance`.
    """
    if list(committed.columns) != list(fresh.columns):
        return [f"{name}: columns differ: committed {list(committed.columns)}, fresh {list(fresh.columns)}"]
    key = list(spec["key"])
    a, b = _keyed(committed, key), _keyed(fresh, key)
    out = []
    for idx in a.index.difference(b.index, sort=False):
        out.append(
            "{}: series {!r}, point {}: row only in the committed table".format(name, *_point(key, idx))
        )
    for idx in b.index.difference(a.index, sort=False):
        out.append("{}: series {!r}, point {}: row only in the fresh table".format(name, *_point(key, idx)))
    common = a.index.intersection(b.index, sort=False)
    a, b = a.loc[common], b.loc[common]
    series = _text(a["series"]) if "series" in a else np.full(len(a), "-", dtype=object)
    for col in (c for c in committed.columns if c not in key):
        if _is_numeric(committed[col]) and _is_numeric(fresh[col]):
            out += _numeric_column(name, key, col, a, b, series, spec, tols)
        else:
            bad = _text(a[col]) != _text(b[col])
            for i in np.flatnonzero(bad):
                s, p = _point(key, a.index[i])
                out.append(
                    f"{name}: series {s!r}, point {p}: {col} committed {a[col].iloc[i]!r}, "
                    f"fresh {b[col].iloc[i]!r} (compared exactly)"
                )
    return _capped(name, out)


def _numeric_column(
    name: str,
    key: list[str],
    col: str,
    a: pd.DataFrame,
    b: pd.DataFrame,
    series: np.ndarray,
    spec: dict,
    tols: dict,
) -> list[str]:
    """One numeric column, series by series, within the tolerance of its quantity."""
    ca, cb = a[col].to_numpy(float), b[col].to_numpy(float)
    out = []
    for s in pd.unique(series):
        rows = np.flatnonzero(series == s)
        tol = _tolerance_of(spec, tols, str(s), col)
        if tol is None:
            if np.array_equal(ca[rows], cb[rows], equal_nan=True) and np.isnan(ca[rows]).all():
                continue  # a column the series does not use (NaN throughout) needs no tolerance
            out.append(f"{name}: series {s!r}: column {col!r} has no tolerance in the reproduction config")
            continue
        ok = tol.accepts(ca[rows], cb[rows])
        for i in rows[~ok]:
            _s, p = _point(key, a.index[i])
            out.append(
                f"{name}: series {s!r}, point {p}: {col} committed {float(ca[i]):.10g}, "
                f"fresh {float(cb[i]):.10g} (tolerance {tol})"
            )
    return out


def read_table(path: str | Path) -> pd.DataFrame:
    """A figure table as written by :func:`nes_repro.figures._style.save_csv`."""
    return pd.read_csv(path, keep_default_na=True)


# --------------------------------------------------------------------------- previews
def _image(path: Path) -> tuple[np.ndarray, str | None]:
    """RGB pixels (int16) and the recorded source hash of a preview."""
    from PIL import Image

    with Image.open(path) as im:
        return np.asarray(im.convert("RGB"), dtype=np.int16), im.info.get(SOURCE_KEY)


def compare_preview(rel: str, committed: Path, fresh: Path, rms_max: float) -> list[str]:
    """A committed preview is drawn from the committed table and code; a fresh one agrees.

    The committed preview must carry the :func:`~nes_repro.figures._style.source_hash`
    of the committed ``figures/data/<name>.csv`` and figure code.  Where the fresh
    preview carries the same hash (same table, same code) their pixels must agree within
    an RMS of ``rms_max`` (of 255); where it does not, the table comparison says how the
    tables differ.
    """
    name = Path(rel).stem
    a, src_a = _image(committed / rel)
    table = committed / "figures" / "data" / f"{name}.csv"
    if not table.is_file():
        return [f"{rel}: no committed table figures/data/{name}.csv to have been drawn from"]
    pkg = committed / "src" / "nes_repro"
    if name.startswith(PREVIEW_PREFIX):
        expected, code = map_source_hash(table, pkg), "map code"
    else:
        expected, code = source_hash(name, table, pkg / "figures"), "figure code"
    if src_a != expected:
        return [
            f"{rel}: not drawn from the committed figures/data/{name}.csv and {code} "
            f"(preview records {src_a or 'no source hash'}, expected {expected})"
        ]
    b, src_b = _image(fresh / rel)
    if src_b != src_a:
        return []
    if a.shape != b.shape:
        return [f"{rel}: size committed {a.shape[1]}x{a.shape[0]} px, fresh {b.shape[1]}x{b.shape[0]} px"]
    d = np.abs(a - b)
    rms = math.sqrt(float(np.mean(d.astype(float) ** 2)))
    if rms <= rms_max:
        return []
    ys, xs = np.nonzero(d.max(axis=2))
    return [
        f"{rel}: pixels: RMS difference {rms:.3g} > {rms_max:g} (of 255) for the same table and code; "
        f"{ys.size} pixels differ, in x {xs.min()}-{xs.max()}, y {ys.min()}-{ys.max()}"
    ]


# ------------------------------------------------------------------------------ trees
def _published(root: Path, pattern: str) -> set[str]:
    """Files of ``root`` matching ``pattern``: those tracked by git if ``root`` is a checkout."""
    try:
        res = subprocess.run(
            ["git", "-C", str(root), "ls-files", "-z", "--", pattern],
            capture_output=True,
            text=True,
            check=True,
        )
        if (root / ".git").exists():
            return {f for f in res.stdout.split("\0") if f and fnmatch.fnmatch(f, pattern)}
    except (OSError, subprocess.CalledProcessError):
        pass
    return {str(p.relative_to(root)) for p in root.glob(pattern) if p.is_file()}


def _pair(committed: Path, fresh: Path, pattern: str, fresh_all: bool = True) -> tuple[list[str], list[str]]:
    """Common files and 'only on one side' lines for one pattern."""
    a = _published(committed, pattern)
    b = {str(p.relative_to(fresh)) for p in fresh.glob(pattern) if p.is_file()} if fresh_all else set()
    lines = [f"{f}: committed but not produced by the fresh run" for f in sorted(a - b)]
    lines += [f"{f}: produced by the fresh run but not committed" for f in sorted(b - a)]
    return sorted(a & b), lines


def check_trees(committed: Path, fresh: Path, cfg: dict) -> tuple[list[str], int]:
    """Every difference between the published files of two trees, and the files compared.

    A text of ``cfg["texts"]`` is compared where it is committed; every table and preview
    is compared, and one present on one side only is a difference.
    """
    out: list[str] = []
    n = 0
    for rel in cfg["texts"]:
        if rel not in _published(committed, rel):
            continue
        n += 1
        if not (fresh / rel).is_file():
            out.append(f"{rel}: committed but not produced by the fresh run")
            continue
        out += compare_text(rel, (committed / rel).read_text(), (fresh / rel).read_text())
    tables, lines = _pair(committed, fresh, "figures/data/*.csv")
    out += lines
    for rel in tables:
        n += 1
        name = Path(rel).stem
        if name not in cfg["tables"]:
            out.append(f"{rel}: no entry in the reproduction config (key and tolerances)")
            continue
        out += compare_table(
            rel, read_table(committed / rel), read_table(fresh / rel), cfg["tables"][name], cfg["tolerances"]
        )
    previews, lines = _pair(committed, fresh, cfg["previews"]["pattern"])
    out += lines
    for rel in previews:
        n += 1
        out += compare_preview(rel, committed, fresh, float(cfg["previews"]["rms"]))
    return out, n

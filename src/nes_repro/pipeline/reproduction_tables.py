"""Reproduction check, tables: a committed figure table against its fresh rebuild.

A table's rows are identified by its key columns, then by their order among rows of equal
key; non-numeric columns and flags are compared exactly, except the flags that choose a
band's rule (``band: {flags: [...]}``).  Each numeric column is judged by
the first rule of the table's ``quantities`` that covers its series, of one of three kinds:

* :class:`Tolerance` (scalar): ``|fresh - committed| <= atol + rtol * |committed|``;
* :class:`~nes_repro.pipeline.reproduction_bands.LimitBand` (a simulated limit with its
  band ``lo <= value <= hi``): the two values and bands agree within one search-grid cell;
* :class:`~nes_repro.pipeline.reproduction_bands.Follows` (a column computed from a limit
  of the same row): it moves, relative to its value, no more than its limit moved.

Rows of a search path (``search_points``: the design map's simulated points) are matched by
their abscissa instead of their order, see :func:`compare_search_points`.  NaN equals NaN.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from nes_repro.pipeline.reproduction_bands import (
    ROUND_OFF,
    band_lines,
    band_of,
    follows_lines,
    path_failure,
    same_values,
)

__all__ = [
    "MAX_LINES_PER_FILE",
    "Tolerance",
    "capped",
    "compare_table",
    "compare_search_points",
    "read_table",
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
        """Element-wise: within tolerance, or the same on both sides (NaN or an infinity too)."""
        same = same_values(committed, fresh)
        with np.errstate(invalid="ignore"):
            close = np.abs(fresh - committed) <= self.atol + self.rtol * np.abs(committed)
        # an infinite value is reproduced only by the same infinity (rtol * inf would accept anything)
        return same | (close & np.isfinite(committed) & np.isfinite(fresh))

    def __str__(self) -> str:
        return f"rtol={self.rtol:g}, atol={self.atol:g} [{self.name}]"


def read_table(path: str) -> pd.DataFrame:
    """A figure table as written by :func:`nes_repro.figures._style.save_csv`."""
    return pd.read_csv(path, keep_default_na=True)


def capped(name: str, lines: list[str]) -> list[str]:
    """The first :data:`MAX_LINES_PER_FILE` lines, then a count of the rest."""
    if len(lines) <= MAX_LINES_PER_FILE:
        return lines
    return lines[:MAX_LINES_PER_FILE] + [
        f"{name}: ... and {len(lines) - MAX_LINES_PER_FILE} more differences"
    ]


# --------------------------------------------------------------------------- row keys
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


def _is_numeric(col: pd.Series) -> bool:
    return not str(col.name).endswith(_FLAG_SUFFIX) and pd.api.types.is_numeric_dtype(col)


def _series_of(df: pd.DataFrame, column: str = "series") -> np.ndarray:
    """The series of each row: the table's ``series_column`` (default ``series``), or ``-``."""
    return _text(df[column]) if column in df else np.full(len(df), "-", dtype=object)


# ----------------------------------------------------------------------------- tables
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
        The table's entry of the check config: ``key`` (columns identifying a row),
        ``quantities`` (rules ``{columns | band, tolerance, [series], [follows]}``, first
        match wins), optionally ``not_compared`` (``columns``, ``reason``) and
        ``search_points`` (``series``, ``by``, ``reason``).
    tols : dict
        Tolerance name -> :class:`Tolerance`, :class:`LimitBand` or :class:`Follows`.
    """
    if list(committed.columns) != list(fresh.columns):
        return [f"{name}: columns differ: committed {list(committed.columns)}, fresh {list(fresh.columns)}"]
    sp = spec.get("search_points")
    out: list[str] = []
    if sp:
        on_path_a = _series_of(committed) == sp["series"]
        on_path_b = _series_of(fresh) == sp["series"]
        out += compare_search_points(name, committed[on_path_a], fresh[on_path_b], spec, tols)
        committed, fresh = committed[~on_path_a], fresh[~on_path_b]
    return capped(name, _compare_rows(name, committed, fresh, spec, tols) + out)


def _compare_rows(
    name: str, committed: pd.DataFrame, fresh: pd.DataFrame, spec: dict, tols: dict
) -> list[str]:
    """Rows matched by key: rows on one side only, then every column of the common rows."""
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
    labels = [_point(key, idx)[1] for idx in a.index]
    return out + _compare_matched(name, a, b, labels, key, spec, tols)


def _compare_matched(
    name: str, a: pd.DataFrame, b: pd.DataFrame, labels: list[str], key: list[str], spec: dict, tols: dict
) -> list[str]:
    """Every column but the key of rows matched one to one (``labels`` names their points)."""
    skip = set(key) | set(spec.get("not_compared", {}).get("columns", []))
    # a band's flags choose its rule (band or zone): judged there, not compared exactly
    skip |= {
        f
        for r in spec.get("quantities", [])
        for key in ("flags", "roundoff_flags")
        for f in r.get("band", {}).get(key, [])
    }
    cols = [c for c in a.columns if c not in skip]
    numeric = [c for c in cols if _is_numeric(a[c]) and _is_numeric(b[c])]
    series = _series_of(a, spec.get("series_column", "series"))
    out = []
    for col in (c for c in cols if c not in numeric):
        for i in np.flatnonzero(_text(a[col]) != _text(b[col])):
            out.append(
                f"{name}: series {series[i]!r}, point {labels[i]}: {col} committed {a[col].iloc[i]!r}, "
                f"fresh {b[col].iloc[i]!r} (compared exactly)"
            )
    for s in pd.unique(series):
        rows = np.flatnonzero(series == s)
        out += _series_lines(
            name, str(s), [labels[i] for i in rows], a.iloc[rows], b.iloc[rows], numeric, spec, tols
        )
    return out


def _rules_for(spec: dict, series: str) -> list[dict]:
    return [r for r in spec.get("quantities", []) if "series" not in r or series in r["series"]]


def _band_columns(band: dict) -> list[str]:
    return [c for c in (band["value"], band.get("lo"), band.get("hi")) if c]


def _series_lines(
    name: str,
    s: str,
    labels: list[str],
    a: pd.DataFrame,
    b: pd.DataFrame,
    numeric: list[str],
    spec: dict,
    tols: dict,
) -> list[str]:
    """Every numeric column of one series, each by the first rule that covers it."""
    out: list[str] = []
    done: set[str] = set()
    rules = _rules_for(spec, s)
    for rule in rules:
        tol = tols[rule["tolerance"]]
        if "band" in rule:
            cols = _band_columns(rule["band"])
            if done.intersection(cols) or not set(cols) <= set(numeric):
                continue
            done.update(cols)
            out += band_lines(name, s, labels, a, b, rule["band"], tol)
            continue
        for col in (c for c in rule["columns"] if c in numeric and c not in done):
            done.add(col)
            if "follows" in rule:
                out += follows_lines(name, s, labels, a, b, col, rule["follows"], tol)
            else:
                out += _scalar_lines(name, s, labels, a[col], b[col], col, tol)
    for col in (c for c in numeric if c not in done):
        ca, cb = a[col].to_numpy(float), b[col].to_numpy(float)
        if np.array_equal(ca, cb, equal_nan=True) and np.isnan(ca).all():
            continue  # a column the series does not use (NaN throughout) needs no tolerance
        out.append(f"{name}: series {s!r}: column {col!r} has no tolerance in the reproduction config")
    return out


def _scalar_lines(
    name: str, s: str, labels: list[str], a: pd.Series, b: pd.Series, col: str, tol: Tolerance
) -> list[str]:
    ca, cb = a.to_numpy(float), b.to_numpy(float)
    ok = tol.accepts(ca, cb)
    return [
        f"{name}: series {s!r}, point {labels[i]}: {col} committed {ca[i]:.10g}, "
        f"fresh {cb[i]:.10g} (tolerance {tol})"
        for i in np.flatnonzero(~ok)
    ]


# ---------------------------------------------------------------------- search points
def _band_rule(spec: dict, series: str) -> dict:
    for rule in _rules_for(spec, series):
        if "band" in rule:
            return rule
    raise ValueError(f"reproduction config: search points of series {series!r} have no band rule")


def compare_search_points(
    name: str, committed: pd.DataFrame, fresh: pd.DataFrame, spec: dict, tols: dict
) -> list[str]:
    """The points of a search path, placement by placement, matched by their abscissa.

    A point at the same abscissa on both sides (to :data:`ROUND_OFF`) is judged by the
    series' band rule.  Where the two searches took other paths, a point on one side only is
    a difference only if it contradicts the other side's points
    (:func:`~nes_repro.pipeline.reproduction_bands.path_failure`):
    the count of points is a cost of the search, not a result.
    """
    s, by = spec["search_points"]["series"], spec["search_points"]["by"]
    group = [k for k in spec["key"] if k != "series"]
    ka, kb = _group_keys(committed, group), _group_keys(fresh, group)
    out: list[str] = []
    for g in dict.fromkeys(ka + kb):
        a = committed.loc[np.array([k == g for k in ka], dtype=bool)].sort_values(by)
        b = fresh.loc[np.array([k == g for k in kb], dtype=bool)].sort_values(by)
        where = ", ".join(f"{k}={v}" for k, v in zip(group, g, strict=True))
        out += _placement_lines(name, s, where, a, b, spec, tols)
    return out


def _group_keys(df: pd.DataFrame, group: list[str]) -> list[tuple]:
    cols = [_text(df[c]) for c in group]
    return list(zip(*cols, strict=True)) if cols else [()] * len(df)


def _placement_lines(
    name: str, s: str, where: str, a: pd.DataFrame, b: pd.DataFrame, spec: dict, tols: dict
) -> list[str]:
    """The search points of one placement: matched ones by every rule, the rest by the path."""
    rule, by = _band_rule(spec, s), spec["search_points"]["by"]
    band, tol = rule["band"], tols[rule["tolerance"]]
    xa, xb = a[by].to_numpy(float), b[by].to_numpy(float)
    ia, ib = _matches(xa, xb)
    labels = [f"{where}, {by}={x:.10g}" for x in xa[ia]]
    key = [*spec["key"], by]
    out = _compare_matched(name, a.iloc[ia], b.iloc[ib], labels, key, spec, tols)
    for side, df, x, idx, other in (("committed", a, xa, ia, b), ("fresh", b, xb, ib, a)):
        for i in np.setdiff1d(np.arange(len(df)), idx):
            why = path_failure(band_of(df.iloc[[i]], band), x[i], band_of(other, band), other[by], tol)
            if why:
                out.append(
                    f"{name}: series {s!r}, point {where}, {by}={x[i]:.10g}: point only in the {side} "
                    f"search, {band['value']} {df[band['value']].iloc[i]:.10g}: {why} (search path, {tol})"
                )
    return out


def _matches(xa: np.ndarray, xb: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Indices of the points of two sorted abscissae that coincide to :data:`ROUND_OFF`."""
    ia, ib = [], []
    j = 0
    for i, x in enumerate(xa):
        while j < len(xb) and xb[j] < x and not np.isclose(xb[j], x, rtol=ROUND_OFF, atol=0.0):
            j += 1
        if j < len(xb) and np.isclose(xb[j], x, rtol=ROUND_OFF, atol=0.0):
            ia.append(i)
            ib.append(j)
            j += 1
    return np.array(ia, dtype=int), np.array(ib, dtype=int)

"""Reproduction check: the published files of a committed tree against a freshly built one.

Published files are the report(s), the table of every figure (``figures/data/*.csv``) and
the README previews (``docs/figures/*.png``).  The committed side is ``HEAD`` of the
checkout (:func:`check_head`, through :mod:`~nes_repro.pipeline.reproduction_git`), so
that a build made in place does not compare with itself; :func:`check_trees` compares two
plain directories.  What is compared and how closely is stated once in
``config/reproduction.yaml``:

* reports (:mod:`~nes_repro.pipeline.reproduction_reports`): words, marks and the count of
  numbers of each line exactly, counts exactly, other numbers within the printed digits,
  the band of their point and a relative tolerance;
* tables (:mod:`~nes_repro.pipeline.reproduction_tables`): the same columns and rows;
  non-numeric columns and flags exactly; each numeric column by the rule of its quantity:
  a scalar tolerance, a simulated limit with its band (one search-grid cell), or a column
  that moves with its limit; a tolerance is given as a number or as a key of
  ``config/config.yaml`` (``*_from`` times ``factor``) so that a search tolerance is
  written once;
* previews: each committed preview records the hash of the table and the figure code it
  was drawn from (for a design map, ``design_map_<system>.png``, the map code
  :func:`nes_repro.design.report_map.map_code`), which must be those of the committed
  tree (so a preview is as reproduced as its table); a fresh preview of the same hash
  must match its pixels within an RMS of ``previews.rms``.

Every difference is one line naming the file, the series or claim, the point, the
committed and the fresh value and the rule.
"""

from __future__ import annotations

import fnmatch
import math
import re
import subprocess
import tempfile
from collections.abc import Callable
from pathlib import Path

import numpy as np
import yaml

from nes_repro.design.report_map import PREVIEW_PREFIX, map_source_hash
from nes_repro.figures._style import SOURCE_KEY, source_hash
from nes_repro.pipeline.reproduction_bands import Follows, LimitBand, band_failures
from nes_repro.pipeline.reproduction_git import NotACheckout, export_head, head_commit
from nes_repro.pipeline.reproduction_reports import ReportRule, compare_report, compare_text
from nes_repro.pipeline.reproduction_tables import MAX_LINES_PER_FILE, Tolerance, compare_table, read_table

__all__ = [
    "MAX_LINES_PER_FILE",
    "Follows",
    "LimitBand",
    "NotACheckout",
    "ReportRule",
    "Tolerance",
    "band_failures",
    "check_head",
    "check_trees",
    "compare_preview",
    "compare_report",
    "compare_table",
    "compare_text",
    "head_commit",
    "load_config",
    "read_table",
]

TABLES = "figures/data/*.csv"
#: Code the committed previews are hashed with, read from the committed side too.
CODE = "src/nes_repro"


# ----------------------------------------------------------------------------- config
def _dotted(cfg: dict, key: str) -> float:
    if key.startswith("design_map.search."):
        # a search option of the design map's simulated cells: the library's MAP_OPTIONS
        # and LimitSettings with the config's overrides
        from nes_repro.design.options import DesignOptions
        from nes_repro.design.placement import map_options

        field = key.split(".", 2)[2]
        opts = map_options(cfg.get("design_map", {}).get("search", {}))
        if field in opts:
            return float(opts[field])
        try:
            return float(getattr(DesignOptions.from_mapping(opts).settings(), field))
        except AttributeError:
            raise ValueError(
                f"reproduction config: {key!r} is not a search option of the design map"
            ) from None
    if key.startswith("search."):
        # a limit-search setting: the config holds only overrides of the library's defaults
        from nes_repro.pipeline.settings import search_settings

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


def _value(spec: dict, t: str, pipeline_cfg: dict, default: float = 0.0) -> float:
    """``spec[t]``, or ``factor`` times the pipeline-config value named by ``spec[t_from]``."""
    if f"{t}_from" in spec:
        return float(spec.get("factor", 1.0)) * _dotted(pipeline_cfg, spec[f"{t}_from"])
    return float(spec.get(t, default))


def _reason(what: str, spec: dict) -> str:
    if not str(spec.get("reason", "")).strip():
        raise ValueError(f"reproduction config: {what} states no reason")
    return " ".join(str(spec["reason"]).split())


def _tolerance(name: str, spec: dict, pipe: dict) -> Tolerance | LimitBand | Follows:
    reason = _reason(f"tolerance {name!r}", spec)
    kind = spec.get("kind", "scalar")
    if kind == "band":
        cell = _value(spec, "cell", pipe)
        if not cell > 0:
            raise ValueError(f"reproduction config: band tolerance {name!r} has no cell")
        zone = float(spec.get("zone_cells", 1.0))
        if not zone >= 1:
            raise ValueError(f"reproduction config: band tolerance {name!r}: zone_cells must be >= 1")
        slack, ro = float(spec.get("slack", 0.0)), float(spec.get("roundoff_cells", 1.0))
        return LimitBand(name, cell, float(spec.get("offset", 0.0)), reason, zone, slack, ro)
    rtol, atol = _value(spec, "rtol", pipe), _value(spec, "atol", pipe)
    if kind == "follows":
        return Follows(name, float(spec.get("offset", 0.0)), rtol, atol, reason)
    if kind != "scalar":
        raise ValueError(f"reproduction config: tolerance {name!r} has an unknown kind {kind!r}")
    return Tolerance(name, rtol, atol, reason)


_KINDS = {"band": LimitBand, "follows": Follows, "columns": Tolerance}


def _check_table_spec(name: str, spec: dict, tols: dict) -> None:
    """Every rule names a tolerance of its kind; exclusions and search points state reasons."""
    for rule in spec.get("quantities", []):
        kind = "band" if "band" in rule else "follows" if "follows" in rule else "columns"
        tol = tols.get(rule["tolerance"])
        if not isinstance(tol, _KINDS[kind]):
            raise ValueError(
                f"reproduction config: table {name!r}: a {kind} rule names no {_KINDS[kind].__name__} "
                f"tolerance {rule['tolerance']!r}"
            )
    for extra in ("not_compared", "search_points"):
        if extra in spec:
            _reason(f"table {name!r}: {extra}", spec[extra])
    sp = spec.get("search_points")
    banded = [r.get("series", [sp["series"]]) for r in spec["quantities"] if "band" in r] if sp else []
    if sp and not any(sp["series"] in s for s in banded):
        raise ValueError(f"reproduction config: table {name!r}: its search points have no band rule")


def _report_rule(spec: dict, pipe: dict) -> ReportRule:
    counts, exact = spec.get("counts", {}), spec.get("exact_lines", {})
    if counts:
        _reason("reports: counts", counts)
    if exact:
        _reason("reports: exact_lines", exact)
    moves = spec.get("status_moves") or {}
    if moves:
        _reason("reports: status_moves", moves)
    return ReportRule(
        digits=int(spec["digits"]),
        rtol=_value(spec, "rtol", pipe),
        counts=tuple(re.compile(p) for p in counts.get("patterns", [])),
        exact_lines=tuple(exact.get("containing", [])),
        reason=_reason("reports", spec),
        status_moves=bool(moves.get("allowed", False)),
    )


def load_config(path: str | Path, pipeline_config: str | Path) -> dict:
    """Read the check's config; tolerances resolved against the pipeline config.

    Returns
    -------
    dict
        ``reports`` (``files`` and ``rule``, a :class:`ReportRule`), ``previews``
        (``pattern``, ``rms``, ``reason``), ``tolerances`` (name -> :class:`Tolerance`,
        :class:`LimitBand` or :class:`Follows`) and ``tables`` (name -> spec).
    """
    raw = yaml.safe_load(Path(path).read_text())
    pipe = yaml.safe_load(Path(pipeline_config).read_text())
    tols = {k: _tolerance(k, v, pipe) for k, v in raw["tolerances"].items()}
    for name, spec in raw["tables"].items():
        _check_table_spec(name, spec, tols)
    reports = {"files": list(raw["reports"]["files"]), "rule": _report_rule(raw["reports"], pipe)}
    return {"reports": reports, "previews": raw["previews"], "tolerances": tols, "tables": raw["tables"]}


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
    pkg = committed / CODE
    try:
        if name.startswith(PREVIEW_PREFIX):
            expected, code = map_source_hash(table, pkg), "map code"
        else:
            expected, code = source_hash(name, table, pkg / "figures"), "figure code"
    except (OSError, SyntaxError, ImportError) as exc:  # a committed tree whose code is broken
        return [f"{rel}: the committed code that draws it cannot be read: {exc}"]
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


def _pair(committed: Path, fresh: Path, pattern: str, fresh_only: bool = True) -> tuple[list[str], list[str]]:
    """Files on both sides, and one line per file on one side only, for one pattern.

    ``fresh_only``: a fresh file that is not committed is a difference (a report is
    compared only where it is committed).
    """
    a = _published(committed, pattern)
    lost = sorted(f for f in a if not (committed / f).is_file())  # tracked, deleted from the tree
    a -= set(lost)
    b = {str(p.relative_to(fresh)) for p in fresh.glob(pattern) if p.is_file()}
    lines = [f"{f}: tracked by git but missing from the committed tree (not compared)" for f in lost]
    lines += [f"{f}: committed but not produced by the fresh run" for f in sorted(a - b)]
    if fresh_only:
        lines += [f"{f}: produced by the fresh run but not committed" for f in sorted(b - a)]
    return sorted(a & b), lines


def _guarded(rel: str, compare: Callable[[], list[str]]) -> list[str]:
    """A file that cannot be read or parsed is one difference line, not a traceback."""
    try:
        return compare()
    except (OSError, ValueError) as exc:  # UnicodeDecodeError, pandas' parser errors, PIL's
        first = str(exc).strip().splitlines()
        return [f"{rel}: cannot be read ({type(exc).__name__}: {first[0] if first else 'no detail'})"]
    except KeyError as exc:  # a column config/reproduction.yaml names, missing from the table
        return [f"{rel}: has no column {exc} (named by config/reproduction.yaml or expected of the table)"]


def _table_lines(rel: str, committed: Path, fresh: Path, cfg: dict) -> list[str]:
    name = Path(rel).stem
    if name not in cfg["tables"]:
        return [f"{rel}: no entry in the reproduction config (key and tolerances)"]
    a, b = read_table(committed / rel), read_table(fresh / rel)
    return compare_table(rel, a, b, cfg["tables"][name], cfg["tolerances"])


def check_trees(committed: Path, fresh: Path, cfg: dict) -> tuple[list[str], int]:
    """Every difference between the published files of two directories, and the files compared.

    ``committed`` is read as it is (its files tracked by git, if it is a checkout): see
    :func:`check_head` for the committed side of a checkout.  A report of
    ``cfg["reports"]["files"]`` is compared where it is committed; every table and preview
    is compared, and one present on one side only is a difference.
    """
    out: list[str] = []
    n = 0
    rule = cfg["reports"]["rule"]
    for rel in cfg["reports"]["files"]:
        files, lines = _pair(committed, fresh, rel, fresh_only=False)
        out += lines
        n += len(files) + len(lines)
        for f in files:
            out += _guarded(
                f, lambda f=f: compare_report(f, (committed / f).read_text(), (fresh / f).read_text(), rule)
            )
    rms = float(cfg["previews"]["rms"])
    kinds: list[tuple[str, Callable[[str], list[str]]]] = [
        (TABLES, lambda f: _table_lines(f, committed, fresh, cfg)),
        (cfg["previews"]["pattern"], lambda f: compare_preview(f, committed, fresh, rms)),
    ]
    for pattern, compare in kinds:
        files, lines = _pair(committed, fresh, pattern)
        out += lines
        n += len(files)
        for f in files:
            out += _guarded(f, lambda f=f, compare=compare: compare(f))
    return out, n


def _roots(cfg: dict) -> list[str]:
    """What the check reads on the committed side: published files and the previews' code."""
    dirs = {str(Path(p).parent) for p in (TABLES, cfg["previews"]["pattern"])}
    return [*cfg["reports"]["files"], *sorted(dirs), CODE]


def check_head(repo: Path, fresh: Path, config: Path | None = None) -> tuple[list[str], int]:
    """The published files of ``HEAD`` of the checkout ``repo`` against the tree ``fresh``.

    The committed published files, and the figure and map code their previews are hashed
    with, are read from ``HEAD``'s blobs, not from the working tree, which a build in place
    has overwritten.  The check's rules (``config``, default ``repo/config/reproduction.yaml``,
    and the pipeline config its tolerances refer to) are read from the working tree, as is
    the code that applies them.

    Raises
    ------
    NotACheckout
        If ``repo`` is not the top of a git checkout with a commit.
    ValueError, OSError
        If the check's config cannot be read or is invalid.
    """
    head_commit(repo)
    cfg = load_config(config or repo / "config" / "reproduction.yaml", repo / "config" / "config.yaml")
    with tempfile.TemporaryDirectory(prefix="nes-repro-head-") as tmp:
        lost = export_head(repo, Path(tmp), _roots(cfg))
        diffs, n = check_trees(Path(tmp), fresh, cfg)
    return lost + diffs, n

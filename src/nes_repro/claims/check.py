"""The gate of ``nes-repro check-claims``: a run's claims file against the registry.

A claims file passes when

1. every claim of the registry (``config/claims.yaml``; ``config/claims_atlas.yaml`` for
   an atlas claims file) is in it exactly once, and no other id is;
2. every claim is evaluated, or "not evaluated here" with its reason where the
   configuration that ran cannot decide it (below);
3. every verdict equals the *registry's* expected verdict for that configuration
   (:func:`nes_repro.claims.report.expected_for`), never the one the file records; with a
   reference file, the reference's verdict instead, for the claims evaluated in both;
4. its record of the configuration agrees with the shipped configuration files: with no
   key recorded as changed, the hash is the shipped profile's; for a changed key, the
   recorded shipped value is the files' (else the file was made from other configuration
   files, or edited).

Each failure is one line naming the claim (or ``configuration``) and what is wrong.

Which configurations may leave which claims unevaluated
-------------------------------------------------------
A paper claims file (``results/claims.json``) records the configuration it was evaluated
with: ``config`` = ``profile``, ``hash``, ``changed``
(:func:`nes_repro.claims.run_config.describe_config`).

* A shipped configuration as shipped (``changed`` empty, and the hash that of
  ``config/config.yaml``, with ``config/quick.yaml`` merged for ``quick``) evaluates every
  claim: a "not evaluated" there fails.  This holds for the quick profile too: it only
  coarsens grids (4 simulated mu, 60 analytic mu, coarser Figs. 1, 7, 8, atlas and design
  map) and keeps every eps of Fig. 6, every Theta of Fig. 4, the claims data and the eps
  of the exponent fits, so no measure lacks its data; its expected verdicts are the
  registry's ``expected_verdict_quick`` where one is recorded.
* A configuration that differs from its profile (``changed`` not empty) may leave a
  claim "not evaluated" (:class:`nes_repro.claims.registry.NotEvaluated`), with a
  non-empty ``reason``; a reason that names a configuration key (``(fig06.eps)``) must
  name one that the run changed.
* A file without a configuration record is checked against the ``full`` expectations and
  may leave no claim unevaluated (and fails for the missing record).
* An atlas claims file (``results/atlas/claims.json``, a list) records no configuration:
  every atlas claim is always evaluated (a measuring error gives ``not_reproduced``), and
  is checked against the registry's ``expected_verdict`` (that of the full atlas).

Malformed input (unreadable, not UTF-8, not JSON, a wrong top-level type, an entry
without ``id`` or ``verdict``, a field of the wrong type) raises :class:`ParameterError`
naming the file, so the command exits with status 2 and one line, never a traceback.
"""

from __future__ import annotations

import json
import re
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from nes_repro.claims.atlas import load_atlas_registry
from nes_repro.claims.pointwise import VERDICTS
from nes_repro.claims.report import NOT_EVALUATED, PROFILES, expected_for, load_registry
from nes_repro.claims.run_config import config_hash, flatten, shipped_configs
from nes_repro.model.errors import ParameterError
from nes_repro.model.user_files import read_user_text

__all__ = ["ClaimEntry", "ClaimsFile", "CheckResult", "RunRecord", "read_claims_file", "check_claims"]

#: The largest claims file read (the full build writes about 0.7 MB).
MAX_CLAIMS_BYTES = 20_000_000

REGISTRY = {"paper": "claims.yaml", "atlas": "claims_atlas.yaml"}
KIND = {"paper": "a paper", "atlas": "an atlas"}


@dataclass(frozen=True)
class ClaimEntry:
    """What the gate reads of one claim of a claims file."""

    id: str
    verdict: str
    reason: str | None = None
    expected: str | None = None
    summary: str | None = None


@dataclass(frozen=True)
class RunRecord:
    """The configuration a paper claims file records (``config`` and the top-level ``profile``)."""

    profile: str
    hash: str
    changed: Mapping[str, Mapping[str, Any]]
    top_profile: str | None = None


@dataclass(frozen=True)
class ClaimsFile:
    """A claims file as read: ``kind`` is ``"paper"`` (an object) or ``"atlas"`` (a list)."""

    path: str
    kind: str
    entries: tuple[ClaimEntry, ...]
    config: RunRecord | None = None


@dataclass(frozen=True)
class CheckResult:
    """Outcome of :func:`check_claims`.

    Attributes
    ----------
    passed : int
        Claims present once, evaluated, with the expected (or the reference's) verdict.
    failures : tuple of str
        One line per failure: ``"<claim id>: <what is wrong>"`` or ``"configuration: ..."``.
    not_evaluated : int
        Claims not evaluated where the configuration allows it (not failures).
    not_compared : int
        With a reference: claims evaluated here but absent from, or not evaluated in, it.
    """

    passed: int
    failures: tuple[str, ...]
    not_evaluated: int = 0
    not_compared: int = 0

    def summary(self) -> str:
        """``claims: N passed, M failed`` (the line CI reads), then what was not judged."""
        tail = f", {self.not_evaluated} not evaluated here" if self.not_evaluated else ""
        if self.not_compared:
            tail += f", {self.not_compared} not evaluated in the reference"
        return f"claims: {self.passed} passed, {len(self.failures)} failed{tail}"


def _type(x: Any) -> str:
    """The JSON name of a value's type, for a message."""
    names = {dict: "an object", list: "an array", str: "a string", bool: "a boolean", type(None): "null"}
    return names.get(type(x), "a number" if isinstance(x, (int, float)) else type(x).__name__)


def _read_json(path: str | Path) -> Any:
    text = read_user_text(path, "claims file", MAX_CLAIMS_BYTES)
    try:
        return json.loads(text)
    except json.JSONDecodeError as err:
        what = f"{err.msg} at line {err.lineno}, column {err.colno}"
        raise ParameterError(f"{path}: not JSON ({what})") from None
    except RecursionError:
        raise ParameterError(f"{path}: not a claims file (JSON nested too deeply)") from None


def _entry(path: str | Path, i: int, e: Any) -> ClaimEntry:
    where = f"{path}: claims[{i}]"
    if not isinstance(e, dict):
        raise ParameterError(f"{where} is {_type(e)}, not an object")
    cid = e.get("id")
    if not isinstance(cid, str) or not cid.strip():
        raise ParameterError(f"{where} has no 'id' string")
    where = f"{where} ({cid})"
    if "verdict" not in e:
        raise ParameterError(f"{where} has no 'verdict'")
    # null stands for absent in the optional fields (a reason that is null is no reason)
    for k in ("verdict", "reason", "expected_verdict", "summary"):
        if (k == "verdict" or e.get(k) is not None) and not isinstance(e.get(k), str):
            raise ParameterError(f"{where}: '{k}' is {_type(e.get(k))}, not a string")
    return ClaimEntry(cid, e["verdict"], e.get("reason"), e.get("expected_verdict"), e.get("summary"))


def _run_record(path: str | Path, doc: dict[str, Any]) -> RunRecord | None:
    cfg = doc.get("config")
    if cfg is None:
        return None
    if not isinstance(cfg, dict):
        raise ParameterError(f"{path}: 'config' is {_type(cfg)}, not an object")
    fields = (("profile", str, "a string"), ("hash", str, "a string"), ("changed", dict, "an object"))
    for key, typ, name in fields:
        if not isinstance(cfg.get(key), typ):
            got = "missing" if key not in cfg else _type(cfg[key])
            raise ParameterError(f"{path}: config.{key} is {got}, not {name}")
    for key, v in cfg["changed"].items():
        if not isinstance(v, dict) or not {"run", "shipped"} <= v.keys():
            raise ParameterError(f"{path}: config.changed[{key!r}] is not an object with 'run' and 'shipped'")
    top = doc.get("profile")
    if top is not None and not isinstance(top, str):
        raise ParameterError(f"{path}: 'profile' is {_type(top)}, not a string")
    return RunRecord(cfg["profile"], cfg["hash"], cfg["changed"], top)


def read_claims_file(path: str | Path) -> ClaimsFile:
    """Read and type-check a claims file; any defect of form raises :class:`ParameterError`.

    A paper claims file is an object with a ``claims`` list (``results/claims.json``,
    :func:`nes_repro.claims.report.write_report`), an atlas claims file a list
    (:func:`nes_repro.claims.atlas.write_atlas_report`); each entry an object with an
    ``id`` and a ``verdict`` string (``reason``, ``expected_verdict``, ``summary``: strings
    where present).
    """
    doc = _read_json(path)
    if isinstance(doc, list):
        kind, raw, config = "atlas", doc, None
    elif isinstance(doc, dict):
        raw = doc.get("claims")
        if not isinstance(raw, list):
            got = "missing" if "claims" not in doc else _type(raw)
            raise ParameterError(f"{path}: not a claims file: its 'claims' is {got}, not a list")
        kind, config = "paper", _run_record(path, doc)
    else:
        raise ParameterError(
            f"{path}: not a claims file: the top level is {_type(doc)}, "
            "not an object with a 'claims' list (nor the atlas's list of claims)"
        )
    entries = tuple(_entry(path, i, e) for i, e in enumerate(raw))
    return ClaimsFile(str(path), kind, entries, config)


@dataclass(frozen=True)
class _Setting:
    """What the configuration that ran allows: its profile, and the keys it changed."""

    profile: str
    changed: frozenset[str]  # empty: every claim must be evaluated, for the reason why_all gives
    keys: frozenset[str]  # every key of the profile, those a not-evaluated reason may name
    why_all: str


def _setting(run: ClaimsFile, config_dir: Path) -> tuple[_Setting, list[str]]:
    """The run's setting and the failures of its configuration record (``configuration: ...``)."""
    if run.kind == "atlas":
        why = "an atlas claim is always evaluated (a measuring error gives not_reproduced)"
        return _Setting("full", frozenset(), frozenset(), why), []
    cfg = run.config
    if cfg is None:
        why = "the file records no configuration that could leave a claim undecided"
        return _Setting("full", frozenset(), frozenset(), why), [
            "configuration: the file records none (no 'config'), so neither its profile's "
            "expected verdicts nor its unevaluated claims can be told; checked as `full`"
        ]
    bad, profile = [], cfg.profile
    if profile not in PROFILES:
        bad.append(f"configuration: profile {profile!r} not one of {', '.join(PROFILES)}; checked as `full`")
        profile = "full"
    if cfg.top_profile not in (None, cfg.profile):
        bad.append(f"configuration: 'profile' {cfg.top_profile!r} beside config.profile {cfg.profile!r}")
    shipped = _shipped(config_dir)[profile]
    bad += _record_problems(cfg, profile, shipped, config_dir)
    why = f"the shipped `{profile}` configuration evaluates every claim"
    return _Setting(profile, frozenset(cfg.changed), frozenset(flatten(shipped)), why), bad


def _shipped(config_dir: Path) -> dict[str, dict[str, Any]]:
    files = [config_dir / "config.yaml", config_dir / "quick.yaml"]
    for f in files:
        if not f.is_file():
            raise ParameterError(f"shipped configuration {f} does not exist (see --config-dir)")
    return shipped_configs(*files)


def _record_problems(cfg: RunRecord, profile: str, shipped: Mapping[str, Any], config_dir: Path) -> list[str]:
    """Does the record agree with the shipped files?  A disagreement means the file was made
    from other configuration files (a stale file) or was edited."""
    want, flat, bad = config_hash(shipped), flatten(shipped), []
    if not cfg.changed and cfg.hash != want:
        bad.append(
            f"configuration: hash {cfg.hash!r} is not the shipped `{profile}` configuration's "
            f"({want!r}), yet no key is recorded as changed (made from other configuration files?)"
        )
    if cfg.changed and cfg.hash == want:
        n = len(cfg.changed)
        bad.append(f"configuration: {n} key(s) recorded as changed, yet the hash is the shipped one")
    stale = [k for k, v in cfg.changed.items() if v["shipped"] != flat.get(k)]
    if stale:
        bad.append(
            f"configuration: the shipped values recorded for {', '.join(stale)} are not those of "
            f"{config_dir}/ (made from other configuration files?)"
        )
    return bad


def _named_keys(reason: str, keys: frozenset[str]) -> list[str]:
    """The configuration keys a reason names (``fig06.eps`` in "... (fig06.eps)")."""
    return sorted(k for k in keys if "." in k and re.search(rf"(?<![\w.]){re.escape(k)}(?![\w.])", reason))


def _unevaluated_problem(e: ClaimEntry, s: _Setting) -> str | None:
    """Why a "not evaluated" claim fails, or ``None`` where the configuration allows it."""
    if not (e.reason or "").strip():
        return "not evaluated, without a reason"
    if not s.changed:
        return f"not evaluated ({e.reason}), but {s.why_all}"
    named = _named_keys(e.reason, s.keys)
    if named and not any(c == k or c.startswith(k + ".") for k in named for c in s.changed):
        keys = ", ".join(named)
        return f"not evaluated for {keys}, which this configuration leaves as shipped ({e.reason})"
    return None


def _judge(
    e: ClaimEntry, c: Mapping[str, Any], s: _Setting, ref: Mapping[str, ClaimEntry] | None
) -> tuple[str, list[str]]:
    """``(status, problems)`` of one claim present once; status ``passed``,
    ``not_evaluated`` (allowed), ``not_compared`` (not in the reference) or ``failed``."""
    want = expected_for(dict(c), s.profile)
    bad = []
    if e.expected is not None and e.expected != want:
        bad.append(f"the file records expected_verdict {e.expected!r}, the registry {want!r}")
    if e.verdict == NOT_EVALUATED:
        why = _unevaluated_problem(e, s)
        return ("failed", [why, *bad]) if why else ("failed" if bad else "not_evaluated", bad)
    if e.verdict not in VERDICTS:
        allowed = ", ".join((*VERDICTS, NOT_EVALUATED))
        return "failed", [f"verdict {e.verdict!r} is not one of {allowed}", *bad]
    what = "the registry expects"
    if ref is not None:
        other = ref.get(e.id)
        if other is None or other.verdict not in VERDICTS:
            return ("failed" if bad else "not_compared"), bad
        want, what = other.verdict, "the reference has"
    if e.verdict != want:
        bad.insert(0, f"verdict {e.verdict!r}, {what} {want!r}" + (f" ({e.summary})" if e.summary else ""))
    return ("failed" if bad else "passed"), bad


def _by_id(f: ClaimsFile) -> dict[str, list[ClaimEntry]]:
    out: dict[str, list[ClaimEntry]] = {}
    for e in f.entries:
        out.setdefault(e.id, []).append(e)
    return out


def _registry(kind: str, config_dir: Path) -> tuple[Path, list[dict[str, Any]]]:
    path = config_dir / REGISTRY[kind]
    if not path.is_file():
        raise ParameterError(f"registry {path} does not exist (see --config-dir)")
    return path, load_atlas_registry(path) if kind == "atlas" else load_registry(path)["claims"]


def _reference(path: str | Path, kind: str) -> tuple[dict[str, ClaimEntry], list[str]]:
    ref = read_claims_file(path)
    if ref.kind != kind:
        raise ParameterError(f"{path}: {KIND[ref.kind]} claims file, not {KIND[kind]} one as checked")
    groups = _by_id(ref)
    bad = [f"{i}: present {len(g)} times in the reference {path}" for i, g in groups.items() if len(g) > 1]
    return {i: g[0] for i, g in groups.items() if len(g) == 1}, bad


def check_claims(
    path: str | Path, reference: str | Path | None = None, config_dir: str | Path = "config"
) -> CheckResult:
    """Check a claims file against the registry in ``config_dir`` (module docstring).

    ``reference`` (another claims file of the same kind) replaces the registry's expected
    verdicts by its own for the claims evaluated in both; the other checks stay.  Raises
    :class:`ParameterError` for a malformed file or a missing registry.
    """
    config_dir = Path(config_dir)
    run = read_claims_file(path)
    ref, failures = _reference(reference, run.kind) if reference is not None else (None, [])
    reg_path, registry = _registry(run.kind, config_dir)
    setting, bad = _setting(run, config_dir)
    failures = bad + failures
    groups, counts = _by_id(run), {"passed": 0, "not_evaluated": 0, "not_compared": 0, "failed": 0}
    for c in registry:
        got = groups.get(c["id"], [])
        if len(got) != 1:
            verdicts = ", ".join(e.verdict for e in got)
            what = f"present {len(got)} times ({verdicts})" if got else "missing from the file"
            failures.append(f"{c['id']}: {what}")
            continue
        status, problems = _judge(got[0], c, setting, ref)
        counts[status] += 1
        if problems:
            failures.append(f"{c['id']}: {'; '.join(problems)}")
    known = {c["id"] for c in registry}
    failures += [f"{i}: not a claim of {reg_path} (unknown id)" for i in groups if i not in known]
    return CheckResult(counts["passed"], tuple(failures), counts["not_evaluated"], counts["not_compared"])

"""The configuration a report was made with, described against the shipped ones.

A report names its configuration: the base profile it is nearest to (``full`` =
``config/config.yaml``, ``quick`` = that file with ``config/quick.yaml`` merged on top), the
files merged, a hash of the configuration, and every key whose value differs from the base.
"""

from __future__ import annotations

import copy
import hashlib
import json
from collections.abc import Mapping, Sequence
from pathlib import Path, PurePath
from typing import Any

import yaml

__all__ = ["config_hash", "deep_merge", "describe_config", "flatten", "shipped_configs", "shown_files"]


def deep_merge(base: Mapping[str, Any], over: Mapping[str, Any]) -> dict[str, Any]:
    """``over`` merged into a copy of ``base`` key by key, as Snakemake merges config files."""
    out = copy.deepcopy(dict(base))
    for k, v in over.items():
        out[k] = deep_merge(out[k], v) if isinstance(v, Mapping) and isinstance(out.get(k), Mapping) else v
    return out


def flatten(cfg: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    """``{"fig06.eps": [...], "fig06.search.rtol": 0.001, ...}``: the leaves, dotted keys."""
    out: dict[str, Any] = {}
    for k, v in cfg.items():
        key = f"{prefix}{k}"
        if isinstance(v, Mapping) and v:
            out |= flatten(v, key + ".")
        else:
            out[key] = v
    return out


def config_hash(cfg: Mapping[str, Any]) -> str:
    """First 12 hex digits of the SHA-256 of the configuration as sorted-key JSON."""
    text = json.dumps(cfg, sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:12]


def shipped_configs(full_path: str | Path, quick_path: str | Path) -> dict[str, dict[str, Any]]:
    """``{"full": config.yaml, "quick": config.yaml + quick.yaml}`` as shipped."""
    full = yaml.safe_load(Path(full_path).read_text())
    quick = deep_merge(full, yaml.safe_load(Path(quick_path).read_text()) or {})
    return {"full": full, "quick": quick}


def _diff(run: Mapping[str, Any], base: Mapping[str, Any]) -> dict[str, dict[str, Any]]:
    a, b = flatten(run), flatten(base)
    return {
        k: {"run": a.get(k), "shipped": b.get(k)} for k in sorted(a.keys() | b.keys()) if a.get(k) != b.get(k)
    }


def shown_files(files: Sequence[str], root: str | Path) -> list[str]:
    """Config files as a report names them: relative to ``root`` when inside it, else by
    their name only (the report must not depend on where the tree is checked out);
    repeated files once, in their first place."""
    out = []
    for f in files:
        p = Path(f)
        if p.is_absolute():
            try:
                p = p.resolve().relative_to(Path(root).resolve())
            except ValueError:
                p = PurePath(p.name)
        out.append(p.as_posix())
    return list(dict.fromkeys(out))


def describe_config(
    cfg: Mapping[str, Any], shipped: Mapping[str, Mapping[str, Any]], files: Sequence[str]
) -> dict[str, Any]:
    """Describe the configuration that ran.

    Returns
    -------
    dict
        ``profile`` (the shipped configuration with the fewest differing keys, ``full`` on a
        tie), ``files`` (the config files merged, in order, as given: see :func:`shown_files`),
        ``hash`` (:func:`config_hash`),
        ``changed`` (dotted key -> ``{"run": value, "shipped": value}`` against that profile).
    """
    diffs = {name: _diff(cfg, base) for name, base in shipped.items()}
    profile = min(diffs, key=lambda n: (len(diffs[n]), n != "full"))
    return {
        "profile": profile,
        "files": list(files),
        "hash": config_hash(cfg),
        "changed": diffs[profile],
    }

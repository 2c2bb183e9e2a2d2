"""Glue between a pipeline configuration (config/config.yaml) and the library.

The library never imports Snakemake; ``workflow/scripts/*.py`` parse the snakemake object
and call these helpers.  Everything here is a plain function of the config dict.
"""

from __future__ import annotations

import json
from typing import Any

import xarray as xr

from nes_repro.model.errors import ParameterError
from nes_repro.model.structure import NES, PrimaryStructure
from nes_repro.model.wing import WingParameters, wing_nes, wing_primary
from nes_repro.theory.reduction import ModalReduction, hopf_point, reduce_system

__all__ = [
    "pick",
    "wing_from_config",
    "nes_from_config",
    "reduction_from_config",
    "model_coefficients",
]


def pick(config: dict[str, Any], *keys: str) -> str:
    """The part of ``config`` a rule reads, as canonical JSON (a rule's ``params``).

    Parameters
    ----------
    config : dict
        The whole pipeline config.
    *keys : str
        Dotted paths (``"fig06.eps"``) or whole sections (``"wing"``). A missing key is
        left out (the rule's script then fails on it by name), so an optional section
        costs nothing.

    Returns
    -------
    str
        ``json.dumps`` of the nested sub-config with sorted keys: Snakemake reruns a rule
        exactly when one of the values it reads changes.
    """
    out: dict[str, Any] = {}
    for key in keys:
        *parents, leaf = key.split(".")
        src, dst = config, out
        for k in parents:
            src = src.get(k, {}) if isinstance(src, dict) else {}
            dst = dst.setdefault(k, {})
        if isinstance(src, dict) and leaf in src:
            dst[leaf] = src[leaf]
    return json.dumps(out, sort_keys=True)


def wing_from_config(cfg: dict[str, Any], xi_x: float = 0.0, xi_phi: float = 0.0) -> PrimaryStructure:
    """The wing of ``cfg["wing"]`` (eq:airfoilpar), optionally with primary cubic terms."""
    return wing_primary(WingParameters(**cfg["wing"], xi_x=xi_x, xi_phi=xi_phi))


def nes_from_config(cfg: dict[str, Any], eps: float, zeta_h: float, xi_h: float | None = None) -> NES:
    """The NES of ``cfg["nes"]`` (eq:NESpar) with the given eps and zeta_h."""
    n = cfg["nes"]
    return wing_nes(
        eps,
        zeta_h,
        xi_h=n["xi_h"] if xi_h is None else xi_h,
        m_h=n["m_h"],
        delta=n["delta"],
        coupling=n["coupling"],
    )


def reduction_from_config(
    cfg: dict[str, Any],
    eps: float,
    zeta_h: float,
    xi_h: float | None = None,
    xi_x: float = 0.0,
    xi_phi: float = 0.0,
) -> ModalReduction:
    """Wing + NES of the config reduced at its Hopf point."""
    primary = wing_from_config(cfg, xi_x, xi_phi)
    return reduce_system(primary, nes_from_config(cfg, eps, zeta_h, xi_h), hopf_point(primary))


def model_coefficients(model: xr.Dataset, cfg: dict[str, Any]) -> tuple[complex, complex, float, float]:
    """``(a, b, omega, alpha)`` from the model intermediate (alpha = xi_h/omega^2, eq:parammualp)."""
    omega = float(model.omega)
    a = complex(float(model.a_re), float(model.a_im))
    b = complex(float(model.b_re), float(model.b_im))
    return a, b, omega, cfg["nes"]["xi_h"] / omega**2


def search_settings(search: dict, system: str):
    """:class:`~nes_repro.simulate.limit_search.LimitSettings` of a config ``search`` block.

    The block holds only what differs from the library's defaults: fields of
    ``LimitSettings`` common to both systems, and per-system fields under ``slow:`` and
    ``full:`` (e.g. ``dt``); every other field keeps its default
    (:meth:`LimitSettings.for_system`).
    """
    from nes_repro.simulate.limit_search import LimitSettings

    common = {k: v for k, v in search.items() if k not in ("slow", "full")}
    return LimitSettings.for_system(system, **common, **search.get(system, {}))


_JSON_TYPES = {"float": "number", "int": "integer", "bool": "boolean", "str": "string"}


def search_schema() -> dict[str, Any]:
    """JSON schema of the config's ``search`` block, generated from ``LimitSettings``.

    Every field of :class:`~nes_repro.simulate.limit_search.LimitSettings` is an optional
    key of the block and of its ``slow:`` / ``full:`` sub-blocks, typed as its annotation
    (``float | None`` admits null); the values themselves are checked by the dataclass.
    """
    import dataclasses

    from nes_repro.simulate.limit_search import LimitSettings

    fields = {}
    for f in dataclasses.fields(LimitSettings):
        names = [t.strip() for t in str(f.type).split("|")]
        types = [_JSON_TYPES.get(t, "null" if t == "None" else "string") for t in names]
        fields[f.name] = {"type": types[0] if len(types) == 1 else types}
    per_system = {"type": "object", "additionalProperties": False, "properties": fields}
    return {
        "type": "object",
        "additionalProperties": False,
        "properties": {**fields, "slow": per_system, "full": per_system},
    }


def validate_config(config: dict[str, Any], schema: dict[str, Any]) -> None:
    """Check a merged pipeline config against ``schema`` and the search settings.

    ``schema`` is the YAML schema of ``workflow/schemas/config.schema.yaml``; its ``search``
    property is replaced by :func:`search_schema`. Both systems' ``LimitSettings`` are built,
    so a value the dataclass refuses is refused here, before any job starts.

    Raises
    ------
    ParameterError
        One line: the config path of the first offending key and what is wrong with it.
    """
    import jsonschema

    schema = {**schema, "properties": {**schema.get("properties", {}), "search": search_schema()}}
    errors = sorted(
        jsonschema.Draft202012Validator(schema).iter_errors(config),
        key=lambda e: (list(e.absolute_path), e.message),
    )
    if errors:
        e = errors[0]
        where = ".".join(str(k) for k in e.absolute_path) or "top level"
        raise ParameterError(f"config {where}: {e.message}")
    for system in ("slow", "full"):
        try:
            search_settings(config.get("search", {}), system)
        except ParameterError as exc:
            raise ParameterError(f"config search ({system}): {exc}") from None

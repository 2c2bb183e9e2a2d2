"""The configuration's validation and its search block: what needs the limit search's settings.

Kept apart from :mod:`nes_repro.pipeline.config` (the models a config describes) because
building :class:`~nes_repro.simulate.limit_search.LimitSettings` imports the engine: a job
that does not search (the analytic predictions, a figure) then imports none of it, and an
edit of the engine does not rerun it.
"""

from __future__ import annotations

from typing import Any

from nes_repro.model.errors import ParameterError

__all__ = ["search_schema", "search_settings", "validate_config"]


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

"""The YAML loader of structure files: safe, YAML 1.2 floats, no duplicate keys, no aliases."""

from __future__ import annotations

import re
from typing import Any

import yaml

from nes_repro.model.errors import ParameterError

__all__ = ["MAX_FILE_BYTES", "StructureLoader"]


#: Largest structure file read: a structure of a few dozen DOF takes a few kB; anything
#: larger is refused before it is parsed.
MAX_FILE_BYTES = 1_000_000


class StructureLoader(yaml.SafeLoader):
    """The YAML loader of structure files: a safe loader with YAML 1.2 floats (``1e-3``),
    duplicate keys and anchors / aliases refused with a :class:`ParameterError` naming the line.

    Use as ``yaml.load(text, Loader=StructureLoader)``.
    """

    def compose_node(self, parent, index):  # type: ignore[no-untyped-def]
        # aliases let a few hundred bytes expand into gigabytes (a "billion laughs" file);
        # a structure file never needs them, so the first anchor or alias is refused
        event = self.peek_event()
        if isinstance(event, yaml.AliasEvent) or getattr(event, "anchor", None) is not None:
            kind = "alias" if isinstance(event, yaml.AliasEvent) else "anchor"
            raise ParameterError(
                f"YAML {kind} {'*' if kind == 'alias' else '&'}{event.anchor} at line "
                f"{event.start_mark.line + 1}: anchors and aliases are not allowed in structure files"
            )
        return super().compose_node(parent, index)


StructureLoader.add_implicit_resolver(  # class-local copy: does not touch yaml.SafeLoader
    "tag:yaml.org,2002:float",
    re.compile(
        r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
        |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
        |[-+]?\.[0-9_]+(?:[eE][-+]?[0-9]+)?
        |[-+]?\.(?:inf|Inf|INF)
        |\.(?:nan|NaN|NAN))$""",
        re.X,
    ),
    list("-+0123456789."),
)


def _construct_mapping(loader: StructureLoader, node: yaml.MappingNode, deep: bool = False):
    seen: dict[Any, int] = {}
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=True)
        if key in seen:
            raise ParameterError(
                f"duplicate key {key!r} (lines {seen[key] + 1} and {key_node.start_mark.line + 1})"
            )
        seen[key] = key_node.start_mark.line
    return loader.construct_mapping(node, deep=deep)


StructureLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)

"""Command-line options generated from the fields of a settings dataclass.

A field that an option sets carries the option's help text (and ``choices``) in its
``metadata`` (e.g. :class:`nes_repro.simulate.limit_search.LimitSettings`); the flag is
``--`` + the field's name with ``_`` -> ``-``, the type comes from the field's annotation
and the default from the settings instance the command starts from.  The values are checked
by the dataclass itself (:func:`settings_from_options`), whose
:class:`~nes_repro.model.errors.ParameterError` is reworded to name the flags.
"""

from __future__ import annotations

import argparse
import dataclasses
import re
import types
import typing
from collections.abc import Callable, Iterable, Mapping
from typing import Any

from nes_repro.cli.common import parse_integer, parse_number
from nes_repro.model.errors import ParameterError

__all__ = [
    "add_field_options",
    "flag_of",
    "settings_from_options",
]


def flag_of(name: str) -> str:
    """The command-line flag of the field ``name``: ``--`` + ``name`` with ``_`` -> ``-``."""
    return "--" + name.replace("_", "-")


def _parser_of(annotation: Any) -> Callable[[str], Any]:
    """The ``type=`` of an option from its field's annotation (``X | None`` as ``X``)."""
    args = [a for a in typing.get_args(annotation) if a is not type(None)]
    if typing.get_origin(annotation) in (typing.Union, types.UnionType) and len(args) == 1:
        annotation = args[0]
    if annotation is float:
        return parse_number
    if annotation is int:
        return parse_integer
    if annotation is str:
        return str
    raise TypeError(f"no command-line type for a field annotated {annotation!r}")


def add_field_options(
    parser: argparse.ArgumentParser,
    settings: Any,
    names: Iterable[str],
    *,
    help_texts: Mapping[str, str] | None = None,
    deferred: Iterable[str] = (),
) -> None:
    """Add one option per field ``names`` of the dataclass instance ``settings``.

    Parameters
    ----------
    parser : argparse.ArgumentParser
    settings : dataclass instance
        The settings the command starts from: each option's default, and the ``{default}``
        of its help text (the field's ``metadata["help"]``).
    names : iterable of str
        The fields to expose, in the order of the help listing.
    help_texts : mapping, optional
        Help texts that replace the field's own (e.g. one per system).
    deferred : iterable of str
        Fields whose option defaults to ``None``: the command resolves the value after
        parsing (the help still shows the settings' value).

    Raises
    ------
    TypeError
        A field without help metadata or with a type no option parses.
    """
    fields = {f.name: f for f in dataclasses.fields(settings)}
    hints = typing.get_type_hints(type(settings))
    help_texts = dict(help_texts or {})
    deferred = set(deferred)
    for name in names:
        f = fields[name]
        if name not in help_texts and "help" not in f.metadata:
            raise TypeError(f"{type(settings).__name__}.{name} has no command-line help")
        value = getattr(settings, name)
        kw: dict[str, Any] = {
            "default": None if name in deferred else value,
            "help": help_texts.get(name, f.metadata.get("help", "")).format(default=value),
        }
        if "choices" in f.metadata:
            kw["choices"] = tuple(f.metadata["choices"])
        else:
            kw["type"] = _parser_of(hints[name])
        parser.add_argument(flag_of(name), dest=name, **kw)


def settings_from_options(
    settings: Any, args: argparse.Namespace, names: Iterable[str], **values: Any
) -> Any:
    """``settings`` with the parsed options ``names`` (and ``values``), checked by the dataclass.

    Parameters
    ----------
    settings : dataclass instance
        The settings the command starts from; an option left at ``None`` keeps its value.
    args : argparse.Namespace
    names : iterable of str
        The fields registered by :func:`add_field_options` (an absent one is skipped).
    **values
        Fields resolved by the command (they override the options).

    Returns
    -------
    dataclass instance
        ``dataclasses.replace(settings, ...)``: its ``__post_init__`` validates every field.

    Raises
    ------
    ParameterError
        The dataclass's, with each field name of ``names`` shown as its flag.
    """
    names = [n for n in names if getattr(args, n, None) is not None]
    given = {n: getattr(args, n) for n in names} | values
    try:
        return dataclasses.replace(settings, **given)
    except ParameterError as err:
        pattern = re.compile(r"(?<![\w-])(" + "|".join(map(re.escape, names)) + r")(?!\w)")
        message = pattern.sub(lambda m: flag_of(m.group(1)), str(err)) if names else str(err)
        raise ParameterError(message) from None

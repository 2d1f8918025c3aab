"""The type column of ``--help`` as Typer writes it for people: nothing after a flag, TEXT after a value.

Typer 0.29 vendors Click (``typer._click``) and draws the Rich help's type column itself, from
``display_type_rich``: every parameter gets its Python annotation in angle brackets, a flag too
(``--people <bool>``, ``--help <bool>``) although a flag takes no value, and values read ``<str>``
or ``<list[Path]>``. Its plain-text help leaves flags out (``TyperOption.get_help_record``
checks ``is_flag``); the Rich panel does not. `plain_help_types` puts back the column Typer's help
had before: nothing for a flag, the metavar when one is given, else Click's word for the type.
"""

from __future__ import annotations

import re
from typing import Any

_CLICK_WORDS = {
    "str": "TEXT", "int": "INTEGER", "float": "FLOAT", "bool": "BOOLEAN", "path": "PATH", "Path": "PATH",
    "file": "FILENAME", "directory": "DIRECTORY", "datetime": "DATETIME", "UUID": "UUID",
}
_ANNOTATION = re.compile(r"<(?P<type>.*)>(?P<more>\.\.\.)?")


def click_word(label: str | None) -> str | None:
    """Click's name for a type Typer labels ``<str>``: TEXT; ``<list[Path]>``: PATH...; ``<a|b>``: [a|b]."""
    if label is None:
        return None
    match = _ANNOTATION.fullmatch(label)
    if not match:
        return label  # a metavar, as the command gave it
    inner, more = match["type"], match["more"] or ""
    if inner.startswith("list[") and inner.endswith("]"):
        inner, more = inner[5:-1], "..."
    if "|" in inner:
        return f"[{inner}]{more}"
    return _CLICK_WORDS.get(inner, inner.upper()) + more


def plain_help_types() -> None:
    """Makes Typer's Rich help show no type after flags and Click's type words after values.

    Changes Typer's parameter classes for this process; does nothing on a Typer without them
    (before 0.29, whose help already reads so) and nothing the second time.
    """
    try:
        from typer.core import TyperArgument, TyperOption
    except ImportError:
        return
    for cls in (TyperOption, TyperArgument):
        shown = getattr(cls, "display_type_rich", None)
        if shown is None or getattr(shown, "plain_help_types", False):
            continue

        def display_type_rich(self: Any, ctx: Any, _shown: Any = shown) -> str | None:
            if getattr(self, "is_flag", False) or getattr(self, "count", False):
                return None
            return click_word(_shown(self, ctx))

        display_type_rich.plain_help_types = True  # type: ignore[attr-defined]
        cls.display_type_rich = display_type_rich

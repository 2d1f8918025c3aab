"""Output for people: Rich on a terminal, plain tab-separated text when piped."""

from __future__ import annotations

import sys
from collections.abc import Sequence


def is_terminal(stream=None) -> bool:
    stream = stream or sys.stdout
    return hasattr(stream, "isatty") and stream.isatty()


def print_table(title: str, columns: Sequence[str], rows: Sequence[Sequence[object]], stream=None) -> None:
    """A Rich table on a terminal; otherwise a header line and one tab-separated line per row."""
    stream = stream or sys.stdout
    if is_terminal(stream):
        from rich.console import Console
        from rich.table import Table

        table = Table(title=title)
        for column in columns:
            table.add_column(column)
        for row in rows:
            table.add_row(*("" if v is None else str(v) for v in row))
        Console(file=stream).print(table)
        return
    stream.write("\t".join(columns) + "\n")
    for row in rows:
        stream.write("\t".join(_plain(v) for v in row) + "\n")


def _plain(value: object) -> str:
    # A tab or newline inside a value would break the line format; show them escaped.
    text = "" if value is None else str(value)
    return text.replace("\\", "\\\\").replace("\t", "\\t").replace("\n", "\\n")

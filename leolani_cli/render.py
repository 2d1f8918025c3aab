"""Output for people: Rich on a terminal, plain tab-separated text when piped.

Whatever a command prints from stored data passes through `terminal_safe` first: a label imported
from someone else's RDF may carry escape sequences that would retitle, recolour or clear the
terminal it is printed on.
"""

from __future__ import annotations

import re
import sys
from collections.abc import Sequence
from typing import TYPE_CHECKING, TextIO

if TYPE_CHECKING:
    from rich.text import Text

# ECMA-48: CSI (ESC [ … final byte), OSC/DCS/SOS/PM/APC strings (up to BEL or ST), and two-byte
# escapes; the 8-bit CSI and OSC too. Then every other control character, except tab and newline,
# and the Unicode controls that reorder what follows them on screen.
_SEQUENCE = re.compile(
    r"(?:\x1b\[|\x9b)[0-?]*[ -/]*[@-~]"
    r"|(?:\x1b[\]PX^_]|[\x90\x98\x9d\x9e\x9f]).*?(?:\x07|\x1b\\|\x9c|$)"
    r"|\x1b[ -/]*[0-~]?",
    re.DOTALL,
)
_CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f-\x9f\u202a-\u202e\u2066-\u2069]")


def terminal_safe(value: object) -> str:
    """The text of a value with terminal control sequences and control characters removed.

    Tab and newline stay: the plain table format shows them escaped, and they move no cursor
    anywhere a terminal would not expect.
    """
    text = "" if value is None else str(value)
    return _CONTROL.sub("", _SEQUENCE.sub("", text))


def is_terminal(stream: TextIO | None = None) -> bool:
    stream = stream or sys.stdout
    return hasattr(stream, "isatty") and stream.isatty()


def print_table(
    title: str,
    columns: Sequence[str],
    rows: Sequence[Sequence[object]],
    stream: TextIO | None = None,
    title_when_piped: bool = False,
) -> None:
    """A Rich table on a terminal; otherwise a header line and one tab-separated line per row.

    Args:
        title: the table's title (on a terminal; when piped, only with ``title_when_piped``).
        columns: the column headers.
        rows: the cells, any values; each is made `terminal_safe`.
        stream: where to print; standard output by default.
        title_when_piped: when piped, start with a ``# title`` line, so that several tables in one
            stream can be told apart.
    """
    stream = stream or sys.stdout
    if is_terminal(stream):
        from rich.console import Console
        from rich.table import Table

        table = Table(title=terminal_safe(title))
        for column in columns:
            table.add_column(column)
        for row in rows:
            # Text from the brain is not Rich markup: "[bold]" in a label is printed as typed.
            table.add_row(*(_markup_free(v) for v in row))
        Console(file=stream).print(table)
        return
    if title_when_piped:
        stream.write(f"# {terminal_safe(title)}\n")
    stream.write("\t".join(columns) + "\n")
    for row in rows:
        stream.write("\t".join(_plain(v) for v in row) + "\n")


def _markup_free(value: object) -> Text:
    from rich.text import Text

    return Text(terminal_safe(value))


def _plain(value: object) -> str:
    # A tab or newline inside a value would break the line format; show them escaped.
    return terminal_safe(value).replace("\\", "\\\\").replace("\t", "\\t").replace("\n", "\\n")

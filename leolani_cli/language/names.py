"""People's names as typed (``--as``, ``/as``) or written in transcripts: the one place they are checked.

A name is one or more words of letters, with hyphens or apostrophes inside a word ("Anna Maria",
"O'Neil", "Jean-Luc"). In a transcript NAME an ``_`` stands for a space (``Anna_Maria``), as
TRANSCRIPTS.md says, so it is read as one here too.
"""

from __future__ import annotations

import re
import unicodedata



class InvalidName(ValueError):
    """Text given as a person's name is not one; the CLI maps it to a one-line input error."""

# Letters only: Python's \w less digits and "_"; hyphens and apostrophes join letters within a word.
_WORD = r"[^\W\d_]+(?:['-][^\W\d_]+)*"
_NAME = re.compile(rf"{_WORD}(?: {_WORD})*")


def person_name(text: str, what: str = "NAME") -> str:
    """The display form of a person's name: ``_`` read as a space, white space runs made one space.

    Args:
        text: the name as typed or as a transcript NAME.
        what: how the error names the place the name was given ("--as", "/as").

    Returns:
        The name as it is shown and stored ("Anna_Maria" gives "Anna Maria").

    Raises:
        InvalidName: the text is empty or has anything but letters, spaces, hyphens and apostrophes.
    """
    # NFC first, so a letter typed as letter + combining accent counts as the one letter it is; a
    # typographic apostrophe (O\u2019Neil, as phones type it) is stored as the plain one.
    name = " ".join(unicodedata.normalize("NFC", text).replace("_", " ").split()).replace("\u2019", "'")
    if not _NAME.fullmatch(name):
        raise InvalidName(
            f"{what} needs a name of letters, with spaces, hyphens or apostrophes inside "
            f"(Anna Maria, O'Neil, Jean-Luc), not {text!r}"
        )
    return name

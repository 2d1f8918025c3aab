"""`leolani_cli.language.names`: the one check of a person's name, for --as, /as and --speaker."""

from __future__ import annotations

import pytest

from leolani_cli.language.names import InvalidName, person_name


@pytest.mark.parametrize("typed, shown", [
    ("Bram", "Bram"),
    ("Anna Maria", "Anna Maria"),
    ("Anna_Maria", "Anna Maria"),  # a transcript NAME: _ is a space
    ("  Anna   Maria ", "Anna Maria"),
    ("O'Neil", "O'Neil"),
    ("O\u2019Neil", "O'Neil"),
    ("Jean-Luc", "Jean-Luc"),
    ("Zoe\u0308", "Zo\u00eb"),  # e + combining diaeresis is the one letter ë
    ("José María", "José María"),
    ("Ægir", "Ægir"),
])
def test_a_name_is_letters_with_spaces_hyphens_and_apostrophes_inside(typed, shown):
    assert person_name(typed) == shown


@pytest.mark.parametrize("typed", ["", "   ", "_", "R2D2", "x');DROP", "<script>", "-Anna", "Anna-", "Jean--Luc",
                                   "'Bram", "Bram!", "Bram\x1b[2J", "a/b"])
def test_anything_else_is_refused_with_where_it_was_given(typed):
    with pytest.raises(InvalidName) as caught:
        person_name(typed, "--as")
    message = str(caught.value)
    assert message.startswith("--as needs a name of letters") and message.endswith(f"not {typed!r}")
    assert "\n" not in message and "\x1b" not in message

"""The grammar, lexicon and reply templates, as data files (see README.md beside this file)."""

from pathlib import Path

GRAMMARS_DIR = Path(__file__).resolve().parent


def language_dir(language: str = "en") -> Path:
    """The folder holding one language's data files."""
    return GRAMMARS_DIR / language

"""The optional libraries of the senses, imported when a sense is first used.

An extra that is not installed is a one-line `SenseError` that says which one to install, never
an ImportError at some later line.
"""

from __future__ import annotations

import importlib
from types import ModuleType

from leolani_cli.senses.errors import SenseError


class ExtraMissing(SenseError):
    """A library of an optional extra (``speech``, ``vision``) is not installed."""


def need(module: str, extra: str, what: str) -> ModuleType:
    """The module, imported; ``what`` says what needs it ("reading audio").

    Raises:
        ExtraMissing: it is not installed.
    """
    try:
        return importlib.import_module(module)
    except ImportError:
        raise ExtraMissing(f"{what} needs {module}: pip install 'leolani[{extra}]'") from None

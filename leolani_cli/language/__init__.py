"""The language layer: understanding utterances and phrasing the brain's answers and thoughts.

Importing this package is cheap: the grammar files and the morphology tables load on first use.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from leolani_cli.language.analysis import (
    ASKED, Act, Analysis, Context, Element, PerspectiveAnalysis, TripleAnalysis,
)

if TYPE_CHECKING:
    from leolani_cli.language.phrasing import Phraser


def understand(text: str, context: Context | None = None) -> Analysis:
    """Analyses one utterance (see `leolani_cli.language.understanding.understand`)."""
    from leolani_cli.language.understanding import understand as _understand

    return _understand(text, context)


def __getattr__(name: str) -> Any:
    if name == "Phraser":
        from leolani_cli.language.phrasing import Phraser

        return Phraser
    raise AttributeError(name)


__all__ = ["ASKED", "Act", "Analysis", "Context", "Element", "PerspectiveAnalysis", "Phraser",
           "TripleAnalysis", "understand"]

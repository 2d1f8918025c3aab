"""The language layer: understanding utterances (grammar, lexicon, morphology).

Phrasing replies is the dialogue's `leolani_cli.dialogue.language.Speech`, over the templates of
``grammars/en/dialogue.toml`` and this layer's morphology. Importing this package is cheap: the
grammar files and the morphology tables load on first use.
"""

from __future__ import annotations

from leolani_cli.language.analysis import (
    ASKED, Act, Analysis, Context, Element, PerspectiveAnalysis, TripleAnalysis,
)


def understand(text: str, context: Context | None = None) -> Analysis:
    """Analyses one utterance (see `leolani_cli.language.understanding.understand`)."""
    from leolani_cli.language.understanding import understand as _understand

    return _understand(text, context)


__all__ = ["ASKED", "Act", "Analysis", "Context", "Element", "PerspectiveAnalysis", "TripleAnalysis", "understand"]

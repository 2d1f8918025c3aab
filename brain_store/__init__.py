"""Leolani's brain: a GRaSP triple store of what people said and sensors saw, with perspectives.

Importing this package does no work; open a brain with `open_brain`.
"""

from brain_store.brain import Brain, default_location, open_brain
from brain_store.errors import (
    BrainBusy,
    BrainCorrupt,
    BrainError,
    BrainNotFound,
    EndpointError,
    FormatError,
    UnknownBackend,
)
from brain_store.model import (
    Certainty,
    ClaimAnswer,
    Emotion,
    Entity,
    Gap,
    MentionInfo,
    Observation,
    ObservedObject,
    Overlap,
    Perspective,
    Polarity,
    Relabelling,
    Sentiment,
    Statement,
    Thoughts,
    Triple,
    Trust,
    ValueSources,
)

__all__ = [
    "Brain", "open_brain", "default_location",
    "BrainError", "BrainBusy", "BrainCorrupt", "BrainNotFound", "EndpointError", "FormatError", "UnknownBackend",
    "Certainty", "ClaimAnswer", "Emotion", "Entity", "Gap", "MentionInfo", "Observation",
    "ObservedObject", "Overlap", "Perspective", "Polarity", "Relabelling", "Sentiment",
    "Statement", "Thoughts", "Triple", "Trust", "ValueSources",
]

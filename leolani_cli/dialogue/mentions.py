"""Reading the brain's mentions as the dialogue needs them."""

from __future__ import annotations

from collections.abc import Iterable
from datetime import datetime

from brain_store.model import Certainty, MentionInfo


def is_retraction(mention: MentionInfo) -> bool:
    """A mention that takes the source's claim back ("forget that", "I was wrong"): the claim's
    factuality left underspecified by its own source (docs/BRAIN.md)."""
    return mention.perspective.certainty is Certainty.UNDERSPECIFIED


def latest_by_source(mentions: Iterable[MentionInfo]) -> dict[str, MentionInfo]:
    """Each person's latest mention, by case-folded name: what they hold now (sensors left out,
    and those who took the claim back); her own facts under her name."""
    latest: dict[str, MentionInfo] = {}
    for m in sorted(mentions, key=lambda m: m.time or datetime.min):
        if m.source_kind in ("person", "self"):  # her own facts she holds like a person
            latest[m.source.casefold()] = m
    return {k: m for k, m in latest.items() if not is_retraction(m)}

"""Reading the brain's mentions as the dialogue needs them."""

from __future__ import annotations

from collections.abc import Iterable
from datetime import datetime

from brain_store.model import MentionInfo


def latest_by_source(mentions: Iterable[MentionInfo]) -> dict[str, MentionInfo]:
    """Each person's latest mention, by case-folded name: what they hold now (sensors left out)."""
    latest: dict[str, MentionInfo] = {}
    for m in sorted(mentions, key=lambda m: m.time or datetime.min):
        if m.source_kind == "person":
            latest[m.source.casefold()] = m
    return latest

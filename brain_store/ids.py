"""The identities the brain mints: unique across processes and brains, without reading the store.

Chats, their contexts, and sensor signals get a time-ordered unique id (ULID layout: 48 bits of
milliseconds since 1970, then 80 random bits, in Crockford's base 32: 26 characters that sort as
the times they hold). Utterances, mentions and attributions are named from the chat or signal
they belong to (``chat{ID}_utterance{TURN}``, ``..._char{B}-{E}``, ``..._ATTR``), and one process
holds a chat, so their names cannot collide either. No writer reads "the last number" first, so
any number of clients may write one store at once, and one brain's export imported into another
keeps both histories apart (docs/BRAIN.md, "Identities").

Within one process ids are strictly increasing even when the clock stands still or goes back (the
random part is incremented), so ids minted in order sort in order.
"""

from __future__ import annotations

import os  # os.urandom, as secrets does: importing secrets (hashlib, hmac) cost 8 ms of every start

import re
import threading
from datetime import datetime, timezone

_ALPHABET = "0123456789ABCDEFGHJKMNPQRSTVWXYZ"  # Crockford's base 32: no I, L, O, U
_RANDOM_BITS = 80
_MAX_MS = (1 << 48) - 1

# A minted id: 26 base-32 characters, the first at most 7 (48 + 80 = 128 bits).
ID_PATTERN = re.compile(r"[0-7][0-9A-HJKMNP-TV-Z]{25}")

_lock = threading.Lock()
_last = 0  # the last id minted by this process, as an integer


def _millis(time: datetime | None) -> int:
    if time is None:
        time = datetime.now(timezone.utc)
    elif time.tzinfo is None:
        time = time.replace(tzinfo=timezone.utc)  # a naive time is read as UTC, the same on every host
    try:
        ms = int(time.timestamp() * 1000)
    except (OverflowError, OSError, ValueError):
        ms = 0
    return min(max(ms, 0), _MAX_MS)


def _random_bits() -> int:
    size = (_RANDOM_BITS + 7) // 8
    return int.from_bytes(os.urandom(size), "big") >> (8 * size - _RANDOM_BITS)


def new_id(time: datetime | None = None) -> str:
    """A fresh unique id whose first ten characters are ``time`` (now when None) in milliseconds.

    Args:
        time: the time of what the id names (a chat's start, a signal's capture): ids of things
            sort by their times; a naive time is read as UTC.
    """
    global _last
    value = (_millis(time) << _RANDOM_BITS) | _random_bits()
    with _lock:
        if value <= _last:  # same millisecond or an earlier clock: keep this process's order
            value = _last + 1
        _last = value
    return encode(value)


def encode(value: int) -> str:
    """The 26-character base-32 text of a 128-bit id."""
    chars = []
    for _ in range(26):
        chars.append(_ALPHABET[value & 31])
        value >>= 5
    return "".join(reversed(chars))


def is_minted(text: str) -> bool:
    """Whether ``text`` is an id `new_id` makes (a legacy number such as ``12`` is not)."""
    return ID_PATTERN.fullmatch(text) is not None

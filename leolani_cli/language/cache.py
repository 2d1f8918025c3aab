"""Where what every start would otherwise redo is kept (issue 16, point 6: the cold start).

A cache only: every entry is checked against what it was made from and made again when that
changed; one that cannot be read or written is ignored. ``LEOLANI_CACHE`` names the directory;
else ``$XDG_CACHE_HOME/leolani`` or ``~/.cache/leolani``.
"""

from __future__ import annotations

import os
from pathlib import Path


def cache_dir() -> Path:
    """The directory of the cache (not created here)."""
    if os.environ.get("LEOLANI_CACHE"):
        return Path(os.environ["LEOLANI_CACHE"])
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "leolani"


def write_atomically(path: Path, data: bytes) -> None:
    """Writes ``data`` to ``path`` so that a reader sees the old file or the whole new one;
    a cache that cannot be written is left (OSError is swallowed)."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp")
        tmp.write_bytes(data)
        os.replace(tmp, path)
    except OSError:
        pass

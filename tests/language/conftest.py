"""Shared fixtures for the language tests."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
DATA = Path(__file__).resolve().parent / "data"


def shared_dir() -> Path:
    """The lab's shared material: `shared/` beside the repository, or $LEOLANI_SHARED."""
    env = os.environ.get("LEOLANI_SHARED")
    return Path(env) if env else (REPO / ".." / "shared").resolve()


@pytest.fixture
def gold_files() -> list[Path]:
    folder = shared_dir() / "benchmarks" / "cltl-nlu"
    files = sorted(folder.glob("*.txt"))
    if not files:
        pytest.skip(f"the lab's gold set is not at {folder} (set LEOLANI_SHARED)")
    return files

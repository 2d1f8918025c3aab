"""Writers for the load and fault tests: `leolani chat` processes, each holding its own
conversation with one shared brain, and what each must find in the brain afterwards."""

from __future__ import annotations

import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

LEOLANI = str(Path(sys.executable).with_name("leolani"))
NAMES = ("Ann", "Bob", "Cleo", "Dan", "Eve", "Finn", "Gus", "Hana", "Ivo", "Jana", "Kees", "Lia")
THINGS = ("apples", "pears", "cats", "dogs", "books", "movies", "songs", "trains", "boats", "birds",
          "cheese", "tea", "coffee", "rain", "snow", "bikes", "maps", "clocks", "plants", "horses")


@dataclass(frozen=True)
class Conversation:
    name: str
    statements: tuple[str, ...]  # the texts the person says, each a claim of theirs

    def transcript(self) -> str:
        lines = [f"@friend {self.name}", f"[{self.name} arrives]"]
        lines += [f"{self.name}: {text}" for text in self.statements]
        return "\n".join(lines) + "\n"


def conversation(writer: int, turns: int) -> Conversation:
    name = NAMES[writer % len(NAMES)]
    return Conversation(name, tuple(f"I like {THINGS[k % len(THINGS)]}" for k in range(turns)))


def start_writer(location: str, talk: Conversation) -> subprocess.Popen:
    process = subprocess.Popen([LEOLANI, "chat", "--brain", location], stdin=subprocess.PIPE,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    return process


def run_writers(location: str, writers: int, turns: int, timeout: float = 300) -> tuple[float, list[Conversation]]:
    """``writers`` chats at once on one brain; the seconds they took, and their conversations.

    Raises:
        AssertionError: a writer failed.
    """
    talks = [conversation(i, turns) for i in range(writers)]
    start = time.monotonic()
    processes = [start_writer(location, t) for t in talks]
    outputs = [p.communicate(t.transcript(), timeout=timeout) for p, t in zip(processes, talks)]
    elapsed = time.monotonic() - start
    for p, (_, err) in zip(processes, outputs):
        assert p.returncode == 0, err
    return elapsed, talks


def missing_statements(location: str, talks: list[Conversation]) -> list[str]:
    """The statements of these conversations the brain does not hold, each as the speaker said
    it (an utterance attributed to the speaker, in a claim of the speaker's)."""
    from brain_store import open_brain

    missing = []
    with open_brain(location, create=False) as brain:
        for talk in talks:
            said = {m.utterance for a in brain.told_by(talk.name) for m in a.mentions if m.source == talk.name}
            missing += [f"{talk.name}: {s}" for s in talk.statements if s not in said]
    return missing


def check(location: str) -> list[str]:
    """The consistency checker's lines, as `leolani brain check` prints them (none: consistent)."""
    from brain_store import open_brain

    with open_brain(location, create=False) as brain:
        return [p.line() for p in brain.check()]

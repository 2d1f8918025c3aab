"""SIGKILL trials: a `leolani chat` on a new embedded brain killed at a random moment (often in
its first second, while it creates the brain), then the brain must open, be consistent, and hold
every statement the chat acknowledged.

A statement is acknowledged once the chat answered a later line: the chat captures each line
(one atomic write) before it reads the next, so the ``/brain`` line after each statement, once
answered, proves every statement before it was written.
"""

from __future__ import annotations

import random
import subprocess
import threading
import time
from dataclasses import dataclass
from pathlib import Path

from tests.reliability.load import LEOLANI, Conversation, conversation


@dataclass(frozen=True)
class Trial:
    killed_after: float
    acknowledged: int
    opened: bool
    problems: tuple[str, ...]
    lost: tuple[str, ...]
    message: str  # what opening the brain again said on standard error, if anything


def _transcript(talk: Conversation) -> str:
    lines = [f"@friend {talk.name}", f"[{talk.name} arrives]"]
    for text in talk.statements:
        lines += [f"{talk.name}: {text}", "/brain"]
    return "\n".join(lines) + "\n"


def trial(location: Path, kill_within: float, rng: random.Random, turns: int = 8) -> Trial:
    talk = conversation(rng.randrange(12), turns)
    process = subprocess.Popen([LEOLANI, "chat", "--brain", str(location)], stdin=subprocess.PIPE,
                               stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    answered: list[str] = []

    def read() -> None:
        for line in process.stdout:
            if line.startswith("brain:"):
                answered.append(line)

    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    try:
        process.stdin.write(_transcript(talk))
        process.stdin.close()
    except BrokenPipeError:
        pass
    delay = rng.uniform(0, kill_within)
    time.sleep(delay)
    process.kill()
    process.wait(timeout=30)
    reader.join(timeout=10)
    acknowledged = Conversation(talk.name, talk.statements[:len(answered)])
    return _inspect(location, delay, acknowledged)


def _inspect(location: Path, delay: float, acknowledged: Conversation) -> Trial:
    # Opened again by a new process, as a user would: the message it prints is part of the result.
    probe = subprocess.run([LEOLANI, "brain", "check", "--brain", str(location)], capture_output=True, text=True, timeout=120)
    if not location.exists():  # killed before the brain was begun: nothing to open, nothing lost
        return Trial(delay, 0, True, (), (), "")
    opened = probe.returncode in (0, 1)
    problems = tuple(probe.stdout.splitlines()) if probe.returncode == 1 else ()
    lost: tuple[str, ...] = ()
    if opened and acknowledged.statements:
        from tests.reliability.load import missing_statements

        lost = tuple(missing_statements(str(location), [acknowledged]))
    return Trial(delay, len(acknowledged.statements), opened, problems, lost, probe.stderr.strip())

"""Fuzz: random bytes, random UTF-8 and hostile payloads piped through `leolani chat` never end
it. Each bad line is reported on its own line or taken as data, and the chat exits 0 (it handled
every line); never an internal error (70), a traceback or a hang; the brain stays consistent and
the conversation's last, plain line is still answered."""

from __future__ import annotations

import random
import subprocess

import pytest

from tests.brain.test_hostile_text import HOSTILE
from tests.reliability.load import LEOLANI

ROUNDS = 3
LINES = 40
ESC = ["\x1b[2J\x1b[H", "\x1b]0;pwned\x07", "\x9b31m", "\x00\x07\x08", "\u202e\u200b"]


def _random_bytes(rng: random.Random) -> bytes:
    return bytes(rng.randrange(256) for _ in range(rng.randrange(1, 80))).replace(b"\n", b" ")


def _random_utf8(rng: random.Random) -> bytes:
    chars = [chr(rng.choice([rng.randrange(32, 127), rng.randrange(0xA0, 0xD7FF), rng.randrange(0xE000, 0x10FFFF)]))
             for _ in range(rng.randrange(1, 40))]
    return "".join(chars).encode("utf-8", "replace")


def _hostile(rng: random.Random) -> bytes:
    payload = rng.choice(HOSTILE + ESC).replace("\n", " ")
    form = rng.choice(["Ann: I like {}", "Ann: {} is from Paris", "Ann: what do you know about {}?", "[sees {}]",
                       "[{} arrives]", "@friend {}", "{}", "Ann: {}", "/why", "/brain", "/help"])
    return form.format(payload).encode("utf-8", "surrogatepass")


@pytest.mark.parametrize("seed", range(ROUNDS))
def test_fuzzed_lines_never_end_a_chat(seed, tmp_path):
    rng = random.Random(seed)
    lines = [b"@friend Ann", b"[Ann arrives]"]
    lines += [rng.choice([_random_bytes, _random_utf8, _hostile])(rng) for _ in range(LINES)]
    lines += [b"[Ann arrives]", b"Ann: I am from Utrecht"]
    brain = str(tmp_path / "brain")
    done = subprocess.run([LEOLANI, "chat", "--brain", brain], input=b"\n".join(lines) + b"\n",
                          capture_output=True, timeout=240)
    err = done.stderr.decode("utf-8", "replace")
    assert done.returncode == 0, err
    assert "Traceback" not in err and "internal error" not in err
    assert all(line.startswith("leolani: error: <stdin>:") for line in err.splitlines()), err
    out = done.stdout.decode("utf-8")
    assert "\x1b" not in out and "\x9b" not in out  # no control sequence reaches the terminal
    assert "Utrecht" in out.splitlines()[-1]
    check = subprocess.run([LEOLANI, "brain", "check", "--brain", brain], capture_output=True, text=True, timeout=120)
    assert check.returncode == 0, check.stdout + check.stderr

"""Replaying a transcript on a fresh brain and comparing what the robot says (TRANSCRIPTS.md)."""

from __future__ import annotations

import re
from dataclasses import dataclass, field

import regex

from brain_store import open_brain

from leolani_cli.dialogue.clock import TranscriptClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.language import Speech
from leolani_cli.dialogue.port import said
from leolani_cli.dialogue.transcript import Transcript, TranscriptError, read_transcript
from leolani_cli.dialogue.transcript_lines import Comment, Expect, Lenient
from leolani_cli.dialogue.transcript_source import transcript_source

# How long one L~ pattern may take to match one robot line.
PATTERN_SECONDS = 1.0
_QUOTES = str.maketrans({"\u2018": "'", "\u2019": "'", "\u201c": '"', "\u201d": '"', "\u00b4": "'", "\u0060": "'"})


class PatternTimeout(ValueError):
    """An ``L~`` pattern took too long to match a robot line."""

    def __init__(self, expect: Expect) -> None:
        super().__init__(f"the pattern took longer than {PATTERN_SECONDS:g} s to match a line "
                         f"(nested quantifiers?): {expect.text}")
        self.line = expect.line


def normalise(text: str, fold_case: bool = True) -> str:
    """White space runs made one space, typographic quotes straight, final . ! ? dropped; case folded
    unless ``fold_case`` is False (TRANSCRIPTS.md folds case; the golden tests compare it too)."""
    text = " ".join(text.translate(_QUOTES).split())
    if fold_case:
        text = text.casefold()
    return re.sub(r"[.!?]+$", "", text).rstrip()


def _pattern_matches(expect: Expect, text: str) -> bool:
    # `regex` runs Python's pattern syntax with a time limit: a pattern written by anyone must not
    # hang a replay by catastrophic backtracking.
    try:
        return regex.fullmatch(expect.text, text, regex.IGNORECASE, timeout=PATTERN_SECONDS) is not None
    except TimeoutError:
        raise PatternTimeout(expect) from None


def matches(expect: Expect, said: str, fold_case: bool = True) -> bool:
    """Whether a robot line matches the expected one (TRANSCRIPTS.md, "Matching").

    Args:
        fold_case: compare ``L:`` lines case-folded, as the format says; False compares their capitals
            too (an addition to the format). ``L~`` patterns are case-insensitive either way: the
            format defines them so.
    """
    if expect.pattern:
        return _pattern_matches(expect, said.strip()) or _pattern_matches(expect, normalise(said))
    return normalise(expect.text, fold_case) == normalise(said, fold_case)


@dataclass
class Block:
    """One input line (or the start of the file) with the robot lines expected and said after it."""

    line: int  # the input's line number; 0 for lines before any input
    input_text: str
    expected: list[Expect] = field(default_factory=list)
    said: list[str] = field(default_factory=list)
    lenient: bool = False
    fold_case: bool = True

    def passes(self) -> bool:
        fold = self.fold_case
        if not self.lenient:
            return len(self.expected) == len(self.said) and all(
                matches(e, s, fold) for e, s in zip(self.expected, self.said))
        position = 0
        for expect in self.expected:
            while position < len(self.said) and not matches(expect, self.said[position], fold):
                position += 1
            if position == len(self.said):
                return False
            position += 1
        return True


@dataclass
class ReplayResult:
    path: str
    title: str
    blocks: list[Block]

    @property
    def passed(self) -> bool:
        return all(b.passes() for b in self.blocks)

    def diff(self) -> list[str]:
        """For each failing block: where it is, then ``-`` expected and ``+`` said lines."""
        out = []
        for block in self.blocks:
            if block.passes():
                continue
            where = f"{self.path}:{block.line}" if block.line else f"{self.path}:1"
            out.append(f"{where}: after {block.input_text!r}" if block.line else f"{where}: before any input")
            for expect in block.expected:
                mark = "L~" if expect.pattern else "L:"
                out.append(f"  - {expect.line}: {mark} {expect.text}")
            for line in block.said:
                out.append(f"  + L: {line}")
        return out


def _input_text(text_lines: list[str], line: int) -> str:
    return text_lines[line - 1].strip() if 0 < line <= len(text_lines) else ""


def run_transcript(transcript: Transcript, brain=None, seed: int = 0, fold_case: bool = True) -> ReplayResult:
    """Runs a transcript on a brain (a fresh memory brain by default) and collects every block.

    Args:
        fold_case: compare robot lines case-folded (TRANSCRIPTS.md); False compares capitals too.

    Raises:
        TranscriptError: an ``L~`` pattern took too long to match.
    """
    brain = brain or open_brain("memory:")
    clock = TranscriptClock()
    source = transcript_source(Controller(brain, clock, Speech(seed)), clock)
    lenient = False
    blocks = [Block(0, "", lenient=False, fold_case=fold_case)]
    for item in transcript.lines:
        clock.tick()
        if isinstance(item, Comment):
            continue
        if isinstance(item, Lenient):
            lenient = True
            blocks[-1].lenient = True
            continue
        if isinstance(item, Expect):
            blocks[-1].expected.append(item)
            continue
        if source.is_input(item):
            block = Block(item.line, _input_text(transcript.text_lines, item.line), lenient=lenient,
                          fold_case=fold_case)
            block.said = said(source.feed(item))
            blocks.append(block)
            continue
        source.feed(item)
    result = ReplayResult(transcript.path, transcript.title, blocks)
    try:
        for block in blocks:  # every block, so that no later reading of the result can time out
            block.passes()
    except PatternTimeout as exc:
        raise TranscriptError(transcript.path, exc.line, str(exc)) from None
    return result


def replay_file(path: str, fold_case: bool = True) -> ReplayResult:
    """Reads and replays one transcript file (``fold_case`` as in `run_transcript`).

    Raises:
        TranscriptError: the file cannot be read or has a malformed line.
    """
    return run_transcript(read_transcript(path), fold_case=fold_case)


def updated_text(transcript: Transcript, result: ReplayResult) -> str:
    """The transcript's text with the robot lines of failing blocks replaced by what was said."""
    drop: set[int] = set()
    insert_at: dict[int, list[str]] = {}
    for block in result.blocks:
        if block.passes():
            continue
        old = [e.line for e in block.expected]
        drop.update(old)
        anchor = old[0] if old else block.line
        new = [f"L: {s}" for s in block.said]
        if old:
            insert_at.setdefault(anchor, []).extend(new)
        else:
            insert_at.setdefault(-anchor, []).extend(new)  # after the input line
    out: list[str] = []
    for number, text in enumerate(transcript.text_lines, start=1):
        if number in insert_at:
            out.extend(insert_at[number])
        if number not in drop:
            out.append(text)
        if -number in insert_at:
            out.extend(insert_at[-number])
    return "\n".join(out) + "\n"

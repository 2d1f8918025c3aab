"""Reading the transcript language of ``shared/TRANSCRIPTS.md``: lines in, events out.

A transcript is read whole (`read_transcript`) or a line at a time (`parse_line`, as the chat
does). Every error names the file and the line: ``meeting.txt:7: ...``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path

from leolani_cli.dialogue.transcript_lines import (
    Arrives,
    Comment,
    Expect,
    Friend,
    Leaves,
    Lenient,
    Line,
    Says,
    Seed,
    Seen,
    Sees,
    SetDate,
    Told,
)

ROBOT = "L"
_NAME = r"[^\W\d_](?:\w*[^\W_])?"
_PERSON_LINE = re.compile(rf"^(?P<name>{_NAME})\s*(?:\((?P<conf>[^)]*)\))?\s*:\s*(?P<text>.*)$")
_EVENT = re.compile(rf"^\[\s*(?P<name>{_NAME})\s+(?P<verb>arrives|leaves)\s*\]$", re.IGNORECASE)
_SEES = re.compile(r"^\[\s*sees(?:\s+(?P<rest>[^\]]*))?\]$", re.IGNORECASE)
_DIRECTIVE = re.compile(r"^@(?P<name>\w+)(?:\s+(?P<args>.*))?$")
_OBJECT_ID = re.compile(r"^#(?P<id>\w+)$")
_LABEL_WORD = re.compile(r"^[^\W\d_][\w'-]*$")
# The clock advances a second per line from @date; the last year leaves it room to.
_LAST_DATE = datetime(9999, 1, 1)


class TranscriptError(ValueError):
    """A transcript line cannot be read; the message starts with ``FILE:LINE:``."""

    def __init__(self, source: str, line: int, problem: str) -> None:
        super().__init__(f"{source}:{line}: {problem}")
        self.source, self.line, self.problem = source, line, problem


@dataclass
class Transcript:
    """A transcript as read: its title (the first comment), its lines, and the raw text lines."""

    path: str
    title: str
    lines: list[Line]
    text_lines: list[str] = field(default_factory=list)


def person_name(token: str) -> str:
    """A NAME token as the person's name: ``Mary_Ann`` is Mary Ann."""
    return token.replace("_", " ")


def _confidence(text: str, source: str, line: int, what: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise TranscriptError(source, line, f"{what} {text!r} is not a number") from None
    if not 0.0 <= value <= 1.0:
        raise TranscriptError(source, line, f"{what} {value} is not between 0 and 1")
    return value


def _sighting(rest: str, source: str, line: int) -> tuple[str, float, str | None]:
    """``LABEL [CONF] [#ID]`` into its parts."""
    words = rest.split()
    object_id = None
    confidence = 1.0
    if words and (m := _OBJECT_ID.match(words[-1])):
        object_id = m.group("id")
        words.pop()
    if words and re.fullmatch(r"[-+]?\d*\.?\d+(?:[eE][-+]?\d+)?", words[-1]):
        confidence = _confidence(words.pop(), source, line, "confidence")
    if not words:
        raise TranscriptError(source, line, "a sighting needs a label: [sees LABEL [CONF] [#ID]]")
    for word in words:
        if not _LABEL_WORD.match(word):
            raise TranscriptError(source, line, f"{word!r} is not a word of a label")
    return " ".join(words), confidence, object_id


def _directive(name: str, args: str, source: str, line: int) -> Line:
    name = name.lower()
    if name == "date":
        try:
            time = datetime.fromisoformat(args)
        except ValueError:
            raise TranscriptError(source, line, f"@date needs a date such as 2018-05-12 or 2018-05-12T10:30, not {args!r}") from None
        if time.tzinfo is not None:  # the clock keeps local time, as the brain stores it
            time = time.astimezone().replace(tzinfo=None)
        if time >= _LAST_DATE:
            raise TranscriptError(source, line, f"@date {args} leaves the clock no room to advance: use a date before {_LAST_DATE.year}")
        return SetDate(time, line)
    if name == "friend":
        if not re.fullmatch(_NAME, args):
            raise TranscriptError(source, line, f"@friend needs one NAME (words joined by _), not {args!r}")
        return Friend(person_name(args), line)
    if name == "told":
        m = _PERSON_LINE.match(args)
        if not m or m.group("conf") is not None or not m.group("text").strip() or m.group("name") == ROBOT:
            raise TranscriptError(source, line, "@told needs NAME: utterance")
        return Told(person_name(m.group("name")), m.group("text").strip(), line)
    if name == "seen":
        label, confidence, object_id = _sighting(args, source, line)
        return Seen(label, confidence, object_id, line)
    if name == "seed":
        if not re.fullmatch(r"-?\d+", args):
            raise TranscriptError(source, line, f"@seed needs a whole number, not {args!r}")
        return Seed(int(args), line)
    if name == "lenient":
        if args:
            raise TranscriptError(source, line, "@lenient takes no arguments")
        return Lenient(line)
    raise TranscriptError(
        source, line, f"unknown directive @{name}: use @date, @friend, @told, @seen, @seed or @lenient"
    )


def looks_like_transcript_line(text: str) -> bool:
    """True when the text has the shape of a transcript line other than plain speech."""
    text = text.strip()
    return bool(
        text.startswith(("#", "@", "["))
        or text.startswith(("L:", "L~"))
        or _PERSON_LINE.match(text)
    )


def parse_line(text: str, source: str = "<input>", line: int = 1) -> Line | None:
    """One transcript line as a value, or None for a blank line.

    Raises:
        TranscriptError: the line is not in the transcript language.
    """
    text = text.strip()
    if not text:
        return None
    if text.startswith("#"):
        return Comment(text[1:].strip(), line)
    if text.startswith("@"):
        m = _DIRECTIVE.match(text)
        if not m:
            raise TranscriptError(source, line, f"malformed directive {text!r}")
        return _directive(m.group("name"), (m.group("args") or "").strip(), source, line)
    if text.startswith("["):
        if m := _EVENT.match(text):
            name = person_name(m.group("name"))
            return Arrives(name, line) if m.group("verb").lower() == "arrives" else Leaves(name, line)
        if m := _SEES.match(text):
            label, confidence, object_id = _sighting(m.group("rest") or "", source, line)
            return Sees(label, confidence, object_id, line)
        raise TranscriptError(source, line, f"unknown event {text!r}: use [NAME arrives], [NAME leaves] or [sees LABEL [CONF] [#ID]]")
    if text.startswith("L~"):
        pattern = text[2:].strip()
        try:
            re.compile(pattern)
        except re.error as exc:
            raise TranscriptError(source, line, f"bad regular expression: {exc}") from None
        return Expect(pattern, True, line)
    m = _PERSON_LINE.match(text)
    if m:
        name, conf, said = m.group("name"), m.group("conf"), m.group("text").strip()
        if name == ROBOT:
            if conf is not None:
                raise TranscriptError(source, line, "a robot line has no confidence: L: text")
            return Expect(said, False, line)
        confidence = 1.0 if conf is None else _confidence(conf.strip(), source, line, "speech confidence")
        return Says(person_name(name), said, confidence, line)
    raise TranscriptError(
        source, line, f"cannot read {_shorten(text)!r}: expected NAME: text, L: text, [event], @directive or # comment"
    )


def _shorten(text: str, limit: int = 60) -> str:
    return text if len(text) <= limit else text[: limit - 1] + "…"


def read_transcript(path: str | Path) -> Transcript:
    """Reads a transcript file.

    Raises:
        TranscriptError: a line is malformed, or the file cannot be read (line 0).
    """
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise TranscriptError(str(path), 0, f"cannot read the transcript: {exc.strerror or exc}") from None
    try:
        raw = data.decode("utf-8")
    except UnicodeDecodeError as exc:  # named by its line, as every other error of a transcript
        line = data.count(b"\n", 0, exc.start) + 1
        raise TranscriptError(str(path), line, "not UTF-8") from None
    text_lines = raw.splitlines()
    lines: list[Line] = []
    title = ""
    for number, text in enumerate(text_lines, start=1):
        item = parse_line(text, str(path), number)
        if item is None:
            continue
        if isinstance(item, Comment) and not title:
            title = item.text
        lines.append(item)
    return Transcript(str(path), title, lines, text_lines)

"""Tab completion in `leolani chat`: slash commands, the names she knows and the transcript's events.

What a line starts with says what it is (TRANSCRIPTS.md): ``/`` a command (``/as`` takes a name, ``/look`` a file),
``[`` an event (``[NAME arrives]``, ``[NAME leaves]``, ``[sees LABEL]``), anything else words said,
in which a name she knows is completed.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence

from prompt_toolkit.completion import (
    CompleteEvent, Completer, Completion, NestedCompleter, PathCompleter, WordCompleter,
)
from prompt_toolkit.document import Document

from leolani_cli.dialogue.session import SLASH_COMMANDS
from leolani_cli.dialogue.transcript import TranscriptError, parse_line

# The word before the cursor, for names: prompt-toolkit's default word is ASCII ([a-zA-Z0-9_]), so
# "Zo" of "Zoë" would not be one. Matched against the reversed text, hence anchored at its start.
_NAME_BEFORE_CURSOR = re.compile(r"^[\w'-]+")
_SEES = "[sees "


class ChatCompleter(Completer):
    """Completes a chat line with prompt-toolkit's word completers, chosen by how the line starts.

    Args:
        names: the people she knows (her friends), as shown ("Anna Maria").
        labels: the labels of things she has seen ("teddy bear").
    """

    def __init__(self, names: Iterable[str] = (), labels: Iterable[str] = ()) -> None:
        self.learn(names, labels)
        commands = [command.split()[0] for command in SLASH_COMMANDS]
        # The command itself is matched whole ("/a" is the start of "/as"): NestedCompleter's own
        # first level splits "/a" into "/" and the word "a".
        self._commands = WordCompleter(commands, ignore_case=True, sentence=True)
        self._arguments = NestedCompleter(
            {"/as": WordCompleter(lambda: self.names, ignore_case=True, sentence=True),
             "/look": PathCompleter(expanduser=True)}, ignore_case=True)
        self._events = WordCompleter(lambda: self.events, ignore_case=True, sentence=True,
                                     display_dict={_SEES: "[sees LABEL]"})
        self._names = WordCompleter(lambda: self.names, ignore_case=True, pattern=_NAME_BEFORE_CURSOR)

    def learn(self, names: Iterable[str], labels: Iterable[str]) -> None:
        """Takes the names and labels to complete from now on."""
        self.names = sorted(set(names), key=str.casefold)
        self.events = event_forms(self.names, sorted(set(labels), key=str.casefold))

    def learn_from(self, brain) -> None:
        """Takes her friends and the labels of what she saw from the brain (the REPL does after each line)."""
        self.learn(brain.friends(), (seen.label for seen in brain.seen()))

    def get_completions(self, document: Document, complete_event: CompleteEvent) -> Iterable[Completion]:
        line = document.text_before_cursor.lstrip()
        if line.startswith("/"):
            completer = self._arguments if " " in line else self._commands
        elif line.startswith("["):
            completer = self._events
        elif document.get_word_before_cursor(pattern=_NAME_BEFORE_CURSOR) or complete_event.completion_requested:
            completer = self._names
        else:
            return  # no name menu after every space typed; Tab still asks for one
        yield from completer.get_completions(document, complete_event)


def event_forms(names: Sequence[str], labels: Sequence[str]) -> list[str]:
    """The event lines to offer: arrivals and departures of the names, sightings of the labels.

    A name is written as a transcript NAME (spaces as ``_``); a form the transcript reader would
    reject (its NAME has no hyphens or apostrophes) is not offered.
    """
    forms = []
    for name in names:
        token = name.replace(" ", "_")
        forms += [f"[{token} arrives]", f"[{token} leaves]"]
    forms += [f"[sees {label}]" for label in labels]
    return [form for form in forms if _readable(form)] + [_SEES]


def _readable(line: str) -> bool:
    try:
        parse_line(line, "<completion>", 1)
    except TranscriptError:
        return False
    return True

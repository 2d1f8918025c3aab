"""`leolani query`'s work, and its command line read without Typer when it is a plain one.

Importing Typer (and Click within it) is a sixth of a `leolani query`'s start (~35 ms of CPU),
and a question asked from a script or another program is the command run most often. So a
command line of the plain shape ``query QUESTION [--as NAME] [--json] [--brain LOCATION]`` (in any
order, each option at most once, no ``--help``, no value that looks like an option) is read here
and answered as Typer would; anything else (help, a mistake, an unknown option) goes to the Typer
app, which answers or explains as before. `query_cmd` registers the same command with Typer.
"""

from __future__ import annotations

import os
from collections.abc import Callable

from leolani_cli.errors import InputError
from leolani_cli.language.names import person_name
from leolani_cli.render import terminal_safe

DEFAULT_SPEAKER = "stranger"
BRAIN_FROM_ENVIRONMENT = "LEOLANI_BRAIN"  # as `options.BrainOption` reads it


def query(question: str, speaker: str = DEFAULT_SPEAKER, brain_location: str | None = None) -> dict:
    """Asks the brain one question; returns the English answer and the claims behind it.

    Raises:
        InputError: the text is empty or not a question the grammar can analyse, or the speaker
            is not a name.
        BrainError: the brain cannot be opened.
    """
    if not question.strip():
        raise InputError("the question is empty")
    speaker = person_name(speaker, "--as")
    from brain_store import open_brain

    from leolani_cli.dialogue.ask import ask
    from leolani_cli.dialogue.clock import WallClock

    brain = open_brain(brain_location)
    try:
        asked = ask(brain, question, speaker, WallClock())
        if not asked.lines:
            raise InputError(f"cannot answer {question.strip()!r}: it is not a question I understand")
    finally:
        brain.close()
    return {"question": question, "speaker": speaker, "act": asked.act, "answer": " ".join(asked.lines),
            "lines": asked.lines, "claims": asked.why["claims"]}


def printed(result: dict, as_json: bool) -> list[str]:
    """What `leolani query` prints for a result: the JSON, or each line made safe for a terminal."""
    if as_json:
        import json

        # JSON escapes control characters itself (ESC is \u001b), so the data stays as stored.
        return [json.dumps(result, ensure_ascii=False, indent=2)]
    return [terminal_safe(line) for line in result["lines"]]


def plain_query(args: list[str]) -> Callable[[], int] | None:
    """The run of a plain ``query`` command line (``args`` after ``query``), or None for any
    other, which the Typer app then reads."""
    question: str | None = None
    values: dict[str, str] = {}
    as_json = False
    i = 0
    while i < len(args):
        word = args[i]
        if word in ("--as", "--brain"):
            if word in values or i + 1 >= len(args) or args[i + 1].startswith("-"):
                return None
            values[word] = args[i + 1]
            i += 2
            continue
        if word == "--json" and not as_json:
            as_json = True
        elif word.startswith("-") or question is not None:
            return None  # --help, an unknown or repeated option, "--", a second argument: Typer's
        else:
            question = word
        i += 1
    if question is None:
        return None
    brain = values.get("--brain") or os.environ.get(BRAIN_FROM_ENVIRONMENT) or None

    def run() -> int:
        for line in printed(query(question, values.get("--as", DEFAULT_SPEAKER), brain), as_json):
            print(line, flush=True)
        return 0

    return run

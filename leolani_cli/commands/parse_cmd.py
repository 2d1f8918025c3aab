"""`leolani parse`: the grammar's analysis of utterances."""

from __future__ import annotations

import json
import sys
from typing import TYPE_CHECKING, Annotated, Optional

import typer

from leolani_cli.errors import InputError
from leolani_cli.language.names import person_name
from leolani_cli.options import ContextBrainOption

if TYPE_CHECKING:
    from rich.console import Console

    from leolani_cli.language.analysis import Analysis


def analysis_record(analysis: Analysis) -> dict:
    """One analysis as the JSON object `parse --json` prints (lab-convention strings, null = asked)."""

    def slot(text: str) -> str | None:
        return None if text == "?" else text

    triples = [
        {"subject": slot(t.subject.text), "predicate": t.predicate, "object": slot(t.object.text),
         "labels": {"subject": t.subject.label, "object": t.object.label},
         "types": {"subject": list(t.subject.types), "object": list(t.object.types)}}
        for t in analysis.triples
    ]
    first = triples[0] if triples else {"subject": None, "predicate": None, "object": None}
    p = analysis.perspective
    record = {
        "utterance": analysis.utterance, "type": analysis.act.value,
        "subject": first["subject"], "predicate": first["predicate"], "object": first["object"],
        "triples": triples,
        "perspective": {"certainty": p.certainty, "polarity": p.polarity, "sentiment": p.sentiment,
                        "emotion": p.emotion},
        "cues": list(analysis.cues), "rule": analysis.rule,
    }
    for key in ("name", "old_label", "new_label", "person", "topic", "wh", "place"):
        value = getattr(analysis, key)
        if value is not None:
            record[key] = value
    return record


def _render(console: Console, analysis: Analysis) -> None:
    from rich.table import Table

    p = analysis.perspective
    table = Table(title=analysis.utterance or "(empty)", title_justify="left", show_header=True)
    for column in ("subject", "predicate", "object", "labels"):
        table.add_column(column)
    for t in analysis.triples:
        table.add_row(t.subject.text, t.predicate, t.object.text or "-",
                      f"{t.subject.label} / {t.object.label or '-'}")
    console.print(f"[bold]{analysis.act.value}[/bold]  rule {analysis.rule}")
    if analysis.triples:
        console.print(table)
    console.print(f"certainty {p.certainty:g}  polarity {p.polarity}  sentiment {p.sentiment:g}  "
                  f"emotion {p.emotion or '-'}  cues {' '.join(analysis.cues) or '-'}")
    extras = {k: getattr(analysis, k) for k in ("name", "old_label", "new_label", "person", "topic", "place")
              if getattr(analysis, k) is not None}
    if extras:
        console.print("  ".join(f"{k} {v}" for k, v in extras.items()))


def known_people(brain_location: str | None) -> tuple[str, ...]:
    """The friends of the brain at the location, as the grammar's known people; none without a brain.

    The grammar's `Context` has one list of people it knows of, ``recent_people``, which also
    resolves he, she and they: with a brain, a pronoun may stand for one of its friends.

    Raises:
        BrainError: the brain cannot be opened.
    """
    if brain_location is None:
        return ()
    from brain_store import open_brain

    with open_brain(brain_location) as brain:
        return tuple(friend.casefold() for friend in brain.friends())


def parse(
    text: Annotated[Optional[str], typer.Argument(metavar="UTTERANCE", help="The utterance, or '-' for one utterance a line on stdin.")] = None,
    speaker: Annotated[str, typer.Option("--speaker", metavar="NAME", help="Who says it ('I', 'me', 'my').")] = "lenka",
    as_json: Annotated[bool, typer.Option("--json", help="One JSON object a line.")] = False,
    brain: ContextBrainOption = None,
) -> None:
    """Show the dialogue act, triples and perspective the grammar finds in an utterance."""
    from leolani_cli.language import Context, understand

    if text is None:
        raise InputError("give an utterance, or '-' to read utterances from standard input")
    speaker = person_name(speaker, "--speaker")
    # The grammar takes the people it has heard of as persons ("Bram" in "I like Bram"); a brain
    # adds everyone it knows as a friend, as the chat does for the people mentioned in it.
    context = Context(speaker=speaker.lower(), recent_people=known_people(brain))
    lines = sys.stdin.read().splitlines() if text == "-" else [text]
    console = None
    if not as_json:
        from rich.console import Console

        console = Console(highlight=False)
    for line in lines:
        analysis = understand(line, context)
        if as_json:
            sys.stdout.write(json.dumps(analysis_record(analysis), ensure_ascii=False) + "\n")
        else:
            _render(console, analysis)


def register(app: typer.Typer) -> None:
    """Adds `parse` to the app."""
    app.command("parse")(parse)

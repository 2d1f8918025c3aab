"""`leolani eval tomi` and `leolani eval babi`: her theory of mind on story benchmarks.

Each story is told to a fresh in-memory brain through the dialogue's port, as a chat would, and
her answers are scored per question type (`leolani_cli.dialogue.story_eval`).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import typer

from leolani_cli.errors import InputError


def register(eval_app: typer.Typer) -> None:
    """Adds `tomi` and `babi` to the `eval` sub-app."""
    eval_app.command("tomi")(tomi)
    eval_app.command("babi")(babi)


def tomi(
    file: Annotated[Path, typer.Argument(help="A ToMi file (bAbI format); its .trace beside it gives the question types.")],
    limit: Annotated[int | None, typer.Option("--limit", min=1, metavar="N", help="Only the first N stories.")] = None,
    errors: Annotated[int, typer.Option("--errors", min=0, metavar="K", help="Show the first K wrong answers.")] = 0,
    as_json: Annotated[bool, typer.Option("--json", help="The scores as one JSON object.")] = False,
) -> None:
    """Accuracy per ToMi question type (first/second order x true/false belief, reality, memory)."""
    _run([file], limit, errors, as_json, "ToMi")


def babi(
    files: Annotated[list[Path], typer.Argument(help="bAbI task files (qa1_..., qa6_...): one score per task.")],
    limit: Annotated[int | None, typer.Option("--limit", min=1, metavar="N", help="Only the first N stories a file.")] = None,
    errors: Annotated[int, typer.Option("--errors", min=0, metavar="K", help="Show the first K wrong answers a file.")] = 0,
    as_json: Annotated[bool, typer.Option("--json", help="One JSON object a file.")] = False,
) -> None:
    """Accuracy per bAbI task."""
    _run(files, limit, errors, as_json, "bAbI")


def _run(files: list[Path], limit: int | None, errors: int, as_json: bool, title: str) -> None:
    from leolani_cli.dialogue.story_eval import StoryFormatError, evaluate

    scores = []
    for path in files:
        try:
            scores.append(evaluate(path, limit))
        except StoryFormatError as exc:
            raise InputError(str(exc)) from exc
    if as_json:
        for s in scores:
            typer.echo(json.dumps({
                "file": s.file, "stories": s.stories, "seconds": round(s.seconds, 3),
                "ms_per_story": round(s.ms_per_story, 2),
                "types": {k: {"asked": s.asked[k], "right": s.right.get(k, 0), "accuracy": round(s.accuracy(k), 2)}
                          for k in sorted(s.asked)},
                "errors": [m.__dict__ for m in s.misses[:errors]],
            }, ensure_ascii=False))
        return
    from rich.console import Console
    from rich.table import Table

    console = Console(highlight=False)
    table = Table(title=f"{title}: answers against gold")
    for column in ("file", "question type", "n", "accuracy %", "ms/story"):
        table.add_column(column, justify="left" if column in ("file", "question type") else "right")
    for s in scores:
        for kind in sorted(s.asked):
            table.add_row(Path(s.file).name, kind, str(s.asked[kind]), f"{s.accuracy(kind):.1f}", f"{s.ms_per_story:.1f}")
    console.print(table)
    for s in scores:
        console.print(f"{Path(s.file).name}: {s.stories} stories in {s.seconds:.1f} s", markup=False)
        for m in s.misses[:errors]:
            console.print(f"{m.file}:{m.line} [{m.kind}] {m.question!r}\n    gold {m.gold}\n    said {m.said}",
                          markup=False)

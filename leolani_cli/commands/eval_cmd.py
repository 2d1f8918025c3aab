"""`leolani eval nlu`: scores the grammar against gold files in the lab's format."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import typer

from leolani_cli.errors import InputError

eval_app = typer.Typer(help="Evaluate the language layer against gold data.", no_args_is_help=True)


@eval_app.command("nlu")
def nlu(
    files: Annotated[list[Path], typer.Argument(help="Gold files: 'utterance: subject predicate object[: perspective]'.")],
    as_json: Annotated[bool, typer.Option("--json", help="One JSON object a file.")] = False,
    errors: Annotated[bool, typer.Option("--errors", help="List every miss with gold and produced.")] = False,
    speaker: Annotated[str, typer.Option("--speaker", metavar="NAME", help="The gold's speaker.")] = "lenka",
    robot: Annotated[str, typer.Option("--robot", metavar="NAME", help="The gold's robot.")] = "leolani",
) -> None:
    """Triple accuracy (subject, predicate and object all right), per element, and perspective accuracy."""
    from leolani_cli.language.nlu_eval import GoldFormatError, evaluate

    try:
        scores = evaluate(files, speaker=speaker, robot=robot)
    except GoldFormatError as exc:
        raise InputError(str(exc)) from exc
    if as_json:
        for score in scores:
            typer.echo(json.dumps(score.as_dict(errors=errors), ensure_ascii=False))
        return
    from rich.console import Console
    from rich.table import Table

    console = Console(highlight=False)
    table = Table(title="NLU against gold")
    for column in ("file", "n", "triple", "subj", "pred", "obj", "persp"):
        table.add_column(column, justify="left" if column == "file" else "right")
    for score in scores:
        elements = score.element_accuracy()
        table.add_row(score.file, str(score.utterances), f"{score.triple_accuracy:.1f}",
                      f"{elements['subject']:.1f}", f"{elements['predicate']:.1f}", f"{elements['object']:.1f}",
                      f"{score.perspective_accuracy:.1f}")
    console.print(table)
    if errors:
        for score in scores:
            for miss in score.misses:
                what = "triple" if not miss.triple_ok else "perspective"
                console.print(f"{score.file}:{miss.line} [{what}] {miss.utterance!r}\n"
                              f"    gold     {' '.join(miss.gold)} : {miss.gold_perspective}\n"
                              f"    produced {' '.join(miss.produced)} : {miss.produced_perspective}",
                              markup=False)


def register(app: typer.Typer) -> None:
    """Adds the `eval` sub-app (with `nlu`) to the app."""
    from leolani_cli.commands import eval_stories_cmd

    eval_stories_cmd.register(eval_app)  # `eval tomi` and `eval babi`
    app.add_typer(eval_app, name="eval")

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


def dialogue_group(path: Path) -> str:
    """The group a transcript belongs to: its name without the last ``-`` segment.

    ``b1-any-predicate-live-town.txt`` is in ``b1-any-predicate-live``; a name without ``-``
    is its own group. The generalisation sets name files ``<set>-<point>-<topic>``, so topics of
    several words share the group of their first words (see tests/dialogue/generalisation).
    """
    stem = path.stem
    return stem.rsplit("-", 1)[0] if "-" in stem else stem


def point_group(path: Path) -> str:
    """The coarser group: the name's first two ``-`` segments, the set and the point of its issue
    (``b1-any-predicate-live-town.txt`` is in ``b1-any``, ``b1-self-who-am-i.txt`` in ``b1-self``)."""
    parts = path.stem.split("-")
    return "-".join(parts[:2]) if len(parts) > 2 else path.stem


@eval_app.command("dialogue")
def dialogue(
    directory: Annotated[Path, typer.Argument(help="A directory of transcripts (*.txt), lenient or strict.")],
    as_json: Annotated[bool, typer.Option("--json", help="One JSON object: groups and files.")] = False,
    by: Annotated[str, typer.Option("--by", help="Group by 'point' (the name's first two '-' segments) "
                                                 "or 'topic' (the name up to its last '-').")] = "point",
    prefix: Annotated[str, typer.Option("--prefix", help="Only the files whose name starts so (e.g. 'b1-').")] = "",
) -> None:
    """Pass rate of every transcript in DIRECTORY, per file group and in all (each on a fresh brain)."""
    from leolani_cli.commands.replay_cmd import replay

    if not directory.is_dir():
        raise InputError(f"{directory}: not a directory")
    if by not in ("topic", "point"):
        raise InputError(f"--by {by!r}: expected 'point' or 'topic'")
    files = sorted(p for p in directory.glob("*.txt") if p.name.startswith(prefix))
    if not files:
        raise InputError(f"{directory}: no *.txt transcripts")
    group_of = dialogue_group if by == "topic" else point_group
    groups: dict[str, list[tuple[str, bool]]] = {}
    for path, passed, _, _ in replay(files):
        groups.setdefault(group_of(Path(path)), []).append((Path(path).name, passed))
    total = sum(len(v) for v in groups.values())
    passed_total = sum(p for v in groups.values() for _, p in v)
    if as_json:
        typer.echo(json.dumps({
            "passed": passed_total, "files": total, "rate": round(100 * passed_total / total, 1),
            "groups": {g: {"passed": sum(p for _, p in v), "files": len(v),
                           "rate": round(100 * sum(p for _, p in v) / len(v), 1),
                           "failed": [n for n, p in v if not p]} for g, v in sorted(groups.items())},
        }, ensure_ascii=False))
        return
    from rich.console import Console
    from rich.table import Table

    table = Table(title=f"Dialogue transcripts in {directory}")
    for column in ("group", "passed", "files", "rate"):
        table.add_column(column, justify="left" if column == "group" else "right")
    for group, results in sorted(groups.items()):
        ok = sum(p for _, p in results)
        table.add_row(group, str(ok), str(len(results)), f"{100 * ok / len(results):.1f}")
    table.add_row("all", str(passed_total), str(total), f"{100 * passed_total / total:.1f}")
    Console(highlight=False).print(table)


def register(app: typer.Typer) -> None:
    """Adds the `eval` sub-app (with `nlu`) to the app."""
    from leolani_cli.commands import eval_stories_cmd

    eval_stories_cmd.register(eval_app)  # `eval tomi` and `eval babi`
    app.add_typer(eval_app, name="eval")

"""`leolani brain stats|check|export|import|reset`: look after the brain itself."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Annotated, Optional

import typer

from leolani_cli.errors import InputError
from leolani_cli.options import BrainOption
from leolani_cli.render import print_table

brain_app = typer.Typer(help="Inspect, export, import or reset the brain.", no_args_is_help=True)

FormatOption = Annotated[
    Optional[str],
    typer.Option("--format", "-f", metavar="FORMAT", help="trig, nquads, turtle (graphs merged) or jsonld. Default: from the file name, else trig."),
]


@brain_app.command("stats")
def stats(brain: BrainOption = None) -> None:
    """How much the brain holds."""
    from brain_store import open_brain

    with open_brain(brain, create=brain is None) as b:
        s = b.stats()
    rows = [
        ("location", s.location), ("backend", s.backend), ("triples", s.triples), ("claims", s.claims),
        ("mentions", s.mentions), ("people", s.people), ("friends", s.friends), ("chats", s.chats),
        ("observations", s.observations), ("sources", s.sources),
    ]
    print_table("Brain", ("what", "count"), rows)


@brain_app.command("check")
def check(
    brain: BrainOption = None,
    repair: Annotated[bool, typer.Option("--repair", help="First write the mention digests, label words and kind index entries the brain lacks, from the GRaSP graphs, and recount the kept tallies that differ from a recount (both are caches).")] = False,
) -> None:
    """Check the brain's consistency: every mention one claim and one source, every utterance
    one text, one speaker and one chat. Exit 1 and list what is wrong, if anything."""
    from brain_store import open_brain

    with open_brain(brain, create=False) as b:
        if repair:
            print(f"{b.location}: {b.repair_digests()} mention digests written")
            print(f"{b.location}: {b.repair_label_words()} label words written")
            kinds = b.repair_kinds()
            if kinds is not None:
                print(f"{b.location}: {kinds} kind index entries written")
        problems = b.check()
        location = b.location
        # Kept tallies (a cache) against a full recount: recounted with --repair, else reported.
        drifted = False
        for line in b.repair_tallies(fix=repair):
            print(f"{location}: {line}")
            drifted = drifted or line.startswith("drifted")
    if drifted and not problems:
        print(f"{location}: tallies drifted from a recount; `leolani brain check --repair` recounts them")
        raise typer.Exit(1)
    if not problems:
        print(f"{location}: consistent")
        return
    for problem in problems:
        print(problem.line())
    raise typer.Exit(1)


@brain_app.command("export")
def export(
    file: Annotated[Optional[Path], typer.Argument(metavar="FILE", help="Where to write; standard output by default.", show_default=False)] = None,
    fmt: FormatOption = None,
    brain: BrainOption = None,
) -> None:
    """Write the whole brain as RDF."""
    from brain_store import open_brain
    from brain_store.brain import format_for_path

    chosen = fmt or (format_for_path(str(file)) if file else None) or "trig"
    with open_brain(brain, create=brain is None) as b:
        data = b.export(chosen)
    if file is None:
        sys.stdout.buffer.write(data)
        sys.stdout.flush()
        return
    _write_file(file, data)


def _write_file(file: Path, data: bytes) -> None:
    from brain_store.errors import BrainError

    if file.is_dir():  # checked first: writing the .part beside it would leave it behind
        raise BrainError(f"cannot write {file}: Is a directory")
    try:
        tmp = file.with_name(file.name + ".part")
        tmp.write_bytes(data)
        tmp.replace(file)
    except OSError as exc:
        try:
            tmp.unlink(missing_ok=True)  # a failed export leaves nothing behind
        except OSError:
            pass
        raise BrainError(f"cannot write {file}: {exc.strerror or exc}") from exc


@brain_app.command("import")
def import_(
    file: Annotated[Path, typer.Argument(metavar="FILE", help="An RDF file (.trig, .nq, .ttl, .jsonld), or - for standard input.")],
    fmt: FormatOption = None,
    brain: BrainOption = None,
) -> None:
    """Add the triples of an RDF file to the brain (all or nothing)."""
    from brain_store import open_brain
    from brain_store.brain import format_for_path

    if str(file) == "-":
        data = sys.stdin.buffer.read()
        chosen = fmt or "trig"
    else:
        if not file.exists():
            raise InputError(f"no such file: {file}")
        if not file.is_file():  # a directory, a FIFO or a device would block or fail to read
            raise InputError(f"not a regular file: {file}")
        chosen = fmt or format_for_path(str(file))
        if chosen is None:
            raise InputError(f"cannot tell the RDF format of {file}: give --format")
        try:
            data = file.read_bytes()
        except OSError as exc:
            raise InputError(f"cannot read {file}: {exc.strerror}") from exc
    with open_brain(brain) as b:
        count = b.import_data(data, chosen)
    print(f"imported {count} quads into {b.location}")


@brain_app.command("reset")
def reset(
    yes: Annotated[bool, typer.Option("--yes", "-y", help="Do not ask.")] = False,
    brain: BrainOption = None,
) -> None:
    """Forget everything the brain holds (the ontology stays)."""
    from brain_store import open_brain

    with open_brain(brain, create=brain is None) as b:
        if not yes:
            if not sys.stdin.isatty():
                raise InputError("reset needs --yes when standard input is not a terminal")
            if not typer.confirm(f"Forget everything in {b.location}?", default=False):
                print("nothing was changed")
                return
        b.reset()
    print(f"reset {b.location}")


def register(app: typer.Typer) -> None:
    app.add_typer(brain_app, name="brain")

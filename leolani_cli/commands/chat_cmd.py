"""`leolani chat [--as NAME] [--brain PATH|URL]`: talk with Leolani (a REPL, or transcript lines piped in)."""

from __future__ import annotations

import sys
from typing import Annotated

import typer

from leolani_cli.options import BrainOption  # noqa: E402  (honours LEOLANI_BRAIN)
AsOption = Annotated[str | None, typer.Option("--as", help="Who is speaking plain text.")]


def open_session(brain_location: str | None, speaker: str | None, source: str):
    """A chat session over the brain at the location (the default brain when None)."""
    from brain_store import open_brain

    from leolani_cli.dialogue.clock import WallClock
    from leolani_cli.dialogue.controller import Controller
    from leolani_cli.dialogue.session import ChatSession, SessionClock

    if speaker is not None and not all(w.isalpha() for w in speaker.replace("_", " ").split()):
        from leolani_cli.app import InputError

        raise InputError(f"--as needs a name of letters only, not {speaker!r}")
    brain = open_brain(brain_location)
    clock = SessionClock(WallClock())
    return ChatSession(Controller(brain, clock), clock, speaker, source)


def run_piped(session, lines, out=sys.stdout, err=sys.stderr) -> int:
    """Feeds transcript lines; prints only the robot's lines as ``L: …``. Returns the exit code."""
    errors = 0
    for text in lines:
        reply = session.feed(text.rstrip("\n"))
        if reply.error:
            errors += 1
            print(f"leolani: error: {reply.error}", file=err)
        for line in reply.lines:
            print(f"L: {line}", file=out, flush=True)
        if reply.quit:
            break
    return 4 if errors else 0


def history_path():
    from pathlib import Path

    from platformdirs import user_data_dir

    directory = Path(user_data_dir("leolani", appauthor=False))
    directory.mkdir(parents=True, exist_ok=True)
    return directory / "chat_history"


def why_tree(why: dict):
    """The /why answer as a Rich tree: intention, desire, reason; claims, mentions, perspectives."""
    from rich.markup import escape
    from rich.tree import Tree

    tree = Tree(f"[bold]{escape(why['intention'])}[/bold]")
    if why.get("desire"):
        tree.add(f"desire: {escape(why['desire'])}")
    if why.get("reason"):
        tree.add(f"because: {escape(why['reason'])}")
    if why["claims"]:
        answer = tree.add("last answer")
        for claim in why["claims"]:
            node = answer.add(f"claim: {escape(claim['claim'])}")
            for m in claim["mentions"]:
                perspective = ", ".join(v for v in (m["polarity"], m["certainty"], m["sentiment"], m["emotion"]) if v)
                said = f' "{escape(m["utterance"])}"' if m.get("utterance") else ""
                node.add(f"{escape(m['source'])} ({m['kind']}) at {m['time']}{said}: {perspective}")
    return tree


def run_repl(session, input=None, output=None, history=None) -> int:
    """The prompt-toolkit REPL: completion of names and commands, a status line, history."""
    from prompt_toolkit import PromptSession
    from prompt_toolkit.completion import WordCompleter
    from prompt_toolkit.history import FileHistory, InMemoryHistory
    from rich.console import Console

    from leolani_cli.dialogue.session import SLASH_COMMANDS

    console = Console(file=output and _OutputWriter(output), force_terminal=output is None or None)
    words = [c.split()[0] for c in SLASH_COMMANDS]

    def completions():
        return words + session.controller.brain.friends()

    def status():
        s = session.controller.status()
        view = ", ".join(s["in_view"]) or "nobody"
        return f" in view: {view} | {s['intention']} | speaking: {session.speaker or '?'}"

    prompt = PromptSession(
        history=history if history is not None else (InMemoryHistory() if input is not None else FileHistory(str(history_path()))),
        completer=WordCompleter(completions, ignore_case=True, sentence=True),
        bottom_toolbar=status,
        input=input,
        output=output,
    )
    while True:
        try:
            text = prompt.prompt(f"{session.speaker or 'you'}> ")
        except (EOFError, KeyboardInterrupt):
            break
        reply = session.feed(text)
        if reply.error:
            console.print(f"[red]error:[/red] {_escape(reply.error)}")
        for line in reply.info:
            console.print(_escape(line))
        if reply.why is not None:
            console.print(why_tree(reply.why))
        for line in reply.lines:
            console.print(f"[bold cyan]L:[/bold cyan] {_escape(line)}")
        if reply.quit:
            break
    return 0


def _escape(text: str) -> str:
    from rich.markup import escape

    return escape(text)


class _OutputWriter:
    """A file-like view of a prompt-toolkit output, so Rich can print through it in tests."""

    def __init__(self, output) -> None:
        self.output = output

    def write(self, text: str) -> int:
        self.output.write(text)
        self.output.flush()
        return len(text)

    def flush(self) -> None:
        self.output.flush()


def register(app: typer.Typer) -> None:
    @app.command("chat")
    def chat(speaker: AsOption = None, brain: BrainOption = None) -> None:
        """Talk with Leolani. Piped standard input is read as transcript lines."""
        interactive = sys.stdin.isatty()
        session = open_session(brain, speaker, "<terminal>" if interactive else "<stdin>")
        try:
            code = run_repl(session) if interactive else run_piped(session, sys.stdin)
        finally:
            session.controller.brain.close()
        if code:
            raise typer.Exit(code)

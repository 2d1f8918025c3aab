"""`leolani chat [--as NAME] [--brain LOCATION] [--mic | --audio FILE.wav...] [--speak] [--speak-to DIR]`:
talk with Leolani (a REPL, transcript lines piped in, or speech)."""

from __future__ import annotations

import sys
from collections.abc import Iterable
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, TextIO

import typer

from leolani_cli.dialogue.port import said
from leolani_cli.errors import InputError
from leolani_cli.exit_status import ExitStatus
from leolani_cli.language.names import person_name
from leolani_cli.options import BrainOption
from leolani_cli.render import terminal_safe
from leolani_cli.speech_options import AsrOption, AudioOption, MicOption, SpeakOption, SpeakToOption, VoiceOption

if TYPE_CHECKING:
    from prompt_toolkit.history import History
    from prompt_toolkit.input import Input
    from prompt_toolkit.output import Output
    from rich.tree import Tree

    from leolani_cli.dialogue.session import ChatSession

AsOption = Annotated[str | None, typer.Option("--as", metavar="NAME", help="Who is speaking plain text.")]


def open_session(brain_location: str | None, speaker: str | None, source: str) -> ChatSession:
    """A chat session over the brain at the location (the default brain when None).

    Raises:
        InvalidName: the speaker is not a person's name.
        BrainError: the brain cannot be opened.
    """
    from brain_store import open_brain

    from leolani_cli.dialogue.clock import WallClock
    from leolani_cli.dialogue.controller import Controller
    from leolani_cli.dialogue.session import ChatSession, SessionClock

    if speaker is not None:
        speaker = person_name(speaker, "--as")
    brain = open_brain(brain_location)
    clock = SessionClock(WallClock())

    def camera():
        # Imported on the first /look: the vision libraries take seconds to load.
        from leolani_cli.senses.vision.eyes import Eyes

        return Eyes.open(brain, clock=clock.now)

    return ChatSession(Controller(brain, clock), clock, speaker, source, camera=camera)


def run_piped(session: ChatSession, lines: Iterable[str | bytes], out: TextIO = sys.stdout,
              err: TextIO = sys.stderr) -> int:
    """Feeds transcript lines; prints the robot's lines as ``L: …`` and what a slash command shows.

    Lines given as bytes are decoded as UTF-8; one that is not UTF-8 is read with replacement
    characters, and the chat says which line it was and goes on. Returns the exit code: 0 when
    the input ran out or was quit, also after lines it reported and went past — a chat that
    handled a bad line has done its job (input that stops a command, such as a brain that cannot
    be opened, raises before or out of this loop and gets its own status).
    """
    for number, raw in enumerate(lines, start=1):
        if isinstance(raw, bytes):
            try:
                raw = raw.decode("utf-8")
            except UnicodeDecodeError:
                raw = raw.decode("utf-8", errors="replace")
                print(f"leolani: error: {session.source}:{number}: not UTF-8; read with replacement characters",
                      file=err)
        reply = session.feed(raw.rstrip("\r\n"))
        if reply.error:
            print(f"leolani: error: {terminal_safe(reply.error)}", file=err)
        for line in reply.info:
            print(terminal_safe(line), file=out)
        if reply.why is not None:
            _print_why(reply.why, out)
        for line in reply.lines:
            print(f"L: {terminal_safe(line)}", file=out, flush=True)
        if reply.quit:
            break
    return int(ExitStatus.OK)


def _print_why(why: dict, out: TextIO) -> None:
    from rich.console import Console

    Console(file=out, color_system=None, width=100, force_terminal=False).print(why_tree(why))


def history_path() -> Path:
    from platformdirs import user_data_dir

    directory = Path(user_data_dir("leolani", appauthor=False))
    directory.mkdir(parents=True, exist_ok=True)
    return directory / "chat_history"


def why_tree(why: dict) -> Tree:
    """The /why answer as a Rich tree: intention, desire, reason; claims, mentions, perspectives."""
    from rich.tree import Tree

    tree = Tree(f"[bold]{_escape(why['intention'])}[/bold]")
    if why.get("desire"):
        tree.add(f"desire: {_escape(why['desire'])}")
    if why.get("reason"):
        tree.add(f"because: {_escape(why['reason'])}")
    if why["claims"]:
        answer = tree.add("last answer")
        for claim in why["claims"]:
            node = answer.add(f"claim: {_escape(claim['claim'])}")
            for m in claim["mentions"]:
                perspective = ", ".join(v for v in (m["polarity"], m["certainty"], m["sentiment"], m["emotion"]) if v)
                said = f' "{_escape(m["utterance"])}"' if m.get("utterance") else ""
                node.add(f"{_escape(m['source'])} ({m['kind']}) at {m['time']}{said}: {perspective}")
    return tree


def run_repl(session: ChatSession, input: Input | None = None, output: Output | None = None,
             history: History | None = None) -> int:
    """The prompt-toolkit REPL: Tab completion (see `chat_completion`), a status line, history.

    Args:
        session: the chat session lines are fed to.
        input: a prompt-toolkit input; the terminal when None.
        output: a prompt-toolkit output; the terminal when None. Replies are printed through it too.
        history: the prompt's history; the chat history file when None and ``input`` is None.
    """
    from prompt_toolkit import PromptSession
    from prompt_toolkit.history import FileHistory, InMemoryHistory
    from rich.console import Console

    from leolani_cli.commands.chat_completion import ChatCompleter

    if output is None:
        console = Console(force_terminal=True)
    else:
        # Through the prompt's own output, as wide as it says it is, so a test reads what a user sees.
        console = Console(file=_OutputWriter(output), width=output.get_size().columns)
    completer = ChatCompleter()

    def status() -> str:
        s = session.controller.status()
        view = ", ".join(s["in_view"]) or "nobody"
        return terminal_safe(f" in view: {view} | {s['intention']} | speaking: {session.speaker or '?'}")

    if history is None:
        history = InMemoryHistory() if input is not None else FileHistory(str(history_path()))
    prompt = PromptSession(history=history, completer=completer, bottom_toolbar=status, input=input, output=output)
    completer.learn_from(session.controller.brain)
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
        completer.learn_from(session.controller.brain)
    return 0


def _escape(text: str) -> str:
    """Text from the brain or the user, printed by Rich: no markup, no terminal control sequences."""
    from rich.markup import escape

    return escape(terminal_safe(text))


class _OutputWriter:
    """A file-like view of a prompt-toolkit output, so Rich can print through it in tests."""

    def __init__(self, output: Output) -> None:
        self.output = output

    def write(self, text: str) -> int:
        self.output.write(text)
        self.output.flush()
        return len(text)

    def flush(self) -> None:
        self.output.flush()


def run_spoken(session: ChatSession, utterances: Iterable, out: TextIO = sys.stdout) -> int:
    """A spoken conversation: each utterance heard is shown with its confidence, then her replies.

    Returns:
        The exit code (0, also when a file could not be heard: that is told and the turns go on).
    """
    loop = session.transcript.loop
    for utterance in utterances:
        session.clock.tick()
        print(f"heard ({utterance.confidence:.2f}): {terminal_safe(utterance.text)}", file=out, flush=True)
        for line in said(loop.step(utterance)):
            print(f"L: {terminal_safe(line)}", file=out, flush=True)
    return int(ExitStatus.OK)


def _spoken(session: ChatSession, mic: bool, audio: list[Path] | None, asr: str, speak: bool,
            speak_to: Path | None, voice: str, err: TextIO = sys.stderr) -> int | None:
    """Sets up the speech of a chat; runs it when it is spoken (returns its exit code), else None.

    Raises:
        InputError: --mic with --audio, an audio file that is not there, or a recogniser, voice or
            device that cannot be had.
    """
    from leolani_cli.dialogue.port import SensorError
    from leolani_cli.senses.spoken import SpokenChat

    if mic and audio:
        raise InputError("--mic and --audio: choose one")
    # A file named that is not there stops the chat before it starts (as any missing input file);
    # one that is there but cannot be heard is told, and the turns go on.
    missing = next((path for path in audio or () if not path.is_file()), None)
    if missing is not None:
        raise InputError(f"no such audio file: {missing}")

    def told(exc: Exception) -> None:
        # A file that cannot be heard is told and the turns go on: like a line that cannot be
        # read, it does not make the chat fail (see `run_piped`).
        print(f"leolani: error: {terminal_safe(str(exc))}", file=err)

    try:
        # The recogniser expects the names of the friends she knows (as the controller read them).
        # Not her own: alone in the prompt it pulls a stranger's name to it ("My name is Leolani").
        spoken = SpokenChat(asr=asr if (mic or audio) else None, speak=speak, speak_to=speak_to, voice=voice,
                            expected_names=session.controller.people.names())
        session.transcript.loop.sinks.extend(spoken.sinks)  # typed or heard, the replies are spoken
        if not (mic or audio):
            return None
        if audio:
            events = spoken.audio_events(audio, now=session.clock.now, on_error=told)
        else:
            events = spoken.microphone_events(now=session.clock.now)
        code = run_spoken(session, events)
    except SensorError as exc:
        raise InputError(str(exc)) from None
    return code


def register(app: typer.Typer) -> None:
    @app.command("chat")
    def chat(
        speaker: AsOption = None,
        brain: BrainOption = None,
        mic: MicOption = False,
        audio: AudioOption = None,
        asr: AsrOption = "whisper",
        speak: SpeakOption = False,
        speak_to: SpeakToOption = None,
        voice: VoiceOption = "espeak-ng",
    ) -> None:
        """Talk with Leolani. Piped standard input is read as transcript lines; --mic or --audio talk."""
        interactive = sys.stdin.isatty()
        session = open_session(brain, speaker, "<terminal>" if interactive else "<stdin>")
        try:
            code = None
            if mic or audio or speak or speak_to is not None:
                code = _spoken(session, mic, audio, asr, speak, speak_to, voice)
            if code is None:
                code = run_repl(session) if interactive else run_piped(session, sys.stdin.buffer)
        finally:
            session.controller.brain.close()
        if code:
            raise typer.Exit(code)

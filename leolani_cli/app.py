"""The `leolani` command: one Typer app; each command lives in `leolani_cli/commands/`.

Exceptions from the core are mapped to one-line errors and exit codes here, and only here.
Typer is imported when the app is built: a plain `leolani query` runs without it
(`commands/query_run.plain_query`; issue 16, the cold start).
"""

from __future__ import annotations

import importlib
import os
import sys
from functools import cache
from typing import TYPE_CHECKING, Annotated

from brain_store.errors import BrainError, FormatError
from leolani_cli.errors import InputError
from leolani_cli.language.names import InvalidName
from leolani_cli.exit_status import ExitStatus

if TYPE_CHECKING:
    import typer

# The commands, in the order `leolani --help` lists them; each is `leolani_cli.commands.NAME_cmd`.
COMMANDS = ("brain", "parse", "eval", "chat", "query", "dump", "replay", "perceive", "listen", "run")


@cache
def _typer():
    """Typer, imported (and adjusted) when the app is first built."""
    global typer
    import typer

    from leolani_cli.help_types import plain_help_types
    from leolani_cli.typer_fast import install as skip_pydantic_for_plain_parameters

    # Before any command runs: a text or flag parameter then costs no pydantic import (0.07-0.17 s).
    skip_pydantic_for_plain_parameters()
    plain_help_types()
    return typer


def _print_version(wanted: bool) -> None:
    if not wanted:
        return
    from importlib.metadata import version

    typer.echo(f"leolani {version('leolani')}")
    raise typer.Exit()


def _leolani(
    version: Annotated[
        bool, typer.Option("--version", callback=_print_version, is_eager=True, help="Show the version and exit.")
    ] = False,
) -> None:
    # Only --version lives here; Typer needs the callback to give the app options of its own.
    pass


def make_app(only: str | None = None) -> typer.Typer:
    """The `leolani` app with every command, or with the command ``only`` alone: a run of one
    command imports that command's module and builds its parameters, not the other eight's."""
    typer = _typer()
    made = typer.Typer(
        name="leolani",
        help="Leolani: a social-robot brain with a theory of mind.",
        no_args_is_help=True,
        pretty_exceptions_enable=False,
        add_completion=False,
    )
    made.callback()(_leolani)
    for name in COMMANDS if only is None else (only,):
        importlib.import_module(f"leolani_cli.commands.{name}_cmd").register(made)
    return made


def __getattr__(name: str) -> typer.Typer:
    # `leolani_cli.app.app`, the whole app, built when asked for (documentation, tests).
    if name == "app":
        return make_app()
    if name == "typer":
        return _typer()
    raise AttributeError(name)


def _command_named(argv: list[str]) -> str | None:
    """The command a command line runs, when its first word is one (else None: the whole app
    answers, for --help, --version, or a mistyped command with its suggestions)."""
    return argv[0] if argv and argv[0] in COMMANDS else None


def _fail(message: str, status: ExitStatus) -> int:
    first_line = " ".join(str(message).split()) or "unknown error"
    print(f"leolani: error: {first_line}", file=sys.stderr)
    return int(status)


def run(argv: list[str] | None = None) -> int:
    """Runs the CLI and returns its exit code; every error becomes one line on standard error."""
    args = sys.argv[1:] if argv is None else list(argv)
    plain = _plain_run(args)
    # Typer's own exceptions, only when Typer runs (a plain query never raises them).
    exits, interrupted = ((), (KeyboardInterrupt, EOFError)) if plain is not None else \
        (_typer().Exit, (_typer().Abort, KeyboardInterrupt, EOFError))
    try:
        if plain is not None:
            code = plain()
        else:
            code = make_app(_command_named(args))(args=args, prog_name="leolani", standalone_mode=False)
    except exits as exc:
        return exc.exit_code
    except interrupted:
        return _fail("interrupted", ExitStatus.INTERRUPTED)
    except FormatError as exc:
        return _fail(str(exc), ExitStatus.INPUT)
    except BrainError as exc:
        return _fail(str(exc), ExitStatus.BRAIN)
    except (InputError, InvalidName) as exc:
        return _fail(str(exc), ExitStatus.INPUT)
    except BrokenPipeError:
        return int(ExitStatus.OK)
    except Exception as exc:  # noqa: BLE001 - the one place that turns any failure into one line
        if _is_usage_error(exc):
            exc.show()
            return int(getattr(exc, "exit_code", ExitStatus.USAGE))
        if os.environ.get("LEOLANI_DEBUG"):
            raise
        return _fail(f"internal error: {type(exc).__name__}: {exc} (set LEOLANI_DEBUG=1 for details)", ExitStatus.INTERNAL)
    return code if isinstance(code, int) else int(ExitStatus.OK)


def _plain_run(args: list[str]):
    """The run of a command line that needs no Typer (a plain query), else None."""
    if args[:1] != ["query"]:
        return None
    from leolani_cli.commands.query_run import plain_query

    return plain_query(args[1:])


def _is_usage_error(exc: Exception) -> bool:
    # Typer vendors click from 0.29 on, so its exceptions are not click's: recognise them by shape.
    return hasattr(exc, "show") and hasattr(exc, "exit_code")


def main() -> None:
    sys.exit(run())

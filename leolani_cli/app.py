"""The `leolani` command: one Typer app; each command lives in `leolani_cli/commands/`.

Exceptions from the core are mapped to one-line errors and exit codes here, and only here.
"""

from __future__ import annotations

import os
import sys
from typing import Annotated

import typer

from brain_store.errors import BrainError, FormatError
from leolani_cli.commands import (
    brain_cmd, chat_cmd, dump_cmd, eval_cmd, listen_cmd, parse_cmd, perceive_cmd, query_cmd, replay_cmd,
)
from leolani_cli.commands import run_cmd  # the robot loop (docs/ROBOT.md)
from leolani_cli.errors import InputError
from leolani_cli.language.names import InvalidName
from leolani_cli.exit_status import ExitStatus
from leolani_cli.help_types import plain_help_types

app = typer.Typer(
    name="leolani",
    help="Leolani: a social-robot brain with a theory of mind.",
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    add_completion=False,
)


def _print_version(wanted: bool) -> None:
    if not wanted:
        return
    from importlib.metadata import version

    typer.echo(f"leolani {version('leolani')}")
    raise typer.Exit()


@app.callback()
def _leolani(
    version: Annotated[
        bool, typer.Option("--version", callback=_print_version, is_eager=True, help="Show the version and exit.")
    ] = False,
) -> None:
    # Only --version lives here; Typer needs the callback to give the app options of its own.
    pass


plain_help_types()
for _command in (brain_cmd, parse_cmd, eval_cmd, chat_cmd, query_cmd, dump_cmd, replay_cmd, perceive_cmd, listen_cmd):
    _command.register(app)
run_cmd.register(app)


def _fail(message: str, status: ExitStatus) -> int:
    first_line = " ".join(str(message).split()) or "unknown error"
    print(f"leolani: error: {first_line}", file=sys.stderr)
    return int(status)


def run(argv: list[str] | None = None) -> int:
    """Runs the CLI and returns its exit code; every error becomes one line on standard error."""
    try:
        code = app(args=argv, prog_name="leolani", standalone_mode=False)
    except typer.Exit as exc:
        return exc.exit_code
    except (typer.Abort, KeyboardInterrupt, EOFError):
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


def _is_usage_error(exc: Exception) -> bool:
    # Typer vendors click from 0.29 on, so its exceptions are not click's: recognise them by shape.
    return hasattr(exc, "show") and hasattr(exc, "exit_code")


def main() -> None:
    sys.exit(run())

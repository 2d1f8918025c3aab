"""A command's start imports what that command uses (docs/PERFORMANCE.md, cold start)."""

from __future__ import annotations

import subprocess
import sys

from leolani_cli.app import COMMANDS, run


def _modules_after(argv: list[str], wanted: tuple[str, ...]) -> list[str]:
    script = ("import sys\nfrom leolani_cli.app import run\n"
              f"code = run({argv!r})\n"
              f"print(code, sorted(m for m in sys.modules if m.split('.')[0] in {wanted!r} or m in {wanted!r}))\n")
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    return done.stdout.splitlines()[-1].split(" ", 1)


def test_a_query_imports_neither_pydantic_nor_the_other_commands(tmp_path):
    others = tuple(f"leolani_cli.commands.{name}_cmd" for name in COMMANDS if name != "query")
    code, modules = _modules_after(["query", "who likes rabbits", "--brain", str(tmp_path / "brain")],
                                   ("pydantic", "pydantic_core", *others))
    assert (code, modules) == ("0", "[]")


def test_text_and_flag_parameters_still_reach_the_command_as_typed(tmp_path, capsys):
    assert run(["query", "who likes rabbits", "--as", "Bram", "--json", "--brain", str(tmp_path / "brain")]) == 0
    out = capsys.readouterr().out
    assert '"speaker": "Bram"' in out


def test_the_whole_app_answers_help_and_mistyped_commands(capsys):
    assert run(["--help"]) == 0
    listed = capsys.readouterr().out
    assert all(name in listed for name in COMMANDS)
    assert run(["quer", "x"]) == 2
    assert "query" in capsys.readouterr().err


def test_a_plain_query_runs_without_typer_and_answers_as_typer_would(tmp_path):
    brain = str(tmp_path / "brain")
    code, modules = _modules_after(["query", "who likes rabbits", "--as", "Bram", "--json", "--brain", brain],
                                   ("typer", "click"))
    assert (code, modules) == ("0", "[]")
    # Anything but the plain shape is Typer's: help, a missing question, an unknown option.
    for argv in (["query", "--help"], ["query"], ["query", "x", "--nope"], ["query", "--as", "--json", "x"]):
        _, modules = _modules_after(argv + ["--brain", brain] if argv[-1] != "--help" else argv, ("typer",))
        assert "typer" in modules, argv


def test_a_plain_query_and_typer_print_the_same(tmp_path, capsys, monkeypatch):
    from leolani_cli.commands import query_run

    brain = str(tmp_path / "brain")
    argv = ["query", "who are your friends", "--as", "Bram", "--brain", brain]
    assert run(argv) == 0
    plain = capsys.readouterr().out
    monkeypatch.setattr(query_run, "plain_query", lambda args: None)  # every command line to Typer
    assert run(argv) == 0
    assert capsys.readouterr().out == plain
    assert run(["query", "", "--brain", brain]) == 4  # the same one-line error either way

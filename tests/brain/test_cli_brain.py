"""`leolani brain …` as a user runs it: real subprocesses and in-process calls."""

from __future__ import annotations

import os

import pytest

from pyoxigraph import Dataset, RdfFormat, parse

from brain_store import open_brain
from leolani_cli.app import run
from tests.brain.helpers import at, say
from tests.brain.test_locations import leolani


def _filled(location: str) -> None:
    with open_brain(location) as brain:
        brain.add_friend("Lenka")
        chat = brain.start_chat("Lenka", at(0))  # a minted id: an import keeps it (numbers are renamed)
        say(brain, "Lenka", "Lenka", "be-from", "Serbia", chat=chat, text="I am from Serbia")


def test_stats_prints_plain_counts_when_piped(tmp_path):
    location = str(tmp_path / "brain")
    _filled(location)
    result = leolani("brain", "stats", "--brain", location)
    assert result.returncode == 0, result.stderr
    lines = dict(line.split("\t") for line in result.stdout.splitlines()[1:])
    assert (lines["claims"], lines["friends"], lines["backend"], lines["location"]) == ("1", "1", "oxigraph", location)


def test_leolani_brain_environment_variable_names_the_brain(tmp_path):
    location = str(tmp_path / "brain")
    _filled(location)
    env = dict(os.environ, LEOLANI_BRAIN=location)
    result = leolani("brain", "stats", env=env)
    assert "claims\t1" in result.stdout.splitlines()


def test_export_then_import_into_another_brain_gives_the_same_dataset(tmp_path):
    first = str(tmp_path / "one")
    _filled(first)
    for fmt, suffix in (("trig", "trig"), ("nquads", "nq"), ("jsonld", "jsonld")):
        file = tmp_path / f"brain.{suffix}"
        assert leolani("brain", "export", str(file), "--brain", first).returncode == 0
        target = str(tmp_path / f"two-{fmt}")
        result = leolani("brain", "import", str(file), "--brain", target)
        assert result.returncode == 0, result.stderr
        with open_brain(first) as a, open_brain(target) as b:
            assert Dataset(parse(a.export("nquads"), format=RdfFormat.N_QUADS)) == Dataset(parse(b.export("nquads"), format=RdfFormat.N_QUADS))
    stdout = leolani("brain", "export", "--format", "nquads", "--brain", first).stdout
    assert "<http://cltl.nl/leolani/world/lenka_be-from_serbia>" in stdout


def test_malformed_import_changes_nothing(tmp_path):
    location = str(tmp_path / "brain")
    _filled(location)
    with open_brain(location) as brain:
        before = brain.export("nquads")
    bad = tmp_path / "bad.trig"
    bad.write_text('<http://a> <http://b> "fine" .\n<http://a> <http://b> "unterminated .\n')
    result = leolani("brain", "import", str(bad), "--brain", location)
    assert result.returncode == 4
    assert result.stderr.startswith("leolani: error: cannot parse TriG data")
    assert len(result.stderr.splitlines()) == 1
    with open_brain(location) as brain:
        assert brain.export("nquads") == before


def test_import_of_a_missing_file_and_an_unknown_format(tmp_path):
    location = str(tmp_path / "brain")
    _filled(location)
    assert run(["brain", "import", str(tmp_path / "none.trig"), "--brain", location]) == 4
    odd = tmp_path / "data.xyz"
    odd.write_text("x")
    assert run(["brain", "import", str(odd), "--brain", location]) == 4
    assert run(["brain", "export", "--format", "yaml", "--brain", location]) == 4


def test_reset_asks_unless_yes_and_refuses_without_a_terminal(tmp_path):
    location = str(tmp_path / "brain")
    _filled(location)
    result = leolani("brain", "reset", "--brain", location, input="")
    assert result.returncode == 4 and "--yes" in result.stderr
    with open_brain(location) as brain:
        assert brain.stats().claims == 1
    assert leolani("brain", "reset", "--yes", "--brain", location).returncode == 0
    with open_brain(location) as brain:
        assert brain.stats().claims == 0


def test_remote_brain_through_the_cli(oxigraph_server, tmp_path):
    url = oxigraph_server.query_url
    data = tmp_path / "brain.trig"
    local = str(tmp_path / "local")
    _filled(local)
    leolani("brain", "export", str(data), "--brain", local)
    assert leolani("brain", "reset", "--yes", "--brain", url).returncode == 0
    result = leolani("brain", "import", str(data), "--brain", url)
    assert result.returncode == 0, result.stderr
    assert "claims\t1" in leolani("brain", "stats", "--brain", url).stdout.splitlines()


def test_unknown_command_is_a_usage_error_without_traceback():
    result = leolani("brain", "frobnicate")
    assert result.returncode == 2
    assert "No such command" in result.stderr and "Traceback" not in result.stderr


@pytest.mark.parametrize("location, message", [
    ("http://[::1/query", "http://[::1/query is not a URL: Invalid IPv6 URL"),
    ("http://127.0.0.1:99999/query", "http://127.0.0.1:99999/query is not a URL: Port out of range 0-65535"),
    ("http://127.0.0.1:9/query|ftp://x", "ftp://x is not an http(s) URL with a host"),
])
def test_a_malformed_endpoint_url_is_a_one_line_brain_error(location, message, capsys):
    assert run(["brain", "stats", "--brain", location]) == 3
    assert capsys.readouterr().err == f"leolani: error: {message}\n"

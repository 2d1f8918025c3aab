"""Opening brains that are missing, foreign, corrupt or unreachable: one clear line, nothing changed."""

from __future__ import annotations

import json
import subprocess

import pytest

from brain_store import BrainCorrupt, BrainNotFound, EndpointError, open_brain
from brain_store.backends.sparql import update_url_for
from tests.conftest import BIN


def leolani(*args: str, env: dict | None = None, input: str | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([str(BIN / "leolani"), *args], capture_output=True, text=True, timeout=120, env=env, input=input)


def _snapshot(folder):
    return {p.relative_to(folder): p.read_bytes() for p in folder.rglob("*") if p.is_file()}


def test_missing_brain_is_not_created_by_a_reading_command(tmp_path):
    location = tmp_path / "nothing-here"
    result = leolani("brain", "stats", "--brain", str(location))
    assert (result.returncode, result.stdout) == (3, "")
    assert result.stderr == f"leolani: error: no brain at {location}\n"
    assert not location.exists()
    with pytest.raises(BrainNotFound):
        open_brain(str(location), create=False)


def test_a_file_is_not_a_brain_and_is_left_alone(tmp_path):
    file = tmp_path / "notes.txt"
    file.write_text("my notes")
    result = leolani("brain", "import", "--brain", str(file), str(file), "--format", "trig")
    assert result.returncode == 3
    assert result.stderr == f"leolani: error: {file} is a file, not a brain directory\n"
    assert file.read_text() == "my notes"


def test_a_foreign_directory_is_refused_and_left_alone(tmp_path):
    foreign = tmp_path / "photos"
    foreign.mkdir()
    (foreign / "cat.jpg").write_bytes(b"\xff\xd8 not really")
    before = _snapshot(foreign)
    result = leolani("brain", "reset", "--yes", "--brain", str(foreign))
    assert result.returncode == 3
    assert result.stderr.startswith(f"leolani: error: {foreign} is not a Leolani brain")
    assert _snapshot(foreign) == before


def test_a_corrupt_brain_is_reported_and_not_overwritten(tmp_path):
    location = tmp_path / "brain"
    open_brain(str(location)).close()
    (location / "leolani-brain.json").write_text("{ not json")
    before = _snapshot(location)
    with pytest.raises(BrainCorrupt, match="unreadable"):
        open_brain(str(location))
    (location / "leolani-brain.json").write_text(json.dumps({"format": 1}))
    for f in (location / "store").iterdir():
        if f.name.startswith("CURRENT"):
            f.write_text("garbage\n")
    result = leolani("brain", "stats", "--brain", str(location))
    assert result.returncode == 3
    assert result.stderr.startswith(f"leolani: error: cannot open brain {location}")
    assert len(result.stderr.splitlines()) == 1
    assert set(_snapshot(location)) >= set(before)


def test_an_unreachable_endpoint_is_named_in_the_error():
    result = leolani("brain", "stats", "--brain", "http://127.0.0.1:9/query")
    assert result.returncode == 3
    assert result.stderr.startswith("leolani: error: cannot reach SPARQL endpoint http://127.0.0.1:9/query")
    assert "Traceback" not in result.stderr


def test_an_endpoint_answering_errors_is_reported(oxigraph_server):
    with pytest.raises(EndpointError, match="answered HTTP 4"):
        open_brain(f"{oxigraph_server.url}/no-such-service")
    result = leolani("brain", "stats", "--brain", f"{oxigraph_server.url}/no-such-service")
    assert result.returncode == 3
    assert "answered HTTP 4" in result.stderr and len(result.stderr.splitlines()) == 1


def test_update_urls_are_derived_from_query_urls():
    assert update_url_for("http://h:7878/query") == "http://h:7878/update"
    assert update_url_for("http://h/repositories/leolani") == "http://h/repositories/leolani/statements"
    assert update_url_for("http://h/sparql") == "http://h/sparql"

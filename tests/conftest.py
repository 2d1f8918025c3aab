"""Fixtures shared by every test: real brains over every backend, and a real Oxigraph server."""

from __future__ import annotations

import os
import shutil
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

try:
    # qi first: in one process, loading vosk and then qi aborts it (the robot tests and the Vosk
    # tests may share a worker). qi is the robot extra's; without it the robot tests say so.
    import qi  # noqa: F401
except ImportError:
    pass

REPO = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
BACKENDS = ["memory", "embedded", "remote", "rdflib"]


def shared_dir() -> Path:
    """The shared material (benchmarks, transcript format) beside the repository."""
    env = os.environ.get("LEOLANI_SHARED")
    return Path(env) if env else (REPO.parent / "shared")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class OxigraphServer:
    """`oxigraph serve` on a free loopback port, for the remote SPARQL backend."""

    def __init__(self, location: Path):
        self.location = location
        self.port = _free_port()
        exe = shutil.which("oxigraph", path=str(BIN)) or shutil.which("oxigraph")
        if exe is None:
            raise RuntimeError("the oxigraph server is not installed (pip install oxigraph)")
        self.process = subprocess.Popen(
            [exe, "serve", "--location", str(location), "--bind", f"127.0.0.1:{self.port}"],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.PIPE,
        )
        deadline = time.monotonic() + 20
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise RuntimeError(f"oxigraph serve exited: {self.process.stderr.read().decode()}")
            try:
                urllib.request.urlopen(f"{self.url}/query?query=ASK%7B%7D", timeout=1).read()
                return
            except OSError:
                time.sleep(0.05)
        raise RuntimeError("oxigraph serve did not start")

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.port}"

    @property
    def query_url(self) -> str:
        return f"{self.url}/query"

    def stop(self) -> None:
        self.process.terminate()
        try:
            self.process.wait(10)
        except subprocess.TimeoutExpired:
            self.process.kill()


@pytest.fixture(scope="session")
def oxigraph_server(tmp_path_factory):
    server = OxigraphServer(tmp_path_factory.mktemp("oxigraph-server"))
    yield server
    server.stop()


@pytest.fixture(params=BACKENDS)
def brain(request, tmp_path):
    """A fresh, empty brain on each backend in turn."""
    from brain_store import open_brain

    kind = request.param
    if kind == "memory":
        location = "memory:"
    elif kind == "rdflib":
        location = "rdflib:"
    elif kind == "embedded":
        location = str(tmp_path / "brain")
    else:
        location = request.getfixturevalue("oxigraph_server").query_url
    b = open_brain(location)
    if kind == "remote":
        b.reset()  # the server is shared by the session's tests
    yield b
    b.close()

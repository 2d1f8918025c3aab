"""The table of bad inputs (issue 15): each one a clear one-line message and a non-zero exit (or,
for a chat, a message for that line and the chat goes on), never a traceback or a hang.

Hostile servers are small sockets in this process, on loopback, each answering one way.
"""

from __future__ import annotations

import os
import socket
import subprocess
import threading
import time
from pathlib import Path

import pytest

from tests.reliability.load import LEOLANI

ENV = {**os.environ, "LEOLANI_SPARQL_TIMEOUT": "3"}


def leolani(*args: str, stdin: bytes = b"", timeout: float = 120) -> subprocess.CompletedProcess:
    return subprocess.run([LEOLANI, *args], input=stdin, capture_output=True, timeout=timeout, env=ENV)


class Hostile:
    """A loopback server that answers every connection with ``answer(connection)``."""

    def __init__(self, answer):
        self.sock = socket.socket()
        self.sock.bind(("127.0.0.1", 0))
        self.sock.listen(16)
        self.url = f"http://127.0.0.1:{self.sock.getsockname()[1]}/query"
        self.answer = answer
        threading.Thread(target=self._serve, daemon=True).start()

    def _serve(self) -> None:
        while True:
            try:
                conn, _ = self.sock.accept()
            except OSError:
                return
            threading.Thread(target=self._one, args=(conn,), daemon=True).start()

    def _one(self, conn: socket.socket) -> None:
        try:
            conn.settimeout(5)
            conn.recv(65536)
            self.answer(conn)
        except OSError:
            pass
        finally:
            conn.close()

    def close(self) -> None:
        self.sock.close()


def _json(body: str):
    def answer(conn):
        data = body.encode()
        conn.sendall(b"HTTP/1.1 200 OK\r\nContent-Type: application/sparql-results+json\r\n"
                     + f"Content-Length: {len(data)}\r\n\r\n".encode() + data)
    return answer


def _drip(conn):
    conn.sendall(b"HTTP/1.1 200 OK\r\nContent-Type: application/sparql-results+json\r\n\r\n")
    for ch in b'{"boolean": true}' * 10:
        conn.sendall(bytes([ch]))
        time.sleep(1)


def _not_http(conn):
    conn.sendall(b"SSH-2.0-OpenSSH_9.2\r\n")


SERVERS = {
    "a SELECT answered with a boolean": (_json('{"head": {}, "boolean": true}'), "answered a SELECT with a boolean, not rows"),
    "JSON of the wrong shape": (_json('{"head": {"vars": 5}, "results": "many"}'), "answered with unreadable results"),
    "a non-HTTP server": (_not_http, "does not answer as an HTTP server"),
    "a server dripping a byte a second": (_drip, "did not answer within 3 s"),
}


@pytest.mark.parametrize("case", list(SERVERS))
def test_a_hostile_server_is_one_line_and_exit_3(case):
    answer, message = SERVERS[case]
    server = Hostile(answer)
    try:
        start = time.monotonic()
        done = leolani("brain", "stats", "--brain", server.url, timeout=60)
        took = time.monotonic() - start
    finally:
        server.close()
    err = done.stderr.decode()
    assert done.returncode == 3, err
    assert err.count("\n") == 1 and err.startswith("leolani: error: ") and message in err, err
    assert took < 20  # an overall deadline, not a wait per byte


def _brain_file(tmp_path: Path, text: str, name: str = "data.nq") -> str:
    path = tmp_path / name
    path.write_text(text)
    return str(path)


XSD = "http://www.w3.org/2001/XMLSchema#"
IMPORTS = {
    "an ill-typed decimal": (f'<http://a> <http://b> "abc"^^<{XSD}decimal> .\n', "refused: 'abc' is not an xsd:decimal"),
    "a date past year 9999": (f'<http://a> <http://b> "10000-01-01T00:00:00"^^<{XSD}dateTime> .\n', "is not an xsd:dateTime of a year 1-9999"),
    "the 30th of February": (f'<http://a> <http://b> "2018-02-30"^^<{XSD}date> .\n', "is not an xsd:date"),
    "a 2 MB literal": ('<http://a> <http://b> "' + "x" * 2_000_000 + '" .\n', "longer than the 1 MB a brain takes"),
    "a 30 MB literal": ('<http://a> <http://b> "' + "x" * 30_000_000 + '" .\n', "cannot parse N-Quads data"),
}


@pytest.mark.parametrize("case", list(IMPORTS))
def test_a_bad_literal_is_refused_at_import_with_one_line_and_nothing_imported(case, tmp_path):
    text, message = IMPORTS[case]
    brain = str(tmp_path / "brain")
    done = leolani("brain", "import", _brain_file(tmp_path, text), "--brain", brain)
    err = done.stderr.decode()
    assert done.returncode == 4 and err.count("\n") == 1 and message in err, err
    stats = leolani("brain", "stats", "--brain", brain)
    assert stats.returncode == 0 and "\ntriples\t" in stats.stdout.decode()
    assert leolani("brain", "check", "--brain", brain).returncode == 0


def test_a_time_zone_aware_time_is_read_and_a_chat_goes_on(tmp_path):
    brain = str(tmp_path / "brain")
    text = (f'<http://cltl.nl/leolani/talk/chatX> <http://semanticweb.cs.vu.nl/2009/11/sem/hasBeginTimeStamp> '
            f'"2018-05-12T10:00:00+02:00"^^<{XSD}dateTime> <http://cltl.nl/leolani/talk/Interactions> .\n')
    assert leolani("brain", "import", _brain_file(tmp_path, text), "--brain", brain).returncode == 0
    done = leolani("chat", "--brain", brain, stdin=b"@friend Ann\n[Ann arrives]\nAnn: I like cats\nAnn: What do I like?\n")
    assert done.returncode == 0, done.stderr
    assert done.stdout.decode().splitlines()[-1] == "L: You like cats, you said."


ONE_LINERS = {
    "a malformed endpoint URL": (("brain", "stats", "--brain", "http://[::1/query"), 3, "is not a URL"),
    "an unknown scheme": (("brain", "stats", "--brain", "file:///x"), 3, "no brain backend serves the scheme 'file:'"),
    "dump --graph into a missing directory": (("dump", "--brain", "memory:", "--graph", "/nonexistent/dir/g.html"), 4, "cannot write /nonexistent/dir/g.html"),
}


@pytest.mark.parametrize("case", list(ONE_LINERS))
def test_bad_arguments_are_one_line(case):
    args, code, message = ONE_LINERS[case]
    done = leolani(*args)
    err = done.stderr.decode()
    assert done.returncode == code and err.count("\n") == 1 and message in err, err


def test_import_of_a_directory_or_a_fifo_says_what_it_is(tmp_path):
    os.mkfifo(tmp_path / "pipe.trig")
    (tmp_path / "dir.trig").mkdir()
    for name in ("pipe.trig", "dir.trig"):
        done = leolani("brain", "import", str(tmp_path / name), "--brain", str(tmp_path / "brain"), timeout=30)
        assert done.returncode == 4 and done.stderr.decode() == f"leolani: error: not a regular file: {tmp_path / name}\n"


def test_export_to_a_directory_leaves_no_part_file(tmp_path):
    (tmp_path / "out").mkdir()
    done = leolani("brain", "export", str(tmp_path / "out"), "--brain", "memory:")
    assert done.returncode != 0 and done.stderr.decode().count("\n") == 1
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def test_invalid_utf8_in_a_chat_names_its_line_and_the_chat_goes_on():
    done = leolani("chat", "--brain", "memory:", stdin=b"@friend Ann\n[Ann arrives]\nAnn: I like \xff cats\nAnn: I am from Paris\n")
    assert done.stderr.decode() == "leolani: error: <stdin>:3: not UTF-8; read with replacement characters\n"
    assert done.stdout.decode().splitlines()[-1] == "L: Nice, I did not know anybody from Paris yet."
    assert done.returncode == 0  # the line is reported and the conversation went on: the chat succeeded


def test_replay_names_the_line_that_is_not_utf8(tmp_path):
    path = tmp_path / "t.txt"
    path.write_bytes(b"@friend Ann\n[Ann arrives]\nAnn: \xff\n")
    done = leolani("replay", str(path))
    err = done.stderr.decode() + done.stdout.decode()
    assert done.returncode != 0 and ":3" in err and "line 0" not in err, err


def test_a_closed_output_pipe_ends_quietly_with_its_own_exit():
    # `leolani brain export | head -c 10`: the reader goes away; no traceback.
    p = subprocess.Popen([LEOLANI, "dump", "--brain", "memory:"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=ENV)
    p.stdout.close()
    _, err = p.communicate(timeout=60)
    assert b"Traceback" not in err and p.returncode != 70


def test_an_imported_label_with_terminal_escapes_is_printed_stripped_by_chat_query_and_dump(tmp_path):
    brain = str(tmp_path / "brain")
    label = "Br\\u001B[2Jam\\u001B]0;title\\u0007\\u009B31m"
    text = (f'<http://cltl.nl/leolani/world/bram> <http://www.w3.org/2000/01/rdf-schema#label> "{label}" '
            f'<http://cltl.nl/leolani/world/Instances> .\n')
    assert leolani("brain", "import", _brain_file(tmp_path, text), "--brain", brain).returncode == 0
    chat = leolani("chat", "--brain", brain, stdin=b"@friend Lenka\n[Lenka arrives]\nLenka: Bram likes cats\nLenka: What does Bram like?\n")
    query = leolani("query", "what does Bram like", "--brain", brain)
    dump = leolani("dump", "--brain", brain)
    for done in (chat, query, dump):
        assert done.returncode == 0, done.stderr
        assert b"\x1b" not in done.stdout and b"\x07" not in done.stdout and "\x9b".encode() not in done.stdout
    assert query.stdout.decode().strip() == "Bram likes cats, Lenka said."

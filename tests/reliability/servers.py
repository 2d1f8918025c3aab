"""Real SPARQL servers on loopback for the load and fault tests, each started on a free port with
a fresh database directory and stopped (by its own process id) afterwards.

`oxigraph serve` (PyPI ``oxigraph``) is ready in a fraction of a second; Debian's
``virtuoso-opensource`` takes a few seconds and needs its anonymous SPARQL user granted updates.
"""

from __future__ import annotations

import shutil
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from dataclasses import dataclass, field
from pathlib import Path

VIRTUOSO_VAD = "/usr/share/virtuoso-opensource-7/vad"


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@dataclass
class Server:
    """One running server: its brain location for ``--brain``, and how to stop it."""

    kind: str
    location: str
    process: subprocess.Popen
    workdir: Path
    restart_args: list[str] = field(default_factory=list)

    def kill(self) -> None:
        """SIGKILL, as a crash: no shutdown, no flush."""
        if self.process.poll() is None:
            self.process.kill()
        self.process.wait(timeout=30)

    def stop(self) -> None:
        if self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout=20)
            except subprocess.TimeoutExpired:
                self.kill()


def _wait_ready(url: str, process: subprocess.Popen, deadline: float, what: str) -> None:
    query = b"query=ASK%20%7B%7D"
    while time.monotonic() < deadline:
        if process.poll() is not None:
            raise RuntimeError(f"{what} exited with {process.returncode}")
        try:
            req = urllib.request.Request(url, data=query, headers={"Content-Type": "application/x-www-form-urlencoded"})
            with urllib.request.urlopen(req, timeout=2) as r:
                r.read()
                return
        except (urllib.error.URLError, OSError):
            time.sleep(0.05)
    raise RuntimeError(f"{what} not ready in time")


def oxigraph_binary() -> str:
    found = Path(sys.executable).with_name("oxigraph")
    return str(found) if found.exists() else (shutil.which("oxigraph") or "oxigraph")


def start_oxigraph(workdir: Path, port: int | None = None) -> Server:
    """`oxigraph serve` on a free loopback port over ``workdir/db`` (kept across restarts)."""
    port = port or free_port()
    args = [oxigraph_binary(), "serve", "--location", str(workdir / "db"), "--bind", f"127.0.0.1:{port}"]
    workdir.mkdir(parents=True, exist_ok=True)
    with open(workdir / "oxigraph.log", "ab") as log:
        process = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=log)
    url = f"http://127.0.0.1:{port}/query"
    try:
        _wait_ready(url, process, time.monotonic() + 30, "oxigraph serve")
    except RuntimeError as exc:
        raise RuntimeError(f"{exc}: {(workdir / 'oxigraph.log').read_text()[-500:]}") from None
    return Server("oxigraph", url, process, workdir, args)


_VIRTUOSO_INI = """[Database]
DatabaseFile = {d}/virtuoso.db
ErrorLogFile = {d}/virtuoso.log
LockFile = {d}/virtuoso.lck
TransactionFile = {d}/virtuoso.trx
xa_persistent_file = {d}/virtuoso.pxa
TempStorage = TempDatabase
[TempDatabase]
DatabaseFile = {d}/virtuoso-temp.db
TransactionFile = {d}/virtuoso-temp.trx
[Parameters]
ServerPort = {sql}
DisableUnixSocket = 1
CheckpointInterval = 60
NumberOfBuffers = 10000
MaxDirtyBuffers = 6000
DirsAllowed = ., {vad}
VADInstallDir = {vad}/
[HTTPServer]
ServerPort = 127.0.0.1:{http}
ServerRoot = {d}
ServerThreads = 16
MaxClientConnections = 16
Charset = UTF-8
[SPARQL]
ResultSetMaxRows = 1000000
MaxQueryExecutionTime = 120
DefaultQuery = select 1 where {{}}
"""


def start_virtuoso(workdir: Path) -> Server:
    """Virtuoso on free loopback ports with a fresh database in ``workdir``; anonymous SPARQL
    may update (the brain writes with SPARQL 1.1 Update)."""
    workdir.mkdir(parents=True, exist_ok=True)
    sql, http = free_port(), free_port()
    ini = workdir / "virtuoso.ini"
    ini.write_text(_VIRTUOSO_INI.format(d=workdir, sql=sql, http=http, vad=VIRTUOSO_VAD))
    args = ["virtuoso-t", "+foreground", "+configfile", str(ini)]
    process = subprocess.Popen(args, cwd=workdir, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    url = f"http://127.0.0.1:{http}/sparql"
    _wait_ready(url, process, time.monotonic() + 90, "virtuoso")
    grant = 'GRANT SPARQL_UPDATE TO "SPARQL"; GRANT EXECUTE ON DB.DBA.SPARQL_INSERT_DICT_CONTENT TO "SPARQL";'
    subprocess.run(["isql-vt", f"127.0.0.1:{sql}", "dba", "dba", f"exec={grant}"], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=60)
    return Server("virtuoso", url, process, workdir, args)

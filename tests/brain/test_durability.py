"""An embedded brain survives a killed writer, and refuses a second writer with a clear error."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

from brain_store import BrainBusy, open_brain
from tests.conftest import BIN, REPO

WRITER = textwrap.dedent(
    """
    import sys
    from datetime import datetime, timedelta
    from brain_store import Entity, Perspective, Statement, Triple, open_brain
    brain = open_brain(sys.argv[1])
    t0 = datetime(2018, 5, 12)
    i = 0
    while True:
        st = Statement(Triple(Entity(f"person{i}"), "like", Entity(f"thing{i}")), source=f"source{i % 7}",
                       chat=1, turn=i + 1, time=t0 + timedelta(seconds=i), utterance=f"I like thing{i}")
        brain.capture_statement(st)
        print(i, flush=True)  # acknowledged: the capture returned
        i += 1
    """
)


def test_every_acknowledged_capture_survives_sigkill_and_no_claim_is_half_written(tmp_path):
    location = str(tmp_path / "brain")
    writer = subprocess.Popen(
        [sys.executable, "-c", WRITER, location], stdout=subprocess.PIPE, cwd=REPO, text=True
    )
    acked = -1
    deadline = time.monotonic() + 60
    while acked < 40 and time.monotonic() < deadline:
        line = writer.stdout.readline()
        if not line:
            break
        acked = int(line)
    os.kill(writer.pid, signal.SIGKILL)
    writer.wait()
    assert acked >= 40, "the writer did not get going"

    brain = open_brain(location, create=False)
    for i in range(acked + 1):
        assert brain.answer(f"person{i}", "like", f"thing{i}"), f"acknowledged capture {i} is lost"
    # No half claim: every claim has its triple graph and a mention with an attribution, and every
    # mention denotes a claim that exists.
    rows = brain.backend.select(
        """PREFIX gaf: <http://groundedannotationframework.org/gaf#>
        PREFIX grasp: <http://groundedannotationframework.org/grasp#>
        PREFIX rdf: <http://www.w3.org/1999/02/22-rdf-syntax-ns#>
        SELECT ?claim (COUNT(DISTINCT ?t) AS ?triples) (COUNT(DISTINCT ?m) AS ?mentions) (COUNT(DISTINCT ?v) AS ?values) WHERE {
          GRAPH <http://cltl.nl/leolani/world/Claims> { ?claim a gaf:Assertion }
          OPTIONAL { GRAPH ?claim { ?t ?tp ?to } }
          OPTIONAL { GRAPH <http://cltl.nl/leolani/talk/Perspectives> {
              ?m gaf:denotes ?claim ; grasp:hasAttribution ?a . ?a rdf:value ?v } }
        } GROUP BY ?claim"""
    )
    assert len(rows) >= acked + 1
    for row in rows:
        assert int(row["triples"].value) == 1, row
        assert int(row["mentions"].value) >= 1, row
        assert int(row["values"].value) >= 3, row
    orphans = brain.backend.select(
        """PREFIX gaf: <http://groundedannotationframework.org/gaf#>
        SELECT ?m WHERE { GRAPH <http://cltl.nl/leolani/talk/Perspectives> { ?m gaf:denotes ?c }
          FILTER NOT EXISTS { GRAPH <http://cltl.nl/leolani/world/Claims> { ?c a gaf:Assertion } } }"""
    )
    assert orphans == []
    brain.close()


def test_second_process_gets_a_clear_busy_error_while_a_chat_holds_the_brain(tmp_path):
    location = str(tmp_path / "brain")
    holder = open_brain(location)
    try:
        started = time.monotonic()
        result = subprocess.run(
            [str(BIN / "leolani"), "brain", "stats", "--brain", location], capture_output=True, text=True, timeout=60
        )
        waited = time.monotonic() - started
        assert result.returncode == 3
        assert result.stderr.strip().splitlines() == [
            f"leolani: error: brain {location} is busy: another Leolani process has it open "
            "(serve it with 'oxigraph serve' and use its URL to share it)"
        ]
        assert waited < 30
    finally:
        holder.close()
    # Once the holder is gone, the same command works.
    result = subprocess.run([str(BIN / "leolani"), "brain", "stats", "--brain", location], capture_output=True, text=True, timeout=60)
    assert result.returncode == 0, result.stderr


def test_busy_error_in_process(tmp_path):
    location = str(tmp_path / "brain")
    holder = open_brain(location)
    try:
        with pytest.raises(BrainBusy):
            open_brain(location)
    finally:
        holder.close()

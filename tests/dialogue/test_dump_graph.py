"""`leolani dump --graph`: pictures of entities, claims and their sources."""

from __future__ import annotations

import json
import re

import pydot
import pytest

from brain_store import Observation, open_brain
from leolani_cli.app import run
from leolani_cli.dialogue.brain_view import dot_text, graph_edges
from tests.brain.helpers import at, say

HOSTILE = 'Bram" } ; DROP ALL ; # \\ <x>'


@pytest.fixture
def brain_dir(tmp_path):
    location = str(tmp_path / "brain")
    brain = open_brain(location)
    say(brain, "Lenka", "Bram", "like", "rabbits", turn=1)
    say(brain, HOSTILE, HOSTILE, "be-from", "Amsterdam", turn=2)
    brain.capture_observation(Observation("front-camera", "cat", 0.7, at(3), object_id="1"))
    brain.close()
    return location


def test_the_graph_has_entities_claims_and_who_said_or_saw_them(brain_dir):
    with open_brain(brain_dir) as brain:
        nodes, edges = graph_edges(brain)
    assert nodes["Bram like rabbits"] == "claim" and nodes["rabbits"] == "entity"
    assert nodes["source: Lenka"] == "source" and nodes["source: front-camera"] == "source"
    said = {(e.source, e.target, e.label) for e in edges if e.kind == "said"}
    assert ("source: Lenka", "Bram like rabbits", "said") in said
    assert ("source: front-camera", "#1 be cat", "saw") in said


def test_the_dot_text_parses_as_one_graph_even_with_hostile_names(brain_dir):
    with open_brain(brain_dir) as brain:
        nodes, edges = graph_edges(brain)
    [graph] = pydot.graph_from_dot_data(dot_text(nodes, edges))
    names = {json.loads(n.get_name()) for n in graph.get_nodes() if n.get_name() not in ("node", "edge", "graph")}
    assert names == set(nodes)
    assert len(graph.get_edges()) == len(edges)


def test_dump_draws_html_with_pyvis(brain_dir, tmp_path, capsys):
    out = tmp_path / "brain.html"
    assert run(["dump", "--graph", str(out), "--brain", brain_dir]) == 0
    assert capsys.readouterr().out == f"drew {out}\n"
    html = out.read_text()
    # pyvis writes the nodes as a JSON array for vis.js.
    nodes = json.loads(re.search(r"nodes = new vis\.DataSet\((\[.*?\])\);", html, re.S).group(1))
    assert {"Bram like rabbits", "source: Lenka", f"source: {HOSTILE}"} <= {n["label"] for n in nodes}


def test_dump_svg_without_graphviz_says_how_to_get_it(brain_dir, tmp_path, capsys, monkeypatch):
    # The test command installs no Debian packages, so Graphviz's own rendering is not run here;
    # what we hand it (the DOT text) is checked above.
    out = tmp_path / "brain.svg"
    monkeypatch.setenv("PATH", str(tmp_path))  # no dot here
    assert run(["dump", "--graph", str(out), "--brain", brain_dir]) == 4
    err = capsys.readouterr().err
    assert "apt-get install graphviz" in err and err.count("\n") == 1 and not out.exists()


def test_dump_refuses_other_picture_types(brain_dir, tmp_path, capsys):
    assert run(["dump", "--graph", str(tmp_path / "brain.png"), "--brain", brain_dir]) == 4
    assert "use a .svg or .html file" in capsys.readouterr().err

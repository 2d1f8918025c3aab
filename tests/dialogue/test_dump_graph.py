"""`leolani dump`: tables with headers, and pictures of entities, claims and their sources.

The .html picture is opened in headless Chromium (Debian's ``chromium``; `.ci/run` installs it)
with every host name unresolvable, so it must draw from what the file itself holds.
"""

from __future__ import annotations

import io
import json
import re
import shutil
import subprocess

import pydot
import pytest

from brain_store import Observation, open_brain
from leolani_cli.app import run
from leolani_cli.dialogue.brain_view import dot_text, graph_edges
from leolani_cli.render import print_table, terminal_safe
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


def test_dump_draws_html_with_every_node(brain_dir, tmp_path, capsys):
    out = tmp_path / "brain.html"
    assert run(["dump", "--graph", str(out), "--brain", brain_dir]) == 0
    assert capsys.readouterr().out == f"drew {out}\n"
    html = out.read_text()
    # The nodes are a JSON array for vis-network, with < > & escaped so no label can end the script.
    nodes = json.loads(re.search(r"nodes = new vis\.DataSet\((\[.*?\])\);", html, re.S).group(1))
    with open_brain(brain_dir) as brain:
        assert {n["label"] for n in nodes} == set(graph_edges(brain)[0])
    assert {"Bram like rabbits", "source: Lenka", f"source: {HOSTILE}"} <= {n["label"] for n in nodes}
    assert "<x>" not in html.split("<script>")[-1]


def test_the_html_page_refers_to_nothing_outside_itself(brain_dir, tmp_path):
    out = tmp_path / "brain.html"
    assert run(["dump", "--graph", str(out), "--brain", brain_dir]) == 0
    html = out.read_text()
    assert re.findall(r"<(?:script|link|img|iframe)\b[^>]*\b(?:src|href)\s*=", html, re.I) == []
    assert re.findall(r"""(?:src|href)\s*=\s*["']?\s*(?:https?:)?//""", html, re.I) == []
    assert re.findall(r"url\(\s*(?![\"']?data:)", html) == [] and "@import" not in html
    assert "vis-network" in html and "node_modules" not in html


CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")

# Added to a copy of the page: once vis has drawn, write the count of nodes and of painted pixels
# of the network's canvas into the DOM, for --dump-dom to show.
PROBE = """<script>
network.once("afterDrawing", function () {
  var canvas = document.querySelector("#brain canvas");
  var pixels = canvas.getContext("2d").getImageData(0, 0, canvas.width, canvas.height).data;
  var painted = 0;
  for (var i = 3; i < pixels.length; i += 4) { if (pixels[i] !== 0) { painted++; } }
  var out = document.createElement("pre");
  out.id = "drawn";
  out.textContent = JSON.stringify({nodes: network.body.data.nodes.length, painted: painted});
  document.body.appendChild(out);
});
// The page's own script may have drawn its first frame before this one ran (the parser can
// yield between two scripts): drawing again makes sure an afterDrawing comes after the listener.
network.redraw();
</script>
</body>"""


def drawn_offline(page, tmp_path) -> dict | None:
    """What headless Chromium drew of the page with no network at all; None when vis drew nothing."""
    assert CHROMIUM, "the .html test needs Debian's chromium: apt-get install chromium (.ci/run does)"
    probe = tmp_path / "probe.html"
    probe.write_text(page.read_text(encoding="utf-8").replace("</body>", PROBE), encoding="utf-8")
    done = subprocess.run(
        [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run", f"--user-data-dir={tmp_path / 'profile'}",
         "--host-resolver-rules=MAP * ~NOTFOUND", "--window-size=1000,800", "--virtual-time-budget=15000",
         "--dump-dom", probe.as_uri()],
        capture_output=True, text=True, timeout=180,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    found = re.search(r'<pre id="drawn">(.*?)</pre>', done.stdout)
    return json.loads(found.group(1)) if found else None


def test_the_html_graph_draws_its_nodes_in_a_browser_with_no_network(brain_dir, tmp_path):
    out = tmp_path / "brain.html"
    assert run(["dump", "--graph", str(out), "--brain", brain_dir]) == 0
    with open_brain(brain_dir) as brain:
        nodes, _ = graph_edges(brain)
    drawn = drawn_offline(out, tmp_path)
    assert drawn is not None, "vis-network drew nothing"
    assert drawn["nodes"] == len(nodes) and drawn["painted"] > 1000


def test_a_page_that_loads_vis_network_from_a_cdn_draws_nothing_offline(tmp_path):
    # The page pyvis writes with cdn_resources="remote", as `dump` wrote it before: blank offline.
    from pyvis.network import Network

    net = Network(directed=True, cdn_resources="remote")
    net.add_node("Bram", label="Bram")
    net.add_node("rabbits", label="rabbits")
    net.add_edge("Bram", "rabbits", label="like")
    page = tmp_path / "cdn.html"
    page.write_text(net.generate_html().replace("mynetwork", "brain"), encoding="utf-8")
    assert drawn_offline(page, tmp_path) is None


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


def _tables_brain(location: str) -> None:
    with open_brain(location) as brain:
        brain.add_friend("Lenka")
        brain.start_chat("Lenka", at(0))
        say(brain, "Lenka", "Bram", "like", "rabbit", turn=1, text="Bram likes rabbits")
        say(brain, "Lenka", "Lenka", "be-from", "Serbia", turn=2, text="I am from Serbia")
        say(brain, "Bram", "Bram", "like", "rabbit", turn=3, text="I like rabbits")
        brain.capture_observation(Observation("front-camera", "cat", 0.7, at(3), object_id="1"))
        brain.capture_observation(Observation("front-camera", "cat", 0.9, at(4), object_id="1"))
        brain.capture_observation(Observation("face-recognizer", "Lenka", 1.0, at(5), face=True))


def test_dump_tables_have_headers_when_piped(tmp_path, capsys):
    location = str(tmp_path / "brain")
    _tables_brain(location)
    with open_brain(location) as brain:
        assert round(brain.trust("Lenka").value, 2) == 0.8
    assert run(["dump", "--people", "--claims", "--observations", "--brain", location]) == 0
    assert capsys.readouterr().out == (
        "# people\n"
        "person\tchats\tclaims told\ttrust\n"
        "Lenka\t1\t2\t0.80\n"
        "# claims\n"
        "subject\tpredicate\tobject\tpolarity\tsources\n"
        "Bram\tlike\trabbit\tPOSITIVE\tBram, Lenka\n"
        "Lenka\tbe-from\tSerbia\tPOSITIVE\tLenka\n"
        "#1\tbe\tcat\tPOSITIVE\tfront-camera\n"
        "Leolani\tsee\tLenka\tPOSITIVE\tface-recognizer\n"
        "# observations\n"
        "seen\tlabel\tlabel from\tconfidence\tsightings\tfirst seen\tlast seen\n"
        "#1\tcat\tfront-camera\t0.9\t2\t2018-05-12 10:00:03\t2018-05-12 10:00:04\n"
        "face\tLenka\tface-recognizer\t1.0\t1\t2018-05-12 10:00:05\t2018-05-12 10:00:05\n"
    )


def test_one_dump_table_is_a_header_and_rows_without_a_title(tmp_path, capsys):
    location = str(tmp_path / "brain")
    _tables_brain(location)
    assert run(["dump", "--people", "--brain", location]) == 0
    assert capsys.readouterr().out == "person\tchats\tclaims told\ttrust\nLenka\t1\t2\t0.80\n"


def test_dump_observations_lists_what_brain_stats_counts(tmp_path, capsys):
    # A friend's face alone: `brain stats` counted one observation and dump printed none.
    location = str(tmp_path / "brain")
    with open_brain(location) as brain:
        brain.add_friend("Lenka")
        brain.capture_observation(Observation("face-recognizer", "Lenka", 1.0, at(1), face=True))
        assert brain.stats().observations == 1
    assert run(["dump", "--observations", "--brain", location]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[1:] == ["face\tLenka\tface-recognizer\t1.0\t1\t2018-05-12 10:00:01\t2018-05-12 10:00:01"]


def test_an_empty_dump_table_still_has_its_header(capsys):
    assert run(["dump", "--observations", "--brain", "memory:"]) == 0
    assert capsys.readouterr().out == "seen\tlabel\tlabel from\tconfidence\tsightings\tfirst seen\tlast seen\n"


class Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_a_table_on_a_terminal_is_a_rich_table_with_title_and_headers():
    screen = Terminal()
    print_table("people", ("person", "trust"), [("[bold]Lenka\x1b[2J", "0.80")], stream=screen)
    shown = re.sub(r"\x1b\[[0-9;]*m", "", screen.getvalue())  # Rich's own colours
    lines = [line.strip() for line in shown.splitlines()]
    assert lines[0] == "people"
    assert re.fullmatch(r"┃ person +┃ trust ┃", lines[2])
    assert re.fullmatch(r"│ \[bold\]Lenka +│ 0\.80 +│", lines[4])
    assert "\x1b[2J" not in screen.getvalue()


def test_dump_strips_terminal_control_sequences_from_imported_labels(tmp_path, capsys):
    location = str(tmp_path / "brain")
    with open_brain(location) as brain:
        # As an imported brain could hold: a name that retitles the terminal, clears it and reverses text.
        say(brain, "Le\x1b]0;owned\x07nka", "Bram\x1b[2J\x9b31m", "like", "rabbit\u202e", text="Bram\x08\x08likes")
    assert run(["dump", "--claims", "--perspectives", "--brain", location]) == 0
    out = capsys.readouterr().out
    assert re.findall(r"[\x00-\x08\x0b-\x1f\x7f-\x9f\u202a-\u202e]", out) == []
    assert "Bram\tlike\trabbit\tPOSITIVE\tLenka\n" in out


@pytest.mark.parametrize("raw, shown", [
    ("plain text, ünïcode and 'quotes'", "plain text, ünïcode and 'quotes'"),
    ("red \x1b[31mtext\x1b[0m", "red text"),
    ("title \x1b]0;owned\x07here", "title here"),
    ("title \x1b]0;owned\x1b\\here", "title here"),
    ("reset \x1bc now", "reset  now"),
    ("8-bit \x9b2J csi", "8-bit  csi"),
    ("back\x08space and \rreturn", "backspace and return"),
    ("tab\tand\nnewline stay", "tab\tand\nnewline stay"),
    ("abc\u202edcb", "abcdcb"),
    (None, ""),
])
def test_terminal_safe_removes_control_sequences_only(raw, shown):
    assert terminal_safe(raw) == shown

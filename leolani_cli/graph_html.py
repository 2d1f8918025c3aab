"""The brain's graph as one HTML page that draws itself with vis-network and needs no network.

pyvis's own page loads Bootstrap from a CDN whatever ``cdn_resources`` says, and vis-network too
unless it is ``in_line`` (``local`` points at a ``lib/`` folder beside the page): opened offline,
or mailed to someone, it is blank. So the page is written here, with vis-network's script and
style sheet (the files pyvis ships) inlined; nothing in it refers to another file or host.
"""

from __future__ import annotations

import importlib.util
import json
import re
from pathlib import Path

from leolani_cli.dialogue.brain_view import Edge
from leolani_cli.errors import InputError

_COLOURS = {"entity": "#97c2fc", "claim": "#fbe39a", "source": "#f4a6a6"}
_OPTIONS = {
    "edges": {"arrows": {"to": {"enabled": True}}, "font": {"align": "middle", "size": 11}},
    "nodes": {"font": {"size": 14}},
    "physics": {"solver": "barnesHut", "stabilization": {"iterations": 200}},
}


def vis_network_files() -> tuple[Path, Path]:
    """vis-network's script and style sheet, from the pyvis package (found without importing it).

    Raises:
        InputError: pyvis is not installed, or its copy of vis-network is missing.
    """
    spec = importlib.util.find_spec("pyvis")
    if spec is None or not spec.submodule_search_locations:
        raise InputError("drawing .html needs pyvis: pip install 'leolani[graph]'")
    lib = Path(next(iter(spec.submodule_search_locations))) / "lib"
    # pyvis keeps more than one vis-network (lib/vis-9.0.4, lib/vis-9.1.2): take the newest.
    found = sorted(lib.glob("vis-*/vis-network.min.js"), key=lambda p: _version(p.parent.name))
    if not found or not found[-1].with_name("vis-network.css").is_file():
        raise InputError(f"pyvis has no copy of vis-network under {lib}: reinstall pyvis")
    return found[-1], found[-1].with_name("vis-network.css")


def _version(folder: str) -> tuple[int, ...]:
    return tuple(int(part) for part in re.findall(r"\d+", folder))


def network_page(nodes: dict[str, str], edges: list[Edge]) -> str:
    """A self-contained HTML page drawing the nodes (id to kind) and edges of `graph_edges`.

    The network is the page's global ``network`` (a ``vis.Network``) in the element ``#brain``.
    """
    script, style = vis_network_files()
    node_data = [{"id": node, "label": node, "color": _COLOURS[kind], "shape": "box" if kind == "claim" else "dot"}
                 for node, kind in nodes.items()]
    edge_data = [{"from": e.source, "to": e.target, "label": e.label, "dashes": e.kind == "said"} for e in edges]
    return f"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>Leolani's brain</title>
<style>{style.read_text(encoding="utf-8")}</style>
<style>html, body {{ margin: 0; height: 100%; }} #brain {{ width: 100%; height: 100vh; }}</style>
<script>{script.read_text(encoding="utf-8")}</script>
</head>
<body>
<div id="brain"></div>
<script>
var nodes = new vis.DataSet({_script_json(node_data)});
var edges = new vis.DataSet({_script_json(edge_data)});
var network = new vis.Network(document.getElementById("brain"), {{nodes: nodes, edges: edges}}, {_script_json(_OPTIONS)});
</script>
</body>
</html>
"""


def _script_json(value: object) -> str:
    # JSON inside <script>: a label holding "</script>" or "<!--" must not end or change the script.
    text = json.dumps(value, ensure_ascii=True)
    return text.replace("<", "\\u003c").replace(">", "\\u003e").replace("&", "\\u0026")


"""Dataset comparison by graph isomorphism, with a readable diff (as rdflib's GraphHelper)."""

from __future__ import annotations

import rdflib
from rdflib.compare import graph_diff, to_isomorphic


def _graphs(data: bytes, fmt: str) -> dict[str, rdflib.Graph]:
    dataset = rdflib.Dataset()
    dataset.parse(data=data, format=fmt)
    out = {}
    for graph in dataset.graphs():
        if len(graph):
            out[str(graph.identifier)] = graph
    return out


def assert_isomorphic_datasets(actual: bytes, expected: bytes, fmt: str = "trig") -> None:
    """Fails with the triples only one side has, graph by graph, in N-Triples."""
    ours, theirs = _graphs(actual, fmt), _graphs(expected, fmt)
    problems = []
    for name in sorted(set(ours) | set(theirs)):
        a = ours.get(name, rdflib.Graph())
        b = theirs.get(name, rdflib.Graph())
        if to_isomorphic(a) == to_isomorphic(b):
            continue
        _, only_actual, only_expected = graph_diff(to_isomorphic(a), to_isomorphic(b))
        problems.append(f"graph <{name}>:")
        problems += [f"  + {line}" for line in sorted(only_actual.serialize(format="nt").splitlines()) if line]
        problems += [f"  - {line}" for line in sorted(only_expected.serialize(format="nt").splitlines()) if line]
    assert not problems, "datasets differ (+ actual only, - expected only):\n" + "\n".join(problems)

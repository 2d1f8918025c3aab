"""Dataset comparison by graph isomorphism, with a readable diff (as rdflib's GraphHelper).

The brain mints fresh ids for chats, contexts, signals and new objects (`brain_store.ids`), so two
runs never give the same IRIs. Each side's minted ids are renamed ``ID1``, ``ID2``, ... in their
own order (the order of the times they hold, and of minting within one process) wherever they
occur, in IRIs and in literals (digests); then the datasets must be isomorphic. This is stricter
than treating minted IRIs as blank nodes: the renaming is one fixed bijection, and the names
derived from a chat or a signal (its utterances, mentions, attributions) must still derive from it.
"""

from __future__ import annotations

import re

import rdflib

from brain_store.ids import ID_PATTERN

# Case-insensitive: an object's id is in its IRI case-folded (``object-01cd…``, a slug) and in
# its label as minted (``#01CD…``); both are the one id.
_MINTED = re.compile(r"(?:chat|context|_signal|object-|#)(" + ID_PATTERN.pattern + r")", re.IGNORECASE)


def canonical_ids(data: bytes) -> bytes:
    """The data with its minted ids renamed ID1, ID2, ... in sorted (time) order."""
    text = data.decode("utf-8")
    found = sorted({m.upper() for m in _MINTED.findall(text)})
    names = {minted: f"ID{i}" for i, minted in enumerate(found, 1)}
    if not names:
        return data
    pattern = re.compile("|".join(map(re.escape, found)), re.IGNORECASE)
    return pattern.sub(lambda m: names[m.group(0).upper()], text).encode("utf-8")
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
    """Fails with the triples only one side has, graph by graph, in N-Triples (minted ids renamed,
    see `canonical_ids`)."""
    ours, theirs = _graphs(canonical_ids(actual), fmt), _graphs(canonical_ids(expected), fmt)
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

"""Where a brain's quads and bytes go: quads by kind, per claim, and bytes per claim on disk.

    python bench/bench_store_size.py --claims 10000                  # a brain of bench/build_brain.py
    python bench/bench_store_size.py --transcripts transcripts/*.txt # the goldens replayed into one brain
    python bench/bench_store_size.py --brain DIR                     # a brain that exists (read only)

A quad's kind is its graph's role (ontology, instances, claims, a claim's own graph,
interactions, perspectives, digests) with its predicate, and for ``rdf:type`` the class: the
table says which kinds carry the store's size (by GRaSP graph, also for the mentions and
utterances an embedded brain keeps in the default graph). Bytes are the store's directory after
``optimize`` (a built or replayed brain is compacted first; one given by --brain is measured as it
lies, and its page of figures says so).
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import tempfile
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from pyoxigraph import NamedNode, Store  # noqa: E402

from brain_store.backends import folding  # noqa: E402
from brain_store.namespaces import PREFIXES  # noqa: E402

_RDF_TYPE = "http://www.w3.org/1999/02/22-rdf-syntax-ns#type"
_BY_LENGTH = sorted(PREFIXES.items(), key=lambda item: -len(item[1]))
_FIXED = {"Ontology", "Instances", "Claims", "Interactions", "Perspectives", "MentionDigests"}


def short(iri: str) -> str:
    for prefix, namespace in _BY_LENGTH:
        if iri.startswith(namespace):
            return f"{prefix}:{iri[len(namespace):]}"
    return f"<{iri}>"


def graph_role(graph) -> str:
    if not isinstance(graph, NamedNode):
        return "default"
    local = graph.value.rsplit("/", 1)[-1]
    return local if local in _FIXED else "claim graph"


def kind(quad) -> str:
    role = graph_role(quad.graph_name)
    if role in ("Ontology", "claim graph"):
        return role
    predicate = quad.predicate.value
    if predicate == _RDF_TYPE:
        return f"{role}: a {short(quad.object.value)}"
    if role == "MentionDigests":
        return f"{role}: {'<claim>' if predicate.startswith(PREFIXES['leolaniWorld']) else short(predicate)}"
    return f"{role}: {short(predicate)}"


def du(path: Path) -> int:
    return sum(f.stat().st_size for f in path.rglob("*") if f.is_file())


def breakdown(store_dir: Path) -> dict:
    store = Store.read_only(str(store_dir))
    kinds: Counter[str] = Counter()
    claims = 0
    # By the GRaSP graph each quad belongs to, also where an embedded brain keeps two of them in
    # the default graph (`brain_store.backends.folding`).
    for q in folding.unfold(store):
        k = kind(q)
        kinds[k] += 1
        if k == "Claims: a gaf:Assertion":
            claims += 1
    total = sum(kinds.values())
    return {"claims": claims, "quads": total, "quads_per_claim": round(total / max(claims, 1), 2),
            "disk_bytes": du(store_dir), "bytes_per_claim": round(du(store_dir) / max(claims, 1)),
            "kinds": dict(kinds.most_common())}


def markdown(result: dict) -> str:
    claims = max(result["claims"], 1)
    lines = [f"{result['claims']:,} claims, {result['quads']:,} quads: **{result['quads_per_claim']} quads a claim**, "
             f"{result['disk_bytes'] / 1e6:.1f} MB on disk: **{result['bytes_per_claim'] / 1000:.1f} KB a claim**", "",
             "| kind | quads | a claim |", "|---|---|---|"]
    lines += [f"| {k} | {n:,} | {n / claims:.2f} |" for k, n in result["kinds"].items()]
    return "\n".join(lines)


def _optimize(directory: Path) -> None:
    store = Store(str(directory / "store"))
    store.optimize()
    store.flush()
    del store


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("--claims", type=int, help="build a brain of this many claims (bench/build_brain.py)")
    source.add_argument("--transcripts", nargs="+", help="replay these transcripts into one brain")
    source.add_argument("--brain", help="an embedded brain's directory, measured as it lies (opened read-only)")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    work = Path(tempfile.mkdtemp(prefix="leolani-size-"))
    try:
        if args.brain:
            directory = Path(args.brain)
        else:
            directory = work / "brain"
            if args.claims:
                from bench.build_brain import build

                build(str(directory), args.claims)["brain"].close()
            else:
                leolani = Path(sys.executable).with_name("leolani")
                subprocess.run([str(leolani), "replay", "--brain", str(directory), *args.transcripts],
                               check=False, capture_output=True)
            _optimize(directory)
        result = breakdown(directory / "store")
        print(json.dumps(result) if args.json else markdown(result))
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()

"""The namespaces of the Leolani brain and the one way labels become IRIs.

The namespaces are those of the Leolani platform's own brain, so data can move between them.
Labels are free text from people: `slug` percent-encodes everything that is not a letter, digit or
one of ``-.~``, so no label can break out of an IRI, and distinct labels never share one.
"""

from __future__ import annotations

from urllib.parse import quote, unquote

from pyoxigraph import NamedNode

N2MU = "http://cltl.nl/leolani/n2mu/"
LW = "http://cltl.nl/leolani/world/"
LTALK = "http://cltl.nl/leolani/talk/"
LF = "http://cltl.nl/leolani/friends/"
LI = "http://cltl.nl/leolani/inputs/"
LC = "http://cltl.nl/leolani/context/"
GAF = "http://groundedannotationframework.org/gaf#"
GRASP = "http://groundedannotationframework.org/grasp#"
GRASPF = "http://groundedannotationframework.org/grasp/factuality#"
GRASPS = "http://groundedannotationframework.org/grasp/sentiment#"
GRASPE = "http://groundedannotationframework.org/grasp/emotion#"
SEM = "http://semanticweb.cs.vu.nl/2009/11/sem/"
PROV = "http://www.w3.org/ns/prov#"
RDF = "http://www.w3.org/1999/02/22-rdf-syntax-ns#"
RDFS = "http://www.w3.org/2000/01/rdf-schema#"
OWL = "http://www.w3.org/2002/07/owl#"
XSD = "http://www.w3.org/2001/XMLSchema#"
# NIF for character spans of mentions and ITS for detector and recogniser confidences: both W3C
# community standards, so no term of our own is needed for them.
NIF = "http://persistence.uni-leipzig.org/nlp2rdf/ontologies/nif-core#"
ITSRDF = "http://www.w3.org/2005/11/its/rdf#"

PREFIXES: dict[str, str] = {
    "n2mu": N2MU,
    "leolaniWorld": LW,
    "leolaniTalk": LTALK,
    "leolaniFriends": LF,
    "leolaniInputs": LI,
    "leolaniContext": LC,
    "gaf": GAF,
    "grasp": GRASP,
    "graspf": GRASPF,
    "grasps": GRASPS,
    "graspe": GRASPE,
    "sem": SEM,
    "prov": PROV,
    "rdf": RDF,
    "rdfs": RDFS,
    "owl": OWL,
    "xsd": XSD,
    "nif": NIF,
    "itsrdf": ITSRDF,
}

SPARQL_PREFIXES = "".join(f"PREFIX {p}: <{iri}>\n" for p, iri in PREFIXES.items())


def slug(label: str) -> str:
    """The IRI-safe local name for a label: case-folded, spaces as ``-``, the rest percent-encoded.

    ``_`` is encoded too, because it separates the parts of claim names.
    """
    text = "-".join(label.strip().casefold().split())
    if not text:
        return "%20"  # the empty label still gets an IRI of its own, distinct from every other
    if text.isascii() and text.replace("-", "").isalnum():
        return text  # what quote leaves as it is, without its per-character work
    return quote(text, safe="-.~")


def unslug(local: str) -> str:
    """The readable label back from a local name."""
    if local == "%20":
        return ""
    return unquote(local).replace("-", " ")


def n(namespace: str, local: str) -> NamedNode:
    return NamedNode(namespace + local)


def expand(curie: str) -> str:
    """The full IRI of a prefixed name such as ``sem:hasActor``; a bare name is in n2mu."""
    prefix, sep, local = curie.partition(":")
    if sep and prefix in PREFIXES and not local.startswith("//"):
        return PREFIXES[prefix] + local
    return N2MU + slug(curie)


def local_name(iri: str) -> str:
    for namespace in (N2MU, LW, LF, LI, LTALK, LC, SEM, GRASP, GAF):
        if iri.startswith(namespace):
            return iri[len(namespace):]
    return iri.rsplit("/", 1)[-1].rsplit("#", 1)[-1]


# The graphs of the GRaSP brain.
ONTOLOGY_GRAPH = n(LW, "Ontology")
INSTANCES_GRAPH = n(LW, "Instances")
CLAIMS_GRAPH = n(LW, "Claims")
PERSPECTIVES_GRAPH = n(LTALK, "Perspectives")
INTERACTIONS_GRAPH = n(LTALK, "Interactions")

# The robot's own instance: the source of what she knows of herself (`brain_store.selfknowledge`).
SELF_SOURCE = LW + "leolani"


def source_kind(iri: str) -> str:
    """What kind of source a mention's source is: "self" (her own knowledge), "sensor" or "person"."""
    return "self" if iri == SELF_SOURCE else "sensor" if iri.startswith(LI) else "person"

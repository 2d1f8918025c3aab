"""The faces the brain knows: each friend's face embeddings, kept in a graph of their own.

A friend's face belongs to the friend, so it lives in the brain beside them and travels with
``brain export`` / ``import``. The graph ``leolaniWorld:Faces`` holds one node per embedding::

    leolaniFaces:selene_3f2a9c01b7de a n2mu:faceEmbedding ;
        n2mu:faceOf leolaniFriends:selene ;
        rdf:value "-0.0912 0.1044 ..." ;              # the vector, space-separated decimals
        n2mu:embeddingModel "dlib_face_recognition_resnet_model_v1" ;
        prov:wasAttributedTo leolaniInputs:face-recognizer ;
        prov:generatedAtTime "2026-12-15T04:53:00"^^xsd:dateTime .

The node's name is the friend's slug and a digest of the vector, so enrolling or importing the same
embedding twice stores it once. Only ``brain.backend`` and the namespaces are used: the brain's
own module knows nothing of faces. Vectors are plain tuples of floats; numpy stays in the senses.
"""

from __future__ import annotations

import hashlib
from collections.abc import Sequence
from datetime import datetime

from pyoxigraph import Literal, NamedNode, Quad

from brain_store.errors import FormatError
from brain_store.grasp import person_source_quads, sensor_quads
from brain_store.labels import add_keeping_first_labels
from brain_store.namespaces import LF, LI, LW, N2MU, PROV, RDF, SPARQL_PREFIXES, XSD, slug

FACES = "http://cltl.nl/leolani/faces/"
FACES_GRAPH = NamedNode(LW + "Faces")
FACE_EMBEDDING = NamedNode(N2MU + "faceEmbedding")
FACE_OF = NamedNode(N2MU + "faceOf")
EMBEDDING_MODEL = NamedNode(N2MU + "embeddingModel")
VALUE = NamedNode(RDF + "value")
A = NamedNode(RDF + "type")

_KNOWN_FACES = SPARQL_PREFIXES + """
SELECT ?friend ?vector ?model WHERE {
  GRAPH leolaniWorld:Faces { ?face a n2mu:faceEmbedding ; n2mu:faceOf ?friend ; rdf:value ?vector .
                             OPTIONAL { ?face n2mu:embeddingModel ?model } }
}"""

_FRIEND_LABEL = SPARQL_PREFIXES + "SELECT ?l WHERE { GRAPH leolaniWorld:Instances { ?f rdfs:label ?l } } LIMIT 1"


def _vector_text(vector: Sequence[float]) -> str:
    return " ".join(f"{x:.6f}" for x in vector)


def face_quads(name: str, vector: Sequence[float], model: str, sensor: str, time: datetime) -> list[Quad]:
    """The quads of one embedding of ``name``'s face (see the module's docstring)."""
    text = _vector_text(vector)
    node = NamedNode(f"{FACES}{slug(name)}_{hashlib.sha1(text.encode()).hexdigest()[:12]}")
    g = FACES_GRAPH
    return [
        Quad(node, A, FACE_EMBEDDING, g),
        Quad(node, FACE_OF, NamedNode(LF + slug(name)), g),
        Quad(node, VALUE, Literal(text), g),
        Quad(node, EMBEDDING_MODEL, Literal(model), g),
        Quad(node, NamedNode(PROV + "wasAttributedTo"), NamedNode(LI + slug(sensor)), g),
        Quad(node, NamedNode(PROV + "generatedAtTime"),
             Literal(time.isoformat(), datatype=NamedNode(XSD + "dateTime")), g),
    ]


def enrol_face(brain, name: str, vectors: Sequence[Sequence[float]], model: str, sensor: str, time: datetime) -> None:
    """Makes ``name`` a friend and stores their face embeddings, in one write.

    Raises:
        BrainError: the brain could not be written.
    """
    quads = person_source_quads(name, friend=True) + sensor_quads(sensor)
    for vector in vectors:
        quads += face_quads(name, vector, model, sensor, time)
    add_keeping_first_labels(brain.backend, quads)


def known_faces(brain, model: str | None = None) -> dict[str, list[tuple[float, ...]]]:
    """Every friend's embeddings by the friend's name (of one model only, when given).

    Raises:
        FormatError: a stored vector is not a list of numbers.
    """
    faces: dict[str, list[tuple[float, ...]]] = {}
    names: dict[str, str] = {}
    for row in brain.backend.select(_KNOWN_FACES):
        if model is not None and "model" in row and row["model"].value != model:
            continue
        friend = row["friend"]
        if friend.value not in names:
            labels = brain.backend.select(_FRIEND_LABEL, {"f": friend})
            names[friend.value] = labels[0]["l"].value if labels else friend.value[len(LF):]
        try:
            vector = tuple(float(x) for x in row["vector"].value.split())
        except ValueError:
            raise FormatError(f"the face of {names[friend.value]} in the brain is not a vector of numbers") from None
        faces.setdefault(names[friend.value], []).append(vector)
    return faces

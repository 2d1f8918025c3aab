"""What the sensors perceive: observations, people's corrections of them, and which label wins.

A face is the claim ``leolani see PERSON`` attributed to the face recogniser; an object the claim
``object-ID be LABEL`` attributed to the camera with the detector's confidence. A person's
correction is a denial of the old label and an assertion of the new one by that person, and
**people outrank sensors**: see `resolve_object`.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterable
from datetime import datetime

from pyoxigraph import NamedNode

from brain_store import grasp, ids, queries, reading, seen_labels, tallies
from brain_store.backends import Backend
from brain_store.backends.base import Row
from brain_store.errors import BrainError
from brain_store.labels import add_keeping_first_labels, label_text
from brain_store.mentions import Capture, capture_quads, entity_instance
from brain_store.model import (
    Certainty, Entity, Observation, ObservedObject, Perspective, Polarity, Relabelling, Statement, Triple,
)
from brain_store.namespaces import LI, N2MU, local_name
from brain_store.ontology import Ontology
from brain_store.seen_labels import values_first as _values_first
from brain_store.statements import turn_quads


def capture_observation(backend: Backend, ontology: Ontology, observation: Observation) -> ObservedObject:
    """Stores what a sensor perceived and returns the perceived thing as the brain now sees it.

    Raises:
        BrainError: the confidence is not between 0 and 1.
    """
    obs = observation
    if not 0.0 <= obs.confidence <= 1.0:
        raise BrainError(f"confidence must be between 0 and 1, not {obs.confidence}")
    signal = grasp.signal_iri(obs.sensor, obs.time)
    object_id = obs.label if obs.face else obs.object_id or ids.new_id(obs.time)
    if obs.face:
        subject, subject_quads = entity_instance(ontology, Entity("Leolani", ("robot",)), None)
        thing, thing_quads = grasp.entity_iri(obs.label), grasp.person_source_quads(obs.label)
        predicate = grasp.SEE
        entities = [subject, thing, grasp.friend_iri(obs.label)]
    else:
        subject = grasp.object_iri(object_id)
        subject_quads = grasp.instance_quads(subject, f"#{object_id}", ["physical-object"])
        thing, thing_quads = entity_instance(ontology, Entity(obs.label), None)
        predicate = grasp.BE
        entities = [subject, thing]
    claim = (grasp.claim_iri(subject, predicate, thing), subject, predicate, thing)
    _, labels = reading.entity_facts(backend, entities, tallies.reads_ahead(ontology, [claim]))
    capture = Capture(
        subject=subject, predicate=predicate, obj=thing, entity_quads=subject_quads + thing_quads, signal=signal,
        signal_quads=grasp.sensor_quads(obs.sensor) + grasp.signal_quads(signal, obs.sensor, obs.time),
        mention=NamedNode(f"{signal.value}_{local_name(subject.value)}"), source=grasp.sensor_iri(obs.sensor),
        source_name=obs.sensor, time=obs.time, perspective=Perspective(certainty=Certainty.from_score(obs.confidence)),
        confidence=obs.confidence,
    )
    _, quads = capture_quads(capture, labels)
    add_keeping_first_labels(backend, quads)
    if obs.face:
        return ObservedObject(object_id, obs.label, obs.sensor, obs.confidence, obs.time, obs.time)
    return observed_object(backend, object_id)


def relabel(backend: Backend, ontology: Ontology, relabelling: Relabelling) -> ObservedObject:
    """A person says an observed object is not what it was taken for but something else.

    Stored as two statements of the person's: a denial of the old label and an assertion of the
    new one, so the person's correction wins over any sensor's label (`resolve_object`).

    Raises:
        BrainError: no old label is given and no object with this id was observed.
    """
    r = relabelling
    old = r.old_label if r.old_label is not None else observed_object(backend, r.object_id).label
    subject = Entity(grasp.object_label(r.object_id))
    statements = [
        Statement(Triple(subject, "be", Entity(old)), r.source, r.chat, r.turn, r.time, r.utterance,
                  perspective=Perspective(polarity=Polarity.NEGATIVE)),
        Statement(Triple(subject, "be", Entity(r.new_label)), r.source, r.chat, r.turn, r.time, r.utterance),
    ]
    # The object's entity is the sensor's object-ID, so these claims join the sensor's ones.
    _, labels = reading.entity_facts(backend, [
        grasp.object_iri(r.object_id), grasp.entity_iri(old), grasp.entity_iri(r.new_label),
        grasp.friend_iri(r.source), grasp.entity_iri(r.source),
    ])
    add_keeping_first_labels(backend, [q for _, _, quads in turn_quads(ontology, statements, labels) for q in quads])
    return observed_object(backend, r.object_id)


def observed_objects(backend: Backend, object_iri: NamedNode | None = None) -> list[ObservedObject]:
    """Every perceived object (or the one with this IRI), each with its winning label, first seen first."""
    rows = backend.select(queries.OBSERVED_OBJECTS, {"x": object_iri} if object_iri is not None else None)
    per_object: dict[str, list[Row]] = defaultdict(list)
    for row in rows:
        per_object[row["x"].value].append(row)
    found = [resolve_object(x, object_rows) for x, object_rows in per_object.items()]
    found.sort(key=lambda o: (o.first_seen or datetime.min, o.object_id))
    return found


def observed_object(backend: Backend, object_id: str) -> ObservedObject:
    """The perceived object with this id.

    Raises:
        BrainError: no object with this id was observed.
    """
    found = observed_objects(backend, grasp.object_iri(object_id))
    if not found:
        raise BrainError(f"no observed object #{object_id}")
    return found[0]


def resolve_object(x: str, rows: Iterable[Row]) -> ObservedObject:
    """Which label wins for one object: a person's latest word, else the best sensor score.

    People outrank sensors: once someone said what the object is, a later, higher-scored
    detection of another label does not change it (the paper's rabbit and cat).

    Args:
        x: the object's IRI.
        rows: OBSERVED_OBJECTS rows of its mentions, one per attribution value.
    """
    people: list[tuple[datetime, str, str, Polarity]] = []
    sensors: dict[str, tuple[float, str]] = {}
    labels: dict[str, str] = {}
    times = []
    for row, perspective in reading.by_mention(rows):
        label_iri = row["l"].value
        labels[label_iri] = label_text(row["l"], row.get("ll"))
        when = reading.time_of(row.get("time")) or datetime.min
        times.append(when)
        polarity = perspective.polarity
        who = label_text(row["src"], row.get("srcl"))
        if row["src"].value.startswith(LI):
            conf = float(row["conf"].value) if "conf" in row else 1.0
            if polarity is Polarity.POSITIVE and conf >= sensors.get(label_iri, (-1.0, ""))[0]:
                sensors[label_iri] = (conf, who)
        else:
            people.append((when, label_iri, who, polarity))
    people.sort()
    denied = {label for _, label, _, pol in people if pol is Polarity.NEGATIVE}
    winner, source, confidence = None, "", None
    for _, label, who, pol in reversed(people):
        if pol is Polarity.POSITIVE:
            winner, source = label, who
            break
    if winner is None:
        candidates = [(conf, label, sensor) for label, (conf, sensor) in sensors.items() if label not in denied]
        if candidates:
            confidence, winner, source = max(candidates)
    real_times = [t for t in times if t != datetime.min]
    return ObservedObject(
        object_id=local_name(x)[len("object-"):],
        label=labels[winner] if winner else "",
        label_source=source,
        confidence=confidence,
        first_seen=min(real_times) if real_times else None,
        last_seen=max(real_times) if real_times else None,
    )


def seen(backend: Backend, ontology: Ontology, cls: str | None = None) -> list[ObservedObject]:
    """The objects the camera saw, each with its winning label; only those of class ``cls``
    (or a subclass of it), when given."""
    objects = [o for o in observed_objects(backend) if o.label]
    if cls is None:
        return objects
    target = ontology.class_for_label(cls) or grasp.slug(cls)
    keep = []
    for o in objects:
        known = reading.classes(ontology, reading.types_of(backend, grasp.entity_iri(o.label)))
        if target in known | ontology.ancestors(grasp.slug(o.label)):
            keep.append(o)
    return keep


# --- read by kind, and a page at a time (issue 16 point 3) ------------------------------------------
# "Have you seen a cup?" reads the objects said to be something the question's noun covers, not
# every object she saw: the labels said of objects (a vocabulary, kept by `brain_store.tallies`)
# are matched first, then only the objects said to be one of them are read and resolved.

PHYSICAL_OBJECT = NamedNode(N2MU + "physical-object")
# The bound values first (`_values_first`): appended after the pattern, as `bind_values` does,
# Oxigraph evaluates the OPTIONALs for every object before joining (30 ms for a page of ten).
OBJECTS_SAID_TO_BE = queries.P + """SELECT DISTINCT ?x WHERE { VALUES ?l { %s } GRAPH ?claim { ?x n2mu:be ?l }
    GRAPH leolaniWorld:Instances { ?x a n2mu:physical-object } }"""
OBJECT_LABELS = queries.P + """SELECT ?l (COUNT(DISTINCT ?x) AS ?n) WHERE {
    GRAPH leolaniWorld:Instances { ?x a n2mu:physical-object } GRAPH ?claim { ?x n2mu:be ?l } } GROUP BY ?l"""
# OBJECT_LABELS with each label's own labels (?ll).
OBJECT_LABELS_SHOWN = queries.P + """SELECT ?l ?n ?ll WHERE { { """ + OBJECT_LABELS[len(queries.P):] + """ }
    OPTIONAL { GRAPH leolaniWorld:Instances { ?l rdfs:label ?ll } } }"""
OBJECT_COUNT = queries.P + "SELECT (COUNT(?x) AS ?n) WHERE { GRAPH leolaniWorld:Instances { ?x a n2mu:physical-object } }"
RECENT_OBJECTS = queries.P + """SELECT ?x (MAX(?time) AS ?t) WHERE {
    GRAPH leolaniWorld:Instances { ?x a n2mu:physical-object } GRAPH ?claim { ?x n2mu:be ?l }
    GRAPH leolaniTalk:Perspectives { ?m gaf:denotes ?claim ; prov:wasDerivedFrom ?sig }
    GRAPH leolaniTalk:Interactions { ?sig sem:hasTimeStamp ?time } } GROUP BY ?x ORDER BY DESC(?t) LIMIT %d"""


def object_labels(backend: Backend) -> dict[str, int]:
    """Every label said of an object (by a sensor or a person), with how many objects: read whole.

    A backend that keeps a turn's reads (a remote one, in a turn: `keeps_reads`) reads the
    labels' own labels with them, kept for the turn as `reading.labels_of` asks them next
    (`Brain.object_labels`): that was a round trip of its own."""
    keeps = getattr(backend, "keeps_reads", None)
    if keeps is None or not keeps():
        return {r["l"].value: int(r["n"].value) for r in backend.select(OBJECT_LABELS)}
    remember = backend.remember  # type: ignore[attr-defined]
    counts: dict[str, int] = {}
    shown: dict[str, list[Row]] = {}
    for r in backend.select(OBJECT_LABELS_SHOWN):
        counts.setdefault(r["l"].value, int(r["n"].value))
        shown.setdefault(r["l"].value, []).extend([{"e": r["l"], "l": r["ll"]}] if "ll" in r else [])
    iris = [NamedNode(i) for i in counts]
    for batch in range(0, len(iris), reading.BATCH):
        wanted = iris[batch:batch + reading.BATCH]
        remember(queries.LABELS, {"e": wanted}, [row for e in wanted for row in shown[e.value]])
    return counts


def object_count(backend: Backend) -> int:
    """How many objects she saw, counted."""
    rows = backend.select(OBJECT_COUNT)
    return int(rows[0]["n"].value) if rows else 0


def recent_object_iris(backend: Backend, n: int) -> list[str]:
    """The IRIs of the ``n`` objects seen last, newest first, read from every sighting's time."""
    return [r["x"].value for r in backend.select(RECENT_OBJECTS % max(1, int(n)))]


OBJECT_CLAIMS = queries.P + "SELECT ?x ?claim ?l WHERE { GRAPH ?claim { ?x n2mu:be ?l } }"


def objects_of(backend: Backend, iris: list[str]) -> list[ObservedObject]:
    """These objects, each with its winning label, in the order given: their label claims, then
    those claims' mentions as every answer reads them (`reading.mentions`: the digests), which
    costs what they are (a read of the GRaSP attributions took 2 ms an object at 1M claims), with
    the labels' labels."""
    if not iris:
        return []
    per_object = seen_labels.label_mentions(backend, backend.select(_values_first(OBJECT_CLAIMS, "x", iris)), texts=True)
    return [resolve_mentions(x, per_object[x]) for x in iris if per_object.get(x)]


def resolve_mentions(x: str, items: list[seen_labels.Item]) -> ObservedObject:
    """`resolve_object` over mentions read as answers read them: (label IRI, its text, mention)."""
    labels = {iri: text for iri, text, _ in items}
    times = [m.time for _, _, m in items if m.time is not None]
    winner = seen_labels.winning_label(items)
    return ObservedObject(
        object_id=local_name(x)[len("object-"):],
        label=labels[winner[0]] if winner else "",
        label_source=winner[1] if winner else "",
        confidence=winner[2] if winner else None,
        first_seen=min(times) if times else None,
        last_seen=max(times) if times else None,
    )


def seen_as(backend: Backend, labels: list[str]) -> list[ObservedObject]:
    """The objects whose winning label is one of ``labels`` (IRIs), first seen first: only the
    objects said to be one of them are read."""
    if not labels:
        return []
    wanted = set(labels)
    iris = [r["x"].value for r in backend.select(OBJECTS_SAID_TO_BE % " ".join(str(NamedNode(l)) for l in labels))]
    found = [o for o in objects_of(backend, iris) if o.label and grasp.entity_iri(o.label).value in wanted]
    found.sort(key=lambda o: (o.first_seen or datetime.min, o.object_id))
    return found

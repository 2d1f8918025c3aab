"""The brain: captures statements and observations as GRaSP, answers questions, and thinks.

`Brain` knows nothing of language or devices: it takes values (`brain_store.model`) and gives
values back. Each capture is one atomic write of all its quads, so a crash never leaves half a
claim behind.
"""

from __future__ import annotations

import functools
import os
from collections import defaultdict
from collections.abc import Iterable, Sequence
from datetime import datetime
from pathlib import Path

from pyoxigraph import Literal, NamedNode, Quad, RdfFormat

from brain_store import grasp, queries
from brain_store.digests import DIGEST, Digest, digest_quads, read_digest
from brain_store.backends import Backend, open_backend
from brain_store.errors import BrainError, FormatError
from brain_store.model import (
    BrainStats,
    Certainty,
    ClaimAnswer,
    Emotion,
    EntityNovelty,
    Gap,
    MentionInfo,
    Observation,
    ObservedObject,
    Overlap,
    Perspective,
    Polarity,
    Relabelling,
    Sentiment,
    Statement,
    Thoughts,
    Triple,
    Entity,
    Trust,
    ValueSources,
)
from brain_store.namespaces import (
    GRASPE,
    GRASPF,
    GRASPS,
    LI,
    N2MU,
    INSTANCES_GRAPH,
    ONTOLOGY_GRAPH,
    PERSPECTIVES_GRAPH,
    PREFIXES,
    local_name,
    unslug,
)
from brain_store.ontology import Ontology, load_ontology

FORMATS = {
    "trig": RdfFormat.TRIG,
    "nquads": RdfFormat.N_QUADS,
    "turtle": RdfFormat.TURTLE,
    "jsonld": RdfFormat.JSON_LD,
}
FACE_SENSOR = "face-recognizer"
CAMERA = "front-camera"


def default_location() -> str:
    """The brain used when none is named: ``LEOLANI_BRAIN``, else one in the user data dir."""
    env = os.environ.get("LEOLANI_BRAIN")
    if env:
        return env
    from platformdirs import user_data_dir

    return str(Path(user_data_dir("leolani", appauthor=False)) / "brain")


def open_brain(location: str | None = None, *, create: bool = True, ontology: Ontology | None = None) -> "Brain":
    """Opens (and if needed creates) a brain.

    Args:
        location: a directory for the embedded Oxigraph brain, ``memory:``, ``rdflib:``, or the URL
            of a SPARQL 1.1 endpoint (``QUERY_URL`` or ``QUERY_URL|UPDATE_URL``). None: the default.
        create: create an embedded brain that does not exist yet; otherwise raise BrainNotFound.
        ontology: the ontology to reason with (the packaged one by default).

    Raises:
        BrainError: the location cannot be opened (missing, busy, corrupt, unreachable).
    """
    backend = open_backend(location or default_location(), create)
    return Brain(backend, ontology or load_ontology())


# Each attribution value IRI and the perspective field it sets (certainty, polarity, sentiment or
# emotion): folding is a dictionary lookup per value, which answers do thousands of times.
_PERSPECTIVE_VALUES: dict[str, tuple[int, object]] = {
    **{GRASPF + m.name: (0, m) for m in Certainty},
    **{GRASPF + m.name: (1, m) for m in Polarity},
    **{GRASPS + m.name: (2, m) for m in Sentiment},
    **{GRASPE + m.name: (3, m) for m in Emotion},
}


def _fold_perspective(values: Iterable[str]) -> Perspective:
    return _fold(frozenset(values))


@functools.lru_cache(maxsize=1024)
def _fold(values: frozenset[str]) -> Perspective:
    # A few dozen combinations of values recur across every answer; Perspective is frozen.
    fields: list = [Certainty.CERTAIN, Polarity.POSITIVE, Sentiment.NEUTRAL, None]
    for v in values:
        known = _PERSPECTIVE_VALUES.get(v)
        if known is not None:
            fields[known[0]] = known[1]
    return Perspective(*fields)


def _oldest_first(mentions: Iterable[MentionInfo]) -> list[MentionInfo]:
    return sorted(mentions, key=lambda mi: (mi.time or datetime.min, mi.mention))


def _by_first_mention(answers: list[ClaimAnswer]) -> list[ClaimAnswer]:
    """Answers in the order their claims were first mentioned (each has its mentions oldest first)."""
    return sorted(answers, key=lambda a: (a.mentions[0].time or datetime.min, a.claim))


def _time(term) -> datetime | None:
    if term is None:
        return None
    try:
        return datetime.fromisoformat(term.value)
    except ValueError:
        return None


def _source_name(src: NamedNode, label) -> str:
    if label is not None:
        return label.value
    return unslug(local_name(src.value))


def _by_mention(rows: Iterable[dict]) -> list[tuple[dict, Perspective]]:
    """Rows of mentions with their attribution values (one row per value in ``?val``, or all of
    them space-separated in ``?vals``), folded into one row and its perspective per mention."""
    grouped: dict[str, tuple[dict, set[str]]] = {}
    for row in rows:
        _, values = grouped.setdefault(row["m"].value, (row, set()))
        if "vals" in row:
            values.update(row["vals"].value.split())
        else:
            values.add(row["val"].value)
    return [(row, _fold_perspective(values)) for row, values in grouped.values()]


def _chat_number(chat) -> int | None:
    if chat is None or "chat" not in chat.value:
        return None
    tail = chat.value.rsplit("chat", 1)[-1]
    return int(tail) if tail.isdigit() else None


def _fold_mentions(rows: Iterable[dict]) -> list[MentionInfo]:
    """Rows of MENTIONS_OF_CLAIM into one MentionInfo per mention."""
    mentions = []
    for row, perspective in _by_mention(rows):
        src = row["src"]
        mentions.append(
            MentionInfo(
                mention=row["m"].value,
                source=_source_name(src, row.get("srcl")),
                source_kind="sensor" if src.value.startswith(LI) else "person",
                time=_time(row.get("time")),
                perspective=perspective,
                utterance=row["text"].value if "text" in row else None,
                confidence=float(row["conf"].value) if "conf" in row else None,
                chat=_chat_number(row.get("chat")),
            )
        )
    return _oldest_first(mentions)


def _mention_rows(backend: Backend, claims: list[NamedNode], labels: dict[str, object] | None = None) -> list[dict]:
    """MENTIONS_OF_CLAIM rows of these claims, each with its source's label (``srcl``) if known."""
    rows: list[dict] = []
    for batch in range(0, len(claims), 500):
        rows += backend.select(queries.MENTIONS_OF_CLAIM, {"claim": claims[batch:batch + 500]})
    labels = _labels(backend, [r["src"] for r in rows], labels)
    for row in rows:
        if row["src"].value in labels:
            row["srcl"] = labels[row["src"].value]
    return rows


def _labels(backend: Backend, terms: Iterable[object], known: dict[str, object] | None = None) -> dict[str, object]:
    """The rdfs:label of each of these IRIs that has one (looked up once each).

    An entity keeps the label it was first given, but old or imported data may hold several: the
    least in code-point order is shown (here and in `Brain._facts`), so every store shows the same.
    """
    found = dict(known or {})
    wanted = list({t.value: t for t in terms if isinstance(t, NamedNode) and t.value not in found}.values())
    for batch in range(0, len(wanted), 500):
        fetched: dict[str, object] = {}
        for row in backend.select(queries.LABELS, {"e": wanted[batch:batch + 500]}):
            key, label = row["e"].value, row["l"]
            if key not in fetched or label.value < fetched[key].value:
                fetched[key] = label
        found.update(fetched)
    return found


def _first_labels(quads: list[Quad], labels: dict[str, str]) -> list[Quad]:
    """The quads without a second label for an entity: those in ``labels`` (already labelled)
    lose theirs, and the first label of each other one is added to ``labels``."""
    kept = []
    for q in quads:
        if q.predicate == grasp.LABEL and q.graph_name == INSTANCES_GRAPH:
            if q.subject.value in labels:
                continue
            labels[q.subject.value] = q.object.value
        kept.append(q)
    return kept


def _missing_digests(quads: list[Quad]) -> list[Quad]:
    """Digests for the mentions among these quads that come without one (data from another GRaSP
    brain), read from the quads themselves."""
    denoted = {q.subject.value: q.object for q in quads if q.predicate == grasp.DENOTES and q.graph_name == PERSPECTIVES_GRAPH}
    if not denoted:
        return []
    for q in quads:
        if q.predicate == DIGEST and isinstance(q.object, Literal):
            read = read_digest(q.object.value, _fold_perspective)
            if read is not None:
                denoted.pop(read.mention.mention, None)
    if not denoted:
        return []
    from pyoxigraph import Store

    from brain_store.backends.oxigraph_store import OxigraphBackend

    scratch = Store()
    scratch.extend(quads)
    backend = OxigraphBackend(scratch, "memory", "memory:")
    claims = list({c.value: c for c in denoted.values() if isinstance(c, NamedNode)}.values())
    triples = {r["claim"].value: (r["s"], r["p"], r["o"]) for r in backend.select(queries.CLAIM_TRIPLE, {"claim": claims})}
    labels = _labels(backend, (t for s, _, o in triples.values() for t in (s, o)))
    digests = []
    for row, perspective in _by_mention(_mention_rows(backend, claims)):
        if row["m"].value not in denoted or row["claim"].value not in triples:
            continue
        s, _, o = triples[row["claim"].value]
        entity_labels = tuple(labels[t.value].value if t.value in labels else None for t in (s, o))
        digests += digest_quads(
            row["claim"], triples[row["claim"].value], entity_labels, row["m"], row["src"],
            _source_name(row["src"], row.get("srcl")), row.get("time"),
            [NamedNode(v) for v in row["vals"].value.split()], row["text"].value if "text" in row else None,
            row.get("conf"), _chat_number(row.get("chat")),
        )
    return digests


class Brain:
    """A GRaSP brain over one backend."""

    def __init__(self, backend: Backend, ontology: Ontology):
        self.backend = backend
        self.ontology = ontology
        self._chats: int | None = None  # the last chat's number, once known
        if not backend.ask(queries.HAS_ONTOLOGY):
            self._install_ontology()

    # --- housekeeping ------------------------------------------------------------------------

    def _install_ontology(self) -> None:
        quads = [Quad(q.subject, q.predicate, q.object, ONTOLOGY_GRAPH) for q in self.ontology.quads]
        quads += grasp.robot_quads()
        self.backend.add(quads)

    @property
    def location(self) -> str:
        return self.backend.location

    def close(self) -> None:
        self.backend.close()

    def __enter__(self) -> "Brain":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def reset(self) -> None:
        """Forgets everything, keeping only the ontology."""
        self.backend.clear()
        self._chats = None
        self._install_ontology()

    # --- writing -----------------------------------------------------------------------------

    def start_chat(self, speaker: str, time: datetime) -> int:
        """Records a new chat with a speaker and returns its number."""
        # The sole writer knows what it numbered last; otherwise another process may have added one.
        last = self._chats if self._chats is not None and self.backend.sole_writer else self._last_chat()
        number = last + 1
        self.backend.add(grasp.person_source_quads(speaker) + grasp.chat_quads(number, speaker, time))
        self._chats = number
        return number

    def _last_chat(self) -> int:
        """The number of the last chat: chats are numbered 1, 2, 3, ... so the first missing
        number is found by galloping and bisection, in O(log n) lookups rather than a count of
        every chat (140,000 of them in a 1M-claim brain)."""

        def exists(n: int) -> bool:
            return self.backend.ask(queries.IS_CHAT, {"c": grasp.chat_iri(n)})

        if not exists(1):
            return 0
        low, high = 1, 2
        while exists(high):
            low, high = high, high * 2
        while high - low > 1:  # exists(low) and not exists(high)
            middle = (low + high) // 2
            if exists(middle):
                low = middle
            else:
                high = middle
        return low

    def chats_per_partner(self) -> dict[str, int]:
        """How many chats the robot had with each person, by the person's name."""
        rows = self.backend.select(queries.CHAT_PARTNERS)
        labels = _labels(self.backend, (r["f"] for r in rows))
        counts: dict[str, int] = defaultdict(int)
        for row in rows:
            counts[_source_name(row["f"], labels.get(row["f"].value))] += int(row["n"].value)
        return dict(counts)

    def chat_count(self, name: str) -> int:
        """How many chats the robot had with this person."""
        rows = self.backend.select(queries.CHATS_WITH, {"f": grasp.friend_iri(name)})
        return int(rows[0]["n"].value) if rows else 0

    def add_friend(self, name: str) -> None:
        """Records that the robot has met this person and knows them as a friend."""
        self.backend.add(grasp.person_source_quads(name, friend=True))

    def _entity(self, entity: Entity, implied: str | None) -> tuple[NamedNode, list[Quad]]:
        iri = grasp.entity_iri(entity.label)
        classes = grasp.entity_classes(entity, implied, self.ontology.is_class)
        return iri, grasp.instance_quads(iri, entity.label, classes)

    def statement_quads(
        self, st: Statement, index: int = 0, with_utterance: bool = True, labels: dict[str, str] | None = None,
    ) -> tuple[NamedNode, NamedNode, list[Quad]]:
        """The quads one statement adds (for bulk builders); `capture_statement` writes them.

        ``labels`` maps the IRIs of entities the brain already labelled to their label: an entity
        keeps the label it was first given, so no second one is written, and the digests name it
        by that label. The labels this statement gives are added to it.
        """
        labels = {} if labels is None else labels
        triple = st.triple
        info = self.ontology.predicate(local_name(grasp.predicate_iri(triple.predicate).value))
        s, s_quads = self._entity(triple.subject, info.domain if info else None)
        o, o_quads = self._entity(triple.object, info.range if info else None)
        p = grasp.predicate_iri(triple.predicate)
        claim = grasp.claim_iri(s, p, o)
        utterance = grasp.utterance_iri(st.chat, st.turn)
        span = st.span if st.span is not None else (0, len(st.utterance))
        mention = grasp.mention_iri(utterance, span, index)
        quads = s_quads + o_quads
        quads += grasp.claim_quads(claim, s, p, o, mention)
        if with_utterance:
            quads += grasp.person_source_quads(st.source)
            quads += grasp.utterance_quads(st.chat, st.turn, st.source, st.time, st.utterance, st.confidence)
        confidence = st.confidence if st.confidence < 1.0 else None
        source = grasp.friend_iri(st.source)
        quads += grasp.mention_quads(mention, claim, utterance, source, (s, o), st.perspective, span, confidence)
        quads = _first_labels(quads, labels)
        quads += digest_quads(
            claim, (s, p, o), (labels.get(s.value), labels.get(o.value)), mention, source,
            labels.get(source.value, st.source), grasp.time_literal(st.time),
            grasp.perspective_values(st.perspective), st.utterance,
            grasp.decimal_literal(confidence) if confidence is not None else None, st.chat,
        )
        return claim, mention, quads

    def capture_statement(self, statement: Statement) -> Thoughts:
        """Stores what someone said, with its source and perspective, and returns the thoughts."""
        return self.capture_statements([statement])[0]

    def capture_statements(self, statements: Sequence[Statement]) -> list[Thoughts]:
        """Stores several claims from one utterance (or turn) in one atomic write."""
        if not statements:
            return []
        # Each entity's types before the write tell whether it is new; with the types this write
        # adds, they are its classes for the gaps. One lookup for all the entities, with their labels.
        iris = []
        for st in statements:
            iris += [grasp.entity_iri(st.triple.subject.label), grasp.entity_iri(st.triple.object.label)]
            iris += [grasp.friend_iri(st.source), grasp.entity_iri(st.source)]
        types, labels = self._facts(iris)
        novelty = [
            EntityNovelty(
                grasp.INSTANCE.value not in types[grasp.entity_iri(st.triple.subject.label)],
                grasp.INSTANCE.value not in types[grasp.entity_iri(st.triple.object.label)],
            )
            for st in statements
        ]
        quads: list[Quad] = []
        made = []
        seen_utterances = set()
        for index, st in enumerate(statements):
            key = (st.chat, st.turn)
            claim, mention, q = self.statement_quads(st, index, key not in seen_utterances, labels)
            seen_utterances.add(key)
            quads += q
            made.append((st, claim, mention))
        self.backend.add(quads)
        for q in quads:
            if q.predicate == grasp.A and q.subject in types and q.graph_name == INSTANCES_GRAPH:
                types[q.subject].add(q.object.value)
        return [
            self._think(st.triple, claim, mention, st.source, st.perspective, nov, types)
            for (st, claim, mention), nov in zip(made, novelty)
        ]

    def _facts(self, iris: Iterable[NamedNode]) -> tuple[dict[NamedNode, set[str]], dict[str, str]]:
        """The types of each of these entities (IRIs of them), and the label of each labelled one."""
        types: dict[NamedNode, set[str]] = {iri: set() for iri in iris}
        labels: dict[str, str] = {}
        for row in self.backend.select(queries.ENTITY_FACTS, {"e": list(types)}):
            if "t" in row:
                types[row["e"]].add(row["t"].value)
            if "l" in row:
                key, label = row["e"].value, row["l"].value
                if key not in labels or label < labels[key]:  # the rule of `_labels`, for old data
                    labels[key] = label
        return types, labels

    def _is_instance(self, iri: NamedNode) -> bool:
        return self.backend.ask(queries.IS_INSTANCE, {"e": iri})

    def _new_signal(self, sensor: str, time: datetime) -> NamedNode:
        base = f"{LI}{grasp.slug(sensor)}_signal{time.strftime('%Y%m%dT%H%M%S%f')}"
        candidate, n = NamedNode(base), 1
        while self.backend.ask(queries.EXISTS_NODE, {"x": candidate}):
            n += 1
            candidate = NamedNode(f"{base}-{n}")
        return candidate

    def capture_observation(self, observation: Observation) -> ObservedObject:
        """Stores what a sensor perceived and returns the perceived thing as the brain now sees it.

        A face is stored as the claim ``leolani see PERSON`` attributed to the face recogniser and
        links the person's instance to their friend; an object as ``object-ID be LABEL``
        attributed to the camera, with the detector's confidence.
        """
        obs = observation
        if not 0.0 <= obs.confidence <= 1.0:
            raise BrainError(f"confidence must be between 0 and 1, not {obs.confidence}")
        signal = self._new_signal(obs.sensor, obs.time)
        perspective = Perspective(certainty=Certainty.from_score(obs.confidence))
        object_id = obs.label if obs.face else obs.object_id or obs.time.strftime("%Y%m%dT%H%M%S%f")
        if obs.face:
            entities = [grasp.entity_iri("Leolani"), grasp.entity_iri(obs.label), grasp.friend_iri(obs.label)]
        else:
            entities = [grasp.object_iri(object_id), grasp.entity_iri(obs.label)]
        _, labels = self._facts(entities)
        quads = grasp.sensor_quads(obs.sensor) + grasp.signal_quads(signal, obs.sensor, obs.time)
        if obs.face:
            subject, subject_quads = self._entity(Entity("Leolani", ("robot",)), None)
            thing, thing_quads = grasp.entity_iri(obs.label), grasp.person_source_quads(obs.label)
            predicate = grasp.SEE
            quads += subject_quads + thing_quads
        else:
            subject = grasp.object_iri(object_id)
            quads += grasp.instance_quads(subject, f"#{object_id}", ["physical-object"])
            thing, thing_quads = self._entity(Entity(obs.label), None)
            quads += thing_quads
            predicate = grasp.BE
        claim = grasp.claim_iri(subject, predicate, thing)
        mention = NamedNode(f"{signal.value}_{local_name(subject.value)}")
        quads += grasp.claim_quads(claim, subject, predicate, thing, mention)
        sensor = grasp.sensor_iri(obs.sensor)
        quads += grasp.mention_quads(mention, claim, signal, sensor, (subject, thing), perspective, None, obs.confidence)
        quads = _first_labels(quads, labels)
        quads += digest_quads(
            claim, (subject, predicate, thing), (labels.get(subject.value), labels.get(thing.value)), mention,
            sensor, obs.sensor, grasp.time_literal(obs.time), grasp.perspective_values(perspective),
            confidence=grasp.decimal_literal(obs.confidence),
        )
        self.backend.add(quads)
        if obs.face:
            return ObservedObject(object_id, obs.label, obs.sensor, obs.confidence, obs.time, obs.time)
        return self.observed_object(object_id)

    def relabel(self, relabelling: Relabelling) -> ObservedObject:
        """A person says an observed object is not what it was taken for but something else.

        Stored as two statements of the person's: a denial of the old label and an assertion of
        the new one. A person's correction wins over any sensor's label (see `observed_object`).
        """
        r = relabelling
        old = r.old_label
        if old is None:
            current = self.observed_object(r.object_id)
            old = current.label
        subject = Entity(grasp.object_label(r.object_id))
        statements = [
            Statement(Triple(subject, "be", Entity(old)), r.source, r.chat, r.turn, r.time, r.utterance,
                      perspective=Perspective(polarity=Polarity.NEGATIVE)),
            Statement(Triple(subject, "be", Entity(r.new_label)), r.source, r.chat, r.turn, r.time, r.utterance),
        ]
        # The object's entity is the sensor's object-ID, so these claims join the sensor's ones.
        _, labels = self._facts([grasp.object_iri(r.object_id), grasp.entity_iri(old), grasp.entity_iri(r.new_label),
                                 grasp.friend_iri(r.source), grasp.entity_iri(r.source)])
        quads: list[Quad] = []
        for index, st in enumerate(statements):
            _, _, q = self.statement_quads(st, index, index == 0, labels)
            quads += q
        self.backend.add(quads)
        return self.observed_object(r.object_id)

    # --- reading -----------------------------------------------------------------------------

    def mentions_of(self, claim: str) -> list[MentionInfo]:
        return self._mentions([NamedNode(claim)]).get(claim, [])

    def _mentions(self, claims: list[NamedNode], labels: dict[str, object] | None = None) -> dict[str, list[MentionInfo]]:
        """Every mention of each of these claims, oldest first, by claim IRI.

        A brain that is its store's sole writer reads the mention digests (one lookup per claim);
        claims without digests, and every claim on a shared store, are read from the GRaSP graphs.
        """
        found: dict[str, dict[str, MentionInfo]] = defaultdict(dict)
        rest = claims
        if self.backend.sole_writer:
            for row in self.backend.select(queries.DIGESTS_OF_CLAIM, {"claim": claims}):
                read = read_digest(row["d"].value, _fold_perspective)
                if read is not None and read.claim == row["claim"].value:
                    found[read.claim].setdefault(read.mention.mention, read.mention)
            rest = [c for c in claims if c.value not in found]
        if rest:
            for claim, infos in self._mentions_from_graphs(rest, labels).items():
                for info in infos:
                    found[claim].setdefault(info.mention, info)
        return {
            claim: _oldest_first(infos.values())
            for claim, infos in found.items()
        }

    def _mentions_from_graphs(self, claims: list[NamedNode], labels: dict[str, object] | None = None) -> dict[str, list[MentionInfo]]:
        by_claim: dict[str, list[dict]] = defaultdict(list)
        for row in _mention_rows(self.backend, claims, labels):
            by_claim[row["claim"].value].append(row)
        return {claim: _fold_mentions(claim_rows) for claim, claim_rows in by_claim.items()}

    @staticmethod
    def _label(term, label) -> str:
        if label is not None:
            return label.value
        return unslug(local_name(term.value)) if isinstance(term, NamedNode) else term.value

    def answer(self, subject: str | None = None, predicate: str | None = None, obj: str | None = None) -> list[ClaimAnswer]:
        """Every claim matching the pattern (None is unknown), each with every mention of it."""
        bindings = {}
        if subject is not None:
            bindings["s"] = grasp.entity_iri(subject)
        if predicate is not None:
            bindings["p"] = grasp.predicate_iri(predicate)
        if obj is not None:
            bindings["o"] = grasp.entity_iri(obj)
        # Everything about a subject is one lookup in its digests; with the predicate known too,
        # the claim index finds the one or two claims faster than reading all the subject's.
        if subject is not None and predicate is None and self.backend.sole_writer:
            about = self._answers_about(bindings["s"], bindings.get("p"), bindings.get("o"))
            if about is not None:
                return about
        return self._answers(self.backend.select(queries.MATCHING_CLAIMS, bindings))

    def _answers_about(self, s: NamedNode, p: NamedNode | None, o: NamedNode | None) -> list[ClaimAnswer] | None:
        """Claims about one subject read from its digests (one lookup for all of them), or None
        when the subject has none to read (a brain whose data came without digests)."""
        rows = self.backend.select(queries.DIGESTS_ABOUT, {"s": s})
        if not rows:
            return None
        claims: dict[str, tuple[Digest, dict[str, MentionInfo]]] = {}
        for row in rows:
            digest = read_digest(row["d"].value, _fold_perspective)
            if digest is None:
                return None
            if (p is not None and digest.predicate != p.value) or (o is not None and digest.object_term() != o):
                continue
            _, infos = claims.setdefault(digest.claim, (digest, {}))
            infos.setdefault(digest.mention.mention, digest.mention)
        answers = [
            ClaimAnswer(
                claim=c,
                subject=digest.subject_label if digest.subject_label is not None else self._label(s, None),
                predicate=local_name(digest.predicate),
                object=digest.object_label if digest.object_label is not None else self._label(digest.object_term(), None),
                mentions=tuple(_oldest_first(infos.values())),
            )
            for c, (digest, infos) in claims.items()
        ]
        return _by_first_mention(answers)

    def _answers(self, claims: list[dict]) -> list[ClaimAnswer]:
        """Claim rows (``?claim ?s ?p ?o``) as answers, each with every mention of the claim."""
        if not claims:
            return []
        heads = {r["claim"].value: r for r in claims}
        labels = _labels(self.backend, (t for r in heads.values() for t in (r["s"], r["o"])))
        mentions = self._mentions([r["claim"] for r in heads.values()], labels)
        answers = [
            ClaimAnswer(
                claim=c,
                subject=self._label(head["s"], labels.get(head["s"].value)),
                predicate=local_name(head["p"].value),
                object=self._label(head["o"], labels.get(head["o"].value)),
                mentions=tuple(mentions[c]),
            )
            for c, head in heads.items()
            if mentions.get(c)
        ]
        return _by_first_mention(answers)

    def told_by(self, source: str) -> list[ClaimAnswer]:
        """Everything one person told the robot (each claim with all its mentions, by anyone)."""
        return self._answers(self.backend.select(queries.CLAIMS_TOLD_BY, {"src": grasp.friend_iri(source)}))

    def knows(self, name: str) -> bool:
        return self._is_instance(grasp.entity_iri(name))

    def is_friend(self, name: str) -> bool:
        # Friend IRIs are slugs of case-folded names: one lookup, however many friends there are.
        return self.backend.ask(queries.IS_FRIEND, {"f": grasp.friend_iri(name)})

    def friends(self) -> list[str]:
        rows = self.backend.select(queries.FRIENDS)
        return sorted({self._label(r["f"], r.get("l")) for r in rows}, key=str.casefold)

    def subjects_with(self, predicate: str, obj: str) -> list[str]:
        """Who (or what) is said, positively, to have this predicate and object ("people from X")."""
        names = []
        for answer in self.answer(None, predicate, obj):
            if answer.polarity is Polarity.POSITIVE:
                names.append(answer.subject)
        return sorted(set(names), key=str.casefold)

    def people_from(self, place: str) -> list[str]:
        return self.subjects_with("be-from", place)

    def entity_label(self, label: str) -> str:
        rows = self.backend.select(queries.ENTITY_LABEL, {"e": grasp.entity_iri(label)})
        return rows[0]["l"].value if rows else label

    def entity_classes(self, label: str) -> frozenset[str]:
        """The entity's n2mu classes with all their ancestors."""
        return self._classes_of(grasp.entity_iri(label))

    def _types(self, iri: NamedNode) -> set[str]:
        """The IRIs of the entity's types (``gaf:Instance`` among them once it is known)."""
        return {r["t"].value for r in self.backend.select(queries.ENTITY_CLASSES, {"e": iri})}

    def _classes_of(self, iri: NamedNode) -> frozenset[str]:
        return self._classes(self._types(iri))

    def _classes(self, types: Iterable[str]) -> frozenset[str]:
        """The n2mu classes among these types, with all their ancestors."""
        classes: set[str] = set()
        for t in types:
            if t.startswith(N2MU):
                classes |= self.ontology.ancestors(t[len(N2MU):])
        return frozenset(classes)

    # --- perception --------------------------------------------------------------------------

    def _objects(self, object_iri: NamedNode | None = None) -> list[ObservedObject]:
        bindings = {"x": object_iri} if object_iri is not None else None
        rows = self.backend.select(queries.OBSERVED_OBJECTS, bindings)
        per_object: dict[str, list[dict]] = defaultdict(list)
        for row in rows:
            per_object[row["x"].value].append(row)
        found = []
        for x, object_rows in per_object.items():
            found.append(self._resolve_object(x, object_rows))
        found.sort(key=lambda o: (o.first_seen or datetime.min, o.object_id))
        return found

    def _resolve_object(self, x: str, rows: list[dict]) -> ObservedObject:
        """Which label wins for one object: a person's latest word, else the best sensor score.

        People outrank sensors: once someone said what the object is, a later, higher-scored
        detection of another label does not change it (the paper's rabbit and cat).
        """
        people: list[tuple[datetime, str, str, Polarity]] = []
        sensors: dict[str, tuple[float, str]] = {}
        labels: dict[str, str] = {}
        times = []
        for row, perspective in _by_mention(rows):
            label_iri = row["l"].value
            labels[label_iri] = self._label(row["l"], row.get("ll"))
            when = _time(row.get("time")) or datetime.min
            times.append(when)
            polarity = perspective.polarity
            src = row["src"].value
            who = _source_name(row["src"], row.get("srcl"))
            if src.startswith(LI):
                conf = float(row["conf"].value) if "conf" in row else 1.0
                if polarity is Polarity.POSITIVE and conf >= sensors.get(label_iri, (-1.0, ""))[0]:
                    sensors[label_iri] = (conf, who)
            else:
                people.append((when, label_iri, who, polarity))
        people.sort()
        denied = {label for _, label, _, pol in people if pol is Polarity.NEGATIVE}
        winner, source, confidence = None, "", None
        for when, label, who, pol in reversed(people):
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

    def observed_object(self, object_id: str) -> ObservedObject:
        found = self._objects(grasp.object_iri(object_id))
        if not found:
            raise BrainError(f"no observed object #{object_id}")
        return found[0]

    def seen(self, cls: str | None = None) -> list[ObservedObject]:
        """The objects the camera saw, each with its winning label; only those of class ``cls``
        (or a subclass of it), when given."""
        objects = [o for o in self._objects() if o.label]
        if cls is None:
            return objects
        target = self.ontology.class_for_label(cls) or grasp.slug(cls)
        keep = []
        for o in objects:
            classes = self.entity_classes(o.label) | self.ontology.ancestors(grasp.slug(o.label))
            if target in classes:
                keep.append(o)
        return keep

    # --- thinking ----------------------------------------------------------------------------

    def _think(
        self, triple: Triple, claim: NamedNode, mention: NamedNode, source: str, perspective: Perspective,
        novelty: EntityNovelty, types: dict[NamedNode, set[str]],
    ) -> Thoughts:
        mentions = self.mentions_of(claim.value)
        earlier = tuple(m for m in mentions if m.mention != mention.value)
        negations = tuple(m for m in earlier if m.perspective.polarity is not perspective.polarity)
        s = grasp.entity_iri(triple.subject.label)
        o = grasp.entity_iri(triple.object.label)
        p = grasp.predicate_iri(triple.predicate)
        p_local = local_name(p.value)
        cardinality: tuple[ValueSources, ...] = ()
        if self.ontology.is_functional(p_local):
            values = self._values(s, p)
            if len(values) > 1:
                cardinality = tuple(values)
        overlaps, overlap_count = self._overlaps(s, p, o)
        return Thoughts(
            claim=claim.value,
            statement_novelty=earlier,
            entity_novelty=novelty,
            negation_conflicts=negations,
            cardinality_conflicts=cardinality,
            subject_gaps=tuple(self._gaps(triple.subject.label, s, self._classes(types[s]))),
            object_gaps=tuple(self._gaps(triple.object.label, o, self._classes(types[o]))),
            overlaps=tuple(overlaps),
            overlap_count=overlap_count,
            trust_of=lambda: self.trust(source),
        )

    def _values(self, s: NamedNode, p: NamedNode) -> list[ValueSources]:
        """The values claimed for a subject's predicate, each with the sources asserting it."""
        claims = self.backend.select(queries.MATCHING_CLAIMS, {"s": s, "p": p})
        labels = _labels(self.backend, (r["o"] for r in claims))
        mentions = self._mentions([r["claim"] for r in claims], labels)
        values = []
        for row in sorted(claims, key=lambda r: r["claim"].value):
            sources = {m.source for m in mentions.get(row["claim"].value, ()) if m.perspective.polarity is Polarity.POSITIVE}
            if sources:
                values.append(ValueSources(self._label(row["o"], labels.get(row["o"].value)), tuple(sorted(sources)), row["claim"].value))
        return values

    def _overlaps(self, s: NamedNode, p: NamedNode, o: NamedNode) -> tuple[list[Overlap], int]:
        """A few others with the same predicate and object, with their sources, and how many in all."""
        bound = {"s": s, "p": p, "o": o}
        rows = self.backend.select(queries.OVERLAP_COUNT, bound)
        total = int(rows[0]["n"].value) if rows else 0
        if not total:
            return [], 0
        claims = self.backend.select(queries.OVERLAPPING_CLAIMS, bound)
        labels = _labels(self.backend, (r["x"] for r in claims))
        mentions = self._mentions([r["claim"] for r in claims], labels)
        overlaps = []
        for row in claims:
            sources = {m.source for m in mentions.get(row["claim"].value, ())}
            if sources:
                overlaps.append(Overlap(self._label(row["x"], labels.get(row["x"].value)), "subject", tuple(sorted(sources))))
        return overlaps, total

    def gaps(self, label: str) -> list[Gap]:
        """What the ontology says this entity can have that the brain does not know yet."""
        iri = grasp.entity_iri(label)
        return self._gaps(label, iri, self._classes_of(iri))

    def _gaps(self, label: str, iri: NamedNode, classes: frozenset[str]) -> list[Gap]:
        if not classes:
            return []
        candidates = self.ontology.predicates_for(classes, "subject")
        if not candidates:
            return []
        # Only the predicates worth asking about are looked up, each bound: cheap on any brain.
        bound = {"e": iri, "p": [grasp.predicate_iri(info.name) for info in candidates]}
        known = {local_name(r["p"].value) for r in self.backend.select(queries.SUBJECT_PREDICATES, bound)}
        gaps = []
        for info in candidates:
            if info.name not in known:
                gaps.append(Gap(entity=label, predicate=info.name, role="subject", expected=info.range or "thing"))
        return gaps

    def trust(self, source: str) -> Trust:
        """How much the brain trusts a person, from what they said and what others said of it.

        See docs/BRAIN.md for the formula. Moves it down: a claim of theirs that another source
        denies, a different value another source gives for a one-valued predicate, and their own
        uncertainty; up: a claim another source confirms.
        """
        src = grasp.friend_iri(source)
        own: dict[str, dict[str, set[str]]] = defaultdict(lambda: defaultdict(set))
        for row in self.backend.select(queries.SOURCE_MENTIONS, {"src": src}):
            own[row["claim"].value][row["m"].value].add(row["val"].value)
        own_polarity: dict[str, Polarity] = {}
        uncertain = 0
        for claim, by_mention in own.items():
            for values in by_mention.values():
                p = _fold_perspective(values)
                if p.certainty is not Certainty.CERTAIN:
                    uncertain += 1
                own_polarity[claim] = p.polarity
        others: dict[str, set[Polarity]] = defaultdict(set)
        for row in self.backend.select(queries.OTHERS_ON_SOURCE_CLAIMS, {"src": src}):
            value = row["val2"].value
            if value == GRASPF + "POSITIVE":
                others[row["claim"].value].add(Polarity.POSITIVE)
            elif value == GRASPF + "NEGATIVE":
                others[row["claim"].value].add(Polarity.NEGATIVE)
        denied = sum(1 for c, pol in own_polarity.items() if pol.opposite() in others.get(c, ()))
        corroborated = sum(1 for c, pol in own_polarity.items() if pol in others.get(c, ()))
        functional = [grasp.predicate_iri(name) for name, info in self.ontology.predicates.items() if info.functional]
        conflicts = 0
        if functional and own_polarity:
            rows = self.backend.select(queries.CARDINALITY_CONFLICTS_OF_SOURCE, {"src": src, "functional": functional})
            conflicts = len({r["claim"].value for r in rows if own_polarity.get(r["claim"].value) is Polarity.POSITIVE})
        claims = len(own_polarity)
        support = max(0.0, claims - denied - conflicts - 0.5 * uncertain) + corroborated
        doubt = denied + conflicts + 0.5 * uncertain
        value = (support + 1.0) / (support + doubt + 2.0)
        return Trust(source, round(value, 4), claims, conflicts, denied, uncertain, corroborated)

    # --- whole brain -------------------------------------------------------------------------

    def claim_count(self) -> int:
        """How many claims the brain holds (cheaper than `stats`, which counts every quad too)."""
        rows = self.backend.select(queries.CLAIM_COUNT)
        return int(rows[0]["n"].value) if rows else 0

    def stats(self) -> BrainStats:
        counts = {r["kind"].value: int(r["n"].value) for r in self.backend.select(queries.STATS)}
        return BrainStats(
            triples=self.backend.count(),
            claims=counts.get("claims", 0),
            mentions=counts.get("mentions", 0),
            people=counts.get("people", 0),
            friends=counts.get("friends", 0),
            chats=counts.get("chats", 0),
            observations=counts.get("observations", 0),
            sources=counts.get("sources", 0),
            location=self.backend.location,
            backend=self.backend.name,
        )

    def export(self, fmt: str = "trig") -> bytes:
        """The whole brain in an RDF format: trig, nquads, jsonld, or turtle (graphs merged)."""
        rdf_format = _format(fmt)
        if rdf_format.supports_datasets:
            return self.backend.dump(rdf_format, PREFIXES)
        # Turtle has no graphs: the triples of every graph, merged.
        from pyoxigraph import DefaultGraph, Store, parse

        merged = Store()
        merged.extend(
            Quad(q.subject, q.predicate, q.object, DefaultGraph())
            for q in parse(self.backend.dump(RdfFormat.N_QUADS), format=RdfFormat.N_QUADS)
        )
        return merged.dump(format=rdf_format, from_graph=DefaultGraph(), prefixes=PREFIXES)

    def import_data(self, data: bytes, fmt: str = "trig") -> int:
        """Adds RDF data to the brain in one write; returns the number of quads read.

        Mentions that come without digests (from another GRaSP brain) get them in the same write.
        """
        from pyoxigraph import parse, serialize

        rdf_format = _format(fmt)
        try:
            quads = list(parse(data, format=rdf_format))
        except (SyntaxError, ValueError) as exc:
            raise FormatError(f"cannot parse {rdf_format.name} data: {exc}") from exc
        digests = _missing_digests(quads)
        self._chats = None  # the data may hold chats
        if digests:
            self.backend.load(serialize(quads + digests, format=RdfFormat.N_QUADS), RdfFormat.N_QUADS)
        else:
            self.backend.load(data, rdf_format)
        return len(quads)


def _format(name: str) -> RdfFormat:
    try:
        return FORMATS[name.lower()]
    except KeyError:
        raise FormatError(f"unknown RDF format {name!r}: use one of {', '.join(FORMATS)}") from None


def format_for_path(path: str) -> str | None:
    """The format a file name implies (``.trig``, ``.nq``, ``.ttl``, ``.jsonld``), or None."""
    suffix = Path(path).suffix.lower()
    return {".trig": "trig", ".nq": "nquads", ".nquads": "nquads", ".ttl": "turtle", ".jsonld": "jsonld", ".json": "jsonld"}.get(suffix)

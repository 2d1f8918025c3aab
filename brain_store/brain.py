"""The brain: captures statements and observations as GRaSP, answers questions, and thinks.

`Brain` knows nothing of language or devices: it takes values (`brain_store.model`) and gives
values back. Each capture is one atomic write of all its quads, so a crash never leaves half a
claim behind. `Brain` is a facade: the work is done by the modules named for it (docs/BRAIN.md):
`statements` and `perception` write, through the one mention writer of `mentions`; `reading`
answers; `thoughts` applies the rules of `thinking`; `people` keeps friends and chats; `transfer`
moves data in and out; `tallies` keeps counts (claims, chat partners, trust) as the brain changes.
"""

from __future__ import annotations

import contextlib
import os
import sys
from collections.abc import Callable, Iterable, Sequence
from datetime import datetime
from pathlib import Path

from pyoxigraph import NamedNode, Quad

from brain_store import (
    ahead, consistency, digests, followed, grasp, ids, kind_index, people, perception, queries, reading, repair, seen_labels,
    selfknowledge, situations, stored_tallies,
    tallies,
    thoughts, transfer,
)
from brain_store.backends import Backend, open_backend
from brain_store.labels import add_keeping_first_labels, label_text
from brain_store.model import (
    BrainStats,
    ClaimAnswer,
    Gap,
    MentionInfo,
    Observation,
    ObservedObject,
    Polarity,
    Relabelling,
    Statement,
    Thoughts,
    Trust,
)
from brain_store.ontology import Ontology, load_ontology
from brain_store.statements import capture_statements, statement_quads

# `brain import` and `brain export` read the format from a file name through this module.
from brain_store.transfer import format_for_path

__all__ = ["Brain", "default_location", "format_for_path", "open_brain"]


def default_location() -> str:
    """The brain used when none is named: ``LEOLANI_BRAIN``, else one in the user data dir."""
    env = os.environ.get("LEOLANI_BRAIN")
    if env:
        return env
    # Imported here: platformdirs costs tens of ms of a cold start, and only the default needs it.
    from platformdirs import user_data_dir

    return str(Path(user_data_dir("leolani", appauthor=False)) / "brain")


def open_brain(location: str | None = None, *, create: bool = True, ontology: Ontology | None = None) -> "Brain":
    """Opens (and if needed creates) a brain.

    Args:
        location: a directory for the embedded Oxigraph brain, ``memory:``, ``rdflib:``, the URL
            of a SPARQL 1.1 endpoint (``QUERY_URL`` or ``QUERY_URL|UPDATE_URL``), or a location
            of a scheme a plugin registered (`brain_store.backends.register_backend`). None: the
            default.
        create: create an embedded brain that does not exist yet; otherwise raise BrainNotFound.
        ontology: the ontology to reason with (the packaged one by default).

    Raises:
        BrainError: the location cannot be opened (missing, busy, corrupt, unreachable, or of a
            scheme no backend serves).
    """
    backend = open_backend(location or default_location(), create)
    return Brain(backend, ontology or load_ontology())


class Brain:
    """A GRaSP brain over one backend."""

    def __init__(self, backend: Backend, ontology: Ontology):
        self.backend = backend
        self.ontology = ontology
        # A brain of an earlier version keeps its mention digests in two quads each: one, once.
        digests.upgrade(backend, lambda message: print(f"leolani: {message}", file=sys.stderr))
        fresh = not backend.ask(queries.HAS_ONTOLOGY)
        # Counts kept as the brain changes (None: the backend cannot follow its writes); a
        # remote brain keeps them on its server (`brain_store.stored_tallies`).
        if getattr(backend, "tallies_in_store", False):
            self.tallies = stored_tallies.attach(backend, ontology, fresh)
        else:
            self.tallies = tallies.attach(backend, ontology, fresh)
        followed.attach(backend)
        self._kinds_indexed: bool | None = None  # whether the kind index is read (`kinds_indexed`)
        if fresh:
            self._install_ontology()

    # --- housekeeping ------------------------------------------------------------------------

    def _install_ontology(self) -> None:
        quads = self.ontology.graph_quads + grasp.robot_quads()
        made = kind_index.provider()
        if made is not None:
            quads = quads + [kind_index.marker_quad(made.name)]  # an empty brain's index is whole
        add_keeping_first_labels(self.backend, quads)
        self._kinds_indexed = None

    @property
    def location(self) -> str:
        """Where the brain is: its directory, URL or scheme (``memory:``)."""
        return self.backend.location

    def close(self) -> None:
        """Releases the store (and its lock, for an embedded brain)."""
        self.backend.close()

    def __enter__(self) -> "Brain":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def reset(self) -> None:
        """Forgets everything, keeping only the ontology."""
        self.backend.clear()
        if self.tallies is not None:
            self.tallies.reset()
        self._install_ontology()

    def turn(self) -> contextlib.AbstractContextManager:
        """One turn of a conversation (a context): a remote brain answers a read asked again
        within it without asking its server again, until the turn writes
        (`SparqlBackend.one_turn`); an embedded one reads its store each time, as cheap."""
        one = getattr(self.backend, "one_turn", None)
        return one() if one is not None else contextlib.nullcontext()

    # --- people and chats --------------------------------------------------------------------

    def start_chat(self, speaker: str, time: datetime) -> str:
        """Records a new chat with a speaker and returns its id.

        The id is minted here (`brain_store.ids`), unique without reading the store, so any
        number of clients may start chats in one brain at once; chats are ordered by their times.
        """
        chat = ids.new_id(time)
        add_keeping_first_labels(self.backend, grasp.person_source_quads(speaker) + grasp.chat_quads(chat, speaker, time))
        return chat

    def chats_per_partner(self) -> dict[str, int]:
        """How many chats the robot had with each person, by the person's name."""
        return people.chats_per_partner(self.backend)

    def chat_times(self, name: str) -> list[datetime]:
        """When each chat with this person began, oldest first."""
        rows = self.backend.select(queries.CHAT_TIMES_WITH, {"f": grasp.friend_iri(name)})
        return sorted(t for t in (reading.time_of(r["t"]) for r in rows) if t is not None)

    def talked_to(self, few: int) -> tuple[int, list[str]]:
        """How many people the robot had chats with, and the names of the ``few`` it talked to
        last (most recent first): bounded lookups, however many chats there were."""
        return self.partner_count(), self._recent_partners(few)

    def partner_count(self) -> int:
        """How many people the robot had chats with (a tally kept as chats start, when it can be)."""
        if self.tallies is None:
            return people.partner_count(self.backend)
        return self.tallies.get(tallies.PARTNERS, lambda: people.partner_count(self.backend))

    def _recent_partners(self, few: int) -> list[str]:
        return self.talked_to_page(0, few)

    def talked_to_page(self, start: int, count: int) -> list[str]:
        """The names of the people she talked to, most recent first, from the ``start``-th (0: the
        last) on, at most ``count``: a page of "who have you talked to", as long as it asks."""
        end = start + count
        # Kept by the tallies as chats start (read from the chats' times when not known), as far
        # as they keep; past that, and on a backend that does not report its writes, read from
        # the chats' times (every chat).
        if self.tallies is None or end > tallies.RECENT_KEPT:
            iris = people.recent_partner_iris(self.backend, count, start)
        else:
            iris = self.tallies.recent_partners(lambda n: people.recent_partner_iris(self.backend, n))[start:end]
        return people.partner_names(self.backend, iris)

    def chat_count(self, name: str) -> int:
        """How many chats the robot had with this person."""
        return people.chat_count(self.backend, name)

    def add_friend(self, name: str) -> None:
        """Records that the robot has met this person and knows them as a friend."""
        add_keeping_first_labels(self.backend, grasp.person_source_quads(name, friend=True))

    def is_friend(self, name: str) -> bool:
        """Whether the robot knows this person as a friend (whatever the case of the name)."""
        return people.is_friend(self.backend, name)

    def friends(self) -> list[str]:
        """The names of the robot's friends, in alphabetical order whatever their case."""
        return people.friends(self.backend)

    def friend_name(self, label: str) -> str | None:
        """The name the friend ``label`` names is shown by ("selene": "Selene"), else None."""
        return people.friend_name(self.backend, label)

    def read_friends_ahead(self, labels: Sequence[str], persons: Sequence[str] = ()) -> None:
        """Which friend each of these labels names, and whether each of ``persons`` is a friend,
        asked together where a read is a round trip (a remote brain in a turn): `friend_name`
        and `is_friend` then answer them within the turn, until it writes
        (`brain_store.ahead`). Elsewhere nothing is asked."""
        ahead.friends(self.backend, labels, persons)

    def read_greeting_ahead(self, name: str, asks_what_she_knows: bool) -> None:
        """What a greeting of ``name`` reads after its writes (`chat_count`, and with
        ``asks_what_she_knows``, `told_by_a_person` and `gaps`), asked together where a read is a
        round trip (`brain_store.ahead`). Elsewhere nothing is asked."""
        ahead.greeting(self.backend, self.ontology, name, asks_what_she_knows)

    def friend_count(self) -> int:
        """How many friends the robot has (a tally kept as friends are made, when it can be)."""
        if self.tallies is None:
            return people.friend_count(self.backend)
        return self.tallies.get(tallies.FRIENDS, lambda: people.friend_count(self.backend))

    def friends_page(self, start: int, count: int) -> list[str]:
        """The names of ``count`` of her friends from the ``start``-th, in the store's order (not
        sorted: a page reads what it names)."""
        return people.friends_page(self.backend, start, count)

    # --- what people say ---------------------------------------------------------------------

    def statement_quads(
        self, st: Statement, index: int = 0, with_utterance: bool = True, labels: dict[str, str] | None = None,
    ) -> tuple[NamedNode, NamedNode, list[Quad]]:
        """The claim, mention and quads one statement adds (for bulk builders); `capture_statement`
        writes them. See `brain_store.statements.statement_quads`."""
        return statement_quads(self.ontology, st, index, with_utterance, labels)

    def capture_statement(self, statement: Statement) -> Thoughts:
        """Stores what someone said, with its source and perspective, and returns the thoughts."""
        return self.capture_statements([statement])[0]

    def capture_statements(self, statements: Sequence[Statement]) -> list[Thoughts]:
        """Stores several claims from one utterance (or turn) in one atomic write."""
        return capture_statements(self.backend, self.ontology, statements)

    # --- what she knows of herself (brain_store.selfknowledge) -------------------------------

    def know_self(self, facts: Sequence[selfknowledge.SelfFact]) -> bool:
        """Stores her own facts as claims whose source is herself, unless the brain holds them all
        already (so twice adds nothing); returns whether it wrote them."""
        return selfknowledge.capture_self(self.backend, self.ontology, facts)

    def knows_self(self) -> bool:
        """Whether the brain holds any of her own facts (a brain made before them has none)."""
        return selfknowledge.knows_self(self.backend)

    # --- what sensors perceive ---------------------------------------------------------------

    def capture_observation(self, observation: Observation) -> ObservedObject:
        """Stores what a sensor perceived and returns the perceived thing as the brain now sees it.

        A face is stored as the claim ``leolani see PERSON`` attributed to the face recogniser and
        links the person's instance to their friend; an object as ``object-ID be LABEL``
        attributed to the camera, with the detector's confidence.
        """
        return perception.capture_observation(self.backend, self.ontology, observation)

    def relabel(self, relabelling: Relabelling) -> ObservedObject:
        """A person says an observed object is not what it was taken for but something else.

        A person's correction wins over any sensor's label (see `observed_object`).
        """
        return perception.relabel(self.backend, self.ontology, relabelling)

    def observed_object(self, object_id: str) -> ObservedObject:
        """The perceived object with this id, with the label that wins.

        Raises:
            BrainError: no object with this id was observed.
        """
        return perception.observed_object(self.backend, object_id)

    def seen(self, cls: str | None = None) -> list[ObservedObject]:
        """The objects the camera saw, each with its winning label; only those of class ``cls``
        (or a subclass of it), when given."""
        return perception.seen(self.backend, self.ontology, cls)

    # --- situations: events of a story and others' beliefs (brain_store.situations) -----------

    def object_labels(self) -> dict[str, str]:
        """Every label said of an object she saw, by IRI, with its text: kept as objects are
        seen (`brain_store.tallies`), else read."""
        read = lambda: perception.object_labels(self.backend)  # noqa: E731
        iris = read() if self.tallies is None or not hasattr(self.tallies, "object_labels") else self.tallies.object_labels(read)
        shown = reading.labels_of(self.backend, [NamedNode(i) for i in iris])
        return {i: label_text(NamedNode(i), shown.get(i)) for i in iris}

    def seen_as(self, labels: Sequence[str]) -> list[ObservedObject]:
        """The objects she saw whose winning label is one of these (IRIs), first seen first: only
        the objects said to be one of them are read."""
        return perception.seen_as(self.backend, list(labels))

    def seen_by_label(self, labels: Sequence[str]) -> list[seen_labels.LabelSummary]:
        """The objects she saw whose winning label is one of these (IRIs), by label: how many,
        and when she saw the last of them, the label seen last first. Kept as she sees
        (`brain_store.seen_labels`: what it costs is the labels, not their objects); read from
        the objects of these labels where not kept."""
        won = self.tallies.won_labels() if self.tallies is not None and hasattr(self.tallies, "won_labels") else None
        if won is None:
            return seen_labels.by_label(self.seen_as(labels), lambda o: grasp.entity_iri(o.label).value)
        wanted = [iri for iri in dict.fromkeys(labels) if iri in won]
        unled = [iri for iri in wanted if won[iri].lead is None]
        if unled:  # a label whose last object left it: its objects read once, then kept again
            read: dict[str, list[ObservedObject]] = {}
            for o in self.seen_as(unled):
                read.setdefault(grasp.entity_iri(o.label).value, []).append(o)
            for iri, objects in read.items():
                self.tallies.lead_read(iri, seen_labels.led(objects))
            won = self.tallies.won_labels()
        texts = reading.labels_of(self.backend, [NamedNode(iri) for iri in wanted])
        blank = seen_labels.Sighting(None, None, "")
        return seen_labels.newest_first(
            (seen_labels.LabelSummary(iri, label_text(NamedNode(iri), texts.get(iri)), won[iri].count,
                                      (won[iri].lead or blank).last_seen), won[iri].lead or blank)
            for iri in wanted)

    def seen_count(self) -> int:
        """How many objects she saw: kept as objects are seen, else counted."""
        count = lambda: perception.object_count(self.backend)  # noqa: E731
        return count() if self.tallies is None else self.tallies.get(tallies.SEEN, count)

    def seen_page(self, start: int, count: int) -> list[ObservedObject]:
        """``count`` objects from the ``start``-th, the one seen last first (kept as they are
        seen, as far as `tallies.RECENT_KEPT`; past that, read from every sighting's time)."""
        end = start + count
        read = lambda n: perception.recent_object_iris(self.backend, n)  # noqa: E731
        if self.tallies is None or end > tallies.RECENT_KEPT or not hasattr(self.tallies, "recent_objects"):
            iris = read(end)[start:end]
        else:
            iris = self.tallies.recent_objects(read)[start:end]
        return [o for o in perception.objects_of(self.backend, iris) if o.label]

    def capture_event(self, event: situations.SituationEvent, classes: dict[str, str] | None = None) -> str:
        """Stores a narrated or perceived event as a claim of its own (told twice: two events);
        returns its claim IRI. ``classes``: the n2mu class of an entity by label, when known."""
        return situations.capture_event(self.backend, self.ontology, event, classes or {})

    def capture_belief(self, belief: situations.HeldBelief, index: int) -> None:
        """Stores where someone believes a thing is, attributed to them, with its evidence."""
        situations.capture_belief(self.backend, belief, index)

    # --- reading -----------------------------------------------------------------------------

    def mentions_of(self, claim: str) -> list[MentionInfo]:
        """Every mention of a claim (by its IRI), oldest first."""
        return reading.mentions(self.backend, [NamedNode(claim)]).get(claim, [])

    def answer(self, subject: str | None = None, predicate: str | None = None, obj: str | None = None) -> list[ClaimAnswer]:
        """Every claim matching the pattern (None is unknown), each with every mention of it."""
        return reading.answer(self.backend, subject, predicate, obj)

    def told_by_a_person(self, subject: str) -> bool:
        """Whether a person (neither a sensor nor she herself) told her anything of this subject:
        as a mention from a person of one of `answer`'s claims, asked for the first one only."""
        return reading.told_by_a_person(self.backend, subject)

    def answer_any(self, predicates: list[str], subject: str | None = None, obj: str | None = None,
                   keep: Callable[[str, str, str], bool] | None = None) -> list[ClaimAnswer]:
        """Every claim with one of these predicates (and this subject and object when given), only
        those ``keep(subject label, predicate, object label)`` wants when given."""
        return reading.answer_any(self.backend, subject, predicates, obj, keep) if predicates else []

    def answer_some(self, predicates: list[str], limit: int,
                    keep: Callable[[str, str, str], bool] | None = None) -> tuple[list[ClaimAnswer], bool]:
        """At most ``limit`` claims with one of these predicates, and whether there may be more
        (`reading.answer_some`)."""
        return reading.answer_some(self.backend, predicates, limit, keep) if predicates else ([], False)

    def kinds_indexed(self) -> bool:
        """Whether the brain's kind index was made by the installed provider, so that it is read
        (`brain_store.kind_index`): looked up once; a brain of an earlier version has none until
        ``brain check --repair`` writes it."""
        if self._kinds_indexed is None:
            made = kind_index.provider()
            rows = self.backend.select(kind_index.made_by_query()) if made is not None else []
            self._kinds_indexed = any(r["n"].value == made.name for r in rows)
        return self._kinds_indexed

    def answer_of_kinds(self, predicates: list[str], kinds: Iterable[str], limit: int,
                        keep: Callable[[str, str, str], bool] | None = None) -> tuple[list[ClaimAnswer], bool] | None:
        """At most ``limit`` claims with one of these predicates whose object is of one of these
        kinds (keys of the kind index's provider), and whether there may be more; None when the
        brain has no kind index to read (`kinds_indexed`)."""
        if not self.kinds_indexed():
            return None
        return reading.answer_of_kinds(self.backend, predicates, kinds, limit, keep) if predicates else ([], False)

    def answer_naming(self, predicates: list[str], specs: Sequence[Sequence[Sequence[str]]],
                      keep: Callable[[str, str, str], bool] | None = None) -> list[ClaimAnswer]:
        """The claims with one of these predicates whose object's label has the words a question
        says: for one of the ``specs``, a word of each of its groups (`reading.answer_naming`)."""
        return reading.answer_naming(self.backend, predicates, specs, keep) if predicates else []

    def told_by(self, source: str) -> list[ClaimAnswer]:
        """Everything one person told the robot (each claim with all its mentions, by anyone)."""
        return reading.answers(self.backend, self.backend.select(queries.CLAIMS_TOLD_BY, {"src": grasp.friend_iri(source)}))

    def knows(self, name: str) -> bool:
        """Whether the brain has this entity (a person, a place, a thing) at all."""
        return self.backend.ask(queries.IS_INSTANCE, {"e": grasp.entity_iri(name)})

    def subjects_with(self, predicate: str, obj: str) -> list[str]:
        """Who (or what) is said, positively, to have this predicate and object ("people from X")."""
        # A claim only she holds (her own fact) is not something she was told of anyone.
        names = {a.subject for a in self.answer(None, predicate, obj) if a.polarity is Polarity.POSITIVE
                 and any(m.source_kind != "self" for m in a.mentions)}
        return sorted(names, key=str.casefold)

    def people_from(self, place: str) -> list[str]:
        """Who is said, positively, to be from this place."""
        return self.subjects_with("be-from", place)

    def count_subjects_with(self, predicate: str, obj: str) -> int:
        """How many are said, positively, to have this predicate and object (as `subjects_with`
        finds them): a count kept as the brain changes, when the backend reports its writes
        (counted once, the first time a pair is asked about); else counted."""
        def count() -> int:
            return len(self.subjects_with(predicate, obj))

        if self.tallies is None:
            return count()
        return self.tallies.get(tallies.subjects_key(grasp.predicate_iri(predicate), grasp.entity_iri(obj)), count)

    def subjects_reader(self, predicate: str, obj: str) -> Callable[[int, int], list[str]]:
        """A reader of pages of those `subjects_with` finds, ``read(start, count)``, in the store's
        order (not sorted): a page reads the mentions of about as many claims as it names, and
        what earlier pages read is kept for the next."""
        bindings = {"p": grasp.predicate_iri(predicate), "o": grasp.entity_iri(obj)}
        names: list[str] = []
        state = {"offset": 0, "done": False}

        def read(start: int, count: int) -> list[str]:
            chunk = max(8, count)
            while len(names) < start + count and not state["done"]:
                rows = self.backend.select(queries.MATCHING_CLAIMS + f" LIMIT {chunk} OFFSET {state['offset']}", bindings)
                names.extend(a.subject for a in reading.answers(self.backend, rows) if a.polarity is Polarity.POSITIVE
                             and any(m.source_kind != "self" for m in a.mentions))
                state["offset"] += len(rows)
                state["done"] = len(rows) < chunk
            return names[start:start + count]

        return read

    def count_people_from(self, place: str) -> int:
        """How many are said, positively, to be from this place."""
        return self.count_subjects_with("be-from", place)

    def entity_label(self, label: str) -> str:
        """The label the brain knows an entity by ("Bram" for "bram"), else the label given."""
        iri = grasp.entity_iri(label)
        shown = reading.labels_of(self.backend, [iri]).get(iri.value)
        return shown.value if shown is not None else label

    def entity_classes(self, label: str) -> frozenset[str]:
        """The entity's n2mu classes with all their ancestors."""
        return reading.classes(self.ontology, reading.types_of(self.backend, grasp.entity_iri(label)))

    def entity_classes_of(self, labels: Iterable[str]) -> dict[str, frozenset[str]]:
        """`entity_classes` of each of these labels, in one read."""
        iris = {label: grasp.entity_iri(label) for label in labels}
        types = reading.types_of_all(self.backend, list(dict.fromkeys(iris.values())))
        return {label: reading.classes(self.ontology, types.get(iri.value, ())) for label, iri in iris.items()}

    # --- thinking ----------------------------------------------------------------------------

    def gaps(self, label: str) -> list[Gap]:
        """What the ontology says this entity can have that the brain does not know yet."""
        iri = grasp.entity_iri(label)
        classes = reading.classes(self.ontology, reading.types_of(self.backend, iri))
        return thoughts.gaps_of(self.backend, self.ontology, label, iri, classes)

    def trust(self, source: str) -> Trust:
        """How much the brain trusts a person, from what they said and what others said of it.

        See docs/BRAIN.md for the formula. Moves it down: a claim of theirs that another source
        denies, a different value another source gives for a one-valued predicate, and their own
        uncertainty; up: a claim another source confirms.
        """
        return thoughts.trust_in(self.backend, self.ontology, source)

    # --- whole brain -------------------------------------------------------------------------

    def claim_count(self) -> int:
        """How many claims the brain holds: a tally kept as claims are captured, when the backend
        can follow its writes (`brain_store.tallies`); else counted."""
        every = self._count_claims() if self.tallies is None else self.tallies.get(tallies.CLAIMS, self._count_claims)
        # Her own facts are not something she was told: only the claims someone else holds count
        # (a few bound lookups from her mentions).
        return every - selfknowledge.self_counts(self.backend)[0]

    def _count_claims(self) -> int:
        rows = self.backend.select(queries.CLAIM_COUNT)
        return int(rows[0]["n"].value) if rows else 0

    def stats(self) -> BrainStats:
        """How much the brain holds: quads, claims, mentions, people, chats, observations. Her own
        facts, mentions and her as their source are not counted among what she was told."""
        counts = {r["kind"].value: int(r["n"].value) for r in self.backend.select(queries.STATS)}
        own_claims, own_mentions = selfknowledge.self_counts(self.backend)  # hers, not told: left out
        counts["claims"] = counts.get("claims", 0) - own_claims
        counts["mentions"] = counts.get("mentions", 0) - own_mentions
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

    def check(self) -> list["consistency.Problem"]:
        """Every consistency rule the brain breaks, none for a sound one (`brain_store.consistency`)."""
        return consistency.check(self.backend)

    def repair_tallies(self, fix: bool = True) -> list[str]:
        """Checks the kept tallies (counts and each person's trust) against a full recount from
        the GRaSP graphs; with ``fix``, keeps the recount. Says what differed ("repaired …" or
        "drifted …"). A remote brain's counts are repaired whenever checked
        (`brain_store.stored_tallies`)."""
        if self.tallies is None:
            return []
        self._labels_counted = None  # the labels said of objects, read once for every count of them
        return self.tallies.check(self._recount, people.source_names(self.backend),
                                  lambda s: thoughts.trust_tally_of(self.backend, self.ontology, s), fix)

    def _recount(self, name: str) -> int | None:
        counts = {tallies.CLAIMS: self._count_claims, tallies.PARTNERS: lambda: people.partner_count(self.backend),
                  tallies.FRIENDS: lambda: people.friend_count(self.backend)}
        if name in counts:
            return counts[name]()
        if name == tallies.SEEN:
            return perception.object_count(self.backend)
        if name == tallies.SEEN_LABELS or name.startswith(tallies.SEEN_AS):
            if getattr(self, "_labels_counted", None) is None:
                self._labels_counted = perception.object_labels(self.backend)
            labels = self._labels_counted
            return len(labels) if name == tallies.SEEN_LABELS else labels.get(name[len(tallies.SEEN_AS):], 0)
        pair = tallies.subjects_pair(name)
        return len(self.subjects_with(*pair)) if pair is not None else None

    def repair_digests(self) -> int:
        """Writes the mention digests the brain lacks, read from the GRaSP graphs; returns how many
        (`brain_store.repair`)."""
        return repair.repair_digests(self.backend)

    def repair_label_words(self) -> int:
        """Writes the label words the brain's entities lack; returns how many (`brain_store.repair`)."""
        return repair.repair_label_words(self.backend)

    def repair_kinds(self) -> int | None:
        """Writes the kind index quads the brain's entities lack and marks the index whole; returns
        how many, None without a provider (`brain_store.repair`)."""
        written = repair.repair_kinds(self.backend)
        self._kinds_indexed = None
        return written

    def export(self, fmt: str = "trig") -> bytes:
        """The whole brain in an RDF format: trig, nquads, jsonld, or turtle (graphs merged)."""
        return transfer.export(self.backend, fmt)

    def import_data(self, data: bytes, fmt: str = "trig") -> int:
        """Adds RDF data to the brain in one write; returns the number of quads read.

        Mentions that come without digests (from another GRaSP brain) get them in the same write.
        """
        return transfer.import_data(self.backend, data, fmt)

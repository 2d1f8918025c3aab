"""Reading the brain: claims, their mentions and the labels that show them.

Mentions are read from the mention digests (one lookup per claim, see `brain_store.digests`) when
the brain is its store's sole writer, else from the GRaSP graphs; both readings give equal values.
Labels are looked up once for all the rows of an answer and shown by the one rule of
`brain_store.labels`.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Callable, Iterable, Sequence
from datetime import datetime

from pyoxigraph import Literal, NamedNode

from brain_store import grasp, kind_index, label_words, queries
from brain_store.backends import Backend
from brain_store.backends.base import Row, select_all
from brain_store.digests import Digest, read_digest
from brain_store.labels import label_text, shown_labels
from brain_store.model import ClaimAnswer, MentionInfo, Perspective
from brain_store.namespaces import LTALK, N2MU, local_name, source_kind
from brain_store.ontology import Ontology

# Bound values per query: a VALUES clause of thousands of terms plans worse than a few of 500.
BATCH = 500
# The objects a question names by words: a kind names thousands, each a lookup whatever the batch
# (2,024 forms of "bird" in one read: 26 ms at 1M claims).
OBJECTS_BATCH = 5000


def time_of(term: Literal | None) -> datetime | None:
    """The time a timestamp literal holds, or None (none given, or not a time)."""
    if term is None:
        return None
    try:
        return datetime.fromisoformat(term.value)
    except ValueError:
        return None


def chat_id(chat: NamedNode | None) -> str | None:
    """The id of a chat from its IRI (``leolaniTalk:chat01J…`` is ``01J…``; a legacy brain's
    ``leolaniTalk:chat12`` is ``12``), or None."""
    if chat is None or not chat.value.startswith(LTALK + "chat"):
        return None
    return chat.value[len(LTALK + "chat"):] or None


def oldest_first(mentions: Iterable[MentionInfo]) -> list[MentionInfo]:
    """Mentions by time (those without one first), then by IRI: every store gives this order."""
    return sorted(mentions, key=lambda mi: (mi.time or datetime.min, mi.mention))


def by_first_mention(answers: list[ClaimAnswer]) -> list[ClaimAnswer]:
    """Answers in the order their claims were first mentioned (each has its mentions oldest first)."""
    return sorted(answers, key=lambda a: (a.mentions[0].time or datetime.min, a.claim))


def by_mention(rows: Iterable[Row]) -> list[tuple[Row, Perspective]]:
    """Rows of mentions with their attribution values (one row per value in ``?val``, or all of
    them space-separated in ``?vals``), folded into one row and its perspective per mention."""
    grouped: dict[str, tuple[Row, set[str]]] = {}
    for row in rows:
        _, values = grouped.setdefault(row["m"].value, (row, set()))
        if "vals" in row:
            values.update(row["vals"].value.split())
        else:
            values.add(row["val"].value)
    return [(row, grasp.perspective_of(values)) for row, values in grouped.values()]


def fold_mentions(rows: Iterable[Row]) -> list[MentionInfo]:
    """Rows of MENTIONS_OF_CLAIM (with ``srcl``, the source's label) into one MentionInfo per
    mention, oldest first."""
    mentions = []
    for row, perspective in by_mention(rows):
        src = row["src"]
        mentions.append(
            MentionInfo(
                mention=row["m"].value,
                source=label_text(src, row.get("srcl")),
                source_kind=source_kind(src.value),
                time=time_of(row.get("time")),
                perspective=perspective,
                utterance=row["text"].value if "text" in row else None,
                confidence=float(row["conf"].value) if "conf" in row else None,
                chat=chat_id(row.get("chat")),
            )
        )
    return oldest_first(mentions)


def labels_of(backend: Backend, terms: Iterable[object], known: dict[str, Literal] | None = None) -> dict[str, Literal]:
    """The label shown for each of these IRIs that has one (looked up once each).

    Args:
        backend: the store to read.
        terms: the terms to label; literals and blank nodes are skipped.
        known: labels already looked up, kept and not looked up again.
    """
    found = dict(known or {})
    wanted = list({t.value: t for t in terms if isinstance(t, NamedNode) and t.value not in found}.values())
    for batch in range(0, len(wanted), BATCH):
        rows = backend.select(queries.LABELS, {"e": wanted[batch:batch + BATCH]})
        found.update(shown_labels((row["e"].value, row["l"]) for row in rows))
    return found


def mention_rows(backend: Backend, claims: list[NamedNode], labels: dict[str, Literal] | None = None,
                 terms: Iterable[object] = ()) -> list[Row]:
    """MENTIONS_OF_CLAIM rows of these claims, each with its source's label (``srcl``) if known;
    with the labels of ``terms`` too, into ``labels`` (a dict), when given.

    A remote store is asked all of it in one request (`select_all`): the mentions, their sources'
    labels reached through the claims, and the terms' labels; a local one, as cheap, is asked
    for the mentions, then the labels it lacks."""
    rows: list[Row] = []
    wanted = list({t.value: t for t in terms if isinstance(t, NamedNode)}.values())
    if getattr(backend, "select_many", None) is not None and len(claims) <= BATCH and len(wanted) <= BATCH:
        reads = [(queries.MENTIONS_OF_CLAIM, {"claim": claims}), (queries.SOURCE_LABELS_OF_CLAIM, {"claim": claims})]
        if wanted:
            reads.append(_facts_read(wanted))
        rows, sources, *facts = select_all(backend, reads)
        shown = shown_labels((r["e"].value, r["l"]) for r in sources)
        if facts:
            shown.update({k: v for k, v in _take_facts(backend, wanted, facts[0]).items() if k not in shown or v.value < shown[k].value})
        if labels is not None:
            shown.update(labels)
            labels.update(shown)
    else:
        for batch in range(0, len(claims), BATCH):
            rows += backend.select(queries.MENTIONS_OF_CLAIM, {"claim": claims[batch:batch + BATCH]})
        if labels is not None and wanted:
            labels.update(labels_of(backend, wanted, labels))
        shown = labels_of(backend, [r["src"] for r in rows], labels)
    for row in rows:
        if row["src"].value in shown:
            row["srcl"] = shown[row["src"].value]
    return rows


def mentions(backend: Backend, claims: list[NamedNode], labels: dict[str, Literal] | None = None,
             terms: Iterable[object] = ()) -> dict[str, list[MentionInfo]]:
    """Every mention of each of these claims, oldest first, by claim IRI.

    A brain that is its store's sole writer reads the mention digests (one lookup per claim);
    claims without digests, and every claim on a shared store, are read from the GRaSP graphs.

    Args:
        backend: the store to read.
        claims: the claims' IRIs.
        labels: labels already looked up (the sources' are looked up only when missing).
        terms: entities whose labels are wanted too: looked up into ``labels`` (with the
            mentions, in the same request, from a remote store).
    """
    terms = list(terms)
    found: dict[str, dict[str, MentionInfo]] = defaultdict(dict)
    rest = claims
    if backend.sole_writer:
        for row in backend.select(queries.DIGESTS_OF_CLAIM, {"claim": claims}):
            read = read_digest(row["d"].value, grasp.perspective_of, row["claim"].value)
            if read is not None:
                found[read.claim].setdefault(read.mention.mention, read.mention)
        rest = [c for c in claims if c.value not in found]
    elif getattr(backend, "select_many", None) is not None and claims and len(terms) <= BATCH:
        rest = _checked_digests(backend, claims, found, labels, terms)
        terms = []  # read with them
    return _with_the_rest(backend, found, rest, labels, terms)


def mentions_read_with(backend: Backend, claims: list[NamedNode], rows: list[list[Row]],
                       labels: dict[str, Literal] | None = None) -> dict[str, list[MentionInfo]]:
    """`mentions` of these claims on a remote brain, from the rows of `queries.OVERLAPPING_WITH`
    read with them (each claim ``?claim`` and its subject ``?x``: with its digests ``?d``; its
    mentions' IRIs ``?m``; its subject's types ``?t`` and labels ``?l``), checked as
    `_checked_digests` checks them; a claim whose digests fall short is read from the GRaSP graphs.
    Its subjects' labels go into ``labels``."""
    found: dict[str, dict[str, MentionInfo]] = defaultdict(dict)
    with_digests, with_mentions, with_facts = rows
    digests = [{"claim": r["claim"], "d": r["d"]} for r in with_digests if "d" in r]
    denoting = [{"claim": r["claim"], "m": r["m"]} for r in with_mentions if "m" in r]
    facts = list({(r["x"], r.get("t"), r.get("l")): {k: v for k, v in (("e", r["x"]), ("t", r.get("t")), ("l", r.get("l")))
                                                     if v is not None} for r in with_facts if "t" in r or "l" in r}.values())
    subjects = list({r["x"].value: r["x"] for r in with_facts}.values())
    if labels is not None:
        labels.update({k: v for k, v in _take_facts(backend, subjects, facts).items() if k not in labels})
    rest = _digests_checked(claims, digests, denoting, found)
    return _with_the_rest(backend, found, rest, labels, [])


def _with_the_rest(backend: Backend, found: dict[str, dict[str, MentionInfo]], rest: list[NamedNode],
                   labels: dict[str, Literal] | None, terms: list) -> dict[str, list[MentionInfo]]:
    """`mentions`' end: the claims not read from digests (``rest``) read from the GRaSP graphs."""
    if rest:
        by_claim: dict[str, list[Row]] = defaultdict(list)
        for row in mention_rows(backend, rest, labels, terms):
            by_claim[row["claim"].value].append(row)
        for claim, claim_rows in by_claim.items():
            for info in fold_mentions(claim_rows):
                found[claim].setdefault(info.mention, info)
    elif terms and labels is not None:
        labels.update(labels_of(backend, terms, labels))
    return {claim: oldest_first(infos.values()) for claim, infos in found.items()}


def _checked_digests(backend: Backend, claims: list[NamedNode], found: dict[str, dict[str, MentionInfo]],
                     labels: dict[str, Literal] | None, terms: list) -> list[NamedNode]:
    """A remote brain's digests, checked: others may write the store without them, so a claim's
    digests are read only when they are of every mention the store holds of it (the mentions'
    IRIs read beside them, and the terms' labels, in one request); returns the claims to read
    from the GRaSP graphs instead (a claim with no mention at all has nothing to read)."""
    reads = digest_reads(claims)
    wanted = list({t.value: t for t in terms if isinstance(t, NamedNode) and t.value not in (labels or {})}.values())
    if wanted and labels is not None:
        reads.append(_facts_read(wanted))
    digests, denoting, *facts = select_all(backend, reads)
    if facts and labels is not None:
        labels.update({k: v for k, v in _take_facts(backend, wanted, facts[0]).items() if k not in labels})
    return _digests_checked(claims, digests, denoting, found)


def digest_reads(claims: list[NamedNode]) -> list[tuple[str, dict]]:
    """What a remote brain reads of these claims' mentions (`_checked_digests`): their digests,
    and their mentions' IRIs to check the digests against."""
    return [(queries.DIGESTS_OF_CLAIM, {"claim": claims}), (queries.MENTIONS_DENOTING, {"claim": claims})]


def _digests_checked(claims: list[NamedNode], digests: list[Row], denoting: list[Row],
                     found: dict[str, dict[str, MentionInfo]]) -> list[NamedNode]:
    """Into ``found``, the mentions of each claim whose digests (rows ``?claim ?d``) are of every
    mention the store holds of it (rows ``?claim ?m``); returns the claims with mentions left."""
    held: dict[str, set[str]] = defaultdict(set)
    for row in denoting:
        held[row["claim"].value].add(row["m"].value)
    read: dict[str, dict[str, MentionInfo]] = defaultdict(dict)
    for row in digests:
        digest = read_digest(row["d"].value, grasp.perspective_of, row["claim"].value)
        if digest is not None and digest.claim == row["claim"].value:
            read[digest.claim].setdefault(digest.mention.mention, digest.mention)
    for claim, infos in read.items():
        if set(infos) == held.get(claim):
            found[claim] = infos
    return [c for c in claims if c.value in held and c.value not in found]


def _facts_read(entities: list[NamedNode]) -> tuple[str, dict]:
    """The labels of entities read with their types (ENTITY_FACTS), for `_take_facts`."""
    return queries.ENTITY_FACTS, {"e": entities}


def _take_facts(backend: Backend, entities: list[NamedNode], rows: list[Row]) -> dict[str, Literal]:
    """The labels of ENTITY_FACTS rows; their types kept for the turn, where the backend keeps a
    turn's reads (`SparqlBackend.remember`): the phrasing of the answer asks each entity's types
    (`types_of`), each a round trip."""
    _remember_types(backend, entities, rows)
    return shown_labels((r["e"].value, r["l"]) for r in rows if "l" in r)


def _remember_types(backend: Backend, entities: list[NamedNode], rows: list[Row]) -> None:
    """Each entity's types from ENTITY_FACTS rows, kept as its ENTITY_CLASSES (`types_of`) for the
    turn where the backend keeps a turn's reads (`SparqlBackend.remember`)."""
    remember = getattr(backend, "remember", None)
    if remember is not None:
        types: dict[str, list[Row]] = {e.value: [] for e in entities}
        for row in rows:
            if "t" in row and row["e"].value in types:
                types[row["e"].value].append({"t": row["t"]})
        for e in entities:
            remember(queries.ENTITY_CLASSES, {"e": e}, types[e.value])


def answer(backend: Backend, subject: str | None, predicate: str | None, obj: str | None) -> list[ClaimAnswer]:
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
    if subject is not None and predicate is None and backend.sole_writer:
        about = answers_about(backend, bindings["s"], bindings.get("o"))
        if about is not None:
            return about
    if not backend.sole_writer and getattr(backend, "select_many", None) is not None:
        return _remote_answer(backend, bindings)
    return answers(backend, backend.select(queries.MATCHING_CLAIMS, bindings))


def told_by_a_person(backend: Backend, subject: str) -> bool:
    """Whether a person (neither a sensor nor she herself) said anything of this subject: a
    mention of one of the claims `answer` finds of it, from a person.

    A brain that is its store's sole writer reads the subject's digests (one lookup, `answer`).
    A remote one asks for the first such mention: its digests are not trusted alone, and checking
    them reads every claim of the subject with its mentions, where a yes needs only one."""
    if backend.sole_writer:
        return any(m.source_kind == "person" for a in answer(backend, subject, None, None) for m in a.mentions)
    return backend.ask(queries.TOLD_BY_A_PERSON, {"s": grasp.entity_iri(subject)})


def _remote_answer(backend: Backend, bindings: dict) -> list[ClaimAnswer]:
    """`answer` from a remote store in one request: the claims matching, their digests, their
    mentions' IRIs (the digests are checked against them, as in `_checked_digests`) and their
    entities' types and labels; only claims whose digests fall short are read again."""
    as_subject = {("e" if k == "s" else k): v for k, v in bindings.items()}
    as_object = {("e" if k == "o" else k): v for k, v in bindings.items()}
    claim_rows, digests, denoting, subjects, objects = select_all(backend, [
        (queries.MATCHING_CLAIMS, bindings), (queries.DIGESTS_OF_MATCHING, bindings),
        (queries.MENTIONS_OF_MATCHING, bindings), (queries.FACTS_OF_MATCHING_SUBJECT, as_subject),
        (queries.FACTS_OF_MATCHING_OBJECT, as_object)])
    facts = subjects + objects
    if not claim_rows:
        return []
    heads = {r["claim"].value: r for r in claim_rows}
    entities = list({t.value: t for r in heads.values() for t in (r["s"], r["o"]) if isinstance(t, NamedNode)}.values())
    labels = _take_facts(backend, entities, facts)
    found: dict[str, dict[str, MentionInfo]] = defaultdict(dict)
    rest = _digests_checked([r["claim"] for r in heads.values()], digests, denoting, found)
    mentions_found = {claim: oldest_first(infos.values()) for claim, infos in found.items()}
    if rest:
        mentions_found.update(mentions(backend, rest, labels))
    return _answers(heads, labels, mentions_found)


def answer_any(backend: Backend, subject: str | None, predicates: list[str], obj: str | None,
               keep: Callable[[str, str, str], bool] | None = None) -> list[ClaimAnswer]:
    """Every claim with one of these predicates (and this subject, this object, when given): the
    claims a question may reach when it says less than the statement did ("live" for "live-in").

    Args:
        keep: given the subject's label, the predicate and the object's label, whether a claim is
            wanted; the others are left before their mentions are read (a popular predicate has
            many claims, and reading mentions is the cost of an answer).
    """
    bindings: dict[str, object] = {"p": [grasp.predicate_iri(p) for p in predicates]}
    if subject is not None:
        bindings["s"] = grasp.entity_iri(subject)
    if obj is not None:
        bindings["o"] = grasp.entity_iri(obj)
    return answers(backend, backend.select(queries.MATCHING_CLAIMS, bindings), keep)


def answer_some(backend: Backend, predicates: list[str], limit: int,
                keep: Callable[[str, str, str], bool] | None = None) -> tuple[list[ClaimAnswer], bool]:
    """At most ``limit`` claims with one of these predicates, in the store's order (those ``keep``
    wants among them), and whether there may be more: a question that names neither subject nor
    object ("Who works?") is answered from a bounded read, as a popular predicate has hundreds of
    thousands of claims."""
    rows = backend.select(queries.FIRST_MATCHING_CLAIMS % int(limit), {"p": [grasp.predicate_iri(p) for p in predicates]})
    return answers(backend, rows, keep), len(rows) >= limit


def answer_of_kinds(backend: Backend, predicates: list[str], kinds: Iterable[str], limit: int,
                    keep: Callable[[str, str, str], bool] | None = None) -> tuple[list[ClaimAnswer], bool]:
    """At most ``limit`` claims with one of these predicates whose object the kind index files
    under one of these kinds, in the store's order (those ``keep`` wants among them), and whether
    there may be more: a broad kind ("animal") has thousands of members, a bounded read of their
    claims costs what it says (`kind_index`)."""
    query = kind_index.claims_query(kinds, [grasp.predicate_iri(p) for p in predicates]) + f" LIMIT {int(limit)}"
    rows = backend.select(query)
    return answers(backend, rows, keep), len(rows) >= limit


def answer_naming(backend: Backend, predicates: list[str], specs: Sequence[Sequence[Sequence[str]]],
                  keep: Callable[[str, str, str], bool] | None = None) -> list[ClaimAnswer]:
    """The claims with one of these predicates whose object a question names by words: for one of
    the ``specs``, the object's label has, for each of its groups, one of the group's words (the
    forms the language accepts: "stamp", "stamps"). What is read is the objects so named and
    their claims, not every claim of the predicates (`label_words`).

    Args:
        keep: as for `answer_any`.
    """
    objects: dict[str, NamedNode] = {}
    for groups in specs:
        if not groups or not all(groups):
            continue
        if len(groups) == 1:
            # One word: the entities of that word, among those the brain holds (most forms of
            # a kind's thousands of nouns name nothing here; a held one costs a lookup).
            named = label_words.named_by_iri(groups[0])
            for start in range(0, len(named), OBJECTS_BATCH):
                held = backend.select(queries.HELD_ENTITIES, {"e": named[start:start + OBJECTS_BATCH]})
                objects.update((r["e"].value, r["e"]) for r in held)
        objects.update((r["o"].value, r["o"]) for r in backend.select(label_words.entities_query(groups))
                       if isinstance(r["o"], NamedNode))
    wanted = {grasp.predicate_iri(p).value for p in predicates}
    found = list(objects.values())
    rows = [r for start in range(0, len(found), OBJECTS_BATCH)
            for r in backend.select(queries.CLAIMS_WITH_OBJECT, {"o": found[start:start + OBJECTS_BATCH]})
            if r["p"].value in wanted]
    return answers(backend, rows, keep)


def answers_about(backend: Backend, s: NamedNode, o: NamedNode | None = None) -> list[ClaimAnswer] | None:
    """Claims about one subject (with this object, when given) read from its digests, in one
    lookup for all of them; None when the subject has none to read (data that came without)."""
    rows = backend.select(queries.DIGESTS_ABOUT, {"s": s})
    if not rows:
        return None
    claims: dict[str, tuple[Digest, dict[str, MentionInfo]]] = {}
    for row in rows:
        digest = read_digest(row["d"].value, grasp.perspective_of, row["claim"].value)
        if digest is None:
            return None
        if o is not None and digest.object_term() != o:
            continue
        _, infos = claims.setdefault(digest.claim, (digest, {}))
        infos.setdefault(digest.mention.mention, digest.mention)
    found = [
        ClaimAnswer(
            claim=c,
            subject=digest.subject_label if digest.subject_label is not None else label_text(s, None),
            predicate=local_name(digest.predicate),
            object=digest.object_label if digest.object_label is not None else label_text(digest.object_term(), None),
            mentions=tuple(oldest_first(infos.values())),
        )
        for c, (digest, infos) in claims.items()
    ]
    return by_first_mention(found)


def answers(backend: Backend, claims: list[Row],
            keep: Callable[[str, str, str], bool] | None = None) -> list[ClaimAnswer]:
    """Claim rows (``?claim ?s ?p ?o``) as answers, each with every mention of the claim (only
    those ``keep`` wants, when given: see `answer_any`)."""
    if not claims:
        return []
    heads = {r["claim"].value: r for r in claims}
    terms = [t for r in heads.values() for t in (r["s"], r["o"])]
    if keep is None:  # the labels with the mentions (one request to a remote store)
        labels: dict[str, Literal] = {}
        found = mentions(backend, [r["claim"] for r in heads.values()], labels, terms)
        return _answers(heads, labels, found)
    labels = labels_of(backend, terms)
    heads = {c: r for c, r in heads.items()
             if keep(label_text(r["s"], labels.get(r["s"].value)), local_name(r["p"].value),
                     label_text(r["o"], labels.get(r["o"].value)))}
    if not heads:
        return []
    found = mentions(backend, [r["claim"] for r in heads.values()], labels)
    return _answers(heads, labels, found)


def _answers(heads: dict[str, Row], labels: dict[str, Literal], found: dict[str, list[MentionInfo]]) -> list[ClaimAnswer]:
    return by_first_mention([
        ClaimAnswer(
            claim=c,
            subject=label_text(head["s"], labels.get(head["s"].value)),
            predicate=local_name(head["p"].value),
            object=label_text(head["o"], labels.get(head["o"].value)),
            mentions=tuple(found[c]),
        )
        for c, head in heads.items()
        if found.get(c)
    ])


def entity_facts(backend: Backend, iris: Iterable[NamedNode],
                 ahead: Sequence[tuple[str, dict]] = ()) -> tuple[dict[NamedNode, set[str]], dict[str, str]]:
    """The types of each of these entities (IRIs of them), and the label of each labelled one.

    One query for both, which a capture needs before it writes: the types tell whether an entity
    is new, the labels which label it keeps.

    Args:
        ahead: reads (query, bindings) the caller makes next, before it writes (what its write's
            tallies read: `tallies.reads_ahead`). A remote brain in a turn asks them in this
            request and keeps their answers for the turn until it writes (`SparqlBackend.one_turn`):
            each would be a round trip of its own, and nothing is written in between, so they
            read the same state either way. Elsewhere they are left to be asked when made.
    """
    types: dict[NamedNode, set[str]] = {iri: set() for iri in iris}
    read = (queries.ENTITY_FACTS, {"e": list(types)})
    keeps = getattr(backend, "keeps_reads", None)
    if ahead and keeps is not None and keeps():
        rows = select_all(backend, [read, *ahead])[0]
    else:
        rows = backend.select(*read)
    # The phrasing asks the types of what the capture names once it is written (`types_of`):
    # kept for the turn, they are brought up to date by the write (`brain_store.followed`).
    _remember_types(backend, list(types), rows)
    label_rows = []
    for row in rows:
        if "t" in row:
            types[row["e"]].add(row["t"].value)
        if "l" in row:
            label_rows.append((row["e"].value, row["l"]))
    return types, {key: label.value for key, label in shown_labels(label_rows).items()}


def types_of(backend: Backend, iri: NamedNode) -> set[str]:
    """The IRIs of the entity's types (``gaf:Instance`` among them once it is known)."""
    return {r["t"].value for r in backend.select(queries.ENTITY_CLASSES, {"e": iri})}


def types_of_all(backend: Backend, iris: Sequence[NamedNode]) -> dict[str, set[str]]:
    """`types_of` each of these entities, in one read (an entity with none is left out)."""
    found: dict[str, set[str]] = {}
    if iris:
        for r in backend.select(queries.ENTITY_TYPES, {"e": list(iris)}):
            found.setdefault(r["e"].value, set()).add(r["t"].value)
    return found


def classes(ontology: Ontology, types: Iterable[str]) -> frozenset[str]:
    """The n2mu classes among these types (IRIs), with all their ancestors."""
    found: set[str] = set()
    for t in types:
        if t.startswith(N2MU):
            found |= ontology.ancestors(t[len(N2MU):])
    return frozenset(found)

"""Tallies kept on the server, for a remote brain (a SPARQL endpoint others may write too).

An embedded brain keeps its counts in ``tallies.json`` (`brain_store.tallies`): it is its store's
sole writer. A remote brain cannot: any client may write the same endpoint. So its tallies live in
a graph of their own on the server, `GRAPH`, and every write that changes them carries their
change in the same SPARQL update request as the write itself, as ``DELETE {…} INSERT {…} WHERE
{…}`` operations whose arithmetic runs on the server, before the write's ``INSERT DATA`` and
conditioned on what it brings being new (a claim not held yet, a partner never chatted with, a
mention not stored). A request is one transaction, so concurrent writers keep them right, and a
request sent twice (a retry) counts once.

What is kept (absent: not known, counted from the GRaSP graphs when first asked, in one update that
stores the count only if still absent): the number of claims, of chat partners, of friends, of
objects seen, the last
`tallies.RECENT_KEPT` partners (ranked by the chats started), and each source's `TrustTally`
(every source's, once ``trust-complete`` is set: a fresh brain). The trust changes a capture makes
are computed by the client, as for an embedded brain, from what it reads before the write.

The graph is a cache, never the record: exports and quad counts leave it out, and `repair`
(``leolani brain check``) recounts it from the GRaSP graphs.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from urllib.parse import quote

from pyoxigraph import NamedNode, Quad

from brain_store import grasp, people, perception, queries, thinking
from brain_store.backends import Backend
from brain_store.ontology import Ontology
from brain_store.queries import P
from brain_store.tallies import (
    CLAIMS, FRIENDS, PARTNERS, PHYSICAL_OBJECT, RECENT_KEPT, SEEN, Fresh, Tallies, scan, undigested_claims,
)
from brain_store.thinking import TrustTally

NS = "http://cltl.nl/leolani/tallies/"
GRAPH = NamedNode(NS + "Tallies")
VALUE = f"<{NS}value>"
RANK = f"<{NS}rank>"
STARTED = f"<{NS}chatsStarted>"  # how many chats were started since the ranks were kept
TRUST_COMPLETE = f"<{NS}trustComplete>"
FIELDS = [f"<{NS}{name}>" for name in TrustTally._fields]
G = f"<{GRAPH.value}>"
# A write that starts chats with at most this many people asks of each whether she had a chat
# before, one bounded lookup each; an import with more asks of all of them in one join.
FEW_PARTNERS = 8
# A write of more mentions than this (an import) forgets the trust tallies instead of following
# them: each is counted again when asked (reading every group of every claim would cost more).
FOLLOWED_MENTIONS = 64

# How each count is counted from the GRaSP graphs (a SELECT of one ?n, without its prefixes).
COUNTS = {CLAIMS: queries.CLAIM_COUNT[len(P):], PARTNERS: people.PARTNER_COUNT[len(P):],
          FRIENDS: people.FRIEND_COUNT[len(P):], SEEN: perception.OBJECT_COUNT[len(P):]}
# What makes a claim, and a partner, already counted: ?held bound. (As an OPTIONAL, not a FILTER
# NOT EXISTS: Oxigraph evaluates an EXISTS over chats by scanning them, 30 ms at 100k claims.)
HELD = {CLAIMS: "OPTIONAL { GRAPH leolaniWorld:Claims { ?x a ?held } FILTER (?held = gaf:Assertion) }",
        PARTNERS: "OPTIONAL { GRAPH leolaniTalk:Interactions { ?held sem:hasActor ?x . ?held a grasp:Chat } }",
        FRIENDS: "OPTIONAL { GRAPH leolaniWorld:Instances { ?x a ?held } FILTER (?held = n2mu:friend) }",
        SEEN: "OPTIONAL { GRAPH leolaniWorld:Instances { ?x a ?held } FILTER (?held = n2mu:physical-object) }"}


def node(name: str) -> str:
    return f"<{NS}{quote(name, safe='')}>"


def source_node(key: str) -> str:
    return f"<{NS}source/{quote(key, safe='')}>"


def values(terms: Sequence[object]) -> str:
    return " ".join(str(t) for t in terms)


class StoredTallies(Tallies):
    """The tallies of a remote brain, read from and written to `GRAPH` on the server."""

    def __init__(self, backend: Backend, ontology: Ontology, fresh: bool):
        super().__init__(backend, ontology, None, False)
        self._counts = {}
        if fresh:
            self.reset()

    # --- reading, and counting what is not known -------------------------------------------------

    def _value(self, name: str) -> int | None:
        rows = self.backend.select(P + f"SELECT ?v WHERE {{ GRAPH {G} {{ {node(name)} {VALUE} ?v }} }}")
        return int(rows[0]["v"].value) if rows else None

    def get(self, name: str, count: Callable[[], int]) -> int:
        """The tally ``name`` from the server; counted there, and kept, when not known. A count
        the server does not keep (the people from a place: embedded only so far) is counted each
        time."""
        if name not in COUNTS:
            return count()
        value = self._value(name)
        if value is not None:
            return value
        # Counted and stored in one request, only if no other client stored it meanwhile.
        self.backend.update(P + f"""INSERT {{ GRAPH {G} {{ {node(name)} {VALUE} ?n }} }} WHERE {{
            FILTER NOT EXISTS {{ GRAPH {G} {{ {node(name)} {VALUE} ?v }} }}
            {{ {COUNTS[name]} }} }}""")
        value = self._value(name)
        return value if value is not None else count()

    def recent_partners(self, read: Callable[[int], list[str]]) -> list[str]:
        rows = self.backend.select(P + f"""SELECT ?f ?r ?n WHERE {{ GRAPH {G} {{ {STARTED} {VALUE} ?n
            OPTIONAL {{ ?f {RANK} ?r }} }} }} ORDER BY DESC(?r)""")
        if rows:
            return [r["f"].value for r in rows if "f" in r][:RECENT_KEPT]
        iris = read(RECENT_KEPT)[:RECENT_KEPT]
        ranked = " ".join(f"(<{f}> {len(iris) - i})" for i, f in enumerate(iris))
        self.backend.update(P + f"""INSERT {{ GRAPH {G} {{ {STARTED} {VALUE} {len(iris)} . ?f {RANK} ?r }} }} WHERE {{
            FILTER NOT EXISTS {{ GRAPH {G} {{ {STARTED} {VALUE} ?n }} }}
            OPTIONAL {{ VALUES (?f ?r) {{ {ranked} }} }} }}""")
        return iris

    def object_labels(self, read: Callable[[], dict[str, int]]) -> dict[str, int]:
        """The labels said of objects: not kept on the server (yet), read each time."""
        return read()

    def won_labels(self) -> None:
        """The objects by winning label (`seen_labels`): not kept on the server (yet), so the
        objects of the labels asked about are read each time."""
        return None

    def recent_objects(self, read: Callable[[int], list[str]]) -> list[str]:
        """The objects seen last: not kept on the server (yet), read each time."""
        return read(RECENT_KEPT)

    def trust_tally(self, source: str, count: Callable[[], TrustTally]) -> TrustTally:
        key = thinking.source_key(source)
        t = source_node(key)
        fields = " ".join(f"OPTIONAL {{ {t} {f} ?v{i} }}" for i, f in enumerate(FIELDS))
        rows = self.backend.select(P + f"""SELECT * WHERE {{ GRAPH {G} {{
            OPTIONAL {{ {TRUST_COMPLETE} {VALUE} ?all }} {fields} }} }}""")
        row = rows[0] if rows else {}
        if "v0" in row:
            return TrustTally(*(int(row[f"v{i}"].value) if f"v{i}" in row else 0 for i in range(len(FIELDS))))
        if "all" in row:
            return TrustTally()
        tally = count()
        sets = " ; ".join(f"{f} {n}" for f, n in zip(FIELDS, tally))
        self.backend.update(P + f"""INSERT {{ GRAPH {G} {{ {source_node(key)} {sets} }} }} WHERE {{
            FILTER NOT EXISTS {{ GRAPH {G} {{ {source_node(key)} {FIELDS[0]} ?v }} }} }}""")
        return tally

    # --- writing ---------------------------------------------------------------------------------

    def reset(self) -> None:
        """The tallies of an empty brain (the store was cleared: the graph with it)."""
        self.backend.update(f"""DROP SILENT GRAPH {G} ;
            INSERT DATA {{ GRAPH {G} {{ {node(CLAIMS)} {VALUE} 0 . {node(PARTNERS)} {VALUE} 0 .
            {node(FRIENDS)} {VALUE} 0 . {node(SEEN)} {VALUE} 0 .
            {STARTED} {VALUE} 0 . {TRUST_COMPLETE} {VALUE} true }} }}""")

    def forget(self) -> None:
        """Every tally unknown: the store changed in a way no write reported."""
        self.backend.update(f"DROP SILENT GRAPH {G}")
        self.fresh = Fresh()

    def save(self) -> None:
        """Nothing to write at close: every change went with its write."""

    def repair(self) -> list[str]:
        """Recounts the tallies from the GRaSP graphs and repairs those that are wrong or missing;
        says what it repaired. The last partners, ordered by the chats started, are kept unless
        they are broken (not partners, or ranked twice); the trust tallies, when one is broken, are
        forgotten, each counted again when first asked (a tally kept as the brain changed is not
        checked against a recount: see `tallies.Tallies`)."""
        repaired = []
        for name, count in COUNTS.items():
            rows = self.backend.select(P + count)
            counted = int(rows[0]["n"].value) if rows else 0
            kept = self.backend.select(P + f"SELECT ?v WHERE {{ GRAPH {G} {{ {node(name)} {VALUE} ?v }} }}")
            if [r["v"].value for r in kept] != [str(counted)]:
                shown = ", ".join(r["v"].value for r in kept) or "missing"
                self.backend.update(P + f"""DELETE WHERE {{ GRAPH {G} {{ {node(name)} {VALUE} ?v }} }} ;
                    INSERT DATA {{ GRAPH {G} {{ {node(name)} {VALUE} {counted} }} }}""")
                repaired.append(f"tally of {name}: {shown} → {counted}")
        broken = self.backend.select(P + f"""SELECT ?x WHERE {{
            {{ GRAPH {G} {{ ?x {RANK} ?r }} FILTER NOT EXISTS {{ GRAPH leolaniTalk:Interactions {{ ?c sem:hasActor ?x }} }} }}
            UNION {{ GRAPH {G} {{ ?x {RANK} ?r1, ?r2 }} FILTER (?r1 != ?r2) }}
            UNION {{ GRAPH {G} {{ ?x {VALUE} ?n1, ?n2 }} FILTER (?x = {STARTED} && ?n1 != ?n2) }} }} LIMIT 1""")
        if broken:
            self.backend.update(f"""DELETE WHERE {{ GRAPH {G} {{ ?x {RANK} ?r }} }} ;
                DELETE WHERE {{ GRAPH {G} {{ {STARTED} {VALUE} ?n }} }}""")
            self.recent_partners(lambda n: people.recent_partner_iris(self.backend, n))
            repaired.append("tally of the last partners: broken → read from the chats' times")
        # A source's tally with a field missing or given twice (a writer that died between, or
        # wrote by hand) is broken: then all are forgotten, each counted again when first asked.
        fields = " ".join(f"OPTIONAL {{ ?t {f} ?v{i} }}" for i, f in enumerate(FIELDS))
        doubled = " || ".join(f"?n{i} != 1" for i in range(len(FIELDS)))
        counts = " ".join(f"(COUNT(?v{i}) AS ?n{i})" for i in range(len(FIELDS)))
        broken = self.backend.select(P + f"""SELECT ?t WHERE {{ {{ SELECT ?t {counts} WHERE {{ GRAPH {G} {{
            {{ SELECT DISTINCT ?t WHERE {{ ?t ?field ?x FILTER (?field IN ({", ".join(FIELDS)})) }} }} {fields} }} }}
            GROUP BY ?t }} FILTER ({doubled}) }} LIMIT 1""")
        if broken:
            self.backend.update(P + _forget_trust().rstrip(" ;"))
            repaired.append("trust tallies: broken, forgotten; each counted again from the claims when asked")
        return repaired

    def _check_counts(self, recount: Callable[[str], int | None], fix: bool) -> list[str]:
        """The server's counts are repaired whenever they are checked (`repair`)."""
        return [f"repaired {line}" for line in self.repair()]

    def _set_trust(self, source: str, tally: TrustTally) -> None:
        t = source_node(thinking.source_key(source))
        sets = " ; ".join(f"{f} {n}" for f, n in zip(FIELDS, tally))
        self.backend.update(P + f"""DELETE WHERE {{ GRAPH {G} {{ {t} ?f ?v }} }} ;
            INSERT DATA {{ GRAPH {G} {{ {t} {sets} }} }}""")

    def before_write(self, quads: Sequence[Quad]) -> None:
        raise TypeError("a remote brain's tallies go with the write: use `operations`")

    def operations(self, quads: Sequence[Quad]) -> str:
        """The update operations (each ending in ``;``) that change the tallies as ``quads``
        change the store; sent first in the request that writes them, so they read the store as
        it was before the write."""
        self.fresh = Fresh()
        claims, chats, actors, digests, mentions, graphs = scan(quads)
        ops = []
        started = [q.object for q in actors if q.subject in chats]
        # Friends made and objects seen: typed so in the write (counted if not typed so already).
        friends = list({q.subject for q in quads if q.predicate == grasp.A and q.object == grasp.FRIEND})
        objects = list({q.subject for q in quads if q.predicate == grasp.A and q.object == PHYSICAL_OBJECT})
        for name, new in ((CLAIMS, list(claims)), (PARTNERS, list(dict.fromkeys(started))), (FRIENDS, friends), (SEEN, objects)):
            if new:
                ops.append(_increment(name, new))
        for partner in started:  # newest last
            ops.append(_ranked(partner))
        if started:
            ops.append(_trimmed())
        if len(mentions) > FOLLOWED_MENTIONS or undigested_claims(quads, mentions, digests):
            # Mentions without digests (a story's events, beliefs) are read by the client only
            # once written, too late for this request: the trust tallies are counted again.
            ops.append(_forget_trust())
        elif digests and mentions:
            # A claim the store does not hold has no mentions to read: reading them anyway finds
            # none, and costs less than a request asking which claims it holds.
            for key, change in self._trust_changes(digests, graphs, set()).items():
                ops.append(_trust_change(key, change, sorted(mentions, key=str)))
        # The prefixes once, first: Oxigraph takes no prologue after the first operation.
        return P + "".join(op + "\n" for op in ops) if ops else ""


def _increment(name: str, new: list) -> str:
    """Adds to tally ``name`` how many of ``new`` (claims or partners) the store does not hold."""
    if name == PARTNERS and len(new) <= FEW_PARTNERS:
        gained = _new_partners(new)
    else:
        gained = f"{{ SELECT (COUNT(DISTINCT ?x) AS ?k) WHERE {{ VALUES ?x {{ {values(new)} }} {HELD[name]} FILTER (!BOUND(?held)) }} }}"
    return f"""DELETE {{ GRAPH {G} {{ {node(name)} {VALUE} ?old }} }}
    INSERT {{ GRAPH {G} {{ {node(name)} {VALUE} ?new }} }} WHERE {{
        GRAPH {G} {{ {node(name)} {VALUE} ?old }}
        {gained}
        BIND(?old + ?k AS ?new) }} ;"""


def _new_partners(partners: list) -> str:
    """?k: how many of these partners had no chat yet, each asked for its first chat only (LIMIT
    1). Bound by VALUES, the OPTIONAL above reads every chat of a partner: 0.7-0.9 ms for one
    with 70-90 chats, growing with them, against 0.3 ms whatever their number."""
    counts = " ".join(
        f"{{ SELECT (COUNT(?h{i}) AS ?c{i}) WHERE {{ OPTIONAL {{ SELECT ?h{i} WHERE {{ GRAPH leolaniTalk:Interactions {{ "
        f"?h{i} sem:hasActor {x} . ?h{i} a grasp:Chat }} }} LIMIT 1 }} }} }}" for i, x in enumerate(partners))
    had = " - ".join(f"?c{i}" for i in range(len(partners)))
    return f"{counts} BIND({len(partners)} - {had} AS ?k)"


def _ranked(partner: NamedNode) -> str:
    """The partner of a chat just started ranked first of the recent partners."""
    return f"""DELETE {{ GRAPH {G} {{ {STARTED} {VALUE} ?n . {partner} {RANK} ?r }} }}
    INSERT {{ GRAPH {G} {{ {STARTED} {VALUE} ?n1 . {partner} {RANK} ?n1 }} }} WHERE {{
        GRAPH {G} {{ {STARTED} {VALUE} ?n OPTIONAL {{ {partner} {RANK} ?r }} }} BIND(?n + 1 AS ?n1) }} ;"""


def _trimmed() -> str:
    """Only the `RECENT_KEPT` partners ranked newest keep a rank: every rank below the
    `RECENT_KEPT`-th greatest goes. (One sort of the ranks; comparing each rank with every other,
    as a count of the greater ones, took 20-40 ms at 256 ranks.) Every rank below it goes, not
    only the one a new partner pushed out, so ranks that two racing writers left above the limit
    go with the next chat started."""
    return f"""DELETE {{ GRAPH {G} {{ ?x {RANK} ?r }} }} WHERE {{
        {{ SELECT ?least WHERE {{ GRAPH {G} {{ ?y {RANK} ?least }} }} ORDER BY DESC(?least) OFFSET {RECENT_KEPT - 1} LIMIT 1 }}
        GRAPH {G} {{ ?x {RANK} ?r }} FILTER (?r < ?least) }} ;"""


def _forget_trust() -> str:
    """Every source's trust tally unknown (counted again when asked)."""
    fields = " ".join(f"DELETE WHERE {{ GRAPH {G} {{ ?t {f} ?v }} }} ;" for f in FIELDS)
    return f"{fields} DELETE WHERE {{ GRAPH {G} {{ {TRUST_COMPLETE} {VALUE} ?v }} }} ;"


def _trust_change(key: str, change: TrustTally, mentions: list) -> str:
    """Adds ``change`` to the source's tally when it is known (or every source's is), unless the
    write's mentions are stored already (the request was applied before: its mentions, minted
    together, are new together, so the first one tells)."""
    t = source_node(key)
    old = " ; ".join(f"{f} ?o{i}" for i, f in enumerate(FIELDS))
    new = " ; ".join(f"{f} ?n{i}" for i, f in enumerate(FIELDS))
    kept = " ".join(f"OPTIONAL {{ {t} {f} ?o{i} }}" for i, f in enumerate(FIELDS))
    sums = " ".join(f"BIND(COALESCE(?o{i}, 0) + {d} AS ?n{i})" for i, d in enumerate(change))
    return f"""DELETE {{ GRAPH {G} {{ {t} {old} }} }} INSERT {{ GRAPH {G} {{ {t} {new} }} }} WHERE {{
        OPTIONAL {{ GRAPH {G} {{ {kept} }} }}
        FILTER(BOUND(?o0) || EXISTS {{ GRAPH {G} {{ {TRUST_COMPLETE} {VALUE} true }} }})
        OPTIONAL {{ GRAPH leolaniTalk:Perspectives {{ {mentions[0]} gaf:denotes ?held }} }} FILTER (!BOUND(?held))
        {sums} }} ;"""


def attach(backend: Backend, ontology: Ontology, fresh: bool) -> StoredTallies:
    """The tallies of a remote brain, told of every write the brain makes through ``backend``."""
    tallies = StoredTallies(backend, ontology, fresh)
    backend.watch(tallies)
    return tallies



"""Tallies kept on the server, for a remote brain (a SPARQL endpoint others may write too).

An embedded brain keeps its counts in ``tallies.json`` (`brain_store.tallies`): it is its store's
sole writer. A remote brain cannot: any client may write the same endpoint. So its tallies live in
a graph of their own on the server, `GRAPH`, and every write that changes them carries their
change in the same SPARQL update request as the write itself, as ``DELETE {…} INSERT {…} WHERE
{…}`` operations whose arithmetic runs on the server, before the write's ``INSERT DATA`` and
conditioned on what it brings being new (a claim not held yet, a partner never chatted with, a
mention not stored). A request sent twice (a retry) counts once.

Concurrent writers. A request is one transaction, but `oxigraph serve` evaluates an update's
WHERE on a snapshot taken when it starts: two writers that change a tally at once both read its
old value, and both write their own sum (two values), or the same one (one value, one change
lost, and nothing shows it). So every operation that changes a tally also replaces its *token*
(`TOKEN`), a short random text, by one derived from the token it read: two writers that read the
same tally leave two tokens, whatever values they wrote. A tally read with more than one value or
token is broken and counted again (`get`, `trust_tally`, `recent_partners`, `repair`). The trust
tallies share one token (`TRUST_TOKEN`): a source's tally changes with what other sources say.
The trust changes are computed by the client from what it read before the write, and another
client may have written between that read and the write: so the write first checks that each group
of claims it read still has as many mentions as it read (`_stale_groups`), and when one has more,
forgets every trust tally instead of changing them (each counted again when asked). A count kept
from what the client read (a trust tally, the last partners) is stored only if the token it read
first is still there, and is read bypassing the turn's remembered answers.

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
from typing import NamedTuple
import contextlib
import secrets
from urllib.parse import quote

from pyoxigraph import NamedNode, Quad

from brain_store import grasp, people, perception, queries, thinking
from brain_store.backends import Backend
from brain_store.ontology import Ontology
from brain_store.queries import P
from brain_store.tallies import (
    CLAIMS, GroupRead, FRIENDS, PARTNERS, PHYSICAL_OBJECT, RECENT_KEPT, SEEN, Fresh, Tallies, scan, undigested_claims,
)
from brain_store.thinking import TrustTally

NS = "http://cltl.nl/leolani/tallies/"
GRAPH = NamedNode(NS + "Tallies")
VALUE = f"<{NS}value>"
RANK = f"<{NS}rank>"
STARTED = f"<{NS}chatsStarted>"  # how many chats were started since the ranks were kept
TRUST_COMPLETE = f"<{NS}trustComplete>"
TOKEN = f"<{NS}token>"  # a tally's token: more than one, the tally is broken (see above)
TRUST_TOKEN = f"<{NS}trust>"  # the subject of the trust tallies' token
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


def nonce() -> str:
    return secrets.token_hex(8)


def _literal(text: str) -> str:
    return '"' + text + '"'  # a nonce or a token read back: hexadecimal, nothing to escape


def single(subject: str, predicate: str) -> str:
    """A WHERE part true when ``subject`` has at most one value of ``predicate``."""
    a, b = f"?{predicate.strip('<>').rsplit('/', 1)[-1]}A", f"?{predicate.strip('<>').rsplit('/', 1)[-1]}B"
    return f"FILTER NOT EXISTS {{ GRAPH {G} {{ {subject} {predicate} {a}, {b} FILTER ({a} != {b}) }} }}"


def turning(subject: str, old: str = "", new: str = "", change: str = "", count: str = "", compact: bool = True,
            also: tuple[str, str] = ("", "")) -> str:
    """The operations that change ``subject``'s tally and turn its token: ``old`` and ``new``
    are the templates of its value(s) before and after (``?old``, ``?new``), ``change`` the WHERE
    part that binds ``?new`` from ``?old``; without them, only the token turns (a tally not known
    has only a token: a count of it stored meanwhile, from an older read, shows). With ``count``
    (a SELECT of one ?n), a tally not known is counted and stored. ``also``: a template and the
    WHERE part after the token's that binds it (compact only), written in the same operation.

    The new token is a hash of this write's nonce and the old one: two writers that turned the
    same token leave two, and no two tokens ever become one. A tally with two tokens or values is
    broken, and no operation here changes it (it is counted again when read).

    ``compact``: one operation, the value and token each OPTIONAL (an Oxigraph server). Else
    one operation for each case, in an order where none makes a later one apply (value and token;
    value; token; neither), because Virtuoso 7 drops every solution of a WHERE that binds a
    variable after an OPTIONAL that matched nothing."""
    n = nonce()
    hashed = f'BIND(SUBSTR(SHA1(CONCAT("{n}", STR(?t))), 1, 24) AS ?nt)'
    token, no_token = f"GRAPH {G} {{ {subject} {TOKEN} ?t }} {single(subject, TOKEN)}", \
        f"FILTER NOT EXISTS {{ GRAPH {G} {{ {subject} {TOKEN} ?t }} }}"
    no_value = f"FILTER NOT EXISTS {{ GRAPH {G} {{ {subject} {VALUE} ?v }} }}"
    turn, made, first = f"{subject} {TOKEN} ?t .", f"{subject} {TOKEN} ?nt .", f'{subject} {TOKEN} "{n}" .'
    stored, counted = (f"{subject} {VALUE} ?n .", f"{{ {count} }}") if count else ("", "")
    if compact:
        value = (f"OPTIONAL {{ GRAPH {G} {{ {subject} {VALUE} ?old }} }} {single(subject, VALUE)} {change}" if old else
                 f"FILTER NOT EXISTS {{ GRAPH {G} {{ {subject} {VALUE} ?v }} }} {counted}" if count else "")
        return (f"DELETE {{ GRAPH {G} {{ {old} {turn} }} }} INSERT {{ GRAPH {G} {{ {new} {stored} {made} {also[0]} }} }} WHERE {{ "
                f"{value} OPTIONAL {{ GRAPH {G} {{ {subject} {TOKEN} ?t }} }} {single(subject, TOKEN)} "
                f'BIND(IF(BOUND(?t), SUBSTR(SHA1(CONCAT("{n}", STR(?t))), 1, 24), "{n}") AS ?nt) {also[1]} }} ;')
    ops = []
    if old:
        value = f"GRAPH {G} {{ {subject} {VALUE} ?old }} {single(subject, VALUE)} {change}"
        ops.append(f"DELETE {{ GRAPH {G} {{ {old} {turn} }} }} INSERT {{ GRAPH {G} {{ {new} {made} }} }} "
                   f"WHERE {{ {value} {token} {hashed} }} ;")
        ops.append(f"DELETE {{ GRAPH {G} {{ {old} }} }} INSERT {{ GRAPH {G} {{ {new} {first} }} }} "
                   f"WHERE {{ {value} {no_token} }} ;")
    ops.append(f"DELETE {{ GRAPH {G} {{ {turn} }} }} INSERT {{ GRAPH {G} {{ {stored} {made} }} }} "
               f"WHERE {{ {token} {no_value} {counted} {hashed} }} ;")
    ops.append(f"INSERT {{ GRAPH {G} {{ {stored} {first} }} }} WHERE {{ {no_token} {no_value} {counted} }} ;")
    return "\n".join(ops)


def token_is(subject: str, token: str | None) -> str:
    """A WHERE part true when ``subject``'s token is still ``token`` (None: has none)."""
    if token is None:
        return f"FILTER NOT EXISTS {{ GRAPH {G} {{ {subject} {TOKEN} ?held_token }} }}"
    return f"GRAPH {G} {{ {subject} {TOKEN} {_literal(token)} }}"


def fresh_reads(backend: Backend):
    """Reads that go to the store, not to what the turn remembers (a count kept with the token it
    read first must be of the store as it is after that read)."""
    bypass = getattr(backend, "fresh_reads", None)
    return bypass() if bypass is not None else contextlib.nullcontext()


class Kept(NamedTuple):
    """A tally as read: its values and tokens (more than one of either: broken)."""

    values: list[str]
    tokens: list[str]

    @property
    def broken(self) -> bool:
        return len(self.values) > 1 or len(self.tokens) > 1

    @property
    def token(self) -> str | None:
        return self.tokens[0] if self.tokens else None


def kept_of(rows: list[dict], value: str = "v", token: str = "t") -> Kept:
    return Kept(sorted({r[value].value for r in rows if value in r}), sorted({r[token].value for r in rows if token in r}))


class StoredTallies(Tallies):
    """The tallies of a remote brain, read from and written to `GRAPH` on the server."""

    def __init__(self, backend: Backend, ontology: Ontology, fresh: bool):
        super().__init__(backend, ontology, None, False)
        self._counts = {}
        if fresh:
            self.reset()

    @property
    def compact(self) -> bool:
        """Whether the server takes each change in one operation (see `turning`): an Oxigraph
        server, known from its answers."""
        return bool(getattr(self.backend, "is_oxigraph", lambda: False)())

    # --- reading, and counting what is not known -------------------------------------------------

    def _kept(self, name: str) -> Kept:
        rows = self.backend.select(P + f"""SELECT ?v ?t WHERE {{ GRAPH {G} {{
            {{ {node(name)} {VALUE} ?v }} UNION {{ {node(name)} {TOKEN} ?t }} }} }}""")
        return kept_of(rows)

    def get(self, name: str, count: Callable[[], int]) -> int:
        """The tally ``name`` from the server; counted there, and kept, when not known or broken.
        A count the server does not keep (the people from a place: embedded only so far) is
        counted each time."""
        if name not in COUNTS:
            return count()
        kept = self._kept(name)
        if kept.values and not kept.broken:
            return int(kept.values[0])
        subject = node(name)
        if kept.broken:
            # Two writers changed it at once: counted again, with a token of its own.
            self.backend.update(P + _replaced(subject, "?n", f"{{ {COUNTS[name]} }}"))
        else:
            # Counted and stored in one request, only if no other client stored it meanwhile; the
            # token turned, so that a writer changing it meanwhile (from its own snapshot) shows.
            self.backend.update(P + turning(subject, count=COUNTS[name], compact=self.compact).rstrip(" ;"))
        kept = self._kept(name)
        return int(kept.values[0]) if kept.values and not kept.broken else count()

    def recent_partners(self, read: Callable[[int], list[str]]) -> list[str]:
        rows = self.backend.select(P + f"""SELECT ?f ?r ?n ?t WHERE {{ GRAPH {G} {{
            {{ {STARTED} {VALUE} ?n OPTIONAL {{ ?f {RANK} ?r }} }} UNION {{ {STARTED} {TOKEN} ?t }} }} }} ORDER BY DESC(?r)""")
        kept = kept_of(rows, "n")
        if kept.values and not kept.broken:
            return [r["f"].value for r in rows if "f" in r][:RECENT_KEPT]
        if kept.broken:
            # Two writers started chats at once: the ranks read again from the chats.
            token = nonce()
            self.backend.update(f"""DELETE WHERE {{ GRAPH {G} {{ ?x {RANK} ?r }} }} ;
                DELETE {{ GRAPH {G} {{ {STARTED} ?f ?v }} }} WHERE {{ GRAPH {G} {{ {STARTED} ?f ?v }} }} ;
                INSERT DATA {{ GRAPH {G} {{ {STARTED} {TOKEN} "{token}" }} }}""")
            kept = Kept([], [token])
        with fresh_reads(self.backend):
            iris = read(RECENT_KEPT)[:RECENT_KEPT]
        ranked = " ".join(f"(<{f}> {len(iris) - i})" for i, f in enumerate(iris))
        # Kept only if no chat was started since the token was read (nor the ranks stored).
        self.backend.update(P + f"""INSERT {{ GRAPH {G} {{ {STARTED} {VALUE} {len(iris)} . ?f {RANK} ?r }} }} WHERE {{
            FILTER NOT EXISTS {{ GRAPH {G} {{ {STARTED} {VALUE} ?n }} }} {token_is(STARTED, kept.token)}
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
            {{ OPTIONAL {{ {TRUST_COMPLETE} {VALUE} ?all }} {fields} }} UNION {{ {TRUST_TOKEN} {TOKEN} ?tt }} }} }}""")
        tokens = kept_of(rows, "none", "tt")
        tallies = [r for r in rows if "tt" not in r]
        if tokens.broken or len(tallies) > 1:
            # Two writers changed them at once (or a field is doubled): every source's forgotten.
            token = nonce()
            self.backend.update(P + _forget_trust() + f"""
                DELETE WHERE {{ GRAPH {G} {{ {TRUST_TOKEN} {TOKEN} ?t }} }} ;
                INSERT DATA {{ GRAPH {G} {{ {TRUST_TOKEN} {TOKEN} "{token}" }} }}""")
            tokens, tallies = Kept([], [token]), []
        row = tallies[0] if tallies else {}
        if "v0" in row:
            return TrustTally(*(int(row[f"v{i}"].value) if f"v{i}" in row else 0 for i in range(len(FIELDS))))
        if "all" in row:
            return TrustTally()
        with fresh_reads(self.backend):
            tally = count()
        sets = " ; ".join(f"{f} {n}" for f, n in zip(FIELDS, tally))
        # Kept only if nothing that changes trust was written since the token was read.
        self.backend.update(P + f"""INSERT {{ GRAPH {G} {{ {t} {sets} }} }} WHERE {{
            FILTER NOT EXISTS {{ GRAPH {G} {{ {t} {FIELDS[0]} ?v }} }} {token_is(TRUST_TOKEN, tokens.token)} }}""")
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
            kept = self._kept(name)
            if kept.values != [str(counted)] or len(kept.tokens) > 1:
                shown = ", ".join(kept.values) or "missing"
                if len(kept.tokens) > 1:
                    shown += f" (changed by {len(kept.tokens)} writers at once)"
                subject = node(name)
                self.backend.update(P + _replaced(subject, str(counted)))
                repaired.append(f"tally of {name}: {shown} → {counted}")
        broken = self.backend.select(P + f"""SELECT ?x WHERE {{
            {{ GRAPH {G} {{ ?x {RANK} ?r }} FILTER NOT EXISTS {{ GRAPH leolaniTalk:Interactions {{ ?c sem:hasActor ?x }} }} }}
            UNION {{ GRAPH {G} {{ ?x {RANK} ?r1, ?r2 }} FILTER (?r1 != ?r2) }}
            UNION {{ GRAPH {G} {{ ?x {VALUE} ?n1, ?n2 }} FILTER (?x = {STARTED} && ?n1 != ?n2) }}
            UNION {{ GRAPH {G} {{ ?x {TOKEN} ?n1, ?n2 }} FILTER (?x = {STARTED} && ?n1 != ?n2) }} }} LIMIT 1""")
        if broken:
            self.backend.update(f"""DELETE WHERE {{ GRAPH {G} {{ ?x {RANK} ?r }} }} ;
                DELETE WHERE {{ GRAPH {G} {{ {STARTED} {VALUE} ?n }} }} ;
                DELETE WHERE {{ GRAPH {G} {{ {STARTED} {TOKEN} ?n }} }}""")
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
        if not broken:
            broken = self.backend.select(P + f"""SELECT ?t WHERE {{ GRAPH {G} {{ {TRUST_TOKEN} {TOKEN} ?t, ?u }}
                FILTER (?t != ?u) }} LIMIT 1""")
        if broken:
            self.backend.update(P + _forget_trust() + f" DELETE WHERE {{ GRAPH {G} {{ {TRUST_TOKEN} {TOKEN} ?t }} }}")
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
                ops.append(_increment(name, new, self.compact))
        for partner in started:  # newest last
            ops.append(_ranked(partner, self.compact))
        if started:
            ops.append(_trimmed())
        if len(mentions) > FOLLOWED_MENTIONS or undigested_claims(quads, mentions, digests):
            # Mentions without digests (a story's events, beliefs) are read by the client only
            # once written, too late for this request: the trust tallies are counted again.
            ops.append(turning(TRUST_TOKEN, compact=self.compact))
            ops.append(_forget_trust())
        elif digests and mentions:
            # A claim the store does not hold has no mentions to read: reading them anyway finds
            # none, and costs less than a request asking which claims it holds.
            changes = self._trust_changes(digests, graphs, set())
            ordered = sorted(mentions, key=str)
            ops.append(_trust_turned(self.fresh.groups, ordered[0], self.compact))
            for key, change in changes.items():
                ops.append(_trust_change(key, change, ordered, self.compact))
        # The prefixes once, first: Oxigraph takes no prologue after the first operation.
        return P + "".join(op + "\n" for op in ops) if ops else ""


def _increment(name: str, new: list, compact: bool) -> str:
    """Adds to tally ``name`` how many of ``new`` (claims or partners) the store does not hold,
    and turns its token (also when it is not known: a count of it stored meanwhile shows)."""
    if name == PARTNERS and len(new) <= FEW_PARTNERS:
        gained = _new_partners(new)
    else:
        gained = f"{{ SELECT (COUNT(DISTINCT ?x) AS ?k) WHERE {{ VALUES ?x {{ {values(new)} }} {HELD[name]} FILTER (!BOUND(?held)) }} }}"
    return turning(node(name), f"{node(name)} {VALUE} ?old .", f"{node(name)} {VALUE} ?new .",
                   f"{gained} BIND(?old + ?k AS ?new)", compact=compact)


def _new_partners(partners: list) -> str:
    """?k: how many of these partners had no chat yet, each asked for its first chat only (LIMIT
    1). Bound by VALUES, the OPTIONAL above reads every chat of a partner: 0.7-0.9 ms for one
    with 70-90 chats, growing with them, against 0.3 ms whatever their number."""
    counts = " ".join(
        f"{{ SELECT (COUNT(?h{i}) AS ?c{i}) WHERE {{ OPTIONAL {{ SELECT ?h{i} WHERE {{ GRAPH leolaniTalk:Interactions {{ "
        f"?h{i} sem:hasActor {x} . ?h{i} a grasp:Chat }} }} LIMIT 1 }} }} }}" for i, x in enumerate(partners))
    had = " - ".join(f"?c{i}" for i in range(len(partners)))
    return f"{counts} BIND({len(partners)} - {had} AS ?k)"


def _ranked(partner: NamedNode, compact: bool) -> str:
    """The partner of a chat just started ranked first of the recent partners (its old rank, if
    any, gone first); the token turned even when the ranks are not known: ranks stored meanwhile
    from an older read show."""
    return f"DELETE WHERE {{ GRAPH {G} {{ {partner} {RANK} ?r }} }} ;\n" + turning(
        STARTED, f"{STARTED} {VALUE} ?old .", f"{STARTED} {VALUE} ?new . {partner} {RANK} ?new .", "BIND(?old + 1 AS ?new)",
        compact=compact)


def _trimmed() -> str:
    """Only the `RECENT_KEPT` partners ranked newest keep a rank: every rank below the
    `RECENT_KEPT`-th greatest goes. (One sort of the ranks; comparing each rank with every other,
    as a count of the greater ones, took 20-40 ms at 256 ranks.) Every rank below it goes, not
    only the one a new partner pushed out, so ranks that two racing writers left above the limit
    go with the next chat started."""
    return f"""DELETE {{ GRAPH {G} {{ ?x {RANK} ?r }} }} WHERE {{
        {{ SELECT ?least WHERE {{ GRAPH {G} {{ ?y {RANK} ?least }} }} ORDER BY DESC(?least) OFFSET {RECENT_KEPT - 1} LIMIT 1 }}
        GRAPH {G} {{ ?x {RANK} ?r }} FILTER (?r < ?least) }} ;"""


def _replaced(subject: str, value: str, where: str = "") -> str:
    """The update that leaves the counter ``subject`` one value, ``value`` (a number, or a
    variable ``where`` binds), and one token of its own: a broken counter counted again."""
    return (f"DELETE {{ GRAPH {G} {{ {subject} ?f ?v }} }} WHERE {{ GRAPH {G} {{ "
            f"{subject} ?f ?v FILTER (?f IN ({VALUE}, {TOKEN})) }} }} ;\n"
            f'INSERT {{ GRAPH {G} {{ {subject} {VALUE} {value} ; {TOKEN} "{nonce()}" }} }} WHERE {{ {where} }}')


def _forget_trust() -> str:
    """Every source's trust tally unknown (counted again when asked)."""
    fields = " ".join(f"DELETE WHERE {{ GRAPH {G} {{ ?t {f} ?v }} }} ;" for f in FIELDS)
    return f"{fields} DELETE WHERE {{ GRAPH {G} {{ {TRUST_COMPLETE} {VALUE} ?v }} }} ;"


def _stale(groups: Sequence[GroupRead], first_mention: object) -> str:
    """A WHERE part true when the store holds more mentions of one of these groups than the
    client read (another client wrote since), unless this write's first mention is stored
    already (the request was applied before: a retry)."""
    branches = []
    for i, group in enumerate(groups):
        if group.functional is not None:
            s, p = group.functional
            claims = f"GRAPH ?c{i} {{ <{s}> <{p}> ?o{i} }} " + queries.NOT_A_CLAIM_GRAPH.replace("?claim", f"?c{i}")
        else:
            claims = f"VALUES ?c{i} {{ {values(NamedNode(c) for c in group.claims)} }}"
        branches.append(f"""{{ {{ SELECT (COUNT(DISTINCT ?m{i}) AS ?n{i}) WHERE {{ {claims}
            GRAPH leolaniTalk:Perspectives {{ ?m{i} gaf:denotes ?c{i} }} }} }} FILTER (?n{i} != {group.mentions}) }}""")
    return (f"{{ SELECT (1 AS ?stale) WHERE {{ {' UNION '.join(branches)} }} LIMIT 1 }} "
            f"FILTER NOT EXISTS {{ GRAPH leolaniTalk:Perspectives {{ {first_mention} gaf:denotes ?held }} }}")


def _trust_turned(groups: Sequence[GroupRead], first_mention: object, compact: bool) -> str:
    """The trust tallies' token turned (they may change); and, when a group the client read its
    trust changes from has changed since (`_stale`), a second token: broken, every trust tally is
    forgotten when next read."""
    stale = f'"stale {nonce()}"'
    if not compact:
        turned = turning(TRUST_TOKEN, compact=False)
        if not groups:
            return turned
        return turned + f"\nINSERT {{ GRAPH {G} {{ {TRUST_TOKEN} {TOKEN} {stale} }} }} WHERE {{ {_stale(groups, first_mention)} }} ;"
    if not groups:
        return turning(TRUST_TOKEN)
    # One operation: the second token bound when the OPTIONAL finds a group stale.
    return turning(TRUST_TOKEN, also=(f"{TRUST_TOKEN} {TOKEN} ?second .",
                                      f"OPTIONAL {{ {_stale(groups, first_mention)} BIND({stale} AS ?second) }}"))


def _trust_change(key: str, change: TrustTally, mentions: list, compact: bool) -> str:
    """Adds ``change`` to the source's tally when it is known, or sets it when every source's is
    known and this one's is not (a source who said nothing yet), unless the write's mentions are
    stored already (the request was applied before: its mentions, minted together, are new
    together, so the first one tells). Two operations, one for each case: see `turning`."""
    t = source_node(key)
    old = " ; ".join(f"{f} ?o{i}" for i, f in enumerate(FIELDS))
    new = " ; ".join(f"{f} ?n{i}" for i, f in enumerate(FIELDS))
    sums = " ".join(f"BIND(?o{i} + {d} AS ?n{i})" for i, d in enumerate(change))
    applied = f"FILTER NOT EXISTS {{ GRAPH leolaniTalk:Perspectives {{ {mentions[0]} gaf:denotes ?held }} }}"
    first = " ; ".join(f"{f} {d}" for f, d in zip(FIELDS, change))
    if compact:
        # Only the fields it changes are rewritten (a statement changes one or two of five); the
        # others are written, as 0, only when the tally is new.
        changed = [i for i, d in enumerate(change) if d]
        kept = " ".join(f"OPTIONAL {{ {t} {FIELDS[i]} ?o{i} }}" for i in sorted({0, *changed}))
        old = " ; ".join(f"{FIELDS[i]} ?o{i}" for i in changed)
        sums = " ".join(f"BIND(COALESCE(?o{i}, 0) + {d} AS ?n{i})" if d else f"BIND(IF(BOUND(?o0), ?kept, 0) AS ?n{i})"
                        for i, d in enumerate(change))
        return f"""DELETE {{ GRAPH {G} {{ {t} {old} }} }} INSERT {{ GRAPH {G} {{ {t} {new} }} }} WHERE {{
        OPTIONAL {{ GRAPH {G} {{ {kept} }} }}
        FILTER(BOUND(?o0) || EXISTS {{ GRAPH {G} {{ {TRUST_COMPLETE} {VALUE} true }} }})
        {applied} {sums} }} ;"""
    return f"""DELETE {{ GRAPH {G} {{ {t} {old} }} }} INSERT {{ GRAPH {G} {{ {t} {new} }} }} WHERE {{
        GRAPH {G} {{ {t} {old} }} {applied} {sums} }} ;
    INSERT {{ GRAPH {G} {{ {t} {first} }} }} WHERE {{ GRAPH {G} {{ {TRUST_COMPLETE} {VALUE} true }}
        FILTER NOT EXISTS {{ GRAPH {G} {{ {t} {FIELDS[0]} ?v }} }} {applied} }} ;"""


def attach(backend: Backend, ontology: Ontology, fresh: bool) -> StoredTallies:
    """The tallies of a remote brain, told of every write the brain makes through ``backend``."""
    tallies = StoredTallies(backend, ontology, fresh)
    backend.watch(tallies)
    return tallies



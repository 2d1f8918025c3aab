"""The consistency checker: what must hold of every brain, however many clients wrote it.

Each rule is one SPARQL SELECT over the GRaSP graphs whose rows are the things that break it: a
mention denotes exactly one claim, is attributed to exactly one source and derives from one
signal; a claim is denoted by mentions that denote it; an utterance has one text, one actor and
belongs to one chat. A brain written by colliding writers (two clients numbering the same chat)
breaks these; one with unique minted ids (`brain_store.ids`) never does. `leolani brain check`
runs it.
"""

from __future__ import annotations

from dataclasses import dataclass

from brain_store.backends import Backend
from brain_store.queries import P

# How many offenders of one rule are reported by name (the count is always exact).
SHOWN = 5


@dataclass(frozen=True)
class Rule:
    name: str
    query: str  # SELECT ?x ... : one row per offender ?x


def _more_than_one(graph: str, kind: str, predicate: str) -> str:
    return P + f"""SELECT ?x WHERE {{ {{
        SELECT ?x (COUNT(DISTINCT ?v) AS ?n) WHERE {{
            GRAPH {graph} {{ {kind} . ?x {predicate} ?v }} }} GROUP BY ?x
    }} FILTER (?n > 1) }}"""


def _none(graph: str, kind: str, predicate: str) -> str:
    return P + f"""SELECT DISTINCT ?x WHERE {{ GRAPH {graph} {{ {kind} }}
        FILTER NOT EXISTS {{ GRAPH {graph} {{ ?x {predicate} ?v }} }} }}"""


_PERSP, _TALK = "leolaniTalk:Perspectives", "leolaniTalk:Interactions"
# What makes ?x a thing of its kind, for the rules that need it. The brain stores no gaf:Mention
# nor grasp:Utterance types (docs/BRAIN.md; brains of earlier versions have them): a mention is
# what has an attribution; an utterance what has a text in the interactions, or is in a chat (each
# rule finds the utterances by the field it does not check).
_MENTION, _CHAT = "?x grasp:hasAttribution ?k", "?x a grasp:Chat"
# (A text is a literal: an attribution's values, which an embedded brain keeps in the same graph
# as the utterances, `brain_store.backends.folding`, are not.)
_UTTERANCE = "?x rdf:value ?k FILTER(isLITERAL(?k))"
_IN_A_CHAT = "?x sem:subEventOf ?chat . ?chat a grasp:Chat"

RULES: tuple[Rule, ...] = (
    Rule("mention denoting more than one claim", _more_than_one(_PERSP, _MENTION, "gaf:denotes")),
    Rule("mention denoting no claim", _none(_PERSP, _MENTION, "gaf:denotes")),
    Rule("mention attributed to more than one source", _more_than_one(_PERSP, _MENTION, "grasp:wasAttributedTo")),
    Rule("mention attributed to no source", _none(_PERSP, _MENTION, "grasp:wasAttributedTo")),
    Rule("mention derived from more than one signal", _more_than_one(_PERSP, _MENTION, "prov:wasDerivedFrom")),
    Rule("mention with more than one attribution", _more_than_one(_PERSP, "?x gaf:denotes ?k", "grasp:hasAttribution")),
    Rule("utterance with more than one text", _more_than_one(_TALK, _UTTERANCE, "rdf:value")),
    Rule("utterance with no text", _none(_TALK, _IN_A_CHAT, "rdf:value")),
    Rule("utterance with more than one speaker", _more_than_one(_TALK, _UTTERANCE, "sem:hasActor")),
    Rule("utterance in more than one chat", _more_than_one(_TALK, _UTTERANCE, "sem:subEventOf")),
    Rule("utterance in no chat", _none(_TALK, _UTTERANCE, "sem:subEventOf")),
    Rule("chat with more than one partner", _more_than_one(_TALK, _CHAT, "sem:hasActor")),
    Rule("chat with more than one start", _more_than_one(_TALK, _CHAT, "sem:hasBeginTimeStamp")),
    Rule("claim denoted by a mention that does not denote it", P + """SELECT DISTINCT ?x WHERE {
        GRAPH leolaniWorld:Claims { ?x gaf:denotedBy ?m }
        FILTER NOT EXISTS { GRAPH leolaniTalk:Perspectives { ?m gaf:denotes ?x } } }"""),
    Rule("mention of a claim the brain does not hold", P + """SELECT DISTINCT ?x WHERE {
        GRAPH leolaniTalk:Perspectives { ?x gaf:denotes ?c }
        FILTER NOT EXISTS { GRAPH leolaniWorld:Claims { ?c a gaf:Assertion } } }"""),
)


@dataclass(frozen=True)
class Problem:
    """One rule the brain breaks: how many things break it, and the first few of them."""

    rule: str
    count: int
    examples: tuple[str, ...]

    def line(self) -> str:
        shown = ", ".join(self.examples)
        more = f", and {self.count - len(self.examples)} more" if self.count > len(self.examples) else ""
        return f"{self.count} × {self.rule}: {shown}{more}"


def check(backend: Backend) -> list[Problem]:
    """Every rule the brain breaks (none for a consistent brain)."""
    problems = []
    for rule in RULES:
        rows = backend.select(rule.query)
        if rows:
            offenders = sorted({r["x"].value for r in rows if "x" in r})
            problems.append(Problem(rule.name, len(offenders), tuple(offenders[:SHOWN])))
    return problems

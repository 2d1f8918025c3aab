"""The brain's SPARQL, as fixed text.

Nothing from a person is ever formatted into these strings: values reach them only as bindings
(``?claim``, ``?s``, …) that the backend attaches with a VALUES clause of escaped terms.
"""

from brain_store.namespaces import LI, SELF_SOURCE, SPARQL_PREFIXES

P = SPARQL_PREFIXES

# One row per (mention, attribution value); the brain folds them into MentionInfo.
MENTION_FIELDS = """
    GRAPH leolaniTalk:Perspectives {
        ?m gaf:denotes ?claim ; grasp:wasAttributedTo ?src ; grasp:hasAttribution ?a ;
           prov:wasDerivedFrom ?sig .
        ?a rdf:value ?val .
        OPTIONAL { ?m itsrdf:taConfidence ?conf }
    }
    OPTIONAL { GRAPH leolaniTalk:Interactions {
        ?sig sem:hasTimeStamp ?time .
        OPTIONAL { ?sig rdf:value ?text }
        OPTIONAL { ?sig sem:subEventOf ?chat }
    } }
"""

# (SEPARATOR is written out, though " " is the default: Virtuoso 7 requires it.)
# One row per mention, its attribution values joined in ?vals: a row per value would decode every
# other field again for each (the cost of an answer is mostly decoding terms).
MENTIONS_OF_CLAIM = (
    P
    + "SELECT ?claim ?m ?src ?conf ?time ?text ?chat (GROUP_CONCAT(STR(?val); SEPARATOR=' ') AS ?vals) WHERE {"
    + MENTION_FIELDS
    + "} GROUP BY ?claim ?m ?src ?conf ?time ?text ?chat"
)

# The labels of the sources of claims' mentions: asked with MENTIONS_OF_CLAIM in one request to a
# remote store (`reading.mention_rows`), where the labels of the sources it names would be another.
SOURCE_LABELS_OF_CLAIM = P + """SELECT DISTINCT ?e ?l WHERE {
    GRAPH leolaniTalk:Perspectives { ?m gaf:denotes ?claim ; grasp:wasAttributedTo ?e }
    GRAPH leolaniWorld:Instances { ?e rdfs:label ?l } }"""

# The mentions of claims, by IRI alone: what a remote brain checks its digests against
# (`reading.mentions`).
MENTIONS_DENOTING = P + "SELECT ?claim ?m WHERE { GRAPH leolaniTalk:Perspectives { ?m gaf:denotes ?claim } }"

# The mention digests (see brain_store/digests.py): one quad each, the claim's subject, the claim
# and the JSON. Bound to claims: their mentions; bound to a subject: everything said about it.
DIGESTS = P + "SELECT ?claim ?d WHERE { GRAPH leolaniTalk:MentionDigests { ?s ?claim ?d } }"
DIGESTS_OF_CLAIM = DIGESTS_ABOUT = DIGESTS

CLAIM_TRIPLE = P + "SELECT ?claim ?s ?p ?o WHERE { GRAPH ?claim { ?s ?p ?o } }"

# The labels of entities and sources, fetched once for all the rows of an answer that show them.
LABELS = P + "SELECT ?e ?l WHERE { GRAPH leolaniWorld:Instances { ?e rdfs:label ?l } }"

# Claims matching a pattern; their mentions (MENTIONS_OF_CLAIM) and labels (LABELS) are fetched
# after: small queries plan far better than one join of everything.
# Every graph but the brain's fixed ones is a claim's; excluding those by name costs no lookup,
# where checking each graph is a gaf:Assertion costs one per claim.
NOT_A_CLAIM_GRAPH = """FILTER(?claim NOT IN (leolaniWorld:Ontology, leolaniWorld:Instances, leolaniWorld:Claims,
        leolaniTalk:Perspectives, leolaniTalk:Interactions, leolaniTalk:MentionDigests, leolaniTalk:LabelWords,
        leolaniTalk:Kinds))"""

MATCHING_CLAIMS = P + "SELECT ?claim ?s ?p ?o WHERE { GRAPH ?claim { ?s ?p ?o } " + NOT_A_CLAIM_GRAPH + " }"
# The first claims matching, in the store's order (`reading.answer_some`; %d: how many).
FIRST_MATCHING_CLAIMS = MATCHING_CLAIMS + " LIMIT %d"

# Whether a person (neither a sensor nor she herself: `namespaces.source_kind`) said anything of
# ?s, a mention as MENTION_FIELDS reads one: the first such mention answers it.
TOLD_BY_A_PERSON = P + "ASK { GRAPH ?claim { ?s ?p ?o } " + NOT_A_CLAIM_GRAPH + """
    GRAPH leolaniTalk:Perspectives {
        ?m gaf:denotes ?claim ; grasp:wasAttributedTo ?src ; grasp:hasAttribution ?a ; prov:wasDerivedFrom ?sig .
        ?a rdf:value ?val }
    FILTER (?src != <%s> && !STRSTARTS(STR(?src), "%s")) }""" % (SELF_SOURCE, LI)

# The claims of objects bound as a list, whatever their predicate (`reading.answer_naming`): a
# list for ?p too would bind every pair of the two.
CLAIMS_WITH_OBJECT = MATCHING_CLAIMS

# What a remote brain reads of the claims matching a pattern in the same request as the claims
# (`reading.answer`): their digests, their mentions' IRIs, and their entities' types and labels.
_MATCHING = "GRAPH ?claim { ?s ?p ?o } " + NOT_A_CLAIM_GRAPH
DIGESTS_OF_MATCHING = P + "SELECT ?claim ?d WHERE { " + _MATCHING + """
    GRAPH leolaniTalk:MentionDigests { ?s ?claim ?d } }"""
MENTIONS_OF_MATCHING = P + "SELECT ?claim ?m WHERE { " + _MATCHING + """
    GRAPH leolaniTalk:Perspectives { ?m gaf:denotes ?claim } }"""
# (The subject's and the object's as two queries, the pattern's ?s or ?o named ?e: a BIND in a
# UNION branch would not see the pattern's variables.)
_FACTS_OF_E = " GRAPH leolaniWorld:Instances { { ?e a ?t } UNION { ?e rdfs:label ?l } } }"
FACTS_OF_MATCHING_SUBJECT = (P + "SELECT DISTINCT ?e ?t ?l WHERE { GRAPH ?claim { ?e ?p ?o } "
                             + NOT_A_CLAIM_GRAPH + _FACTS_OF_E)
FACTS_OF_MATCHING_OBJECT = (P + "SELECT DISTINCT ?e ?t ?l WHERE { GRAPH ?claim { ?s ?p ?e } "
                            + NOT_A_CLAIM_GRAPH + _FACTS_OF_E)

# The claims one source mentioned; `Brain.told_by` then lists every mention of each.
CLAIMS_TOLD_BY = (
    P
    + """SELECT DISTINCT ?claim ?s ?p ?o WHERE {
    GRAPH leolaniTalk:Perspectives { ?m grasp:wasAttributedTo ?src ; gaf:denotes ?claim }
    GRAPH ?claim { ?s ?p ?o }
}"""
)

IS_INSTANCE = P + "ASK { GRAPH leolaniWorld:Instances { ?e a gaf:Instance } }"
# (?e's label, not its type: with the type bound, Oxigraph scans every instance before the values.)
HELD_ENTITIES = P + "SELECT DISTINCT ?e WHERE { GRAPH leolaniWorld:Instances { ?e rdfs:label ?l } }"

HAS_ONTOLOGY = P + "ASK { GRAPH leolaniWorld:Ontology { ?s ?p ?o } }"

ENTITY_CLASSES = P + "SELECT ?t WHERE { GRAPH leolaniWorld:Instances { ?e a ?t } }"
ENTITY_TYPES = P + "SELECT ?e ?t WHERE { GRAPH leolaniWorld:Instances { ?e a ?t } }"

# Types and labels of the entities a capture touches, in one query. A UNION, not an OPTIONAL:
# Oxigraph evaluates that OPTIONAL as a hash join over every label in the brain (30 ms at 10k).
ENTITY_FACTS = P + "SELECT ?e ?t ?l WHERE { GRAPH leolaniWorld:Instances { { ?e a ?t } UNION { ?e rdfs:label ?l } } }"

# ?p is bound to n2mu predicates, which only claim graphs hold: no need to check the graph.
SUBJECT_PREDICATES = P + "SELECT DISTINCT ?p WHERE { GRAPH ?claim { ?e ?p ?o } }"

# Others with the same predicate and object: how many, then a few of them with their sources.
# A popular place is shared by thousands; the thought carries the count and names only a few, so
# its cost does not grow with the brain.
# She is not one of the others (her own facts are not what people share).
OVERLAP_COUNT = P + "SELECT (COUNT(DISTINCT ?x) AS ?n) WHERE { GRAPH ?claim { ?x ?p ?o } FILTER(?x != ?s && ?x != leolaniWorld:leolani) }"

OVERLAPPING_CLAIMS = P + "SELECT ?claim ?x WHERE { GRAPH ?claim { ?x ?p ?o } FILTER(?x != ?s && ?x != leolaniWorld:leolani) } LIMIT 3"
# OVERLAPPING_CLAIMS (bound, put in for %s), each claim and its subject with what a remote brain
# reads to check the claim's digests (`reading.mentions`): its digests (?d), its mentions' IRIs
# (?m), its subject's types and labels (?t, ?l). Three reads: one OPTIONAL of the three graphs'
# UNION is evaluated over the whole graphs first (200 ms at 100k claims, against 0.1 ms each).
OVERLAPPING_WITH = [P + "SELECT ?claim ?x ?d WHERE { { %s } OPTIONAL { GRAPH leolaniTalk:MentionDigests { ?x ?claim ?d } } }",
                    P + "SELECT ?claim ?x ?m WHERE { { %s } OPTIONAL { GRAPH leolaniTalk:Perspectives { ?m gaf:denotes ?claim } } }",
                    P + """SELECT ?claim ?x ?t ?l WHERE { { %s } OPTIONAL { GRAPH leolaniWorld:Instances {
                        { ?x a ?t } UNION { ?x rdfs:label ?l } } } }"""]

SOURCE_MENTIONS = (
    P
    + """SELECT ?m ?claim ?val WHERE {
    GRAPH leolaniTalk:Perspectives {
        ?m grasp:wasAttributedTo ?src ; gaf:denotes ?claim ; grasp:hasAttribution ?a .
        ?a rdf:value ?val .
    }
}"""
)

# Other sources' stances on the claims this source made. Her own facts are not another source's
# word on a person (trust is what people's claims earn among people).
OTHERS_ON_SOURCE_CLAIMS = (
    P
    + """SELECT ?claim ?src2 ?val2 WHERE {
    GRAPH leolaniTalk:Perspectives {
        ?m grasp:wasAttributedTo ?src ; gaf:denotes ?claim .
        ?m2 gaf:denotes ?claim ; grasp:wasAttributedTo ?src2 ; grasp:hasAttribution ?a2 .
        ?a2 rdf:value ?val2 .
    }
    FILTER(?src2 != ?src && ?src2 != leolaniWorld:leolani)
}"""
)

IS_FRIEND = P + "ASK { GRAPH leolaniWorld:Instances { ?f a n2mu:friend } }"

FRIENDS = (
    P
    + """SELECT ?f ?l WHERE {
    GRAPH leolaniWorld:Instances { ?f a n2mu:friend . OPTIONAL { ?f rdfs:label ?l } }
}"""
)

# Perceived objects with every mention of every label claimed for them.
OBSERVED_OBJECTS = (
    P
    + """SELECT ?x ?l ?ll ?m ?src ?srcl ?val ?conf ?time WHERE {
    GRAPH leolaniWorld:Instances { ?x a n2mu:physical-object }
    GRAPH ?claim { ?x n2mu:be ?l }
    GRAPH leolaniTalk:Perspectives {
        ?m gaf:denotes ?claim ; grasp:wasAttributedTo ?src ; grasp:hasAttribution ?a ;
           prov:wasDerivedFrom ?sig .
        ?a rdf:value ?val .
        OPTIONAL { ?m itsrdf:taConfidence ?conf }
    }
    OPTIONAL { GRAPH leolaniTalk:Interactions { ?sig sem:hasTimeStamp ?time } }
    OPTIONAL { GRAPH leolaniWorld:Instances { ?l rdfs:label ?ll } }
    OPTIONAL { GRAPH leolaniWorld:Instances { ?src rdfs:label ?srcl } }
}"""
)

# How many chats the robot had with each partner.
CHAT_PARTNERS = (
    P
    + """SELECT ?f (COUNT(?c) AS ?n) WHERE {
    GRAPH leolaniTalk:Interactions { ?c a grasp:Chat ; sem:hasActor ?f }
} GROUP BY ?f"""
)

# When each chat with a person began (``?f`` bound): when the robot met them, talked to them last.
CHAT_TIMES_WITH = P + """SELECT ?c ?t WHERE {
    GRAPH leolaniTalk:Interactions { ?c a grasp:Chat ; sem:hasActor ?f ; sem:hasBeginTimeStamp ?t }
}"""

CHATS_WITH = P + "SELECT (COUNT(DISTINCT ?c) AS ?n) WHERE { GRAPH leolaniTalk:Interactions { ?c a grasp:Chat ; sem:hasActor ?f } }"


EXISTS_NODE = P + "ASK { GRAPH leolaniTalk:Interactions { ?x a ?t } }"

# Each ?x is typed once per graph and quads are a set, so counting rows counts things, without
# the memory and time of DISTINCT over a million claims.
CLAIM_COUNT = P + "SELECT (COUNT(?x) AS ?n) WHERE { GRAPH leolaniWorld:Claims { ?x a gaf:Assertion } }"

STATS = (
    P
    + """SELECT ?kind (COUNT(?x) AS ?n) WHERE {
    {
        GRAPH leolaniWorld:Claims { ?x a gaf:Assertion } BIND("claims" AS ?kind)
    } UNION {
        GRAPH leolaniTalk:Perspectives { ?x gaf:denotes ?c } BIND("mentions" AS ?kind)  # one claim each
    } UNION {
        GRAPH leolaniWorld:Instances { ?x a n2mu:person } FILTER(STRSTARTS(STR(?x), STR(leolaniWorld:)))
        BIND("people" AS ?kind)
    } UNION {
        GRAPH leolaniWorld:Instances { ?x a n2mu:friend } BIND("friends" AS ?kind)
    } UNION {
        GRAPH leolaniTalk:Interactions { ?x a grasp:Chat } BIND("chats" AS ?kind)
    } UNION {
        GRAPH leolaniTalk:Interactions { ?x a grasp:Signal } BIND("observations" AS ?kind)
    } UNION {
        GRAPH leolaniWorld:Instances { ?x a grasp:Source } FILTER(?x != leolaniWorld:leolani)  # herself
        BIND("sources" AS ?kind)
    }
} GROUP BY ?kind"""
)

"""The ontology's relations by rdfs:subPropertyOf: the predicates below one, and the class of a
predicate's subject or object as the nearest broader predicate declares it."""

from brain_store.ontology import load_ontology


def test_a_relation_reaches_the_relations_below_it():
    ontology = load_ontology()
    assert ontology.subproperties("child") == {"child", "son", "daughter"}
    assert {"love", "enjoy"} <= ontology.subproperties("like")
    assert ontology.subproperties("no-such-relation") == frozenset()


def test_a_relation_without_its_own_domain_has_its_broader_relations():
    ontology = load_ontology()
    assert ontology.slot_class("wife", "subject") == "person" == ontology.slot_class("wife", "object")
    assert ontology.slot_class("work-as", "subject") == "person"
    assert ontology.slot_class("love", "object") == "thing"
    assert ontology.slot_class("no-such-relation") is None

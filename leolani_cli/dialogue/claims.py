"""Between the grammar's triples and the brain's claims: entities in, English clauses out.

`ClaimVoice` is what the controller, the answerer and the reactions share: it turns a parsed
triple element into the brain's `Entity` (names keep their capitals) and a claim from the brain
into an English clause relative to who listens. It asks the brain only what kind of thing a
label names (a kind is said in the plural, a name capitalised).
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import replace

from brain_store.model import Entity

from leolani_cli.dialogue import language
from leolani_cli.language import morphology
from leolani_cli.dialogue.people import People
from leolani_cli.language.tokens import POSSESSIVE

# The robot's own label in the brain, the grammar's context and the phrasing.
ROBOT = "leolani"
# Classes whose members English names in the plural as a kind ("rabbits bite").
KIND_CLASSES = frozenset({"animal", "object", "movie", "food"})
# Types whose members are names: capitalised as written.
PROPER_TYPES = frozenset({"person", "location", "country", "city", "organization", "organisation"})


def written_as_name(label: str, texts: Sequence[str]) -> bool:
    """Whether some text writes the label's words capitalised, not where a sentence starts unless
    English knows no such words ("Imani told me that Kofi plays chess", "Bram can sing": Kofi and
    Bram are names, though the brain knows no more of them)."""
    words = [w.casefold() for w in label.split()]
    if not words:
        return False
    for text in texts:
        raw = text.split()
        tokens = [t.strip(".,!?;:\"()") for t in raw]
        for i in range(0, len(tokens) - len(words) + 1):
            span = tokens[i:i + len(words)]
            if [t.casefold() for t in span] != words or not all(t[:1].isupper() for t in span):
                continue
            # where a sentence starts, only words English does not know ("Bram can sing", not "Cats")
            if i == 0 or raw[i - 1].endswith((".", "!", "?")):
                if all(t.isalpha() and not morphology.is_known(t.casefold()) for t in span):
                    return True
                continue
            return True
    return False


_WORD = re.compile(r"[^\W\d_]+")


def as_written(text: str, written: Sequence[str]) -> str:
    """The text with each word its sources wrote with a capital past its first letter in that
    case ("IBM", "VU", "McKenzie": the brain's labels keep no case); not from a text written all
    in capitals (shouting keeps no name's case)."""
    forms: dict[str, str] = {}
    for said in written:
        words = _WORD.findall(said)
        if not words or sum(w.isupper() and len(w) > 1 for w in words) * 2 > len(words):
            continue
        for w in words:
            if len(w) > 1 and any(c.isupper() for c in w[1:]):
                forms.setdefault(w.casefold(), w)
    if not forms:
        return text
    return _WORD.sub(lambda m: forms.get(m.group().casefold(), m.group()), text)


class ClaimVoice:
    """Entities for the brain and claims as English.

    Args:
        brain: the brain the labels are looked up in.
        speech: the phrasing.
        people: the people the dialogue knows by name.
    """

    def __init__(self, brain, speech: language.Speech, people: People) -> None:
        self.brain = brain
        self.speech = speech
        self.people = people
        self._classes: dict[str, frozenset[str]] = {}  # read ahead for the claims about to be said

    def read_classes(self, labels) -> None:
        """Reads the classes of the entities about to be said, in one read, for `is_kind` and
        `is_proper` (each would ask for its label's own); kept until `forget`."""
        wanted = [label for label in dict.fromkeys(labels) if label and label not in self._classes]
        if wanted:
            self._classes.update(self.brain.entity_classes_of(wanted))
            # whether those `is_proper` will ask of are friends, together (one request of a
            # remote brain in a turn, not one each; nothing is asked of an embedded one)
            asked = [label for label in wanted if not (self._classes[label] & PROPER_TYPES and not self._common_phrase(label))]
            if len(asked) > 1:
                self.brain.read_friends_ahead(asked, asked)

    def forget(self) -> None:
        """Drops what `read_classes` read (a new event may change what the brain holds)."""
        self._classes.clear()

    def _entity_classes(self, label: str) -> frozenset[str]:
        known = self._classes.get(label)
        return known if known is not None else self.brain.entity_classes(label)

    @staticmethod
    def looks_up(element) -> bool:
        """Whether `entity` looks the element's label up among the people known (it names something)."""
        return element.label != "" and element.text != ""

    def entity(self, element) -> Entity:
        """The brain entity for a triple element: names and places keep their words and capitals."""
        types = tuple(t for t in element.types if t)
        if not self.looks_up(element):
            return Entity(language.NO_OBJECT)
        known = self.people.known_name(element.label)
        if known or "person" in types:
            return Entity(known or language.display_label(element.label, True), types)
        if set(types) & PROPER_TYPES:
            return Entity(language.display_label(element.text, True), types)
        return Entity(element.label, types)

    def typed(self, triple):
        """The triple with its people typed as people by what it says of them: the subject of a
        predicate whose ontology domain is a person (work-as, a family relation by its broader
        relation), its object by the range or a relational noun naming a person ("my best friend
        is Leo") ("Tomas works as a baker": Tomas is someone "his" may stand for), and the subject
        of "is a" a kind of person ("Eva is a painter")."""
        ontology = self.brain.ontology
        subject, obj = triple.subject, triple.object
        if "person" not in subject.types and subject.label and not subject.types and (
                ontology.slot_class(triple.predicate, "subject") == "person"
                or triple.predicate == "be" and self._names_a_person_kind(obj.label)):
            subject = replace(subject, types=(*subject.types, "person"))
        if "person" not in obj.types and obj.label and not obj.types \
                and (ontology.slot_class(triple.predicate, "object") == "person" or self._person_relation(triple.predicate)):
            obj = replace(obj, types=(*obj.types, "person"))
        return triple if (subject, obj) == (triple.subject, triple.object) else replace(triple, subject=subject, object=obj)

    def _person_relation(self, predicate: str) -> bool:
        """A relational noun naming a person ("best-friend", "neighbour"): whom it relates is one."""
        from leolani_cli.lexicon.kinds import noun_is_a

        return predicate in self.speech.grammar.words["relational_nouns"] \
            and noun_is_a(predicate.split("-")[-1], "person", first_sense=True)

    @staticmethod
    def _names_a_person_kind(label: str) -> bool:
        from leolani_cli.lexicon.kinds import noun_is_a

        words = label.split()
        return len(words) >= 1 and POSSESSIVE not in label and words[-1].isalpha() \
            and noun_is_a(words[-1].casefold(), "person", first_sense=True)

    def label(self, element) -> str | None:
        """The entity label of a triple element, None for the asked one."""
        return None if element.asked else self.entity(element).label

    def is_kind(self, label: str) -> bool:
        """True for labels that name a kind of thing ("rabbit"), which English says in the plural;
        not for one someone has ("Lenka's dog", "your dog" is one dog)."""
        if POSSESSIVE in label:
            return False
        words = label.split()
        head = words[-1].casefold() if words else ""
        ontology = self.brain.ontology
        classes = (self._entity_classes(label) | ontology.ancestors(label.replace(" ", "-").casefold())
                   | ontology.ancestors(head))
        return bool(classes & KIND_CLASSES) and "person" not in classes

    @staticmethod
    def is_mass(label: str) -> bool:
        """True for a substance ("meat", "snow"), which English leaves bare in the singular:
        WordNet files its first sense under matter."""
        from leolani_cli.lexicon.kinds import noun_is_a

        words = label.casefold().split()
        return bool(words) and noun_is_a(words[-1], "matter", first_sense=True)

    def is_proper(self, label: str) -> bool:
        """True for names of people and places: of a class of them, and not a phrase of common
        English words ("physics at the university", "the hospital" are places, not names; a
        name written as one is still one: `written_as_name`)."""
        if self._entity_classes(label) & PROPER_TYPES and not self._common_phrase(label):
            return True
        return self.brain.is_friend(label)  # (asked last: on a remote brain it is a request)

    def _common_phrase(self, label: str) -> bool:
        words = self.speech.grammar.words
        function = words["prepositions"] | words["determiners"] | words["drop_articles"] | words["kept_articles"]
        tokens = label.casefold().replace("-", " ").split()
        return bool(tokens) and morphology.can_be_noun(tokens[-1]) and morphology.is_known(tokens[-1]) \
            and all(t in function or morphology.is_known(t) for t in tokens)

    def is_person(self, entity: Entity) -> bool:
        """A person: typed so, a friend, or someone's relative ("Sofia's boyfriend", whom "he"
        then stands for)."""
        return "person" in entity.types or self._relative(entity.label) or self.brain.is_friend(entity.label)

    def _relative(self, label: str) -> bool:
        from leolani_cli.lexicon.kinds import noun_is_a

        owner, mark, noun = label.rpartition(POSSESSIVE + " ")
        noun = "-".join(noun.split())
        words = self.speech.grammar.words
        return bool(mark and owner) and noun in words["relational_nouns"] and noun_is_a(noun.split("-")[-1], "person", first_sense=True)

    def clause(self, subject: str, predicate: str, obj: str, negative: bool = False,
               listener: str | None = None, said: str | None = None, past: bool = False,
               perfect: bool = False, written: Sequence[str] = (), progressive: bool = False) -> str:
        """A claim as an English clause relative to the listener ("you") and the robot ("I"); only
        names are capitalised (a template says where it starts a sentence). ``said``: the object
        as its source said it ("a taxi"), see `matching.object_as_said`; ``written``: what its
        sources said, where a name the brain knows nothing else of is written as one; ``progressive``:
        said with "be" and its "-ing" ("your mother is visiting you"), see `matching.progressive_as_said`."""
        if self.is_relation(predicate) and obj and obj != language.NO_OBJECT:
            # A relation named by a noun (the ontology's family and work relations): "Radek is
            # Pavel's colleague", "Pua is your sister" (not "Pavel colleagues Radek").
            subject, predicate, obj = obj, "", f"{subject}{POSSESSIVE} {predicate}"
            said, past, perfect, progressive = None, False, False, False
        owner_is_subject = bool(subject) and obj.casefold().startswith(f"{subject}{POSSESSIVE} ".casefold()) \
            and (not listener or subject.casefold() != listener.casefold()) and subject.casefold() != ROBOT
        proper = self._proper(written)
        text = as_written(self.speech.clause(subject, predicate, obj, negative=negative, listener=listener, robot=ROBOT,
                                             kind=self.is_kind, proper=proper, said=said, past=past, mass=self.is_mass,
                                             perfect=perfect, progressive=progressive and not past,
                                             said_subject=self._written_subject(subject, written)),
                          written)
        return self._own_possessive(text, subject, obj, written) if owner_is_subject else text

    def _own_possessive(self, text: str, subject: str, obj: str, written: Sequence[str]) -> str:
        """ "Brannock walks his dog", not "Brannock walks Brannock's dog": what the subject owns
        is said with the possessive of its gender, or the one its source said it with."""
        grammar = self.speech.grammar
        determiners = grammar.words["possessive_determiners"]
        gender = self.people.gender(subject)
        pronoun = next((p for p in sorted(grammar.possessives.get(gender or "", ())) if p in determiners), None)
        if pronoun is None:
            noun = obj.split()[-1].casefold()
            said = [w.casefold() for text_ in written for w in _WORD.findall(text_)]
            pronoun = next((said[i] for i in range(len(said) - 1) if said[i + 1] == noun and said[i] in determiners
                            and grammar.possessive_kind(said[i]) in ("male", "female", "plural")
                            and said[i] not in grammar.words["first_person_plural"]), None)
        if pronoun is None:
            return text
        owned = f"{subject}{POSSESSIVE} ".casefold()
        at = text.casefold().rfind(owned)
        return text if at <= 0 else text[:at] + pronoun + " " + text[at + len(owned):]

    def source_as_heard(self, source: str, listener: str | None) -> str:
        """A source as the listener hears it: their own relative as theirs ("your brother", not
        "Yuki's brother"), anyone else as named."""
        owner, mark, relation = source.rpartition(POSSESSIVE + " ")
        if mark and listener and owner.casefold() == listener.casefold():
            return f"{self.speech.grammar.dialogue_words['speech']['listener_possessive']} {relation.lower()}"
        return source

    def modal_clause(self, subject: str, modal: str, predicate: str, obj: str, negative: bool = False,
                     listener: str | None = None, said: str | None = None, written: Sequence[str] = ()) -> str:
        """A claim with its modal ("Kiwi can talk"), its names as written."""
        return as_written(self.speech.modal_clause(subject, modal, predicate, obj, listener=listener, robot=ROBOT,
                                                   kind=self.is_kind, proper=self._proper(written), said=said,
                                                   negative=negative), written)

    @staticmethod
    def _written_subject(subject: str, written: Sequence[str]) -> str | None:
        """The subject as its source wrote it when the writing keeps a case the label lost ("The
        CLTL lab made me": "the CLTL lab", not "cltl lab"); None when it keeps none."""
        from leolani_cli.dialogue.matching import object_as_said

        if not written or not subject or POSSESSIVE in subject:
            return None
        as_written = object_as_said(subject, list(written))
        if not as_written or as_written.split()[-1].casefold() != subject.split()[-1].casefold():
            return None  # another number of it ("cats" for "cat"): the label's own form
        words = as_written.split()
        # a capital past the first letter of a word (an acronym): what the label's display loses
        return as_written if any(any(c.isupper() for c in w[1:]) for w in words) else None

    def attribute_values(self, subject: str, predicate: str, values: Sequence[str], listener: str | None = None,
                         written: Sequence[str] = ()) -> str:
        """An attribute with several values as one clause ("your children's names are Lotte and Finn")."""
        return self.speech.attribute_values(subject, predicate, values, listener=listener, robot=ROBOT,
                                            proper=self._proper(written))

    def _proper(self, written: Sequence[str]):
        """`is_proper`, and a name its sources wrote as one (``written``)."""
        if not written:
            return self.is_proper
        return lambda label: self.is_proper(label) or written_as_name(label, written)

    def is_relation(self, predicate: str) -> bool:
        """True for a predicate the ontology files under a broader relation of people (sister
        under family relation, colleague under work relation): English names it with a noun."""
        ontology = self.brain.ontology
        info = ontology.predicate(predicate) if predicate and "-" not in predicate else None
        seen = set()
        while info is not None and info.parent and info.parent not in seen:
            seen.add(info.parent)
            info = ontology.predicate(info.parent)
            if info is not None and info.domain == "person" and info.range == "person":
                return True  # a relation between people (love, under like, is not one)
        return False

    def embedded_question(self, wh: str | None, subject: str | None, predicate: str, obj: str | None,
                          listener: str | None = None, past: bool = False, said: str | None = None,
                          written: Sequence[str] = ()) -> str:
        """A question as a clause ("where you work", "who likes cats", "whether cats bite"); None
        for the asked subject or object; ``written``: the question's words, whose names keep their
        capitals ("whether your child is Bob")."""
        return as_written(self.speech.embedded_question(wh, subject, predicate, obj, listener=listener, robot=ROBOT,
                                                        kind=self.is_kind, proper=self._proper(written), past=past,
                                                        said=said), written)

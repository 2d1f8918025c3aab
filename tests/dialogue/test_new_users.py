"""Conversations as new users have them (session 9): relatives counted through the ontology's
relations, feelings towards things, people by what they do, her own facts as written."""

from __future__ import annotations

import pytest


# --- relatives: a son is a child (the ontology's sub-properties) -------------------------------

def test_a_son_named_in_passing_is_counted_as_a_child(talk):
    [_, count] = talk("We have a son named Ilias.", "How many children do I have?")
    assert count == ["You have one child: Ilias."]


def test_a_son_and_a_daughter_are_two_children(talk):
    [_, _, count] = talk("I have a daughter called Wren.", "I have a son called Ilias.", "How many children do I have?")
    assert count == ["You have two children: Ilias and Wren."] or count == ["You have two children: Wren and Ilias."]


def test_having_a_son_answers_whether_one_has_a_son(talk):
    [_, yes] = talk("I have a son called Ilias.", "Do I have a son?")
    assert yes[0].startswith("Yes")


def test_a_son_is_not_a_daughter_nor_a_pet(talk):
    [_, daughters, dogs] = talk("I have a son called Ilias.", "How many daughters do I have?", "How many dogs do I have?")
    assert daughters == ["As far as I know, you do not have daughters."]
    assert dogs == ["As far as I know, you do not have dogs."]


# --- a feeling towards a thing ----------------------------------------------------------------

@pytest.mark.parametrize("line, reply", [
    ("I am scared of wasps.", "that you are scared of wasps."),
    ("I am terrified of the dark.", "that you are terrified of the dark."),
    ("I hate traffic jams.", "that you hate traffic jams."),
    ("I am angry with my neighbour.", "that you are angry with your neighbour."),
])
def test_a_strong_bad_feeling_towards_a_thing_is_met_with_sympathy(talk, line, reply):
    [[said]] = talk(line)
    assert said.startswith("I am sorry") and said.endswith(reply)


@pytest.mark.parametrize("line, reply", [
    ("I love my parrot.", "that you love your parrot."),
    ("I adore my grandmother.", "that you adore your grandmother."),
    ("I am crazy about chess.", "that you are crazy about chess."),
])
def test_a_strong_good_feeling_towards_a_thing_is_met_gladly(talk, line, reply):
    [[said]] = talk(line)
    assert said.endswith(reply) and not said.startswith("I am sorry")


@pytest.mark.parametrize("line", ["I like chess.", "I am fond of chess.", "I do not love my job.",
                                  "I think I love chess.", "I work at the harbour."])
def test_a_mild_denied_or_unsure_feeling_and_any_other_claim_she_only_listens_to(talk, line):
    assert talk(line) == [[]]


def test_anothers_feeling_is_no_feeling_of_the_speaker(talk):
    [said] = talk("My brother Tim hates snow.")
    assert not any("sorry" in line for line in said)


def test_a_worry_about_a_thing_is_stored_as_a_feeling_and_found(talk):
    [_, found] = talk("I am worried about my exam.", "What am I worried about?")
    assert found == ["You are worried about your exam, you said."]


# --- people by what is said of them -------------------------------------------------------------

@pytest.mark.parametrize("first", ["Brannock works as a welder.", "Brannock works for a shipyard.",
                                   "Brannock is a welder.", "Brannock studies at the academy."])
def test_someone_said_to_work_or_be_a_kind_of_person_is_whom_his_stands_for(talk, first):
    [_, told, asked] = talk(first, "His wife is Saoirse.", "Who is Brannock's wife?")
    assert told == ["You told me that Saoirse is Brannock's wife."]
    assert asked == ["Saoirse is Brannock's wife, Noa said."]


def test_a_relative_is_a_person_she_may_then_stand_for(talk):
    [_, _, told] = talk("Brannock's wife is Saoirse.", "Saoirse is a painter.", "She paints harbours.")
    assert told == ["You told me that Saoirse paints harbours."]


def test_a_thing_said_to_be_something_is_no_person(talk):
    [_, _, told] = talk("My brother Cian lives in Cork.", "The boat is a wreck.", "He sails.")
    assert told == ["You told me that Cian sails."]


@pytest.mark.parametrize("name", ["Peter", "Grace"])
def test_a_name_that_is_also_an_english_word_opens_a_statement(talk, name):
    [told, asked] = talk(f"{name} works as a baker.", f"What does {name} do?")
    assert told == [f"You told me that {name} works as a baker."]
    assert asked == [f"{name} works as a baker, Noa said."]


# --- names said in the case they were written --------------------------------------------------

def test_her_own_maker_is_said_as_her_facts_write_it(talk):
    [made] = talk("Who made you?")
    assert made == ["The CLTL lab made me."]


def test_an_acronym_keeps_its_capitals_where_she_says_it_back(talk):
    [told, asked] = talk("My cousin works at KPMG.", "Where does my cousin work?")
    assert told == ["You told me that your cousin works at KPMG."]
    assert asked == ["Your cousin works at KPMG, you said."]


def test_words_shouted_in_capitals_are_said_in_her_own_case(talk):
    [_, asked] = talk("MY COUSIN WORKS AT THE HARBOUR.", "Where does my cousin work?")
    assert asked[0].casefold() == "your cousin works at the harbour, you said." and "HARBOUR" not in asked[0]


# --- how long is no object --------------------------------------------------------------------

def test_how_long_one_has_been_married_leaves_one_married(talk):
    [told, asked] = talk("I have been married for twelve years.", "Am I married?")
    assert told == []
    assert "married" in asked[0] and "year" not in asked[0] and "know" not in asked[0]


def test_how_long_one_has_lived_somewhere_leaves_where(talk):
    [_, asked] = talk("I have lived in Tromsø for three years.", "Where do I live?")
    assert asked == ["You have lived in Tromsø, you said."]


def test_how_long_one_has_been_something_leaves_what(talk):
    [told, _] = talk("My uncle has been a ferryman for 20 years.", "What does my uncle do?")
    assert told == ["You told me that your uncle is a ferryman."]


def test_named_sisters_counted_with_their_number_are_that_many(talk):
    [_, count] = talk("I have two sisters, Lea and Mia.", "How many sisters do I have?")
    assert count == ["You have two sisters, you said."]


# --- relatives named together, asked for together -------------------------------------------

def test_a_son_and_a_daughter_named_in_one_breath_are_both_the_speakers(talk):
    [told, children] = talk("I have a son named Ilias and a daughter named Wren.", "Who are my children?")
    assert told == ["You told me that your son's name is Ilias.", "You told me that your daughter's name is Wren."]
    assert sorted(children) == ["Ilias is your son, you said.", "Wren is your daughter, you said."]


def test_relatives_unknown_are_asked_about_in_the_plural(talk):
    [parents, sister] = talk("Who are my parents?", "Who is my sister?")
    assert parents == ["I don't know who your parents are."]
    assert sister == ["I don't know who your sister is."]


# --- people by name, ages as people say them ---------------------------------------------------

def test_a_best_friend_named_with_a_word_wordnet_knows_is_a_name(talk):
    [_, _, _, dog, friend] = talk("My best friend is Leo.", "Leo has a dog.", "His dog is called Bolt.",
                                  "What is the name of Leo's dog?", "Who is my best friend?")
    assert dog == ["Leo's dog's name is Bolt, Noa said."]
    assert friend == ["Your best friend is Leo, you said."]


def test_a_nationality_written_with_a_capital_still_describes(talk):
    [_, asked] = talk("My boyfriend is German.", "Who is my boyfriend?")
    assert asked == ["I don't know who your boyfriend is."]


def test_an_age_is_said_in_years_and_asked_about_by_its_number(talk):
    [_, how_old, yes, no, one] = talk("My grandmother is 90.", "How old is my grandmother?", "Is my grandmother 90?",
                                      "Is my grandmother 85?", "How old am I?")
    assert how_old == ["Your grandmother is 90 years old, you said."]
    assert yes == ["Yes, your grandmother is 90 years old, you said."]
    assert no[0].startswith("No, your grandmother is 90 years old")
    [_, dog] = talk("My dog is one year old.", "How old is my dog?")
    assert dog == ["Your dog is 1 year old, you said."]


# --- what one likes is not what one does not -----------------------------------------------------

def test_what_one_likes_leaves_out_what_one_does_not(talk):
    [_, _, liked, disliked] = talk("I like olives.", "I do not like celery.", "What do I like?", "What do I not like?")
    assert liked == ["You like olives, you said."]
    assert disliked == ["You do not like celery, you said."]


def test_what_one_likes_with_only_a_dislike_known_says_the_dislike(talk):
    [_, liked] = talk("I do not like celery.", "What do I like?")
    assert liked == ["You do not like celery, you said."]


# --- what someone can do is said with "can" ---------------------------------------------------

def test_what_someone_can_do_is_answered_yes_with_can(talk):
    [_, yes] = talk("Pirkko can juggle.", "Can Pirkko juggle?")
    assert yes == ["Yes, Pirkko can juggle, Noa said."]


def test_what_someone_cannot_do_is_answered_no_without_an_understood_object(talk):
    [_, no] = talk("Pirkko cannot drive.", "Can Pirkko drive?")
    assert no == ["No, Pirkko can not drive, Noa said."]


def test_what_someone_does_is_said_without_a_modal(talk):
    [_, yes] = talk("Pirkko juggles.", "Does Pirkko juggle?")
    assert yes == ["Yes, Pirkko juggles, Noa said."]


def test_a_name_english_knows_keeps_its_capital_in_an_unknown(talk):
    [unknown] = talk("Can Kiwi swim?")
    assert unknown == ["I don't know whether Kiwi can swim."]


# --- names of relatives and pets ---------------------------------------------------------------

def test_the_name_of_a_relative_named_in_passing_is_whom_the_relation_holds(talk):
    [_, name, of] = talk("My sister Oona is a pilot.", "What is my sister's name?", "What is the name of my sister?")
    assert name == of == ["Oona is your sister, you said."]


def test_what_a_pet_is_called_asks_its_name(talk):
    [_, called] = talk("I have a parrot called Pipo.", "What is my parrot called?")
    assert called == ["Your parrot's name is Pipo, you said."]


def test_the_name_of_a_relative_unknown_is_asked_about_as_the_listeners(talk):
    [unknown] = talk("What is my brother's name?")
    assert unknown == ["I don't know what your brother's name is."]


def test_a_fear_is_found_whichever_word_said_it(talk):
    [_, _, fears] = talk("I am scared of wasps.", "I am afraid of the dark.", "What am I afraid of?")
    assert sorted(fears) == ["You are afraid of the dark, you said.", "You are scared of wasps, you said."]


def test_a_fear_is_not_a_fondness(talk):
    [_, _, fond] = talk("I am scared of wasps.", "I am fond of jazz.", "What am I fond of?")
    assert fond == ["You are fond of jazz, you said."]


def test_what_she_was_told_is_said_back_as_it_was_said(talk):
    [_, _, _, told] = talk("I have a hamster.", "I moved to Tromsø in 2019.", "I live in Tromsø.",
                           "What do you know about me?")
    assert "You told me that you have a hamster." in told
    assert "You told me that you moved to Tromsø." in told
    assert "You told me that you live in Tromsø." in told


def test_an_age_not_known_is_said_not_known_as_an_age(talk):
    [_, daughter, me, moon] = talk("My daughter is called Ilse.", "How old is my daughter?", "How old am I?",
                                   "How old is the moon?")
    assert daughter == ["I don't know how old your daughter is."]
    assert me == ["I don't know how old you are."]
    assert moon[0].startswith("Sorry")  # of no one she knows of


# --- where one studies, who someone is --------------------------------------------------------

def test_what_and_where_one_studies_are_two_answers(talk):
    [_, where, what] = talk("I study geology at Utrecht University.", "Where do I study?", "What do I study?")
    assert where == ["You study at Utrecht University, you said."]
    assert what == ["You study geology, you said."]


def test_where_one_goes_without_a_place_particle_is_still_answered(talk):
    [_, where] = talk("I go home.", "Where do I go?")
    assert where == ["You go home, you said."]


def test_what_she_knows_about_someone_starts_with_who_they_are_to_others(talk):
    [_, _, about] = talk("Karl's wife is called Greta.", "Greta bakes bread.", "What do you know about Greta?")
    assert len(about) == 2 and about[0].startswith("Greta is Karl's wife") and about[1] == "Greta bakes bread, Noa said."


def test_a_name_that_is_also_a_word_is_no_kind_in_a_question(talk):
    [_, asked, kind] = talk("I have a son named Ilias.", "Is Bob my child?", "Is my son a cat?")
    assert asked == ["I don't know whether your child is Bob."]
    assert kind == ["No, your son is not a cat."]


def test_the_listeners_own_relative_as_a_source_is_theirs(talk):
    [_, said, who] = talk("My brother Cian sails.", "My brother says that Cian is brave.", "Who told you that Cian is brave?")
    assert said == ["So your brother says that Cian is brave."]
    assert who == ["Your brother told me that Cian is brave."]


def test_a_pets_name_that_is_also_an_adjective_is_its_name(talk):
    [_, _, name] = talk("I have a rabbit.", "Its name is Fluffy.", "What is the name of my rabbit?")
    assert name == ["Your rabbit's name is Fluffy, you said."]


def test_a_relative_named_is_said_back_once(talk):
    [told] = talk("Karl's wife is called Greta.")
    assert told == ["You told me that Greta is Karl's wife."]


def test_the_speakers_own_relative_named_is_still_said_back(talk):
    [told] = talk("My husband is called Jorge.")
    assert told == ["You told me that your husband's name is Jorge."]


def test_an_age_said_as_a_bare_number_word_is_an_age(talk):
    [told, asked] = talk("My son Ilias is ten.", "How old is Ilias?")
    assert told == ["You told me that Ilias is 10 years old."]
    assert asked == ["Ilias is 10 years old, Noa said."]


def test_an_adjective_with_its_object_takes_no_article(talk):
    [_, told] = talk("My son Ilias sails.", "He is very good at chess.")
    assert told == ["You told me that Ilias is good at chess."]

"""Conversations as new users have them, again (session 9, second pass): groups that "they" and
"their" stand for, a relative and its name as one, counted and named relatives together, numbers
in words, when and how a thing is done, who bears a name."""

from __future__ import annotations

import pytest


# --- numbers in words, any size ----------------------------------------------------------------

@pytest.mark.parametrize("line, told, asked", [
    ("Brannock is sixty.", "Brannock is 60 years old.", "Brannock is 60 years old, Noa said."),
    ("Brannock is eighty-four years old.", "Brannock is 84 years old.", "Brannock is 84 years old, Noa said."),
])
def test_an_age_in_words_above_twelve_is_an_age(talk, line, told, asked):
    [said_back, how_old] = talk(line, "How old is Brannock?")
    assert said_back == [f"You told me that {told}"]
    assert how_old == [asked]


# --- who bears a name ---------------------------------------------------------------------------

@pytest.mark.parametrize("question", ["Who is called Pipkin?", "Who is named Pipkin?"])
def test_who_bears_a_name_is_asked_of_the_name(talk, question):
    [_, asked] = talk("My parrot is called Pipkin.", question)
    assert asked == ["Your parrot's name is Pipkin, you said."]


def test_a_name_nobody_bears_is_said_unknown_as_a_name(talk):
    [asked] = talk("Who is called Pipkin?")
    assert asked == ["I don't know who is called Pipkin."]


def test_what_a_relative_is_called_still_asks_its_name(talk):
    [_, asked] = talk("My parrot is called Pipkin.", "What is my parrot called?")
    assert asked == ["Your parrot's name is Pipkin, you said."]


# --- when a thing is done, and that it is going on ------------------------------------------------

@pytest.mark.parametrize("told, asked, answer", [
    ("Brannock fixes nets every Sunday.", "When does Brannock fix nets?", "Brannock fixes nets every Sunday, Noa said."),
    ("Brannock sails on Mondays.", "When does Brannock sail?", "Brannock sails on Mondays, Noa said."),
    ("In the morning Brannock walks his dog.", "When does Brannock walk his dog?",
     "Brannock walks his dog in the morning, Noa said."),
])
def test_when_a_thing_is_done_is_said_with_the_time_its_source_gave(talk, told, asked, answer):
    [_, said_back] = talk(told, asked)
    assert said_back == [answer]


def test_a_time_true_only_of_the_day_it_was_said_is_not_said_again(talk):
    [_, asked] = talk("Brannock met Saoirse yesterday.", "When did Brannock meet Saoirse?")
    assert asked == ["Brannock met Saoirse, Noa said."]


def test_a_date_that_is_the_claims_object_is_said_once(talk):
    [_, asked] = talk("I was born in 1987.", "When was I born?")
    assert asked == ["You were born in 1987, you said."]


def test_the_time_is_said_only_when_asked_for(talk):
    [_, what] = talk("Brannock fixes nets every Sunday.", "What does Brannock fix?")
    assert what == ["Brannock fixes nets, Noa said."]


@pytest.mark.parametrize("line, told, question, answer", [
    ("My mother is visiting us.", "your mother is visiting you", "Who is visiting me?",
     "Your mother is visiting you, you said."),
    ("Brannock is living in Cork.", "Brannock is living in Cork", "Where does Brannock live?",
     "Brannock is living in Cork, Noa said."),
])
def test_what_is_going_on_keeps_its_progressive(talk, line, told, question, answer):
    [said_back, asked] = talk(line, question)
    assert said_back == [f"You told me that {told}."]
    assert asked == [answer]


def test_a_verb_said_simply_stays_simple_and_a_gerund_object_is_no_progressive(talk):
    [lives, likes] = talk("Brannock lives in Cork.", "My sister likes dancing.")
    assert lives == ["You told me that Brannock lives in Cork."]
    assert likes == ["You told me that your sister likes dancing."]


# --- "his" and "her" after the verb stand first for its subject ----------------------------------

@pytest.mark.parametrize("line, question, answer", [
    ("Brannock walks his dog.", "What does Brannock walk?", "Brannock walks his dog, Noa said."),
    ("My brother washes his car.", "What does my brother wash?", "Your brother washes his car, you said."),
])
def test_a_possessive_after_the_verb_is_its_subjects_own(talk, line, question, answer):
    [_, _, asked] = talk("Saoirse is a painter.", line, question)
    assert asked == [answer]



# --- "they" and "their": a counted group just mentioned ------------------------------------------

def test_their_names_after_counted_relatives_name_them(talk):
    [_, told, who, count] = talk("We have two daughters.", "Their names are Wren and Isla.", "Who are my daughters?",
                                 "How many children do I have?")
    assert not any("Their" in line for line in told)
    assert who == ["Your daughters are Wren and Isla, you said."]
    assert count == ["You have two children: Isla and Wren."]


def test_they_after_counted_relatives_named_are_each_of_them(talk):
    [_, _, told] = talk("I have two sons.", "Their names are Ilias and Tiago.", "They live in Porto.")
    assert sorted(told) == ["You told me that Ilias lives in Porto.", "You told me that Tiago lives in Porto."]


def test_their_after_people_named_together_is_no_counted_group(talk):
    [_, _, told] = talk("I have two sons.", "Ilias and Tiago are my colleagues.", "Their office is in Porto.")
    assert not any("sons" in line for line in told)


def test_one_counted_relative_is_no_group(talk):
    [_, told] = talk("I have one sister.", "Their names are Wren and Isla.")
    assert not any("sister" in line for line in told)


# --- a relative or pet described and its name are one ----------------------------------------------

def test_a_pet_described_is_the_one_its_name_names(talk):
    [_, _, yes, who] = talk("I have a dog named Pipkin.", "I love my dog.", "Do I love Pipkin?", "Who loves Pipkin?")
    assert yes == ["Yes, you love your dog, you said."]
    assert who == ["You love your dog, you said."]


def test_a_name_said_of_a_pet_answers_a_question_on_the_pet(talk):
    [_, _, yes] = talk("I have a dog named Pipkin.", "My dog barks.", "Does Pipkin bark?")
    assert yes == ["Yes, your dog barks, you said."]


def test_another_name_is_no_alias_of_the_pet(talk):
    [_, _, _, unknown] = talk("I have a dog named Pipkin.", "My cat is called Wisp.", "I love my dog.", "Do I love Wisp?")
    assert unknown == ["I don't know whether you love Wisp."]


# --- counted and named relatives together ---------------------------------------------------------

def test_a_son_named_and_daughters_counted_are_all_children(talk):
    [_, _, count] = talk("I have a son called Ilias.", "I have two daughters.", "How many children do I have?")
    assert count == ["You have three children: Ilias and two daughters."]


def test_counted_relatives_above_twelve_are_counted(talk):
    [_, count] = talk("I have fifteen cousins.", "How many cousins do I have?")
    assert count == ["You have fifteen cousins, you said."]


def test_pets_are_the_animals_one_has_not_the_relatives(talk):
    [_, _, count] = talk("I have fifteen cousins.", "I have two dogs and a cat.", "How many pets do I have?")
    assert count == ["You have three pets: a cat and two dogs."]


def test_named_relatives_within_their_count_are_not_counted_twice(talk):
    [_, _, count] = talk("I have three sisters.", "My sister Ana is a pilot.", "How many sisters do I have?")
    assert count == ["You have three sisters, you said."]


def test_what_a_relative_described_is_answers_for_their_name(talk):
    [_, _, yes, unknown] = talk("My wife is called Saoirse.", "She is a doctor.", "Is Saoirse a doctor?",
                                "Is Saoirse a nurse?")
    assert yes == ["Yes, your wife is a doctor, you said."]
    assert unknown == ["I don't know whether Saoirse is a nurse."]


def test_another_name_is_not_whom_a_relation_holds(talk):
    [_, other, same] = talk("My wife is called Saoirse.", "Is Ana my wife?", "Is Saoirse my wife?")
    assert not other[0].startswith("Yes")
    assert same == ["Yes, Saoirse is your wife, you said."]


# --- a greeting is no one spoken of ----------------------------------------------------------------

def test_a_greeting_before_a_comma_is_no_member_of_a_group(talk):
    [_, told] = talk("Hi, I am Noa and I live in Ghent.", "My mother is visiting us.")
    assert told == ["You told me that your mother is visiting you."]


# --- a place said as a common noun and where it is --------------------------------------------------

def test_a_common_place_in_a_named_one_is_capitalised_only_in_its_name(talk):
    [_, asked] = talk("I work at the hospital in Utrecht.", "Where do I work?")
    assert asked == ["You work at the hospital in Utrecht, you said."]


def test_a_name_with_of_inside_it_is_still_a_name(talk):
    [_, asked] = talk("My cousin works at the Bank of England.", "Where does my cousin work?")
    assert "Bank of England" in asked[0]


# --- relatives of a group named one at a time, or together -----------------------------------------

def test_one_of_a_counted_group_named_is_one_of_them(talk):
    [_, _, _, _, who, count] = talk("I have a son called Ilias.", "I have two daughters.", "One of them is called Wren.",
                                    "One of them is called Isla.", "Who are my daughters?", "How many children do I have?")
    assert sorted(who[0].removeprefix("Your daughters are ").removesuffix(", you said.").split(" and ")) == ["Isla", "Wren"]
    assert count == ["You have three children: Ilias, Isla and Wren."] or count == ["You have three children: Ilias, Wren and Isla."]


def test_one_of_ones_relatives_named_is_that_relative(talk):
    [_, who] = talk("One of my brothers is called Tiago.", "Who is Tiago?")
    assert who == ["Tiago is your brother, you said."]


def test_relatives_named_together_are_said_back_one_name_each(talk):
    [told] = talk("My sons are called Ilias and Tiago.")
    assert told == ["You told me that your son's name is Ilias.", "You told me that your son's name is Tiago."]


# --- who a name is: whose pet, whose relative ------------------------------------------------------

def test_a_pets_name_is_who_the_pet_is(talk):
    [_, _, who] = talk("Brannock has a parrot.", "Its name is Pipkin.", "Who is Pipkin?")
    assert who == ["Pipkin is Brannock's parrot, you said."]


def test_a_relative_the_ontology_does_not_hold_is_still_who_one_is(talk):
    [_, who] = talk("My girlfriend Saoirse is from Cork.", "Who is Saoirse?")
    assert who == ["Saoirse is your girlfriend, you said."]


def test_an_attribute_that_names_no_person_is_no_relation(talk):
    [_, who] = talk("My favourite colour is teal.", "Who is teal?")
    assert "favourite" not in who[0]


def test_the_perfect_of_a_progressive_is_said_as_told(talk):
    [_, asked] = talk("I have been living in Tromsø for three years.", "Where do I live?")
    assert asked == ["You have been living in Tromsø, you said."]

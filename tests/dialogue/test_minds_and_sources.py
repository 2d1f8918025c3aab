"""The dialogue minds who said what (issue 10): hearsay, changes of mind, retractions, spelling.

Each conversation is a lenient transcript (greetings and gap questions may come between), with
names and wordings of its own; the lines listed must come as written.
"""

from __future__ import annotations


from leolani_cli.dialogue.replay import replay_file

HEAD = "# {title}\n@lenient\n@date 2020-02-03T09:00\n"


def _replay(tmp_path, title: str, body: str):
    path = tmp_path / "t.txt"
    path.write_text(HEAD.format(title=title) + body)
    result = replay_file(str(path))
    assert result.passed, "\n".join(result.diff())


def test_hearsay_is_answered_with_the_source_and_the_reporter(tmp_path):
    _replay(tmp_path, "hearsay", """@friend Wanjiru
@friend Baraka
[Wanjiru arrives]
Wanjiru: Imani told me that Kofi plays chess.
[Wanjiru leaves]
[Baraka arrives]
Baraka: What does Kofi play?
L: Kofi plays chess, Imani said, Wanjiru told me.
Baraka: Who told you that?
L: Imani told me that.
""")


def test_a_second_value_is_asked_about_and_the_answer_kept(tmp_path):
    _replay(tmp_path, "change of mind", """@friend Wanjiru
@told Wanjiru: I am from Kenya.
[Wanjiru arrives]
Wanjiru: I live in Lamu.
Wanjiru: I live in Malindi.
L: You told me before that you live in Lamu. Is it true that you live in Malindi now?
Wanjiru: Yes.
Wanjiru: Where do I live?
L: You live in Malindi, you said.
""")


def test_forget_that_takes_a_claim_back_and_a_denial_of_ones_own_claim_replaces_it(tmp_path):
    _replay(tmp_path, "retraction", """@friend Baraka
@friend Kofi
@told Baraka: I am from Kenya.
[Baraka arrives]
Baraka: I think Kofi plays chess.
L~ you think that kofi plays chess.*
Baraka: Forget that.
L: OK, I will forget that.
Baraka: Who plays chess?
L: I don't know who plays chess.
Baraka: Kofi swims.
L: You told me that Kofi swims.
Baraka: That is not true.
L: OK, so it is not true.
Baraka: Does Kofi swim?
L: No, Kofi does not swim, Baraka said.
""")


def test_a_misspelt_verb_is_confirmed_before_it_is_stored(tmp_path):
    _replay(tmp_path, "spelling", """@friend Imani
@friend Kofi
@told Imani: I am from Kenya.
[Imani arrives]
Imani: Kofi swms in the lake.
L: Do you mean 'swims'?
Imani: Yes.
L: You told me that Kofi swims in the lake.
Imani: Kofi pants.
L: You told me that Kofi pants.
Imani: Kofi pnts.
L: Do you mean 'paints'?
Imani: No.
L: OK, then I did not understand that.
Imani: Who paints?
L: I don't know who paints.
""")


def test_what_someone_else_thinks_is_their_belief_not_the_speakers(tmp_path):
    # "Amara believes that P" said by Tendai: P is Amara's, held with her doubt; Tendai only
    # reported it, so Tendai's own different view is a conflict between two people.
    _replay(tmp_path, "another's belief", """@friend Tendai
[Tendai arrives]
Tendai: Amara believes that Jabu is from Ghana.
L: So Amara thinks that Jabu is from Ghana.
Tendai: Where is Jabu from?
L: Amara thinks that Jabu is from Ghana, but she is not sure.
Tendai: Jabu is from Togo.
L: I am surprised.
L: Jabu is from Ghana, says Amara.
L: Jabu is from Togo, says Tendai.
""")


def test_who_told_you_that_right_after_a_statement_names_its_source(tmp_path):
    _replay(tmp_path, "who told you that, after a statement", """@friend Tendai
@friend Amara
[Tendai arrives]
[Amara arrives]
Amara: Jabu plays the flute.
Tendai: Who told you that?
L: Amara told me that.
""")

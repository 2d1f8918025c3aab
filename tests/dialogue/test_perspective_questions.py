"""Questions about someone's perspective on a claim ("Is Marta sure that P?"), answered from that
person's own mention of it; and feelings stated with an adjective and its preposition.

Lenient transcripts with names and wordings of their own; the lines listed must come as written.
"""

from __future__ import annotations

from leolani_cli.dialogue.replay import replay_file

HEAD = "# {title}\n@lenient\n@date 2021-05-06T10:00\n"


def _replay(tmp_path, title: str, body: str):
    path = tmp_path / "t.txt"
    path.write_text(HEAD.format(title=title) + body)
    result = replay_file(str(path))
    assert result.passed, "\n".join(result.diff())


def test_is_someone_sure_is_answered_from_their_mention(tmp_path):
    _replay(tmp_path, "sure", """@told Marta: Maybe Oskar speaks Welsh.
@told Duda: Oskar speaks Welsh.
@friend Lior
[Lior arrives]
Lior: Is Marta sure that Oskar speaks Welsh?
L~ No, Marta thinks that .*speaks welsh, but she is not sure\\.
Lior: Is Duda sure that Oskar speaks Welsh?
L~ Yes, .*speaks welsh, Duda said\\.
Lior: Is Halina sure that Oskar speaks Welsh?
L~ Halina did not tell me that .*speaks welsh\\.
""")


def test_a_feeling_adjective_is_asked_about_with_every_wh_word(tmp_path):
    _replay(tmp_path, "afraid of", """@friend Lior
[Lior arrives]
Lior: I am scared of thunder.
Lior: What am I scared of?
L~ (?!.*\\bdon't know\\b).*\\bthunder\\b.*
Lior: Who is scared of thunder?
L~ (?!.*\\bdon't know\\b).*\\byou\\b.*
""")


def test_one_sure_source_and_one_hedged_are_one_answer(tmp_path):
    _replay(tmp_path, "sure and unsure", """@told Marta: I think Oskar sings in a choir.
@told Duda: Oskar sings in a choir.
@friend Lior
[Lior arrives]
Lior: Where does Oskar sing?
L~ .*sings in a choir, Duda said; Marta thinks so too, but she is not sure\\.
""")


def test_a_negative_feeling_answers_a_liking_no(tmp_path):
    _replay(tmp_path, "afraid, so no liking", """@friend Lior
[Lior arrives]
Lior: I am terrified of heights.
Lior: Do I like heights?
L~ No, .*terrified of heights.*
""")


def test_feelings_of_one_emotion_answer_each_other(tmp_path):
    _replay(tmp_path, "scared is afraid", """@told Marta: Oskar is frightened of snakes.
@friend Lior
[Lior arrives]
Lior: Is Oskar afraid of snakes?
L~ Yes, .*frightened of snakes, Marta said\\.
Lior: Who is scared of snakes?
L~ .*\\boskar\\b.*
""")

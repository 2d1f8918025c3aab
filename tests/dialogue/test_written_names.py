"""A name the brain knows nothing else of keeps its capital where its source wrote it as a name."""

from __future__ import annotations

from leolani_cli.dialogue.claims import written_as_name
from leolani_cli.dialogue.replay import replay_file


def test_a_word_capitalised_inside_a_sentence_is_written_as_a_name():
    assert written_as_name("kofi", ["Imani told me that Kofi plays chess."])
    assert written_as_name("anna maria", ["I think that Anna Maria sings."])
    # a sentence's first word says nothing, unless English knows no such word (session 9)
    assert not written_as_name("grace", ["Grace plays chess."])
    assert written_as_name("kofi", ["Kofi plays chess."])
    assert not written_as_name("chess", ["Imani told me that Kofi plays chess."])
    assert not written_as_name("tea", ["I like coffee. Tea is nice."])


def test_hearsay_about_a_stranger_is_answered_with_the_name_capitalised(tmp_path):
    path = tmp_path / "t.txt"
    path.write_text("""@lenient
@friend Wanjiru
[Wanjiru arrives]
Wanjiru: Imani told me that Tendai plays chess.
Wanjiru: Who told you that Tendai plays chess?
L: Imani told me that Tendai plays chess.
""")
    result = replay_file(str(path))
    assert result.passed, "\\n".join(result.diff())

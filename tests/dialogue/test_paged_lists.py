"""Long lists said a page at a time, the rest on request (issue 16, point 3): "Who have you talked
to?" among 31 partners, then "Anybody else?" and other ways of asking for the rest; the same
follow-up pages her friends and the claims of one person. Transcripts in the golden format."""

from __future__ import annotations

from datetime import datetime, timedelta

from brain_store import open_brain, people
from leolani_cli.dialogue.clock import WallClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.port import FaceAppears, Say, Utterance
from leolani_cli.dialogue.replay import replay_file

PARTNERS = ["Ada", "Bea", "Cai", "Dov", "Eli", "Fen", "Gia", "Hal", "Ida", "Jon", "Kai", "Lia", "Max", "Nia", "Oto",
            "Pia", "Quin", "Rui", "Sol", "Tam", "Uma", "Vik", "Wen", "Xia", "Yao", "Zoe", "Arno", "Bodil", "Cosmo",
            "Dagny"]
THINGS = ["jazz", "tea", "chess", "rain", "maps", "owls", "figs", "kites", "boats", "snow", "clocks", "bread"]


def _replay(tmp_path, body: list[str], told: tuple[str, ...] = ()) -> None:
    # Thirty people each told her something in a chat of their own, a second apart, then Mira
    # told her twelve things she likes; Mira is the one asking.
    lines = ["@date 2018-06-04T09:00"]
    lines += [f"@told {n}: I am from Ghana." if i % 3 == 0 else f"@told {n}: I like {THINGS[i % len(THINGS)]}."
              for i, n in enumerate(PARTNERS)]
    lines += [f"@told Mira: I like {t}." for t in THINGS] + list(told)
    lines += ["@friend Mira", "[Mira arrives]", "L: Greetings Mira. Nice to see you again."] + body
    path = tmp_path / "paged.txt"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    result = replay_file(str(path), fold_case=False)
    assert result.passed, "\n".join(result.diff())


def test_the_people_she_talked_to_a_page_at_a_time_most_recent_first(tmp_path):
    _replay(tmp_path, [
        "Mira: Who have you talked to?",
        "L: I have talked to 31 people, most recently you, Dagny, Cosmo, Bodil and Arno.",
        "Mira: Anybody else?",
        "L: Then Zoe, Yao, Xia, Wen, Vik, Uma, Tam, Sol, Rui and Quin. That leaves 16 people.",
        "Mira: And the rest?",
        "L: Then Pia, Oto, Nia, Max, Lia, Kai, Jon, Ida, Hal and Gia. That leaves six people.",
        "Mira: Keep going.",
        "L: Then Fen, Eli, Dov, Cai, Bea and Ada. That is all of them.",
        "Mira: Are there any more?",
        "L: That is all I know.",
    ])


def test_another_question_ends_the_list_and_a_new_one_starts_over(tmp_path):
    _replay(tmp_path, [
        "Mira: Who have you spoken with?",
        "L: I have talked to 31 people, most recently you, Dagny, Cosmo, Bodil and Arno.",
        "Mira: What time is it?",
        "L: It is 9:00.",
        "Mira: Who else?",
        "L: That is all I know.",
        "Mira: Who did you talk to?",
        "L: I have talked to 31 people, most recently you, Dagny, Cosmo, Bodil and Arno.",
        "Mira: What about the others?",
        "L: Then Zoe, Yao, Xia, Wen, Vik, Uma, Tam, Sol, Rui and Quin. That leaves 16 people.",
    ])


def test_the_same_follow_up_pages_her_friends_and_what_someone_likes(tmp_path):
    _replay(tmp_path, [
        "Mira: Who are your friends?",
        # Not sorted: a page in the store's order reads only the friends it names.
        "L: I have 31 friends, among them you, Dagny, Cosmo, Bodil, Arno, Zoe, Yao, Xia, Wen and Vik.",
        "Mira: Name all of them.",
        "L: Then Uma, Tam, Sol, Rui, Quin, Pia, Oto, Nia, Max and Lia. That leaves eleven friends.",
        "Mira: What do I like?",
        "L: You like bread, you said.",
        "L: You like clocks, you said.",
        "L: You like snow, you said.",
        "L: You like boats, you said.",
        "L: You like kites, you said.",
        "L: You like figs, you said.",
        "L: You like owls, you said.",
        "L: You like maps, you said.",
        "L: You like rain, you said.",
        "L: You like chess, you said.",
        "L: I know two more things.",
        "Mira: What else?",
        "L: You like tea, you said.",
        "L: You like jazz, you said.",
        "Mira: Anything else?",
        "L: That is all I know.",
    ])


def test_a_short_list_is_said_whole_and_has_no_rest(tmp_path):
    _replay(tmp_path, [
        "Mira: How many people do you know?",
        "L: I know 31 people.",
        "Mira: How many friends are from Ghana?",
        "L: I know 10 people from Ghana.",
        "Mira: How many people from Ghana do you know?",
        "L: I know of ten people: Ada, Bodil, Dov, Gia, Jon, Max, Pia, Sol, Vik and Yao.",
        "Mira: Who else?",
        "L: That is all I know.",
    ])


def test_pages_of_partners_come_from_the_kept_tallies_not_a_read_of_every_chat():
    brain = open_brain("memory:")
    start = datetime(2018, 6, 4, 9)
    names = [f"Person{i}" for i in range(40)]
    for i, who in enumerate(names):
        brain.start_chat(who, start + timedelta(minutes=i))
    brain.add_friend("Asker")
    controller = Controller(brain, WallClock())
    controller.handle(FaceAppears("t1", "Asker"))
    asked: list[str] = []
    select = brain.backend.select

    def watched(query, *args, **kwargs):
        asked.append(query)
        return select(query, *args, **kwargs)

    brain.backend.select = watched
    said = [[a.text for a in controller.handle(Utterance(line, "t1", None)) if isinstance(a, Say)]
            for line in ("Who have you talked to?", "Who else?", "More, please.", "Next.")]
    assert said[0] == ["I have talked to 41 people, most recently you, Person39, Person38, Person37 and Person36."]
    assert said[1] == ["Then " + ", ".join(f"Person{i}" for i in range(35, 26, -1)) + " and Person26. That leaves 26 people."]
    assert said[3] == ["Then " + ", ".join(f"Person{i}" for i in range(15, 6, -1)) + " and Person6. That leaves six people."]
    # The newest partners are kept as chats start: no page reads the chats' times.
    assert not any(people.RECENT_PARTNERS.split("LIMIT")[0] in q for q in asked)


def test_the_people_from_a_place_are_counted_and_named_a_page_at_a_time(tmp_path):
    from_peru = [f"@told {n}: I am from Peru." for n in PARTNERS[:13]]
    lines_before = [f"@told {n}: I am not from Peru." for n in PARTNERS[13:15]]  # denied: not counted
    _replay(tmp_path, [
        "Mira: How many people from Peru do you know?",
        # In the store's order: a page reads the claims it names, not all of them to sort.
        "L: I know of 13 people, among them Fen, Gia, Hal, Ida, Jon, Kai, Lia, Max, Ada and Bea.",
        "Mira: And who else?",
        "L: Then Cai, Dov and Eli. That is all of them.",
    ], told=tuple(from_peru + lines_before))

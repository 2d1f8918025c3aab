"""Objects from the ImageNet classifier, their brain classes, and one track per physical thing."""

import pytest

from brain_store.ontology import load_ontology
from leolani_cli.senses.vision import media
from leolani_cli.senses.vision.face_store import FaceStore
from leolani_cli.senses.vision.objects import Kinds, object_classifier
from leolani_cli.senses.vision.perception import Perceiver
from leolani_cli.senses.vision.viewing import perceive_file

from .conftest import rgb


@pytest.fixture(scope="module")
def kinds():
    return Kinds(load_ontology())


def perceiver(kinds, **options):
    return Perceiver(FaceStore(), classifier=object_classifier(), kinds=kinds, **options)


def test_chelsea_is_an_egyptian_cat_and_so_a_cat_and_an_animal(kinds):
    guesses = object_classifier().classify(rgb("chelsea"))
    assert guesses[0].name == "Egyptian cat" and guesses[0].synset == "n02124075"
    assert 0.6 < guesses[0].confidence < 0.95
    kind = kinds.of(guesses[0])
    assert (kind.label, kind.cls) == ("cat", "cat")
    assert "animal" in kind.ancestors


def test_coffee_is_espresso_which_is_food_and_a_cup(kinds):
    p = perceiver(kinds, min_confidence=0.03)
    p.frame(rgb("coffee"))
    seen = {t.label: t for t in p.scene("coffee").objects}
    assert seen["espresso"].cls == "food" and seen["espresso"].confidence > 0.8
    assert seen["cup"].cls == "cup" and seen["cup"].ancestors == ("cup", "object", "thing")


def test_a_picture_labels_summed_by_brain_class(kinds):
    p = perceiver(kinds)
    p.frame(rgb("chelsea"))
    (cat,) = p.scene("chelsea").objects
    # Egyptian cat, tiger cat and tabby are all cats: the cat's probability is their sum.
    assert cat.label == "cat" and cat.guess == "Egyptian cat" and cat.confidence > 0.9


def test_a_video_gives_one_person_for_one_face_across_frames(astronaut_video, kinds):
    scene = perceive_file(astronaut_video, perceiver(kinds, objects=False))
    assert scene.frames == 20
    assert len(scene.people) == 1
    assert (scene.people[0].first_frame, scene.people[0].last_frame) == (0, 19)


def test_a_thing_seen_twice_in_a_video_is_one_thing(cat_video, kinds):
    scene = perceive_file(cat_video, perceiver(kinds, classify_every=3, max_missing=6))
    labels = [t.label for t in scene.objects]
    assert sorted(labels) == ["cat", "espresso"]


def test_two_cats_are_two(two_cats_video, kinds):
    scene = perceive_file(two_cats_video, perceiver(kinds, classify_every=3, max_missing=6))
    cats = [t for t in scene.objects if t.label == "cat"]
    assert len(cats) == 2 and cats[0].object_id != cats[1].object_id


def test_video_progress_reports_every_frame_with_its_rate(cat_video, kinds):
    seen = []
    perceive_file(cat_video, perceiver(kinds, objects=False), on_progress=seen.append)
    assert [p.done for p in seen] == list(range(1, 37))
    assert seen[-1].total == 36 and seen[-1].fps > 0


def test_a_video_without_frames_is_refused(tmp_path):
    import cv2

    empty = tmp_path / "empty.avi"
    writer = cv2.VideoWriter(str(empty), cv2.VideoWriter_fourcc(*"MJPG"), 10.0, (640, 480))
    writer.release()
    from leolani_cli.senses.vision.errors import MediaError

    with pytest.raises(MediaError, match="no frames|not a video"):
        media.open_video(empty)

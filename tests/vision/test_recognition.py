"""Faces with dlib: detection, embeddings, the face store and its graph in the brain."""

import numpy as np
import pytest

from brain_store import open_brain
from brain_store.faces import known_faces
from leolani_cli.senses.vision.face_store import FaceStore
from leolani_cli.senses.vision.faces import face_detector, shared_encoder

from .conftest import flipped_rescaled_astronaut, lfw_faces, rgb


def embed(image):
    faces = face_detector("hog").detect(image)
    assert len(faces) == 1, faces
    return shared_encoder().encode(image, faces[0].box)


@pytest.fixture(scope="module")
def astronaut_embedding():
    return embed(rgb("astronaut"))


def test_the_astronaut_has_one_face_where_her_face_is():
    faces = face_detector("hog").detect(rgb("astronaut"))
    assert len(faces) == 1
    box = faces[0].box
    assert 150 < box.left < 220 and 50 < box.top < 110 and 70 < box.width < 130


def test_the_cat_and_the_coffee_have_no_faces():
    assert face_detector("hog").detect(rgb("chelsea")) == []
    assert face_detector("hog").detect(rgb("coffee")) == []


def test_an_embedding_has_128_numbers_of_unit_scale(astronaut_embedding):
    assert astronaut_embedding.shape == (128,)
    assert 0.5 < float(np.linalg.norm(astronaut_embedding)) < 1.5


def test_the_enrolled_astronaut_is_recognised_flipped_and_rescaled(astronaut_embedding):
    store = FaceStore()
    store.enrol("Selene", [astronaut_embedding])
    found = store.recognise(embed(flipped_rescaled_astronaut()))
    assert found.name == "Selene"
    assert 0.5 < found.confidence <= 1.0 and found.distance < 0.6


def test_other_people_stay_unknown(astronaut_embedding):
    store = FaceStore()
    store.enrol("Selene", [astronaut_embedding])
    detector, encoder = face_detector("hog"), shared_encoder()
    results = []
    for face in lfw_faces(8):
        found = detector.detect(face)
        if found:
            results.append(store.recognise(encoder.encode(face, found[0].box)))
    assert len(results) >= 4  # most of the 25-pixel LFW crops, enlarged, still show a face
    assert [r.name for r in results] == [None] * len(results)


def test_an_empty_store_knows_nobody(astronaut_embedding):
    assert FaceStore().recognise(astronaut_embedding).name is None


def test_enrolling_no_embedding_is_refused():
    with pytest.raises(ValueError, match="128-number"):
        FaceStore().enrol("Selene", [])


def test_a_face_store_on_a_brain_makes_the_person_a_friend_and_keeps_her_face(astronaut_embedding):
    brain = open_brain("memory:")
    FaceStore(brain=brain).enrol("Selene", [astronaut_embedding])
    assert brain.friends() == ["Selene"]
    again = FaceStore(brain=brain)
    assert again.friends == ["Selene"]
    assert again.recognise(astronaut_embedding).name == "Selene"


def test_faces_survive_an_export_and_an_import_once_each(astronaut_embedding):
    brain = open_brain("memory:")
    FaceStore(brain=brain).enrol("Selene", [astronaut_embedding])
    exported = brain.export("trig")
    other = open_brain("memory:")
    other.import_data(exported, "trig")
    other.import_data(exported, "trig")  # the same embedding twice is stored once
    faces = known_faces(other)
    assert list(faces) == ["Selene"] and len(faces["Selene"]) == 1
    assert np.allclose(faces["Selene"][0], astronaut_embedding, atol=1e-6)
    assert FaceStore(brain=other).recognise(embed(flipped_rescaled_astronaut())).name == "Selene"


def test_a_store_that_does_not_write_knows_the_brains_faces_and_stores_none(astronaut_embedding):
    brain = open_brain("memory:")
    FaceStore(brain=brain).enrol("Selene", [astronaut_embedding])
    reader = FaceStore(brain=brain, write=False)
    reader.enrol("Bram", [astronaut_embedding * 0.5])
    assert reader.friends == ["Selene", "Bram"]
    assert list(known_faces(brain)) == ["Selene"] and brain.friends() == ["Selene"]

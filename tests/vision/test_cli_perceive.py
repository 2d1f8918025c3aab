"""`leolani perceive`: in-process and subprocess runs, what is printed and stored, and bad input."""

import json
import os
import struct
import subprocess
import sys
import zlib
from pathlib import Path

import cv2
import pytest

from brain_store import open_brain
from leolani_cli.app import run

LEOLANI = str(Path(sys.executable).with_name("leolani"))


def perceive_json(capsys, *args) -> dict:
    assert run(["perceive", *args, "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_a_picture_of_a_cat_is_printed_with_its_class_chain_and_stored_as_an_animal(tmp_path, pictures, capsys):
    brain = str(tmp_path / "brain")
    assert run(["perceive", str(pictures["chelsea"]), "--brain", brain]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0] == f"# {pictures['chelsea']} (1 frame)"
    assert out[1] == "kind\twho or what\tclass\tconfidence\tbox"
    kind, label, chain, confidence, box = out[2].split("\t")
    assert (kind, label, chain, box) == ("object", "cat", "Egyptian cat > cat > animal > agent > thing", "")
    assert float(confidence) > 0.9
    assert out[3:] == ["stored 1 observation"]
    with open_brain(brain) as b:
        (seen,) = b.seen("animal")
        assert (seen.label, seen.label_source) == ("cat", "front-camera")


def test_json_gives_people_and_objects_and_no_store_keeps_the_brain_empty(tmp_path, pictures, capsys):
    brain = str(tmp_path / "brain")
    result = perceive_json(capsys, str(pictures["astronaut"]), "--brain", brain, "--no-store")
    (scene,) = result["scenes"]
    (person,) = scene["people"]
    assert person["name"] is None and set(person["box"]) == {"left", "top", "width", "height"}
    assert scene["objects"] == [] and result["stored"] == 0
    assert not Path(brain).exists()  # --no-store does not even create the brain


def test_enrol_then_recognise_in_a_subprocess(tmp_path, pictures):
    env = dict(os.environ, LEOLANI_BRAIN=str(tmp_path / "brain"))
    done = subprocess.run([LEOLANI, "perceive", "--enroll", "Selene", str(pictures["astronaut"])],
                          capture_output=True, text=True, env=env, timeout=300)
    assert done.returncode == 0, done.stderr
    assert done.stdout == "enrolled 1 face of Selene\n"
    done = subprocess.run([LEOLANI, "perceive", str(pictures["flipped"]), "--json"],
                          capture_output=True, text=True, env=env, timeout=300)
    assert done.returncode == 0, done.stderr
    (person,) = json.loads(done.stdout)["scenes"][0]["people"]
    assert person["name"] == "Selene" and person["confidence"] > 0.5
    with open_brain(str(tmp_path / "brain")) as b:
        assert b.friends() == ["Selene"]
        assert b.stats().observations == 1


def test_a_directory_is_each_picture_and_annotate_writes_each(tmp_path, pictures, capsys):
    folder = tmp_path / "in"
    folder.mkdir()
    for name in ("chelsea", "coffee"):
        (folder / pictures[name].name).write_bytes(pictures[name].read_bytes())
    (folder / "notes.txt").write_text("not a picture")
    out = tmp_path / "out"
    result = perceive_json(capsys, str(folder), "--annotate", str(out), "--no-store", "--brain", "memory:")
    assert [[o["label"] for o in s["objects"]] for s in result["scenes"]] == [["cat"], ["espresso"]]
    drawn = cv2.imread(str(out / "chelsea.png"))
    original = cv2.imread(str(pictures["chelsea"]))
    assert drawn.shape == original.shape and (drawn != original).any()


def test_a_video_gives_one_observation_per_thing(tmp_path, cat_video, capsys):
    brain = str(tmp_path / "brain")
    annotated = tmp_path / "annotated.avi"
    result = perceive_json(capsys, str(cat_video), "--brain", brain, "--annotate", str(annotated))
    (scene,) = result["scenes"]
    assert scene["frames"] == 36 and sorted(o["label"] for o in scene["objects"]) == ["cat", "espresso"]
    assert result["stored"] == 2
    capture = cv2.VideoCapture(str(annotated))
    assert int(capture.get(cv2.CAP_PROP_FRAME_COUNT)) == 36
    capture.release()


def _png_header(width: int, height: int) -> bytes:
    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    ihdr = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(b"\0" * 64)) + chunk(b"IEND", b"")


def _bad_inputs(tmp_path: Path, pictures) -> dict[str, tuple[Path, str]]:
    corrupt = tmp_path / "corrupt.png"
    corrupt.write_bytes(pictures["chelsea"].read_bytes()[:200])
    empty = tmp_path / "empty.jpg"
    empty.write_bytes(b"")
    text = tmp_path / "text.png"
    text.write_text("this is not a picture\n")
    huge = tmp_path / "huge.png"
    huge.write_bytes(_png_header(20000, 20000))
    no_frames = tmp_path / "no-frames.avi"
    writer = cv2.VideoWriter(str(no_frames), cv2.VideoWriter_fourcc(*"MJPG"), 10.0, (640, 480))
    writer.release()
    no_images = tmp_path / "no-images"
    no_images.mkdir()
    (no_images / "readme.txt").write_text("nothing to see")
    return {
        "corrupt": (corrupt, "corrupt"),
        "zero-byte": (empty, "the file is empty"),
        "not an image": (text, "not an image"),
        "20000x20000": (huge, "too many pixels"),
        "no frames": (no_frames, "no frames"),
        "no images": (no_images, "no images in the directory"),
        "missing": (tmp_path / "nowhere.png", "no such file"),
    }


@pytest.mark.parametrize("case", ["corrupt", "zero-byte", "not an image", "20000x20000", "no frames", "no images",
                                  "missing"])
def test_bad_input_is_one_line_error_exit_4_and_nothing_stored(tmp_path, pictures, capsys, case):
    path, message = _bad_inputs(tmp_path, pictures)[case]
    brain = str(tmp_path / "brain")
    assert run(["perceive", str(path), "--brain", brain]) == 4
    captured = capsys.readouterr()
    assert captured.out == ""
    lines = captured.err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("leolani: error: ") and message in lines[0], captured.err
    with open_brain(brain) as b:
        assert b.stats().observations == 0 and b.seen() == []


def test_bad_input_in_a_subprocess_shows_no_traceback(tmp_path, pictures):
    path, _ = _bad_inputs(tmp_path, pictures)["20000x20000"]
    done = subprocess.run([LEOLANI, "perceive", str(path), "--brain", "memory:"], capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 4
    assert "Traceback" not in done.stderr and len(done.stderr.splitlines()) == 1


def test_a_bad_picture_among_good_ones_stores_nothing(tmp_path, pictures, capsys):
    folder = tmp_path / "mixed"
    folder.mkdir()
    (folder / "a-chelsea.png").write_bytes(pictures["chelsea"].read_bytes())
    (folder / "b-broken.png").write_bytes(b"\x89PNG\r\n\x1a\nbroken")
    brain = str(tmp_path / "brain")
    assert run(["perceive", str(folder), "--brain", brain]) == 4
    assert "b-broken.png" in capsys.readouterr().err
    with open_brain(brain) as b:
        assert b.seen() == []


@pytest.mark.parametrize("args, message", [
    (["--enroll", "Selene", "COFFEE"], "no face found"),
    (["--detector", "owl", "COFFEE"], "no face detector 'owl'"),
    (["COFFEE", "COFFEE"], "one image, video or directory"),
])
def test_bad_command_lines_are_one_line_errors(tmp_path, pictures, capsys, args, message):
    args = [str(pictures["coffee"]) if a == "COFFEE" else a for a in args]
    assert run(["perceive", *args, "--brain", str(tmp_path / "brain")]) == 4
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and message in err[0]


@pytest.mark.parametrize("target", ["out.avi", "missing-dir/out.png"])
def test_an_annotation_that_cannot_be_written_is_one_line_error_and_nothing_stored(tmp_path, pictures, capsys, target):
    brain = str(tmp_path / "brain")
    assert run(["perceive", str(pictures["chelsea"]), "--annotate", str(tmp_path / target), "--brain", brain]) == 4
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and "cannot write an annotated image" in err[0]
    with open_brain(brain) as b:
        assert b.seen() == []


def test_annotating_a_directory_into_a_file_is_one_line_error(tmp_path, pictures, capsys):
    folder = tmp_path / "in"
    folder.mkdir()
    (folder / "chelsea.png").write_bytes(pictures["chelsea"].read_bytes())
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    assert run(["perceive", str(folder), "--annotate", str(blocker), "--brain", "memory:"]) == 4
    assert "cannot write the annotated pictures there" in capsys.readouterr().err

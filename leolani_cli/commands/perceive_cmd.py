"""`leolani perceive IMAGE|VIDEO|DIR [--annotate OUT] [--json] [--no-store]`: who and what she sees.

Also ``leolani perceive --enroll NAME IMAGE...``: teaches her NAME's face. The work is in
`leolani_cli.senses.vision`; this module parses, renders and maps its errors to the CLI's.
"""

from __future__ import annotations

import json
from contextlib import contextmanager
from datetime import datetime
from pathlib import Path
from typing import Annotated

import typer

from leolani_cli.errors import InputError
from leolani_cli.options import BrainOption


def _input_error(message: str) -> Exception:
    return InputError(message)


@contextmanager
def _vision_errors():
    from leolani_cli.senses.vision.errors import PerceptionError

    try:
        yield
    except PerceptionError as exc:
        raise _input_error(str(exc)) from None


def scene_data(scene) -> dict:
    """A scene as plain data, for ``--json``."""
    def box(b):
        return {"left": b.left, "top": b.top, "width": b.width, "height": b.height}

    return {
        "source": scene.source,
        "frames": scene.frames,
        "people": [{"track": p.track, "name": p.name, "confidence": p.confidence,
                    "distance": None if p.distance == float("inf") else round(p.distance, 4), "box": box(p.box),
                    "frames": [p.first_frame, p.last_frame]} for p in scene.people],
        "objects": [{"object": t.object_id, "label": t.label, "class": t.cls, "ancestors": list(t.ancestors),
                     "recogniser_label": t.guess, "confidence": t.confidence,
                     "frames": [t.first_frame, t.last_frame]} for t in scene.objects],
    }


def _rows(scene) -> list[tuple]:
    rows = []
    for p in scene.people:
        b = p.box
        rows.append(("person", p.name or "unknown", "person", f"{p.confidence:.2f}",
                     f"{b.left},{b.top} {b.width}x{b.height}"))
    for t in scene.objects:
        chain = " > ".join(dict.fromkeys((t.guess, *t.ancestors)))
        rows.append(("object", t.label, chain, f"{t.confidence:.2f}", ""))
    return rows


def _perceiver_factory(store, brain, no_objects: bool, detector: str, min_confidence: float):
    from leolani_cli.senses.vision.faces import face_detector
    from leolani_cli.senses.vision.objects import Kinds, object_classifier
    from leolani_cli.senses.vision.perception import Perceiver

    try:
        chosen = face_detector(detector)
    except KeyError as exc:
        raise _input_error(exc.args[0]) from None
    classifier = None if no_objects else object_classifier()
    kinds = None if no_objects else Kinds(brain.ontology if brain is not None else _ontology())

    def make(video: bool) -> Perceiver:
        # A video is classified every 5th frame: objects stay in view for many frames.
        return Perceiver(store, chosen, classifier=classifier, kinds=kinds, objects=not no_objects,
                         classify_every=5 if video else 1, min_confidence=min_confidence)

    return make


def _ontology():
    from brain_store.ontology import load_ontology

    return load_ontology()


@contextmanager
def _progress(show: bool):
    if not show:
        yield None
        return
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

    with Progress(TextColumn("[bold]perceiving"), BarColumn(), MofNCompleteColumn(),
                  TextColumn("{task.fields[fps]:.1f} fps"), TimeRemainingColumn(), transient=True) as bar:
        task = bar.add_task("frames", total=None, fps=0.0)

        def update(p) -> None:
            bar.update(task, completed=p.done, total=p.total or None, fps=p.fps)

        yield update


def _enrol(name: str, images: list[Path], brain_location: str | None) -> None:
    from brain_store import open_brain

    from leolani_cli.senses.vision import media
    from leolani_cli.senses.vision.face_store import FaceStore
    from leolani_cli.senses.vision.faces import face_detector, shared_encoder

    if not name.strip():
        raise _input_error("--enroll needs a name")
    if not images:
        raise _input_error(f"--enroll {name} needs at least one picture of {name}")
    detector, encoder = face_detector("hog"), shared_encoder()
    vectors = []
    for path in images:  # every picture is checked before anything is stored
        if path.is_dir():
            raise _input_error(f"{path}: --enroll takes pictures of {name}, not a directory")
        image = media.read_image(path)
        faces = detector.detect(image)
        if not faces:
            raise _input_error(f"{path}: no face found to enrol as {name}")
        if len(faces) > 1:
            raise _input_error(f"{path}: {len(faces)} faces; enrol {name} from a picture of them alone")
        vectors.append(list(map(float, encoder.encode(image, faces[0].box))))
    brain = open_brain(brain_location)
    try:
        FaceStore(brain=brain).enrol(name, vectors)
    finally:
        brain.close()
    typer.echo(f"enrolled {len(vectors)} face{'s' if len(vectors) != 1 else ''} of {name}")


def register(app: typer.Typer) -> None:
    @app.command("perceive")
    def perceive(
        paths: Annotated[list[Path], typer.Argument(help="An image, a video or a directory of images "
                                                         "(with --enroll: pictures of that person).",
                                                    show_default=False)],
        annotate: Annotated[Path | None, typer.Option("--annotate", help="Write the picture or video with boxes "
                                                      "and labels to OUT (a directory for a directory).")] = None,
        as_json: Annotated[bool, typer.Option("--json", help="The people and objects as JSON.")] = False,
        no_store: Annotated[bool, typer.Option("--no-store", help="Do not store what was seen in the brain.")] = False,
        enroll: Annotated[str | None, typer.Option("--enroll", metavar="NAME",
                                                   help="Teach her NAME's face from the pictures given.")] = None,
        no_objects: Annotated[bool, typer.Option("--no-objects", help="Faces only.")] = False,
        detector: Annotated[str, typer.Option("--detector", help="The face detector: hog or cnn.")] = "hog",
        min_confidence: Annotated[float, typer.Option("--min-confidence", min=0.0, max=1.0,
                                                      help="The least probability of an object label.")] = 0.3,
        brain: BrainOption = None,
    ) -> None:
        """See who and what is in a picture or a video, and remember it."""
        from leolani_cli.render import is_terminal

        with _vision_errors():
            if enroll is not None:
                _enrol(enroll, paths, brain)
                return
            if len(paths) != 1:
                raise _input_error("perceive takes one image, video or directory (or --enroll NAME IMAGE...)")
            _perceive(paths[0], annotate, as_json, no_store, no_objects, detector, min_confidence, brain,
                      show_progress=is_terminal() and not as_json)


def _perceive(path: Path, annotate: Path | None, as_json: bool, no_store: bool, no_objects: bool, detector: str,
              min_confidence: float, brain_location: str | None, show_progress: bool) -> None:
    from brain_store import BrainNotFound, open_brain

    from leolani_cli.render import print_table
    from leolani_cli.senses.vision.face_store import FaceStore
    from leolani_cli.senses.vision.record import record_scene
    from leolani_cli.senses.vision.viewing import perceive_path

    try:
        brain = open_brain(brain_location, create=not no_store)
    except BrainNotFound:
        brain = None  # --no-store with no brain yet: no friends' faces to know
    try:
        # The brain's friends' faces are known; perceiving enrols nobody.
        store = FaceStore(brain=brain, write=False)
        make = _perceiver_factory(store, brain, no_objects, detector, min_confidence)
        with _progress(show_progress) as update:
            scenes = perceive_path(path, make, annotate, update)
        stored = 0
        if not no_store:
            now = datetime.now()
            run = now.strftime("%Y%m%dT%H%M%S%f")
            for i, scene in enumerate(scenes):
                stored += record_scene(brain, scene, now, f"{run}-{i}")
    finally:
        if brain is not None:
            brain.close()
    if as_json:
        typer.echo(json.dumps({"scenes": [scene_data(s) for s in scenes], "stored": stored},
                              ensure_ascii=False, indent=2))
        return
    from leolani_cli.render import is_terminal

    for scene in scenes:
        if not is_terminal():
            typer.echo(f"# {scene.source} ({scene.frames} frame{'s' if scene.frames != 1 else ''})")
        print_table(f"{scene.source} ({scene.frames} frame{'s' if scene.frames != 1 else ''})",
                    ("kind", "who or what", "class", "confidence", "box"), _rows(scene))
    if not no_store:
        typer.echo(f"stored {stored} observation{'s' if stored != 1 else ''}")


"""Frames per second of perception on 640x480 video with one face in view.

A 60-frame 640x480 video is assembled from skimage's astronaut (one face, moving a little); each
configuration perceives every frame of it, after one warm-up run, ``--runs`` times, and the
median frames per second is printed:

- detection alone: dlib's HOG detector (the frame shrunk to 480 pixels), no embedding;
- detection + recognition, every frame: each face embedded (ResNet) and matched every frame;
- detection + recognition, as shipped: a followed face embedded again every 5th frame;
- with objects, every 5th frame (as ``perceive`` does for video), and every frame.

    python bench/bench_perception.py [--runs 5] [--frames 60]
"""

from __future__ import annotations

import argparse
import platform
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def video_frames(count: int):
    import cv2
    import numpy as np
    from skimage import data

    face = cv2.resize(data.astronaut(), (480, 480), interpolation=cv2.INTER_AREA)
    frames = []
    for i in range(count):
        canvas = np.zeros((480, 640, 3), dtype=np.uint8)
        left = 40 + (i * 2) % 100  # she moves sideways, as a person in front of a camera does
        canvas[:, left:left + 480] = face
        frames.append(canvas)
    return frames


def configurations():
    from brain_store.ontology import load_ontology
    from leolani_cli.senses.vision.face_store import FaceStore
    from leolani_cli.senses.vision.objects import Kinds, object_classifier
    from leolani_cli.senses.vision.perception import Perceiver

    kinds, classifier = Kinds(load_ontology()), object_classifier()
    store = FaceStore()
    return {
        "detection alone": lambda: Perceiver(store, objects=False, recognise=False),
        "detection + recognition, every frame": lambda: Perceiver(store, objects=False, recognise_every=1),
        "detection + recognition, every 5th frame": lambda: Perceiver(store, objects=False, recognise_every=5),
        "+ objects every 5th frame": lambda: Perceiver(store, classifier=classifier, kinds=kinds, classify_every=5),
        "+ objects every frame": lambda: Perceiver(store, classifier=classifier, kinds=kinds, recognise_every=1),
    }


def fps(make, frames) -> float:
    perceiver = make()
    start = time.perf_counter()
    for frame in frames:
        perceiver.frame(frame)
    return len(frames) / (time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--frames", type=int, default=60)
    args = parser.parse_args()
    frames = video_frames(args.frames)
    print(f"# {platform.processor() or platform.machine()}, Python {platform.python_version()}, "
          f"{args.frames} frames of 640x480, median of {args.runs} runs")
    for name, make in configurations().items():
        fps(make, frames[:10])  # warm-up: models loaded, caches filled
        runs = [fps(make, frames) for _ in range(args.runs)]
        print(f"{name:45s} {statistics.median(runs):6.1f} fps  (runs: {', '.join(f'{r:.1f}' for r in runs)})")


if __name__ == "__main__":
    main()

"""What is in a picture: an ImageNet classifier, and the brain class each of its labels falls under.

Classifiers are one interface with a registry; the one shipped is EfficientNet-Lite0, run by
OpenCV's DNN module from the ONNX file in ``models/`` (see ``models/README.md`` for its source,
licence and the export script). ImageNet's classes are WordNet synsets, so `Kinds` finds the
brain class of each through WordNet's hypernyms: Egyptian cat -> cat -> animal.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Protocol

from leolani_cli.senses.vision.errors import VisionUnavailable

MODELS = Path(__file__).with_name("models")


@dataclass(frozen=True)
class Guess:
    """One class the classifier gives a picture: its name, its WordNet synset, its probability."""

    name: str
    synset: str
    confidence: float


class ObjectClassifier(Protocol):
    """Names what an RGB picture (or a region of one) shows, best first."""

    name: str

    def classify(self, image, top: int = 5) -> list[Guess]: ...


def _labels(path: Path) -> list[tuple[str, str]]:
    rows = []
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.startswith("#"):
            continue
        _, synset, names = line.split("\t")
        rows.append((names.split(",")[0].strip(), synset))
    return rows


class EfficientNetLite0:
    """EfficientNet-Lite0 (ImageNet, 75% top-1) in OpenCV's DNN module: about 20 ms a picture here."""

    name = "efficientnet-lite0"

    def __init__(self, model: Path = MODELS / "efficientnet_lite0.onnx",
                 labels: Path = MODELS / "imagenet_labels.tsv") -> None:
        try:
            import cv2
        except ImportError:
            raise VisionUnavailable("the object classifier needs OpenCV: pip install 'leolani[vision]'") from None
        self._cv2 = cv2
        self._net = cv2.dnn.readNetFromONNX(str(model))
        self._labels = _labels(labels)

    def classify(self, image, top: int = 5) -> list[Guess]:
        import numpy as np

        # The Lite models were trained on pixels scaled to [-1, 1]: (x - 127) / 128.
        blob = self._cv2.dnn.blobFromImage(image, 1 / 128.0, (224, 224), (127.0, 127.0, 127.0), swapRB=False)
        self._net.setInput(blob)
        logits = self._net.forward().ravel().astype(np.float64)
        p = np.exp(logits - logits.max())
        p /= p.sum()
        best = np.argsort(-p)[:top]
        return [Guess(self._labels[i][0], self._labels[i][1], round(float(p[i]), 4)) for i in best]


CLASSIFIERS: dict[str, Callable[[], ObjectClassifier]] = {"efficientnet-lite0": EfficientNetLite0}


@lru_cache(maxsize=None)
def object_classifier(name: str = "efficientnet-lite0") -> ObjectClassifier:
    """The classifier registered under ``name`` (one per process: loading it takes 0.1 s).

    Raises:
        KeyError: no classifier has that name (the message lists those that do).
    """
    try:
        factory = CLASSIFIERS[name]
    except KeyError:
        raise KeyError(f"no object classifier {name!r}: use one of {', '.join(CLASSIFIERS)}") from None
    return factory()


@dataclass(frozen=True)
class Kind:
    """What a classifier's label means to the brain.

    Args:
        label: what she calls the thing: the brain class when it names a kind of thing ("cat",
            "cup"), else the classifier's own name for it ("espresso", a food).
        cls: the brain class the label falls under.
        ancestors: that class and the classes above it, nearest first (cat, animal, agent, thing).
    """

    label: str
    cls: str
    ancestors: tuple[str, ...]


class Kinds:
    """The brain class of a classifier's guess, through WordNet.

    Args:
        ontology: the brain's ontology.
    """

    def __init__(self, ontology) -> None:
        from leolani_cli.lexicon.brain_classes import BrainClasses
        from leolani_cli.lexicon.wordnet import load_wordnet

        self.ontology = ontology
        self._classes = BrainClasses(ontology, load_wordnet())

    def of(self, guess: Guess) -> Kind:
        found = self._classes.of_synset(guess.synset)
        if found is None:
            return Kind(guess.name, "thing", ("thing",))
        label = self.ontology.labels.get(found.name, found.name) if self._names_a_kind(found.name) else guess.name
        return Kind(label, found.name, found.ancestors)

    def _names_a_kind(self, cls: str) -> bool:
        """A leaf class below a general one (cat, cup, person) is what she calls the thing; a
        general class (animal, object) or one right under the root (food) is not a name for it."""
        o = self.ontology
        is_leaf = o.subclasses(cls) == {cls}
        parents = o.ancestors(cls) - {cls}
        return is_leaf and bool(parents - {"thing"}) and len(parents) > 1

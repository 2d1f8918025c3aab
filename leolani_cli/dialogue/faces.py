"""The face recogniser a transcript or a keyboard stands for: a face is known by the name it was enrolled under.

A transcript's ``[NAME arrives]`` is the face of NAME; the robot recognises it only if that face was
enrolled (``@friend NAME``, a friend in the brain, or a name it learned for the track). It is an
action sink: the dialogue's `LearnName` enrols the track, as a real face store enrols embeddings.
"""

from __future__ import annotations

from collections.abc import Iterable

from leolani_cli.dialogue.port import Action, LearnName


class NamedFaces:
    """Face tracks named by the transcript, recognised once enrolled.

    Args:
        known: the people whose faces are known from the start (the brain's friends).
    """

    def __init__(self, known: Iterable[str] = ()) -> None:
        self._names = {name.casefold(): name for name in known}

    def identify(self, track: str) -> str | None:
        """Whose face the track is, or None for a face never enrolled."""
        return self._names.get(track.casefold())

    def enrol(self, track: str, name: str) -> None:
        self._names[track.casefold()] = name

    def act(self, action: Action) -> None:
        if isinstance(action, LearnName):
            self.enrol(action.track, action.name)

"""The face recogniser a transcript or a keyboard stands for: a face is known by the name it was enrolled under.

A transcript's ``[NAME arrives]`` is the face of NAME; the robot recognises it only if that face was
enrolled (``@friend NAME``, a friend in the brain, or a name it learned for the track). It is an
action sink: the dialogue's `LearnName` enrols the track, as a real face store enrols embeddings.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable

from leolani_cli.dialogue.port import Action, LearnName


class NamedFaces:
    """Face tracks named by the transcript, recognised once enrolled.

    Args:
        known: the people whose faces are known from the start.
        friend: whose face a track is among the brain's friends, else None (looked up per face,
            not read all at the start: `People.known_name`).
    """

    def __init__(self, known: Iterable[str] = (), friend: Callable[[str], str | None] | None = None) -> None:
        self._names = {name.casefold(): name for name in known}
        self._friend = friend

    def identify(self, track: str) -> str | None:
        """Whose face the track is, or None for a face never enrolled."""
        name = self._names.get(track.casefold())
        return name if name is not None or self._friend is None else self._friend(track)

    def enrol(self, track: str, name: str) -> None:
        self._names[track.casefold()] = name

    def act(self, action: Action) -> None:
        if isinstance(action, LearnName):
            self.enrol(action.track, action.name)

"""The robot loop: a robot's camera and microphone into the controller, its actions back to the robot.

Each sense runs on a thread of its own (the camera perceives frames, the microphone cuts and
recognises speech) and puts events on one queue; the controller takes them one at a time on the
caller's thread, so the dialogue never runs twice at once. Each event and its actions go to the
session's transcript and to the status the command shows. A lost connection is retried with
backoff (the senses started again on the new connection); then the run ends with `ConnectionLost`.
Nothing learned is lost either way: the brain writes as it learns, and the transcript is written
after every event.
"""

from __future__ import annotations

import collections
import queue
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from leolani_cli.dialogue.loop import Loop
from leolani_cli.dialogue.port import Action, Event, Say, SensorError, Utterance
from leolani_cli.senses.robot.body import ConnectionLost, Part, Robot
from leolani_cli.senses.robot.recording import SessionTranscript

# Seconds to wait before each new attempt to reach a robot that went away.
BACKOFF = (0.5, 1.0, 2.0, 4.0, 8.0)


@dataclass
class Status:
    """What the live status shows."""

    in_view: list[str] = field(default_factory=list)
    intention: str = ""
    heard: str = ""
    said: str = ""
    events: int = 0


@dataclass(frozen=True)
class _Ended:
    """A sense stopped: it ran out (a scene), failed (``error``), or the connection went (``lost``)."""

    sense: str
    lost: bool = False
    error: str | None = None


class _Locked:
    """A sink whose actions wait for a lock (the camera thread uses the same face store)."""

    def __init__(self, sink, lock: threading.Lock) -> None:
        self.sink, self.lock = sink, lock

    def act(self, action: Action) -> None:
        with self.lock:
            self.sink.act(action)


class _Hearing:
    """The recogniser, telling while it works: the camera lets frames go by meanwhile, so that on a
    small computer the words she is hearing are not kept waiting by pictures (a reply's delay is
    mostly recognition)."""

    def __init__(self, recogniser) -> None:
        self.recogniser = recogniser
        self.name = getattr(recogniser, "name", "recogniser")
        self.busy = threading.Event()

    def transcribe(self, audio):
        self.busy.set()
        try:
            return self.recogniser.transcribe(audio)
        finally:
            self.busy.clear()


class RobotRun:
    """One live session of a robot.

    Args:
        robot: the body (`open_robot`).
        loop: the controller's loop; the robot and the eyes are added to its sinks.
        eyes: perception (`Eyes.open`) for the camera; None: the camera is not used.
        recogniser: the speech recogniser for the microphone; None: the microphone is not used.
        transcript: where the session is written.
        gate: shut while she speaks (the robot's speaker shuts it).
        now: the clock of the utterances (the controller's).
        on_change: told after each event, with the status (the command redraws it).
        backoff: the waits between attempts to reconnect.
    """

    def __init__(self, robot: Robot, loop: Loop, eyes, recogniser, transcript: SessionTranscript, gate,
                 now: Callable | None = None, on_change: Callable[[Status, Event, list[Action]], None] | None = None,
                 backoff: Sequence[float] = BACKOFF) -> None:
        self.robot, self.loop, self.eyes = robot, loop, eyes
        self.recogniser = _Hearing(recogniser) if recogniser is not None else None
        self.transcript, self.gate, self.now = transcript, gate, now
        self.on_change = on_change
        self.backoff = tuple(backoff)
        self.status = Status()
        # For timing replies (bench/bench_robot.py): time.monotonic() of each reply's first Say and of
        # each utterance's arrival at the controller; the last thousand, so a day-long session stays small.
        self.replies_started: collections.deque[float] = collections.deque(maxlen=1000)
        self.heard_at: collections.deque[float] = collections.deque(maxlen=1000)
        self._events: queue.Queue = queue.Queue()
        self._stop = threading.Event()
        self._lock = threading.Lock()
        self._threads: list[threading.Thread] = []
        if eyes is not None:
            self.loop.sinks.append(_Locked(eyes, self._lock))  # LearnName enrols the face
        self.loop.sinks.append(robot)

    # --- the senses ---------------------------------------------------------------------------

    def _camera(self) -> None:
        try:
            for image in self.robot.frames(self._stop):
                if self.recogniser is not None and self.recogniser.busy.is_set():
                    continue  # words first: this frame goes by while the recogniser works
                with self._lock:
                    events = self.eyes.frame(image)
                for event in events:
                    self._events.put(event)
            self._events.put(_Ended("camera", lost=not self.robot.alive() and not self._stop.is_set()))
        except ConnectionLost:
            self._events.put(_Ended("camera", lost=True))
        except SensorError as exc:
            self._events.put(_Ended("camera", lost=not self.robot.alive(), error=str(exc)))

    def _microphone(self) -> None:
        from leolani_cli.senses.hearing.microphone import Microphone

        try:
            for utterance in Microphone(self.recogniser, self.gate, self.now, self.robot.microphone()).events():
                self._events.put(utterance)
            self._events.put(_Ended("microphone", lost=not self.robot.alive() and not self._stop.is_set()))
        except ConnectionLost:
            self._events.put(_Ended("microphone", lost=True))
        except SensorError as exc:
            self._events.put(_Ended("microphone", lost=not self.robot.alive(), error=str(exc)))

    def _start_senses(self) -> int:
        senses = []
        if self.eyes is not None and Part.CAMERA in self.robot.parts:
            senses.append(self._camera)
        if self.recogniser is not None and Part.MICROPHONE in self.robot.parts:
            senses.append(self._microphone)
        self._threads = [threading.Thread(target=s, name=f"robot-{s.__name__.strip('_')}", daemon=True)
                         for s in senses]
        for thread in self._threads:
            thread.start()
        return len(self._threads)

    # --- the loop -----------------------------------------------------------------------------

    def run(self) -> None:
        """Runs until the senses end (a scene is over) or the caller interrupts (Ctrl-C).

        Raises:
            ConnectionLost: the robot went away and did not come back after every attempt.
            KeyboardInterrupt: the user stopped it (everything is stored first: see `stop`).
        """
        running = self._start_senses()
        failures: list[str] = []
        while running:
            item = self._next()
            if isinstance(item, _Ended):
                running -= 1
                if item.error:
                    failures.append(item.error)
                if item.lost:
                    running = self._reconnect()
                continue
            try:
                self.step(item)
            except ConnectionLost:
                running = self._reconnect()
        if failures and not self.status.events:
            raise SensorError(failures[0])

    def _next(self):
        # A timeout keeps the main thread where Ctrl-C reaches it (a bare get() would not wake for it).
        while True:
            try:
                return self._events.get(timeout=0.2)
            except queue.Empty:
                continue

    def step(self, event: Event) -> list[Action]:
        """One event through the dialogue: the transcript and the status are updated, the robot acts.

        Raises:
            ConnectionLost: the robot went away while acting (every other sink has acted: a name
                learned is enrolled even when the robot could not say so).
        """
        if isinstance(event, Utterance):
            self.heard_at.append(time.monotonic())
        actions = self.loop.controller.handle(event)
        self.transcript.record(event, actions)  # what she did, written before the robot tries it
        lost: ConnectionLost | None = None
        replying = False
        for action in actions:
            if isinstance(action, Say) and not replying:
                replying = True
                self.replies_started.append(time.monotonic())  # the reply starts with its first line
            for sink in self.loop.sinks:
                if lost is not None and sink is self.robot:
                    continue
                try:
                    sink.act(action)
                except ConnectionLost as exc:
                    lost = exc
        self._update(event, actions)
        if lost is not None:
            raise lost
        return actions

    def _update(self, event: Event, actions: list[Action]) -> None:
        status = self.loop.controller.status()
        self.status.in_view = list(status["in_view"])
        self.status.intention = status["intention"]
        self.status.events += 1
        if isinstance(event, Utterance):
            self.status.heard = f"{event.text} ({event.confidence:.2f})"
        spoken = [a.text for a in actions if isinstance(a, Say)]
        if spoken:
            self.status.said = spoken[-1]
        if self.on_change is not None:
            self.on_change(self.status, event, actions)

    def _reconnect(self) -> int:
        """Waits for the senses of the lost connection, then tries again with backoff; the senses started anew.

        Raises:
            ConnectionLost: every attempt failed.
        """
        from leolani_cli.senses.robot.body import RobotError

        self._stop.set()
        for thread in self._threads:
            thread.join(timeout=5)
        self._drain()
        waited = 0.0
        for attempt, wait in enumerate(self.backoff, start=1):
            time.sleep(wait)
            waited += wait
            try:
                self.robot.reconnect()
            except RobotError:
                continue
            self._stop.clear()
            return self._start_senses()
        raise ConnectionLost(f"lost the connection to {self.robot.name}; tried {len(self.backoff)} times "
                             f"over {waited:g} s; the session is saved in {self.transcript.path}")

    def _drain(self) -> None:
        """What the senses reported before they stopped still reaches the dialogue."""
        while True:
            try:
                item = self._events.get_nowait()
            except queue.Empty:
                return
            if not isinstance(item, _Ended):
                try:
                    self.step(item)
                except ConnectionLost:
                    pass  # already reconnecting

    def stop(self) -> None:
        """Stops the senses and writes the transcript (the caller closes the robot and the brain)."""
        self._stop.set()
        self.transcript.write()

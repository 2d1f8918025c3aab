"""A spoken conversation's parts in one place: the recogniser, the microphone, the voice sinks and their gate.

`SpokenChat` is what ``leolani chat --mic/--audio/--speak/--speak-to`` builds from its options:
it opens the recogniser and the voice once, shares one `SpeakingGate` between the loudspeaker and
the microphone (so she does not hear herself), and hands out the event sources and sinks that the
chat's `Loop` runs.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from datetime import datetime
from pathlib import Path

from leolani_cli.dialogue.port import Action, ActionSink, LearnName, Utterance
from leolani_cli.senses.errors import SenseError
from leolani_cli.senses.gate import SpeakingGate
from leolani_cli.senses.hearing.recognition import DEFAULT_RECOGNISER, Recogniser, expect, open_recogniser, parse_spec
from leolani_cli.senses.voice.synthesis import DEFAULT_SYNTHESISER


class SpokenChat:
    """The speech side of a chat.

    Args:
        asr: the recogniser spec, ``NAME[:MODEL]``; None: no listening (text only, with a voice).
        speak: say the replies aloud on the loudspeaker.
        speak_to: write each reply as a WAV file in this directory.
        voice: the synthesiser spec, ``NAME[:VOICE]``.
        input_device: the microphone (sounddevice's name or number); None: the default.
        output_device: the loudspeaker; None: the default.
        recogniser: an open recogniser to use instead of opening ``asr`` (tests, a long-lived process).
        expected_names: names the recogniser is told to expect: the friends in her brain and her own
            name; the names she learns in the chat are added as she learns them (``LearnName``).

    Raises:
        SenseError: a recogniser, model, synthesiser or device that cannot be had (one line).
    """

    def __init__(self, asr: str | None = DEFAULT_RECOGNISER, speak: bool = False, speak_to: Path | None = None,
                 voice: str = DEFAULT_SYNTHESISER, input_device: int | str | None = None,
                 output_device: int | str | None = None, recogniser: Recogniser | None = None,
                 expected_names: Iterable[str] = ()) -> None:
        from leolani_cli.senses.voice.sinks import Loudspeaker, WavReplies
        from leolani_cli.senses.voice.synthesis import open_synthesiser

        self.gate = SpeakingGate()
        self.input_device = input_device
        self.sinks: list[ActionSink] = []
        if speak or speak_to is not None:
            synthesiser = open_synthesiser(voice)
            if speak:
                self.sinks.append(Loudspeaker(synthesiser, self.gate, output_device))
            if speak_to is not None:
                self.sinks.append(WavReplies(speak_to, synthesiser))
        if asr is not None and recogniser is None:
            parse_spec(asr)  # an unknown name is told before the seconds a model takes to load
        self._asr = asr
        self._recogniser = recogniser
        self._expected = list(expected_names)
        if recogniser is not None:
            expect(recogniser, self._expected)
        self.sinks.append(_NamesLearned(self))

    def expect(self, names: Iterable[str]) -> None:
        """More names for the recogniser to expect (told to it now, or when it is loaded)."""
        names = list(names)
        self._expected += names
        if self._recogniser is not None:
            expect(self._recogniser, names)

    @property
    def recogniser(self) -> Recogniser:
        """The recogniser, loaded on first use.

        Raises:
            RecogniserError: no recogniser was asked for, or it cannot be loaded.
        """
        if self._recogniser is None:
            from leolani_cli.senses.errors import RecogniserError

            if self._asr is None:
                raise RecogniserError("no speech recogniser was chosen (--asr NAME[:MODEL])")
            self._recogniser = open_recogniser(self._asr)
            expect(self._recogniser, self._expected)
        return self._recogniser

    def microphone_events(self, now: Callable[[], datetime] | None = None) -> Iterator[Utterance]:
        """What the microphone hears, one utterance at a time, until interrupted.

        Raises:
            DeviceError: no microphone can be opened (the message names the device).
        """
        from leolani_cli.senses.hearing.microphone import Microphone, sounddevice_stream

        stream = sounddevice_stream(self.input_device)  # the missing device is told before a model loads
        return Microphone(self.recogniser, self.gate, now, stream).events()

    def audio_events(self, files: Iterable[Path], now: Callable[[], datetime] | None = None,
                     on_error: Callable[[SenseError], None] | None = None) -> Iterator[Utterance]:
        """One utterance per audio file; a file that cannot be heard goes to ``on_error`` and the turns go on."""
        from leolani_cli.senses.hearing.listening import audio_turns

        return audio_turns(files, self.recogniser, now, on_error)


class _NamesLearned:
    """A sink: each name the dialogue learns is one the recogniser should expect from then on."""

    def __init__(self, chat: SpokenChat) -> None:
        self._chat = chat

    def act(self, action: Action) -> None:
        if isinstance(action, LearnName):
            self._chat.expect([action.name])

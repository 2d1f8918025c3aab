"""Action sinks that speak: `Say` aloud on the loudspeaker, or one WAV file per reply in a directory.

Each ignores every action but `Say`, as a sink of the port does with what it cannot carry out.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from leolani_cli.dialogue.port import Action, Say
from leolani_cli.senses.errors import DeviceError, VoiceError
from leolani_cli.senses.gate import SpeakingGate
from leolani_cli.senses.hearing.audio import RATE, Audio, write_wav
from leolani_cli.senses.voice.synthesis import Synthesiser


def output_device_name(device: int | str | None = None) -> str:
    """The name of the output device replies would be played on.

    Raises:
        DeviceError: sounddevice or PortAudio is missing, or there is no such output device.
    """
    from leolani_cli.senses.hearing.microphone import sounddevice_module

    sd = sounddevice_module()
    wanted = "the default output device" if device is None else f"output device {device!r}"
    try:
        return str(sd.query_devices(device, kind="output")["name"])
    except (ValueError, sd.PortAudioError) as exc:
        raise DeviceError(f"no loudspeaker: cannot open {wanted} ({' '.join(str(exc).split())}); "
                          "--speak-to DIR writes the replies as WAV files instead") from None


class Loudspeaker:
    """Says each `Say` aloud, with the microphone's gate shut while it does.

    Args:
        synthesiser: the voice (`open_synthesiser`).
        gate: the gate the microphone listens through; None: a gate of its own.
        device: the sound card (sounddevice's device name or number); None: the default.
        play: plays audio to the end; None: sounddevice on ``device`` (checked to exist first).

    Raises:
        DeviceError: there is no such output device.
    """

    def __init__(self, synthesiser: Synthesiser, gate: SpeakingGate | None = None,
                 device: int | str | None = None, play: Callable[[Audio], None] | None = None) -> None:
        if play is None:
            output_device_name(device)
            play = _sounddevice_player(device)
        self.synthesiser = synthesiser
        self.gate = gate or SpeakingGate()
        self._play = play

    def act(self, action: Action) -> None:
        if not isinstance(action, Say):
            return
        audio = self.synthesiser.synthesise(action.text)
        with self.gate.speaking():
            self._play(audio)


def _sounddevice_player(device: int | str | None) -> Callable[[Audio], None]:
    from leolani_cli.senses.hearing.microphone import sounddevice_module

    sd = sounddevice_module()

    def play(audio: Audio) -> None:
        sd.play(audio.samples, RATE, device=device, blocking=True)

    return play


class WavReplies:
    """Writes each `Say` as the next WAV file in a directory: ``reply-0001.wav``, ``reply-0002.wav``, ...

    Numbering goes on after the replies already there, so a second conversation does not overwrite
    the first.

    Args:
        directory: where the files go (made if missing).
        synthesiser: the voice.

    Raises:
        VoiceError: the directory cannot be made or is a file.
    """

    def __init__(self, directory: Path | str, synthesiser: Synthesiser) -> None:
        self.directory = Path(directory)
        if self.directory.exists() and not self.directory.is_dir():
            raise VoiceError(f"--speak-to needs a directory, and {self.directory} is a file")
        try:
            self.directory.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise VoiceError(f"cannot make the directory {self.directory}: {exc.strerror}") from None
        self.synthesiser = synthesiser
        taken = [int(p.stem.removeprefix("reply-")) for p in self.directory.glob("reply-*.wav")
                 if p.stem.removeprefix("reply-").isdigit()]
        self.count = max(taken, default=0)
        self.written: list[Path] = []

    def act(self, action: Action) -> None:
        if not isinstance(action, Say):
            return
        audio = self.synthesiser.synthesise(action.text)
        self.count += 1
        path = self.directory / f"reply-{self.count:04d}.wav"
        write_wav(audio, path)
        self.written.append(path)

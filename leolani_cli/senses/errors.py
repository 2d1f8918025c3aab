"""The senses' own errors: one line each, naming the file, device or package at fault."""

from leolani_cli.dialogue.port import SensorError


class SenseError(SensorError):
    """A sense or a voice cannot do what was asked (bad audio, a missing device, model or package)."""


class AudioError(SenseError):
    """An audio file is missing, empty, not a WAV file, silent or clipped."""


class RecogniserError(SenseError):
    """A speech recogniser is unknown, not installed, or its model cannot be loaded."""


class DeviceError(SenseError):
    """A sound device (microphone or loudspeaker) is missing or cannot be opened."""


class VoiceError(SenseError):
    """Speech cannot be synthesised (the synthesiser is missing or failed)."""

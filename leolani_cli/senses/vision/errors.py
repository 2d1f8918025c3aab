"""The errors of vision. Each message is one line that names the file concerned."""

from leolani_cli.dialogue.port import SensorError


class PerceptionError(SensorError):
    """Perception could not be done."""


class MediaError(PerceptionError):
    """An image, a video or a directory cannot be perceived: missing, empty, corrupt or too large."""


class VisionUnavailable(PerceptionError):
    """The libraries or model files of the ``vision`` extra are not installed."""

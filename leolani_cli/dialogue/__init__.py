"""Layer II, the conversation flow: events and the transcript language, the BDI controller, replay.

Importing this package does no work; see `controller.Controller`, `transcript.read_transcript`
and `replay.replay_file`.
"""

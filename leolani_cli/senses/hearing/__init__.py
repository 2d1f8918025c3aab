"""Hearing: audio files and the microphone, voice activity detection, speech recognisers.

Sound comes in as `Audio` (16 kHz mono, what every recogniser here takes), is cut into utterances
by WebRTC voice activity detection (`vad`), and a `Recogniser` (chosen by name, `recognisers`)
turns each into a `Transcript`; `turns` and `microphone` make the port's `Utterance` events of them.
"""

"""Leolani's senses as event sources and her voice as an action sink (paper §4.I).

``hearing`` turns sound into `Utterance` events (voice activity detection and speech recognisers);
``voice`` says the `Say` actions aloud or writes them as WAV files. Both know nothing of terminals:
the commands hand them files, devices and a clock.
"""

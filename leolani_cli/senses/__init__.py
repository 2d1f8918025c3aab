"""Leolani's senses (paper §4.I): what she sees and hears, turned into the port's events.

Importing this package does no work: the heavy libraries (dlib, OpenCV) load when first used.
"""

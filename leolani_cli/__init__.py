"""Leolani: a command-line social-robot brain with a theory of mind."""

__version__ = "0.1.0"

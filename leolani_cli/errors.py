"""The command line's own exceptions; `leolani_cli.app` maps each to a one-line error and an exit code.

A leaf module: it imports nothing of the project, so every command (and the dialogue) can raise
these without importing the app.
"""


class InputError(Exception):
    """An input file or text given on the command line is missing or malformed."""

"""Exit codes, in one place (as httpie's ExitStatus)."""

import enum


class ExitStatus(enum.IntEnum):
    OK = 0
    FAILURE = 1  # the command ran and the answer is "no" (a transcript failed, a check did not pass)
    USAGE = 2  # the command line was wrong
    BRAIN = 3  # the brain could not be opened, read or written
    INPUT = 4  # an input file or text was missing or malformed
    INTERNAL = 70  # a bug: reported in one line (LEOLANI_DEBUG=1 shows the traceback)
    INTERRUPTED = 130

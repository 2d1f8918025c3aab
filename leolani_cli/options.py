"""Options shared by several commands, each defined here once."""

from __future__ import annotations

from typing import Annotated, Any, Optional

import typer

_LOCATION = (
    "LOCATION is a directory (embedded Oxigraph), 'memory:', or a SPARQL endpoint URL "
    "(QUERY_URL or QUERY_URL|UPDATE_URL)."
)


def _brain_option(meaning: str, from_environment: bool) -> Any:
    # One spelling of --brain and of what a location is; only what the brain is for differs.
    return Annotated[
        Optional[str],
        typer.Option(
            "--brain",
            metavar="LOCATION",
            envvar="LEOLANI_BRAIN" if from_environment else None,
            help=f"{meaning} {_LOCATION}",
            show_default=False,
        ),
    ]


BrainOption = _brain_option(
    "The brain to use. Default: the brain in the user data dir.", from_environment=True
)

# Replay and parse do not read LEOLANI_BRAIN: the brain someone chats with every day must not
# receive golden transcripts, nor change what `parse` prints, unless they name it on purpose.
ReplayBrainOption = _brain_option(
    "Replay onto this brain and write everything the transcripts tell her into it. "
    "Default: a fresh memory brain for each transcript (LEOLANI_BRAIN is not read).",
    from_environment=False,
)
ContextBrainOption = _brain_option(
    "Take the people this brain knows as friends as known people, so their names are recognised "
    "as persons. Default: no brain (LEOLANI_BRAIN is not read).",
    from_environment=False,
)

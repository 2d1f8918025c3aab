"""Options shared by several commands."""

from typing import Annotated, Optional

import typer

BrainOption = Annotated[
    Optional[str],
    typer.Option(
        "--brain",
        envvar="LEOLANI_BRAIN",
        help="The brain: a directory (embedded Oxigraph), 'memory:', or a SPARQL endpoint URL "
        "(QUERY_URL or QUERY_URL|UPDATE_URL). Default: the brain in the user data dir.",
        show_default=False,
    ),
]

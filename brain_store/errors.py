"""The brain's own exceptions. Each message is one line that names the path or URL concerned."""


class BrainError(Exception):
    """Anything that went wrong opening, reading or writing a brain."""


class BrainNotFound(BrainError):
    """There is no brain at the given location."""


class UnknownBackend(BrainError):
    """No backend serves the location's scheme (none registered, none installed)."""


class BrainBusy(BrainError):
    """Another process holds the embedded brain open for writing."""


class BrainCorrupt(BrainError):
    """The location holds something that is not a readable Leolani brain."""


class EndpointError(BrainError):
    """A remote SPARQL endpoint could not be reached or answered with an error."""


class FormatError(BrainError):
    """Data to import or export is not in the named RDF format, or cannot be parsed."""

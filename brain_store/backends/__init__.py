"""Brain backends: one interface (`Backend`), implementations beside it, chosen by location.

Every backend, the default included, registers itself in `brain_store.backends.registry` the same
way and is imported only when a location asks for it (as rdflib's store plugins); installed
packages add theirs through the ``leolani.backends`` entry-point group.
"""

from brain_store.backends.base import Backend
from brain_store.backends.registry import (
    ENTRY_POINT_GROUP,
    PATH,
    BackendFactory,
    find_backend,
    open_backend,
    register_backend,
)

__all__ = ["Backend", "BackendFactory", "ENTRY_POINT_GROUP", "PATH", "find_backend", "open_backend", "register_backend"]

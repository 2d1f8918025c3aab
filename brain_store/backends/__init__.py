"""Brain backends: one interface (`Backend`), implementations beside it, chosen by location.

Every backend, the default included, registers itself here the same way and is imported only when
a location asks for it (as rdflib's store plugins).
"""

from brain_store.backends.base import Backend, open_backend, register_backend

__all__ = ["Backend", "open_backend", "register_backend"]

"""Which backend a location names: a registry of backends by location scheme.

As rdflib's plugin registry, every backend, the built-in ones too, is registered the same way: by
the dotted path of a factory (``"package.module:function"``), imported only when a location asks
for it, so opening an in-memory brain never imports rdflib or the HTTP client. A location's scheme
is what comes before its first ``:`` (``memory:``, ``https://…``); a location without one is a
directory on disk (`PATH`). Third-party packages add backends without any code of ours running
theirs first: an entry point in the group ``leolani.backends``, named for the scheme, whose value
is the factory, e.g. in their ``pyproject.toml``::

    [project.entry-points."leolani.backends"]
    graphdb = "leolani_graphdb:open_graphdb"
"""

from __future__ import annotations

import importlib
import re
from collections.abc import Callable, Iterable
from dataclasses import dataclass

from brain_store.backends.base import Backend
from brain_store.errors import BrainError, UnknownBackend

PATH = ""  # the scheme of a location that has none: a directory on disk
ENTRY_POINT_GROUP = "leolani.backends"

# A factory takes the location and whether to create a brain missing there (``create``).
BackendFactory = Callable[[str, bool], Backend]

# RFC 3986's scheme syntax, of two characters at least, so that "C:\brains" stays a path.
_SCHEME = re.compile(r"([A-Za-z][A-Za-z0-9+.-]+):")


@dataclass(frozen=True)
class BackendPlugin:
    """A registered backend: its name (as `Backend.name` gives it) and its factory's dotted path."""

    name: str
    target: str

    def factory(self) -> BackendFactory:
        """Imports the factory.

        Raises:
            BrainError: the backend's module needs a package that is not installed, or has no
                such factory.
        """
        module_name, _, function = self.target.partition(":")
        try:
            module = importlib.import_module(module_name)
        except ImportError as exc:
            raise BrainError(f"the {self.name} backend needs a package that is not installed: {exc.name}") from exc
        try:
            return getattr(module, function)
        except AttributeError:
            raise BrainError(f"the {self.name} backend has no factory {self.target}") from None


_SCHEMES: dict[str, BackendPlugin] = {}
_ALIASES: dict[str, BackendPlugin] = {}


def register_backend(name: str, target: str, *, schemes: Iterable[str] | None = None, aliases: Iterable[str] = ()) -> None:
    """Registers a backend; a later registration of the same scheme replaces the earlier one.

    Args:
        name: the backend's name.
        target: its factory, ``"package.module:function"``, taking ``(location, create)`` and
            returning a `Backend`; imported when a location first asks for it.
        schemes: the location schemes it serves, without the colon (``"memory"`` for
            ``memory:…``; `PATH` for locations without a scheme). By default, its name.
        aliases: whole locations that name it too (``":memory:"``), in any case.
    """
    plugin = BackendPlugin(name, target)
    for scheme in (name,) if schemes is None else schemes:
        _SCHEMES[scheme.lower()] = plugin
    for alias in aliases:
        _ALIASES[alias.lower()] = plugin


def location_scheme(location: str) -> str:
    """A location's scheme, lower-cased (`PATH` for a location without one)."""
    match = _SCHEME.match(location)
    return match.group(1).lower() if match else PATH


def find_backend(location: str) -> BackendPlugin:
    """The backend a location names: by alias, else by scheme, registered or an entry point's.

    Raises:
        UnknownBackend: no backend serves the location's scheme.
    """
    plugin = _ALIASES.get(location.lower())
    if plugin is not None:
        return plugin
    scheme = location_scheme(location)
    plugin = _SCHEMES.get(scheme) or _discover(scheme)
    if plugin is None:
        known = ", ".join(f"{s}:" for s in sorted(_SCHEMES) if s != PATH)
        raise UnknownBackend(
            f"no brain backend serves the scheme '{scheme}:' of {location} (known: {known}, or a directory)"
        )
    return plugin


def _discover(scheme: str) -> BackendPlugin | None:
    """The backend an installed package offers for this scheme in the entry-point group, now
    registered. Only a scheme nothing registered is looked up, so opening a built-in backend
    reads no package's metadata."""
    # Imported here: importlib.metadata costs some 25 ms of a cold start that never needs it.
    from importlib.metadata import entry_points

    for entry in entry_points(group=ENTRY_POINT_GROUP):
        if entry.name.lower() == scheme:
            register_backend(entry.name, entry.value, schemes=[scheme])
            return _SCHEMES[scheme]
    return None


def open_backend(location: str, create: bool = True) -> Backend:
    """Opens the backend a location names.

    Args:
        location: a directory, or a location of a registered scheme.
        create: create a brain missing at the location (where the backend can).

    Raises:
        BrainError: no backend serves the location, or it cannot be opened.
    """
    plugin = find_backend(location)
    return plugin.factory()(location, create)


# The built-in backends, registered as any plugin registers its own.
register_backend("oxigraph", "brain_store.backends.oxigraph_store:open_embedded", schemes=[PATH])
register_backend("memory", "brain_store.backends.oxigraph_store:open_memory", aliases=["memory", ":memory:"])
register_backend("sparql", "brain_store.backends.sparql:open_sparql", schemes=["http", "https"])
register_backend("rdflib", "brain_store.backends.rdflib_store:open_rdflib", aliases=["rdflib"])

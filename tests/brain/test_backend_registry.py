"""Backends are chosen by location scheme through the registry, and a plugin adds one as ours are added."""

from __future__ import annotations

import pytest
from pyoxigraph import Store

from brain_store import BrainError, BrainNotFound, UnknownBackend, open_brain
from brain_store.backends import ENTRY_POINT_GROUP, find_backend, register_backend, registry
from brain_store.backends.oxigraph_store import OxigraphBackend
from tests.brain.helpers import say
from tests.brain.test_locations import leolani

# The brains of `shelf:NAME` locations, kept for the life of the process.
SHELVES: dict[str, Store] = {}


def open_shelf(location: str, create: bool = True) -> OxigraphBackend:
    """A backend of the ``shelf:NAME`` scheme: in-memory Oxigraph stores kept by name, so a brain
    closed and opened again under the same name still holds what it was told."""
    name = location.partition(":")[2]
    if name not in SHELVES:
        if not create:
            raise BrainNotFound(f"no brain on shelf {name}")
        SHELVES[name] = Store()
    return OxigraphBackend(SHELVES[name], "shelf", location)


@pytest.fixture(autouse=True)
def own_registry(monkeypatch):
    """Whatever a test registers is forgotten after it."""
    monkeypatch.setattr(registry, "_SCHEMES", dict(registry._SCHEMES))
    monkeypatch.setattr(registry, "_ALIASES", dict(registry._ALIASES))
    SHELVES.clear()


@pytest.mark.parametrize(
    ("location", "backend"),
    [
        ("memory:", "memory"), (":memory:", "memory"), ("Memory", "memory"),
        ("rdflib:", "rdflib"), ("rdflib:memory", "rdflib"), ("RDFLIB", "rdflib"),
        ("http://127.0.0.1:7878/query", "sparql"), ("HTTPS://example.org/repositories/leolani", "sparql"),
        ("/var/brains/leolani", "oxigraph"), ("brain", "oxigraph"), ("~/brain", "oxigraph"),
        ("brains/at:noon", "oxigraph"), ("./at:noon", "oxigraph"), ("C:\\brains\\leolani", "oxigraph"),
    ],
)
def test_built_in_locations_name_their_backends_by_scheme(location, backend):
    assert find_backend(location).name == backend


def test_a_backend_registered_for_a_new_scheme_opens_brains_there():
    register_backend("shelf", f"{__name__}:open_shelf")
    with open_brain("shelf:lab") as brain:
        say(brain, "Lenka", "Lenka", "be-from", "Serbia")
        assert brain.stats().backend == "shelf"
    with open_brain("SHELF:lab") as again:
        assert [(a.subject, a.object) for a in again.answer("Lenka", None, None)] == [("Lenka", "Serbia")]
    with open_brain("shelf:home") as other:
        assert other.answer(None, None, None) == []
    with pytest.raises(BrainNotFound, match="no brain on shelf attic"):
        open_brain("shelf:attic", create=False)


def test_an_unknown_scheme_is_an_error_naming_the_scheme():
    with pytest.raises(UnknownBackend) as caught:
        open_brain("shelf:lab")
    assert isinstance(caught.value, BrainError)
    assert str(caught.value) == (
        "no brain backend serves the scheme 'shelf:' of shelf:lab (known: http:, https:, memory:, rdflib:, or a directory)"
    )
    result = leolani("brain", "stats", "--brain", "shelf:lab")
    assert (result.returncode, result.stdout) == (3, "")
    assert result.stderr == f"leolani: error: {caught.value}\n"


def test_a_backend_whose_package_is_missing_says_which():
    register_backend("ghost", "leolani_ghost_backend_not_installed:open_ghost")
    with pytest.raises(BrainError, match="the ghost backend needs a package that is not installed: leolani_ghost_backend"):
        open_brain("ghost:1")


def test_an_installed_package_adds_a_backend_through_its_entry_point(tmp_path, monkeypatch):
    # A distribution as pip installs it: its metadata, and the entry point naming the scheme.
    info = tmp_path / "leolani_shelf-1.0.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: leolani-shelf\nVersion: 1.0\n")
    (info / "entry_points.txt").write_text(f"[{ENTRY_POINT_GROUP}]\nplugged = {__name__}:open_shelf\n")
    with pytest.raises(UnknownBackend, match="'plugged:'"):
        open_brain("plugged:lab")
    monkeypatch.syspath_prepend(str(tmp_path))
    with open_brain("plugged:lab") as brain:
        say(brain, "Bram", "Bram", "like", "romantic movies")
        assert brain.stats().backend == "shelf"
    assert find_backend("plugged:lab").target == f"{__name__}:open_shelf"
    with open_brain("plugged:lab") as again:
        assert [a.object for a in again.answer("bram", "like", None)] == ["romantic movies"]

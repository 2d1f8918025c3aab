"""The HTTP requests a remote brain makes, counted around the real backend's one exit to the
network (`SparqlBackend._post`): every request still goes to the real server, so what a test
counts is what the brain sent and what the server answered."""

from __future__ import annotations

from typing import NamedTuple

import pytest

from brain_store.backends import sparql


class Request(NamedTuple):
    """One request: its form field (``query`` or ``update``), whether its answer was waited for,
    and its text with its white space folded (bound values are inside it)."""

    field: str
    waited: bool
    text: str


def record(monkeypatch: pytest.MonkeyPatch) -> list[Request]:
    """Every request any remote brain of this process makes from now on, in order, until
    ``monkeypatch.undo()`` (or the test's end)."""
    made: list[Request] = []
    original = sparql.SparqlBackend._post

    def counted(self, url, field, text, accept=None, wait=True):
        made.append(Request(field, wait, " ".join(text.split())))
        return original(self, url, field, text, accept, wait)

    monkeypatch.setattr(sparql.SparqlBackend, "_post", counted)
    return made


def kinds(made: list[Request]) -> list[tuple[str, bool]]:
    """The requests as (field, waited): their sequence, without their texts."""
    return [(r.field, r.waited) for r in made]


def reads_before_writes(made: list[Request]) -> list[list[str]]:
    """The texts of the queries before each update, one list per update."""
    runs: list[list[str]] = []
    run: list[str] = []
    for r in made:
        if r.field == "update":
            runs.append(run)
            run = []
        else:
            run.append(r.text)
    return runs

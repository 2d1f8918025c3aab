"""Fixtures of the reliability tests: a fresh Oxigraph server for one test (a test module that
needs another kind, or one for all its tests, defines its own ``server``)."""

from __future__ import annotations

import pytest

from tests.reliability import servers


@pytest.fixture()
def server(tmp_path):
    """A real `oxigraph serve` on a free loopback port, with its own store, stopped after the test."""
    started = servers.start_oxigraph(tmp_path / "oxigraph")
    yield started
    started.stop()

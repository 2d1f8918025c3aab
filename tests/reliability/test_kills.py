"""SIGKILL at random moments, including the first second (a brain being created): every brain
opens again, is consistent and holds every acknowledged statement. bench/bench_reliability.py
runs the same trials 100 times and more (docs/PERFORMANCE.md)."""

from __future__ import annotations

import random

from tests.reliability import kills

TRIALS = 10


def test_killed_chats_leave_brains_that_open_consistent_with_nothing_acknowledged_lost(tmp_path):
    rng = random.Random(15)
    results = [kills.trial(tmp_path / f"brain{i}", 2.5, rng) for i in range(TRIALS)]
    assert [r for r in results if not r.opened or r.problems or r.lost] == []
    assert any(r.killed_after < 1.0 for r in results)
    assert any(r.acknowledged for r in results)  # the kills also land mid-conversation


def test_a_half_made_brain_is_finished_on_the_next_open_with_a_message(tmp_path):
    from brain_store import open_brain

    location = tmp_path / "brain"
    (location / "store").mkdir(parents=True)  # what a creator killed before writing the marker leaves
    import subprocess

    done = subprocess.run([kills.LEOLANI, "brain", "check", "--brain", str(location)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stderr == f"leolani: finishing brain {location}, whose creation was interrupted\n"
    with open_brain(str(location), create=False) as brain:
        assert brain.check() == []


def test_two_chats_creating_one_brain_at_once_race_to_busy_not_to_an_error(tmp_path):
    import subprocess
    import time

    location = str(tmp_path / "brain")
    command = [kills.LEOLANI, "chat", "--brain", location]
    # Both start together; stdin stays open, so the one that wins the store's lock keeps it.
    first, second = (subprocess.Popen(command, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                      text=True) for _ in range(2))
    time.sleep(6)  # longer than the wait for a busy brain
    outcomes = []
    for p in (first, second):
        out, err = p.communicate("@friend Ann\n[Ann arrives]\n", timeout=120)
        outcomes.append((p.returncode, err.strip()))
    winners = [o for o in outcomes if o[0] == 0]
    losers = [o for o in outcomes if o[0] != 0]
    assert len(winners) == 1 and len(losers) == 1, outcomes
    assert losers[0][1].startswith(f"leolani: error: brain {location} is busy"), losers

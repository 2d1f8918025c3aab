"""Queries and rows read by each seen-objects question (load-independent), and its time, on a brain."""
import sys, time
from datetime import datetime
from brain_store import open_brain
from leolani_cli.dialogue.clock import WallClock
from leolani_cli.dialogue.controller import Controller
from leolani_cli.dialogue.port import FaceAppears, Say, Utterance
QUESTIONS = ["What have you seen?", "And the rest?", "Have you seen a cup?", "How many cats have you seen?",
             "Where did you see a dog?", "What animals did you see?", "How many objects have you seen?"]
b = open_brain(sys.argv[1], create=False)
backend = b.backend
stats = {"q": 0, "rows": 0}
select = backend.select
def counted(*a, **k):
    rows = select(*a, **k)
    stats["q"] += 1; stats["rows"] += len(rows)
    return rows
backend.select = counted
c = Controller(b, WallClock())
c.handle(FaceAppears("person1", "person1", time=datetime(2018, 6, 4, 9)))
for rnd in range(3):
    for q in QUESTIONS:
        stats.update(q=0, rows=0)
        t = time.perf_counter()
        out = c.handle(Utterance(q, "person1"))
        ms = (time.perf_counter() - t) * 1000
        said = " ".join(a.text for a in out if isinstance(a, Say))
        if rnd == 2:
            print(f"{q:34} {ms:8.1f} ms {stats['q']:4} queries {stats['rows']:7} rows | {said[:90]}")
b.close()

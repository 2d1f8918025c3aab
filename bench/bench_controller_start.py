"""Controller start on a brain (median of N, each a fresh Controller), and `leolani query` wall time."""
import statistics, sys, time
from brain_store import open_brain
from leolani_cli.dialogue.clock import WallClock
from leolani_cli.dialogue.controller import Controller
b = open_brain(sys.argv[1], create=False)
Controller(b, WallClock())  # warm: imports, grammar
times = []
for _ in range(int(sys.argv[2])):
    t = time.perf_counter(); Controller(b, WallClock()); times.append((time.perf_counter() - t) * 1000)
print(f"controller start ms: median {statistics.median(times):.1f} min {min(times):.1f} max {max(times):.1f}")
b.close()

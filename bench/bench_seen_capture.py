"""What a camera's sighting costs on a brain (it writes: give a copy, `bench/snapshot.py`): the
median and p95 of ``Brain.capture_observation`` of objects seen before, with the queries each
makes, and the first answer that counts what is not kept yet (the winning labels of every object,
`brain_store.seen_labels`).

    PYTHONPATH=. python bench/bench_seen_capture.py COPY_OF_A_BRAIN [N]
"""
import statistics, sys, time
from datetime import datetime, timedelta
from brain_store import open_brain
from brain_store.model import Observation
b = open_brain(sys.argv[1], create=False)
n = int(sys.argv[2]) if len(sys.argv) > 2 else 200
if hasattr(b, "seen_by_label"):
    t = time.perf_counter()
    b.seen_by_label([])
    print(f"first count of the winning labels: {(time.perf_counter() - t) * 1000:.1f} ms")
labels = sorted(b.object_labels().values())
queries = [0]
select, ask = b.backend.select, b.backend.ask
def counted_select(*a, **k):
    queries[0] += 1
    return select(*a, **k)
def counted_ask(*a, **k):
    queries[0] += 1
    return ask(*a, **k)
b.backend.select, b.backend.ask = counted_select, counted_ask
times = []
start = datetime(2018, 7, 1, 9)
for i in range(n):
    # the objects of `bench/snapshot_with_sightings.py` ("o0" …) seen again, as some label, less surely
    obs = Observation("front-camera", labels[i % len(labels)], 0.5, start + timedelta(seconds=i), object_id=f"o{i % 2000}")
    t = time.perf_counter()
    b.capture_observation(obs)
    times.append((time.perf_counter() - t) * 1000)
times.sort()
print(f"capture_observation x{n}: median {statistics.median(times):.2f} ms, p95 {times[int(0.95 * n)]:.2f} ms, "
      f"{queries[0] / n:.1f} queries each")
b.close()

"""A snapshot of the kept 1M brain with 20,000 friends and 4,000 sightings (2,000 objects, 20 kinds).

    PYTHONPATH=. python bench/snapshot_with_sightings.py TARGET [KEPT_1M_BRAIN]
"""
import sys, time
from datetime import datetime, timedelta
from bench.snapshot import snapshot
from brain_store import open_brain, grasp
from brain_store.model import Observation
target = sys.argv[1]
snapshot(sys.argv[2] if len(sys.argv) > 2 else '/work/bench-brains/s7/brain-1000000', target)
b = open_brain(target, create=False)
t0 = time.time()
b.backend.add([q for i in range(20000) for q in grasp.person_source_quads(f'person{i}', friend=True)])
print("friends", time.time() - t0, flush=True)
kinds = ["cup", "cat", "chair", "bottle", "book", "dog", "laptop", "plant", "banana", "apple",
         "table", "phone", "bird", "horse", "clock", "vase", "bowl", "teddy bear", "umbrella", "backpack"]
start = datetime(2018, 5, 1, 9, 0)
t0 = time.time()
for i in range(2000):
    for k in range(2):
        b.capture_observation(Observation("front-camera", kinds[i % len(kinds)], 0.6 + 0.1 * k,
                                          start + timedelta(minutes=i, seconds=k), object_id=f"o{i}"))
print("sightings", time.time() - t0, flush=True)
b.close()

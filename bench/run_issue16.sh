#!/bin/bash
# Every figure of issue 16, three runs each, on the brains `bench_brain.py --keep B` built.
# Usage: B=DIR [OUT=DIR] bench/run_issue16.sh   (the log is OUT/final.log)
set -u
cd "$(dirname "$0")/.."
OUT=${OUT:-/tmp/issue16}; mkdir -p "$OUT"
PY=.venv/bin/python
B=${B:?the directory of the kept brains}
log() { echo "== $* $(date +%T) load $(cut -d' ' -f1-3 /proc/loadavg)"; }
{
log "bench_brain build 10k 100k (import figures, 3 runs)"
for r in 1 2 3; do
  rm -rf /tmp/bb-$r; $PY bench/bench_brain.py --sizes 10000 100000 --rdflib-max 0 --markdown --workdir /tmp/bb-$r 2>&1 | grep -v "^{"; rm -rf /tmp/bb-$r
done
log "bench_brain reuse 1M (capture+thoughts, questions, 3 runs)"
for r in 1 2 3; do
  $PY bench/bench_brain.py --sizes 1000000 --rdflib-max 0 --markdown --reuse 1000000 $B/brain-1000000 --workdir /tmp/bbr 2>&1 | grep -v "^{"
done
log "bench_dialogue 1M (3 runs)"
for r in 1 2 3; do
  $PY bench/bench_dialogue.py --sizes --brain 1000000 $B/brain-1000000 --rounds 3 --slowest 3 2>&1
done
log "bench_remote 100k (3 runs)"
for r in 1 2 3; do
  $PY bench/bench_remote.py --brain 100000 $B/brain-100000 --rounds 3 2>&1 | grep -v "^    "
done
log "cold start 100k (3 runs)"
for r in 1 2 3; do
  $PY bench/bench_cold_start.py --brain $B/brain-100000 --runs 7 2>&1 | tail -8
done
log "store size 10k"
$PY bench/bench_store_size.py --claims 10000 2>&1 | head -3
log done
} > "$OUT/final.log" 2>&1

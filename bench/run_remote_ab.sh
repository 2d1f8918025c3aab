#!/bin/bash
# The remote brain beside the embedded one, the code before and after taking turns: three runs of
# ROUNDS (default 1) rounds each of bench/bench_remote.py on snapshots of the kept 100k brain.
#   bench/run_remote_ab.sh BEFORE_TREE [AFTER_TREE]
# BEFORE_TREE: a tree of the code before (git archive COMMIT | tar -x -C DIR) with this
# bench/bench_remote.py copied in. Both run with this tree's venv.
set -e
BEFORE=${1:?a tree of the code before}
AFTER=${2:-$(cd "$(dirname "$0")/.." && pwd)}
PY="$AFTER/.venv/bin/python"
BRAIN=${BRAIN:-/work/bench-brains/brain-100000}
for run in 1 2 3; do
  for tree in "$BEFORE" "$AFTER"; do
    cd "$tree"
    echo "== $tree run $run $(date +%T) load $(cut -d' ' -f1-3 /proc/loadavg)"
    "$PY" bench/bench_remote.py --brain 100000 "$BRAIN" --rounds "${ROUNDS:-1}" 2>&1 | grep -v "^    "
  done
done

#!/bin/bash
# The remote brain beside the embedded one, the code before and after taking turns: three runs of
# ROUNDS (default 1) rounds each of bench/bench_remote.py on snapshots of the kept 100k brain.
#   bench/run_remote_ab.sh BEFORE_TREE [AFTER_TREE]
# BEFORE_TREE: a checkout of the code before, with bench/bench_remote.py. Each tree runs with its
# own venv (.venv), else with this tree's.
set -e
BEFORE=${1:?a tree of the code before}
AFTER=${2:-$(cd "$(dirname "$0")/.." && pwd)}
HERE="$(cd "$(dirname "$0")/.." && pwd)/.venv/bin/python"
BRAIN=${BRAIN:-/work/bench-brains/s5/brain-100000}
for run in 1 2 3; do
  for tree in "$BEFORE" "$AFTER"; do
    cd "$tree"
    PY="$tree/.venv/bin/python"
    [ -x "$PY" ] || PY="$HERE"
    echo "== $tree run $run $(date +%T) load $(cut -d' ' -f1-3 /proc/loadavg)"
    "$PY" bench/bench_remote.py --brain 100000 "$BRAIN" --rounds "${ROUNDS:-1}" 2>&1 | grep -v "^    "
  done
done

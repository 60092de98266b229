#!/usr/bin/env bash
# CPU load that stands in for a parallel build: N busy shell loops (default 2) at normal priority,
# until this script is stopped (SIGTERM or SIGINT), which stops them too.
#   tools/bench/busy_loops.sh [N] &  ...  kill %1
set -euo pipefail
n=${1:-2}
pids=()
for _ in $(seq 1 "$n"); do
  ( while :; do :; done ) &
  pids+=($!)
done
trap 'kill "${pids[@]}" 2>/dev/null' EXIT TERM INT
wait

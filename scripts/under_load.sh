#!/usr/bin/env bash
# The default scene's aggregation for a fixed wall time, alone and beside one CPU-bound process,
# at 1 thread, 2 threads and the thread count cohdem chooses (the idle cores): how far each got,
# in simulated T0. The trajectories do not depend on the thread count, so the T0 reached is the
# throughput. docs/PERFORMANCE.md, "Under load".
# usage: scripts/under_load.sh [COHDEM] [SECONDS]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cohdem=${1:-$root/build/apps/cohdem}
seconds=${2:-90}
work=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$work"' EXIT
sed -e 's/^progress_seconds = 5.0 /progress_seconds = 2.0 /' "$root/scenes/default.toml" > "$work/scene.toml"

reached() {  # reached LABEL THREAD_OPTION...
  local label=$1; shift
  rm -rf "$work/out"
  timeout "$seconds" "$cohdem" "$@" run "$work/scene.toml" -o "$work/out" > /dev/null 2> "$work/progress.log" || true
  local t threads
  t=$(grep '^\[run\]' "$work/progress.log" | tail -1 | sed -E 's/.*\| t = ([0-9.e+-]+) T0 .*/\1/')
  threads=$(grep -o 'running on [0-9]* thread' "$work/progress.log" | head -1 || true)
  printf '%-34s %-10s %10s T0 in %s s  %s\n' "$label" "${*:-auto}" "${t:-?}" "$seconds" "$threads"
}

for load in no yes; do
  burner=""
  if [ $load = yes ]; then
    sh -c 'while :; do :; done' &
    burner=$!
    sleep 1
  fi
  reached "load: $load" --threads 1
  reached "load: $load" --threads 2
  reached "load: $load"
  [ -z "$burner" ] || kill "$burner"
done

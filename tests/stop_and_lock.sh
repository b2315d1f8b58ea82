#!/usr/bin/env bash
# One writer per output folder, and stops asked by a signal (apps/output_lock.hpp,
# apps/stop_signals.hpp), on a short cohesive campaign of 2 samples (N = 200, 5 states each).
#   lock:    a second `cohdem run` on a folder being written exits 2 at once, naming the PID of
#            the first and writing nothing; the first, killed by SIGKILL, leaves a stale lock file
#            that does not block its resume, which ends bitwise as the uninterrupted run.
#   signals: SIGTERM to a run exits 143 between two steps, saying where it stopped and how to
#            resume, with no temporary file left and the run file readable; SIGINT to a campaign
#            in 2 worker processes exits 130 and stops both workers; each resumes and ends
#            bitwise as the uninterrupted run.
# usage: stop_and_lock.sh COHDEM SOURCE_DIR lock|signals
set -euo pipefail
cohdem=$1
src=$2
mode=$3
work=$(mktemp -d)
trap 'kill -9 $(jobs -p) 2>/dev/null || true; rm -rf "$work"' EXIT
cd "$work"
py=/usr/bin/python3
[ -x "$py" ] || py=python3

scene() {  # scene OUTPUT_DIRECTORY
  cat <<TOML
[sample]
type = "type1"
N = 200
samples = 2
[program]
P_star = 0.1
P_star_max = 0.3
steps_per_decade = 8
decompress = false
moduli = false
[analysis]
at_end = false
[output]
directory = "$1"
TOML
}
fail() {
  for f in *.log; do echo "== $f"; cat "$f"; done
  echo "FAIL: $*"
  exit 1
}
same_as_reference() {  # same_as_reference DIR WHAT
  for s in 1 2; do
    "$py" "$src/tests/compare_run_files.py" "ref/type1_s$s.h5" "$1/type1_s$s.h5" > cmp.log ||
      fail "$2: sample $s differs from the uninterrupted run"
  done
  echo "$2: both samples bitwise the uninterrupted run's"
}
wait_for() {  # wait_for FILE PATTERN: until the file holds the pattern (60 s at most)
  for _ in $(seq 1 600); do
    grep -q "$2" "$1" 2> /dev/null && return 0
    sleep 0.1
  done
  fail "no '$2' in $1 after 60 s"
}
ended_within() {  # ended_within PID SECONDS: sets rc to the status of the process, once it ended
  local pid=$1
  for _ in $(seq 1 $(($2 * 10))); do
    kill -0 "$pid" 2> /dev/null || break
    sleep 0.1
  done
  kill -0 "$pid" 2> /dev/null && fail "process $pid still running after $2 s"
  set +e
  wait "$pid"
  rc=$?
  set -e
}

scene ref > ref.toml
"$cohdem" --threads 1 run ref.toml --jobs 1 > ref.log 2>&1 || fail "the uninterrupted run"

if [ "$mode" = lock ]; then
  scene locked > locked.toml
  "$cohdem" --threads 1 run locked.toml --jobs 1 > first.log 2>&1 &
  first=$!
  wait_for first.log "type1_s1 state 1 "
  set +e
  timeout 20 "$cohdem" --threads 1 run locked.toml --jobs 1 > second.log 2>&1
  rc=$?
  set -e
  [ $rc = 2 ] || fail "the second run on a folder being written exited $rc, not 2"
  grep -q "being written by another cohdem run (PID $first)" second.log || fail "the refusal names no PID $first"
  grep -q "done after\|resumed" second.log && fail "the refused run reported work"
  kill -9 $first
  wait $first 2> /dev/null || true
  [ -e locked/.cohdem.lock ] || fail "no lock file left by the killed run"
  "$cohdem" --threads 1 run locked.toml --jobs 1 > resumed.log 2>&1 || fail "the resume after a kill -9"
  grep -q "resumed from state" resumed.log || fail "the stale lock's folder did not resume"
  same_as_reference locked "killed holder, resumed"
  exit 0
fi

# SIGTERM to a one-process run, once a few states are saved.
scene term > term.toml
"$cohdem" --threads 1 run term.toml --jobs 1 > term1.log 2>&1 &
pid=$!
wait_for term1.log "type1_s1 state 2 "
kill -TERM $pid
ended_within $pid 30
[ "$rc" = 143 ] || fail "SIGTERM: exit status $rc, not 143"
grep -q "interrupted by SIGTERM during state [0-9]" term1.log || fail "SIGTERM: no message saying where the run stopped"
grep -q "run the same command again to resume" term1.log || fail "SIGTERM: no word on how to resume"
[ -z "$(find term -name '*.tmp')" ] || fail "SIGTERM: a temporary file was left"
"$cohdem" info term/type1_s1.h5 > info.log 2>&1 || fail "SIGTERM: the run file does not read back"
"$cohdem" --threads 1 run term.toml --jobs 1 > term2.log 2>&1 || fail "SIGTERM: the resumed run"
grep -q "resumed from state" term2.log || fail "SIGTERM: the second run did not resume"
same_as_reference term "SIGTERM, resumed"

# SIGINT (Ctrl-C) to a campaign in 2 worker processes.
scene int > int.toml
"$cohdem" --threads 1 run int.toml --jobs 2 > int1.log 2>&1 &
pid=$!
wait_for int1.log "state 2 "
kill -INT $pid
ended_within $pid 30
[ "$rc" = 130 ] || fail "SIGINT: exit status $rc, not 130"
[ "$(grep -c 'interrupted by SIGINT during state' int1.log)" = 2 ] || fail "SIGINT: not both workers stopped with a message"
pgrep -f "^$cohdem .*int.toml" > /dev/null && fail "SIGINT: a worker outlived the campaign"
"$cohdem" --threads 1 run int.toml --jobs 2 > int2.log 2>&1 || fail "SIGINT: the resumed campaign"
same_as_reference int "SIGINT to 2 workers, resumed"

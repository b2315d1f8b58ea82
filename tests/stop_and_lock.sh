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
source "$src/tests/script_setup.sh"

# The twice longer time step and 100 times looser tolerances end each run in about 12 s instead of
# 60; the resumes are compared bit for bit, whatever the tolerances.
scene() {  # scene OUTPUT_DIRECTORY
  short_program_scene "$1" 200 2 8
  printf '[numerics]\ndt_fraction = 0.1\n[equilibrium]\nforce = 1e-3\nmoment = 1e-3\nstress = 1e-3\nkinetic = 5e-6\n'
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

# stopped_by SIGNAL STATUS JOBS: a campaign in JOBS processes, sent SIGNAL once a state is
# saved, exits STATUS between two steps: each process says where it stopped and how to resume, no
# process outlives it, no temporary file is left, the run files read back, and the campaign
# resumes to the uninterrupted states.
stopped_by() {
  local signal=$1 status=$2 jobs=$3 dir=stopped_$1_$3 pid f
  scene "$dir" > "$dir.toml"
  "$cohdem" --threads 1 run "$dir.toml" --jobs "$jobs" > "$dir.1.log" 2>&1 &
  pid=$!
  wait_for "$dir.1.log" "state 2 "
  kill "-$signal" $pid
  ended_within $pid 30
  [ "$rc" = "$status" ] || fail "$signal: exit status $rc, not $status"
  [ "$(grep -c "interrupted by SIG$signal during state [0-9]" "$dir.1.log")" = "$jobs" ] ||
    fail "$signal: not each of the $jobs process(es) said where it stopped"
  grep -q "run the same command again to resume" "$dir.1.log" || fail "$signal: no word on how to resume"
  pgrep -f "^$cohdem .*$dir.toml" > /dev/null && fail "$signal: a worker outlived the campaign"
  [ -z "$(find "$dir" -name '*.tmp')" ] || fail "$signal: a temporary file was left"
  for f in "$dir"/type1_s*.h5; do
    "$cohdem" info "$f" > info.log 2>&1 || fail "$signal: $f does not read back"
  done
  "$cohdem" --threads 1 run "$dir.toml" --jobs "$jobs" > "$dir.2.log" 2>&1 || fail "$signal: the resumed run"
  grep -q "resumed from state" "$dir.2.log" || fail "$signal: the second run did not resume"
  same_as_reference "$dir" "SIG$signal to $jobs process(es), resumed"
}
stopped_by TERM 143 1  # a one-process run
stopped_by INT 130 2   # Ctrl-C to a campaign in 2 worker processes

#!/usr/bin/env bash
# `cohdem bench` on the smallest peer state, with the states this build tree unpacked (no --data):
# a few steps, two timed blocks, one measured rate per line, the scalar pair loop on request, a
# batch of copies stepped together (a rate per batch size and its ratio to the batch of one), both
# stepping paths (a rate each and their ratio); a bad
# repeat count, an unknown workload, a size without a state and a missing data folder are refused
# with exit status 2 and a message naming the option (tests/cli_errors.sh: every other option).
# usage: bench_smoke.sh COHDEM
set -euo pipefail
cohdem=$1
out=$("$cohdem" --threads 1 bench --sizes 1400 --states A,B-cohesive --thread-counts 1 --steps 20 --repeats 2)
echo "$out"
echo "$out" | grep -q 'best of 2' || { echo "FAIL: no 'best of 2' in the header"; exit 1; }
# Columns: path, workload, N, batch, threads, seconds, particle-steps/s, ...
rows=$(echo "$out" | awk '$1 == "team" && $3 == 1400 && $4 == 1 && $5 == 1 && $6 >= 0 && $7 > 0' | wc -l)
[ "$rows" = 2 ] || { echo "FAIL: expected 2 measured rows, got $rows"; exit 1; }
scalar=$("$cohdem" --threads 1 bench --sizes 1400 --states A --thread-counts 1 --steps 20 --scalar-pairs)
echo "$scalar" | grep -q 'pair loop scalar' || { echo "FAIL: --scalar-pairs did not choose the scalar loop"; exit 1; }
[ "$(echo "$scalar" | awk '$3 == 1400 && $7 > 0' | wc -l)" = 1 ] || { echo "FAIL: no measured row with --scalar-pairs"; exit 1; }
batch=$("$cohdem" --threads 1 bench --sizes 1400 --states A --thread-counts 1 --steps 20 --batch 1,3)
echo "$batch"
[ "$(echo "$batch" | awk '$3 == 1400 && ($4 == 1 || $4 == 3) && $7 > 0' | wc -l)" = 2 ] ||
  { echo "FAIL: expected a measured row for each of --batch 1,3"; exit 1; }
echo "$batch" | grep -q 'batch throughput over B = 1 .* B = 3: [0-9.]*x' || { echo "FAIL: no batch ratio line"; exit 1; }
# Both stepping paths, each measured, and the ratio of the team path to the device-wide one.
paths=$("$cohdem" --threads 1 bench --sizes 1400 --states A --thread-counts 1 --steps 20 --paths team,device)
echo "$paths"
[ "$(echo "$paths" | awk '($1 == "team" || $1 == "device") && $3 == 1400 && $7 > 0' | wc -l)" = 2 ] ||
  { echo "FAIL: expected a measured row for each of --paths team,device"; exit 1; }
echo "$paths" | grep -q 'team path over device-wide .* B = 1, 1 thread(s): [0-9.]*x' ||
  { echo "FAIL: no team/device-wide ratio line"; exit 1; }
refused() {  # expected-text args...: exit 2 and the text in the message
  local text=$1 rc
  shift
  set +e
  "$cohdem" bench "$@" > bad.log 2>&1
  rc=$?
  set -e
  [ $rc = 2 ] || { cat bad.log; echo "FAIL: bench $* exited $rc, not 2"; exit 1; }
  grep -q -- "$text" bad.log || { cat bad.log; echo "FAIL: bench $*: no '$text' in the message"; exit 1; }
}
refused "repeats" --repeats 0
refused "--states: C not in" --states C --sizes 1400
refused "--sizes 1234: no peer state" --sizes 1234
refused "--data: Directory does not exist" --data /nonexistent --sizes 1400
refused "--sizes" --sizes 14x0
refused "--batch" --batch 0 --sizes 1400
refused "--paths: gpu not in" --paths team,gpu --sizes 1400
rm -f bad.log
echo "bench smoke: ok"

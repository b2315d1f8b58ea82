#!/usr/bin/env bash
# `cohdem bench` on the smallest peer state: a few steps, two timed blocks, one measured rate per
# line, the scalar pair loop on request, and a bad repeat count refused with exit status 2.
# Skipped (77) without the peer states.
# usage: bench_smoke.sh COHDEM SOURCE_DIR
set -euo pipefail
cohdem=$1
data=$2/../shared/peers/lammps/data
[ -f "$data/stateA_1400.data" ] || { echo "no peer states in $data: skipped"; exit 77; }
out=$("$cohdem" --threads 1 bench --data "$data" --sizes 1400 --states A,B-cohesive --thread-counts 1 \
      --steps 20 --repeats 2)
echo "$out"
echo "$out" | grep -q 'best of 2' || { echo "FAIL: no 'best of 2' in the header"; exit 1; }
rows=$(echo "$out" | awk '$2 == 1400 && $3 == 1 && $5 > 0 && $6 > 0' | wc -l)
[ "$rows" = 2 ] || { echo "FAIL: expected 2 measured rows, got $rows"; exit 1; }
scalar=$("$cohdem" --threads 1 bench --data "$data" --sizes 1400 --states A --thread-counts 1 --steps 20 --scalar-pairs)
echo "$scalar" | grep -q 'pair loop scalar' || { echo "FAIL: --scalar-pairs did not choose the scalar loop"; exit 1; }
[ "$(echo "$scalar" | awk '$2 == 1400 && $5 > 0' | wc -l)" = 1 ] || { echo "FAIL: no measured row with --scalar-pairs"; exit 1; }
set +e
"$cohdem" bench --data "$data" --repeats 0 > bad.log 2>&1
rc=$?
set -e
[ $rc = 2 ] || { cat bad.log; echo "FAIL: --repeats 0 exited $rc, not 2"; exit 1; }
rm -f bad.log
echo "bench smoke: ok"

#!/usr/bin/env bash
# Runs the LAMMPS peer benchmark (apps/bench/peers/lammps) and then `cohdem bench` on the same
# states, back to back, and prints both tables. Nothing else should run meanwhile.
# usage: scripts/bench_peers.sh [STEPS [REPEATS]]   (default 20000 steps, as the peer's inputs, and
# 1 repeat; with REPEATS > 1 each LAMMPS run is repeated and the fastest loop time is kept, and
# cohdem bench reports the fastest of as many timed blocks: a shared machine's noise)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
peers=$root/apps/bench/peers/lammps
steps=${1:-20000}
repeats=${2:-1}
command -v lmp >/dev/null || { echo "bench_peers.sh: needs Debian's lammps (apt-get install lammps openmpi-bin)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$peers"/. "$work"/
chmod -R u+w "$work"
cd "$work"
tar xJf data.tar.xz  # the states, data/stateA_N.data and data/stateB_N.data
export OMP_NUM_THREADS=1
echo "LAMMPS $(lmp -h | grep -m1 -o 'LAMMPS ([^)]*)'): particle-steps/s (N * steps / Loop time)"
printf '%6s %6s %6s %12s %16s\n' state N ranks loop_s particle-steps/s
for S in A B; do
  for N in 1400 5600 10976; do
    for np in 1 2; do
      t=
      for r in $(seq "$repeats"); do
        log=lmp_${S}_${N}_${np}_$r.log
        if [ $np = 1 ]; then
          lmp -in bench.in -var N $N -var S $S -var src data -var nsteps $steps -log $log -screen none
        else
          mpirun --allow-run-as-root --oversubscribe -np $np lmp -in bench.in -var N $N -var S $S -var src data \
            -var nsteps $steps -log $log -screen none
        fi
        tr=$(grep -m1 'Loop time' $log | awk '{print $4}')
        if [ -z "$t" ] || [ "$(echo "$tr < $t" | bc -l)" = 1 ]; then t=$tr; fi
      done
      printf '%6s %6s %6s %12s %16.4g\n' $S $N $np $t "$(echo "$N * $steps / $t" | bc -l)"
    done
  done
done
unset OMP_NUM_THREADS
cd "$root"
OMP_PROC_BIND=false "${COHDEM_BUILD:-$root/build}/apps/cohdem" bench --steps "$steps" --repeats "$repeats" --data "$work/data"

#!/usr/bin/env bash
# A campaign of 4 samples (N = 200, cohesionless) run five ways: in this process one sample at a
# time (the reference), stepped together in batches of 3 then 1 on 2 threads and of 4 on 1
# thread (`--batch`), in 2 worker processes (`--jobs 2`), and over 2 MPI ranks batching their
# share; each sample's states must be bitwise the reference's, and so must the campaign summary. Then the MPI run is
# killed while its ranks work (one rank by SIGKILL: mpirun ends the others) and run again: it
# resumes and ends with the same states. Without mpirun or an MPI build, the MPI part is
# skipped with a message (exit 77 after the rest passed).
# usage: campaign_processes.sh COHDEM SOURCE_DIR
set -euo pipefail
cohdem=$1
src=$2
source "$src/tests/script_setup.sh"

# The layouts are compared bit for bit, whatever the tolerances: 100 times looser ones end each
# sample in a fifth of the time.
scene() {  # scene OUTPUT_DIRECTORY
  sed -e 's/^seed = 1/seed = 1\nsamples = 4/' -e "s#^directory = .*#directory = \"$1\"#" \
    "$src/scenes/cohesionless_small.toml"
  printf '[equilibrium]\nforce = 1e-3\nmoment = 1e-3\nstress = 1e-3\nkinetic = 5e-6\n'
}
same_as_reference() {  # same_as_reference DIR WHAT
  for s in 1 2 3 4; do
    "$py" "$src/tests/compare_run_files.py" "ref/cohesionless_s$s.h5" "$1/cohesionless_s$s.h5" > cmp.log ||
      { cat cmp.log; echo "FAIL: $2: sample $s differs from the one-process run"; exit 1; }
  done
  cmp -s ref/campaign.csv "$1/campaign.csv" || { echo "FAIL: $2: campaign summary differs"; exit 1; }
  echo "$2: the 4 samples and the summary are bitwise the one-process run's"
}

scene ref > ref.toml
"$cohdem" --threads 1 run ref.toml --jobs 1 > ref.log 2>&1 || { cat ref.log; echo "FAIL: reference run"; exit 1; }
grep -q 'processes: 1 thread(s), one sample at a time' ref.log || { cat ref.log; echo "FAIL: --jobs 1 layout"; exit 1; }
# The summary is written between two samples (a campaign killed outright keeps one of the samples
# finished) and once at the end: 4 writes for 4 samples, never the same summary twice.
summaries() { grep -c '^campaign summary: ' "$1" || true; }
[ "$(summaries ref.log)" = 4 ] || { cat ref.log; echo "FAIL: $(summaries ref.log) summary writes, expected 4"; exit 1; }
# The consolidation formula is the model's for cohesive compressions (P*): not fitted here, and said so.
"$cohdem" analyze --no-write ref/cohesionless_s1.h5 > analyze.log 2>&1 || { cat analyze.log; echo "FAIL: analyze"; exit 1; }
grep -q 'consolidation fit: not made: .* cohesive compressions' analyze.log ||
  { cat analyze.log; echo "FAIL: a cohesionless run was offered a consolidation fit"; exit 1; }

scene batch3 > batch3.toml
"$cohdem" --threads 2 run batch3.toml --batch 3 > batch3.log 2>&1 || { cat batch3.log; echo "FAIL: --batch 3 run"; exit 1; }
grep -q 'processes: 2 thread(s), 3 samples stepped together' batch3.log ||
  { cat batch3.log; echo "FAIL: --batch 3 layout"; exit 1; }
same_as_reference batch3 "--batch 3 on 2 threads"
scene batch4 > batch4.toml
"$cohdem" --threads 1 run batch4.toml --batch 4 > batch4.log 2>&1 || { cat batch4.log; echo "FAIL: --batch 4 run"; exit 1; }
same_as_reference batch4 "--batch 4 on 1 thread"
# Worker processes and a batch are two ways to use the cores: asking both is bad input.
set +e
"$cohdem" run batch4.toml --batch 2 --jobs 2 > bad.log 2>&1
rc=$?
set -e
[ $rc = 2 ] && grep -q 'choose one' bad.log || { cat bad.log; echo "FAIL: --batch 2 --jobs 2 gave $rc"; exit 1; }

scene jobs > jobs.toml
"$cohdem" run jobs.toml --jobs 2 > jobs.log 2>&1 || { cat jobs.log; echo "FAIL: --jobs 2 run"; exit 1; }
grep -q 'processes: 2 worker processes of 1 thread(s)' jobs.log || { cat jobs.log; echo "FAIL: --jobs 2 layout"; exit 1; }
[ "$(grep -c '^campaign: [1-4] of 4 samples finished' jobs.log)" = 4 ] || { cat jobs.log; echo "FAIL: worker ends"; exit 1; }
[ "$(summaries jobs.log)" = 4 ] || { cat jobs.log; echo "FAIL: $(summaries jobs.log) summary writes, expected 4"; exit 1; }
same_as_reference jobs "--jobs 2"
# A worker's sample index outside the campaign is bad input.
set +e
"$cohdem" run jobs.toml --sample-index 4 > bad.log 2>&1
rc=$?
set -e
[ $rc = 2 ] && grep -q 'has 4 sample(s)' bad.log || { cat bad.log; echo "FAIL: --sample-index 4 gave $rc"; exit 1; }

if ! command -v mpirun > /dev/null || ! ldd "$cohdem" | grep -q libmpi; then
  echo "SKIPPED: the MPI ensemble (no mpirun, or cohdem built without MPI)"
  exit 77
fi
mpi=(mpirun --oversubscribe -np 2)
[ "$(id -u)" != 0 ] || mpi+=(--allow-run-as-root)
scene mpi > mpi.toml
"${mpi[@]}" "$cohdem" run mpi.toml --batch 2 > mpi.log 2>&1 || { cat mpi.log; echo "FAIL: mpirun -np 2"; exit 1; }
grep -q 'processes: 2 MPI ranks, each .* 2 samples stepped together' mpi.log ||
  { cat mpi.log; echo "FAIL: the ranks did not form one ensemble batching their share"; exit 1; }
[ "$(grep -c '^scene ' mpi.log)" = 1 ] || { cat mpi.log; echo "FAIL: the plan printed by more than rank 0"; exit 1; }
same_as_reference mpi "mpirun -np 2 --batch 2"

# Killed while the ranks work: one rank gets SIGKILL as soon as a sample has its first dynamic
# state under way (its fluid state saved); mpirun then ends the other.
scene killed > killed.toml
"${mpi[@]}" "$cohdem" run killed.toml > killed1.log 2>&1 &
launcher=$!
for _ in $(seq 1 600); do
  [ -e killed/cohesionless_s3.h5 ] && break
  sleep 0.05
done
rank=$(pgrep -f "^$cohdem run killed.toml" | tail -1 || true)
[ -n "$rank" ] || { cat killed1.log; echo "FAIL: no rank found to kill"; exit 1; }
kill -9 "$rank"
set +e
wait $launcher
rc=$?
set -e
[ $rc != 0 ] || { cat killed1.log; echo "FAIL: the killed ensemble reported success"; exit 1; }
"${mpi[@]}" "$cohdem" run killed.toml > killed2.log 2>&1 || { cat killed2.log; echo "FAIL: the resumed MPI run"; exit 1; }
# Which sample the kill interrupted depends on how far each rank got before mpirun ended it.
grep -q 'killed/cohesionless_s[1-4].h5: resumed from state 0' killed2.log ||
  { cat killed1.log killed2.log; echo "FAIL: the second run did not resume the interrupted sample"; exit 1; }
same_as_reference killed "mpirun -np 2, killed and resumed"

#!/usr/bin/env bash
# A full disk: a run whose output folder fills up (a tmpfs of 160 KiB) stops with exit 1 and the
# system's reason, "append failed, file unchanged: ... No space left on device", without a crash;
# every state saved before is intact, no temporary file is left, and once there is room again the
# same command resumes and completes the run. `cohdem export` and `cohdem render` on the full disk
# likewise exit 1 (a failed write, not a bad input) naming the file and the reason, and lose
# nothing written before: an earlier output that --force or -o would replace stays as it was.
# Skipped (exit 77) where a tmpfs cannot be mounted (not root, or no mount permission).
# usage: full_disk.sh COHDEM SOURCE_DIR
set -euo pipefail
cohdem=$1
src=$2
source "$src/tests/script_setup.sh"
mkdir disk
if ! mount -t tmpfs -o size=160k tmpfs disk 2>/dev/null; then
  echo "full_disk: cannot mount a tmpfs here: skipped"
  exit 77
fi
trap 'umount "$work/disk" 2>/dev/null || true; kill -9 $(jobs -p) 2>/dev/null || true; rm -rf "$work"' EXIT
fail() {
  cat run*.log
  echo "FAIL: $*"
  exit 1
}
short_program_scene out 200 1 4 | sed 's/P_star_max = 0.3/P_star_max = 1/' > disk/scene.toml
cd disk
status=0
OMP_NUM_THREADS=1 timeout 300 "$cohdem" run scene.toml > ../run1.log 2>&1 || status=$?
cd ..
[ "$status" -eq 1 ] || fail "exit status $status on a full disk, expected 1"
grep -q "append failed, file unchanged: .*No space left on device" run1.log || fail "no clear message"
n=$("$cohdem" info disk/out/type1_s1.h5 | sed -n 's/.*: \([0-9]*\) states.*/\1/p')
[ "$n" -ge 1 ] && [ "$n" -lt 6 ] || fail "$n states saved before the disk filled up, expected 1 to 5"
[ -z "$(find disk -name '*.tmp')" ] || fail "a temporary file was left: $(find disk -name '*.tmp')"
echo "full disk: exit 1 after $n states, each intact, no temporary file left"

# Every file on the disk (but the filler) and its digest: what a failed write must leave as it was.
disk_digest() { (cd disk && find . -type f ! -name filler | sort | xargs sha1sum); }
# refused_on_full_disk FILE ARGS...: `cohdem ARGS` exits 1 naming FILE and the system's reason.
refused_on_full_disk() {
  local file=$1 rc=0
  shift
  "$cohdem" "$@" > full.log 2>&1 || rc=$?
  [ "$rc" -eq 1 ] || { cat full.log; fail "cohdem $*: exit status $rc on a full disk, expected 1"; }
  grep -qF "$file" full.log && grep -q "No space left on device" full.log ||
    { cat full.log; fail "cohdem $*: the message names not both $file and the reason"; }
}
mount -o remount,size=4m disk
run=disk/out/type1_s1.h5
"$cohdem" export $run --xdmf > /dev/null || fail "export --xdmf with room"
"$cohdem" export $run --lammps-dump > /dev/null || fail "export --lammps-dump with room"
"$cohdem" export $run --lammps-data -o disk/state.data > /dev/null || fail "export --lammps-data with room"
"$cohdem" render $run -o disk/picture.png --width 300 > /dev/null || fail "render with room"
cat /dev/zero > disk/filler 2> /dev/null || true  # every block of the disk taken
before=$(disk_digest)
refused_on_full_disk disk/out/type1_s1.xdmf export $run --xdmf --force
refused_on_full_disk disk/out/type1_s1.dump export $run --lammps-dump --force
refused_on_full_disk disk/state.data export $run --lammps-data -o disk/state.data --force
refused_on_full_disk disk/picture.png render $run -o disk/picture.png --width 300
refused_on_full_disk disk/new_picture.png render $run -o disk/new_picture.png --width 300
[ "$(disk_digest)" = "$before" ] || { diff <(echo "$before") <(disk_digest); fail "a failed write changed the disk"; }
rm disk/filler
echo "export and render on the full disk: exit 1 naming the file, every earlier file as it was"

cd disk
OMP_NUM_THREADS=1 timeout 300 "$cohdem" run scene.toml > ../run2.log 2>&1 || fail "the resume failed"
cd ..
grep -q "complete, 6 states" run2.log || fail "the resume did not complete the run"
"$cohdem" info disk/out/type1_s1.h5 > /dev/null || fail "the resumed run file is damaged"
echo "resumed with room again: complete, 6 states"

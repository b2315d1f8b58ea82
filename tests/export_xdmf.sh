#!/usr/bin/env bash
# `cohdem export --xdmf` opened with ParaView's XDMF reader (tests/export/check_xdmf.py): one time
# step per state, the disks as points and the contacts as lines, every array as in the run file;
# also from another folder (the XDMF names the run file by a relative path). Then the refusals,
# exit status 2 with a message naming the problem: an existing output, a missing run file, a
# file that is not a run file, an output folder that does not exist. Skipped (exit 77) where
# ParaView's Python modules (Debian's python3-paraview, scripts/setup.sh) are missing.
# usage: export_xdmf.sh COHDEM SOURCE_DIR
set -euo pipefail
cohdem=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
src=$2
source "$src/tests/script_setup.sh"
"$py" -c "import paraview.simple" 2> /dev/null || { echo "SKIP: no ParaView Python modules (python3-paraview)"; exit 77; }

short_program_scene out 40 1 4 > scene.toml
"$cohdem" --threads 1 run scene.toml > run.log
run=out/type1_s1.h5
states=$("$py" -c "import h5py, sys; print(len(h5py.File(sys.argv[1])['states']))" $run)
[ "$states" -ge 3 ] || { echo "FAIL: the short scene saved $states states, expected at least 3"; exit 1; }

"$cohdem" export $run --xdmf
[ -f out/type1_s1.xdmf ] || { echo "FAIL: no out/type1_s1.xdmf beside the run file"; exit 1; }
! grep -q '<DataItem[^>]*Format="XML"' out/type1_s1.xdmf || { echo "FAIL: the XDMF file holds a copy of an array"; exit 1; }
"$py" "$src/tests/export/check_xdmf.py" $run out/type1_s1.xdmf
mkdir views
"$cohdem" export $run --xdmf -o views/run.xdmf
grep -q '>\.\./out/type1_s1\.h5:/states/00001/particles/sx<' views/run.xdmf ||
  { echo "FAIL: views/run.xdmf does not name the run file by its relative path"; exit 1; }
"$py" "$src/tests/export/check_xdmf.py" $run views/run.xdmf

refused() {  # TEXT ARGS...: exit status 2 and TEXT in the message
  local text=$1 rc=0
  shift
  "$cohdem" export "$@" > out.log 2> err.log || rc=$?
  if [ $rc != 2 ] || ! grep -q -- "$text" err.log; then
    echo "FAIL: cohdem export $* exited $rc (expected 2 and '$text'):"
    cat err.log
    exit 1
  fi
}
refused "exists (--force replaces it)" $run --xdmf
"$cohdem" export $run --xdmf --force > /dev/null
refused "missing.h5" missing.h5 --xdmf
echo "not HDF5" > fake.h5
refused "not a cohdem run file" fake.h5 --xdmf
refused "no/such" $run --xdmf -o no/such/run.xdmf
refused "give one of --xdmf, --lammps-dump, --lammps-data" $run
refused "excludes" $run --xdmf --lammps-dump
echo "PASS: the XDMF file of $states states reads back as the run file"

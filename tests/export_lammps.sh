#!/usr/bin/env bash
# `cohdem export --lammps-dump` and `--lammps-data` against the run file (tests/export/check_lammps.py),
# the data file read by LAMMPS itself when `lmp` is there (the masses it makes of the density
# column), and `[sample] from` on that data file: state 0 of the new run holds its disks, at rest,
# and the preparation goes on from there. Then the refusals, exit status 2 with a message naming
# the file and the line or the option: a data file with a non-numeric field, a diameter outside the
# scene's grains, a position outside the box, a missing file; sample.from with sample.N; a state
# index out of range.
# usage: export_lammps.sh COHDEM SOURCE_DIR
set -euo pipefail
cohdem=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
src=$2
source "$src/tests/script_setup.sh"
check="$py $src/tests/export/check_lammps.py"

short_program_scene out 40 1 4 > scene.toml
"$cohdem" --threads 1 run scene.toml > run.log
run=out/type1_s1.h5
"$cohdem" export $run --lammps-dump
$check dump $run out/type1_s1.dump
"$cohdem" export $run --lammps-data
$check data $run 2 out/type1_s1_00002.data
"$cohdem" export $run --lammps-data --state 1 -o one.data
$check data $run 1 one.data

if command -v lmp > /dev/null; then
  # LAMMPS's own reading: the masses it computes from the density column (read_data,
  # `dimension 2`) are the disks' masses.
  cat > mass.in <<'LMP'
units lj
dimension 2
atom_style sphere
boundary p p p
read_data one.data
dump 1 all custom 1 mass.dump id mass radius x y
dump_modify 1 format float %.17g sort id
run 0
LMP
  lmp -in mass.in -log none -screen none
  "$py" - $run <<'PY'
import sys, h5py, numpy as np
p = h5py.File(sys.argv[1])["states/00001/particles"]
L1, L2 = h5py.File(sys.argv[1])["states/00001"].attrs["cell_length"]
d = np.loadtxt("mass.dump", skiprows=9)
assert np.allclose(d[:, 1], p["mass"][:], rtol=1e-15, atol=0), "LAMMPS's masses differ"
assert np.array_equal(d[:, 2], p["diameter"][:] / 2), "LAMMPS's radii differ"
assert np.allclose(d[:, 3], p["sx"][:] * L1, rtol=0, atol=1e-13) and np.allclose(d[:, 4], p["sy"][:] * L2, rtol=0, atol=1e-13)
print("LAMMPS reads one.data with the run file's masses, radii and positions")
PY
else
  echo "no lmp: LAMMPS's own reading of the data file not checked"
fi

# [sample] from: the exported state as the start of a new run (paths from the scene's folder).
mkdir again
cp one.data again/start.data
cat > again/scene.toml <<'TOML'
[sample]
type = "type1"
from = "start.data"
[program]
P_star = 0.1
[output]
directory = "out_again"
TOML
"$cohdem" --threads 1 run again/scene.toml > again.log
$check from again/start.data out_again/type1_s1.h5
"$py" - <<'PY'
import h5py
f = h5py.File("out_again/type1_s1.h5")
labels = [f["states"][k].attrs["label"] for k in sorted(f["states"])]
assert labels == ["from LAMMPS data", "compression P*=0.1"], labels
assert f["states/00001"].attrs["equilibrated"] == 1, "the relaxation from the data file did not equilibrate"
print("the run from the data file:", labels)
PY

refused() {  # TEXT ARGS...: exit status 2 and TEXT in the message
  local text=$1 rc=0
  shift
  "$cohdem" "$@" > out.log 2> err.log || rc=$?
  if [ $rc != 2 ] || ! grep -qF -- "$text" err.log; then
    echo "FAIL: cohdem $* exited $rc (expected 2 and '$text'):"
    cat err.log
    exit 1
  fi
}
bad_data() {  # SED-SCRIPT TEXT: again/start.data edited by the script is refused with TEXT
  sed "$1" one.data > again/start.data
  refused "$2" run again/scene.toml --check
}
first=$(grep -n '^1 1 ' one.data | head -1 | cut -d: -f1)
bad_data "${first}s/^1 1 [^ ]*/1 1 abc/" "start.data:$first: field 3 (diameter) = 'abc' is not a number"
bad_data "${first}s/^1 1 [^ ]*/1 1 0.2/" "start.data:$first: atom-ID 1: diameter 0.2 is outside [grains.d_min, grains.d_max]"
bad_data "${first}s/^\(1 1 [^ ]* [^ ]*\) [^ ]*/\1 -3/" "start.data:$first: field 5 (x) = -3 is outside the box"
bad_data "${first}s/^1 1 /1 0 /" "start.data:$first: field 2 (atom-type) = 0 is not positive"
bad_data "s/^40 atoms/41 atoms/" "the header gives 41 atoms, the Atoms section holds 40"
# Four of the disks in the same box: the cell would shrink below twice the neighbor cutoff.
"$py" - one.data again/start.data <<'PY'
import sys
lines, out, atoms = open(sys.argv[1]).read().split("\n"), [], None
for line in lines:
    words = line.split()
    if len(words) == 2 and words[1] == "atoms":
        line = "4 atoms"
    if line.strip() == "Atoms" or line.startswith("Atoms "):
        atoms = 0
    elif atoms is not None and len(words) > 3:
        atoms += 1
        if atoms > 4:
            continue
    out.append(line)
open(sys.argv[2], "w").write("\n".join(out))
PY
refused "4 disks, too few for their cell to stay twice the neighbor cutoff" run again/scene.toml --check
rm again/start.data
refused "cannot read LAMMPS data file" run again/scene.toml --check
sed -i 's/^from = "start.data"/from = "start.data"\nN = 40/' again/scene.toml
refused "sample.N is given with sample.from" run again/scene.toml --check
refused "--state 3 out of range (valid: 0 to 2)" export $run --lammps-data --state 3
refused "--state" export $run --lammps-dump --state 1
refused "exists (--force replaces it)" export $run --lammps-dump
echo "PASS: LAMMPS dump and data files as in the run file; a run starts from a data file"

#!/usr/bin/env bash
# One state evaluated by LAMMPS and by cohdem: the same force on every disk. The scene is
# cohesionless and frictionless, without dashpots (e_N = 1) or rolling resistance, so that the
# run file's fx, fy are the static forces of the linear normal springs alone, the law LAMMPS's
# `pair granular hooke` evaluates from positions and diameters (tests/export/lammps_forces.in).
# The state, an equilibrium of 60 disks, goes to LAMMPS through `cohdem export --lammps-data`.
# At equilibrium a disk's net force is a near-cancelling sum (here about 1e-6 of its contact
# forces), and the positions enter LAMMPS as L s rounded to doubles, which moves an overlap by
# 1e-15 L: so the tolerance is relative to the disk's contact forces, |dF_i| <= 1e-9 sum |F_N|
# over its contacts. That it resolves 1e-9: the same comparison must fail when LAMMPS is given
# the data file with one diameter (of the most loaded disk) larger by 1e-9 of itself.
# Skipped (exit 77) without `lmp` (Debian's lammps, scripts/setup.sh).
# usage: lammps_forces.sh COHDEM SOURCE_DIR
set -euo pipefail
cohdem=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
src=$2
source "$src/tests/script_setup.sh"
command -v lmp > /dev/null || { echo "SKIP: no lmp (Debian's lammps)"; exit 77; }

cat > scene.toml <<'TOML'
[material]
K_N = 1e5
F0 = 0
mu = 0
e_N = 1
[sample]
type = "cohesionless"
N = 60
[program]
P_over_KN = 1e-3
[numerics]
local_damping_settle_time = 0
[output]
directory = "out"
TOML
"$cohdem" --threads 1 run scene.toml > run.log
run=out/cohesionless_s1.h5
"$cohdem" export $run --lammps-data --state 1 -o state.data
lmp -in "$src/tests/export/lammps_forces.in" -var data state.data -var out forces.dump -var KN 1e5 -log none -screen none
"$py" - $run <<'PY'
import sys
import h5py
import numpy as np

# state.data with the diameter of the most loaded disk 1e-9 larger.
s = h5py.File(sys.argv[1])["states/00001"]
load = np.zeros(s["particles/fx"].shape[0])
for end in ("i", "j"):
    np.add.at(load, s["contacts"][end][:], np.abs(s["contacts/normal_force"][:]))
atom = str(int(np.argmax(load)) + 1)
lines, section = open("state.data").read().splitlines(), None
for k, line in enumerate(lines):
    words = line.split()
    section = words[0] if words and words[0] in ("Atoms", "Velocities") else section
    if section == "Atoms" and len(words) == 7 and words[0] == atom:
        words[2] = repr(float(words[2]) * (1 + 1e-9))
        lines[k] = " ".join(words)
open("perturbed.data", "w").write("\n".join(lines) + "\n")
PY
lmp -in "$src/tests/export/lammps_forces.in" -var data perturbed.data -var out perturbed.dump -var KN 1e5 -log none -screen none
"$py" - $run <<'PY'
import sys
import h5py
import numpy as np

f = h5py.File(sys.argv[1])
s = f["states/00001"]
assert s.attrs["equilibrated"] == 1, "the state is not an equilibrium"
p, c = s["particles"], s["contacts"]
n, m = p["fx"].shape[0], c["i"].shape[0]
assert m >= n and not c["tangential_force"][:].any(), f"{m} contacts, tangential forces {c['tangential_force'][:].max()}"
scale = np.zeros(n)
for end in ("i", "j"):
    np.add.at(scale, c[end][:], np.abs(c["normal_force"][:]))
assert (scale > 0).sum() > n // 2, "too few disks carry forces"
ours = np.column_stack([p["fx"][:], p["fy"][:]])


def worst(dump):
    d = np.loadtxt(dump, skiprows=9)
    assert np.array_equal(d[:, 0], np.arange(1, n + 1)), f"{dump}: atom ids"
    assert not d[:, 3].any(), f"{dump}: fz"
    return (np.hypot(*(d[:, 1:3] - ours).T) / np.where(scale > 0, scale, 1.0)).max()


same, perturbed = worst("forces.dump"), worst("perturbed.dump")
print(f"{n} disks, {m} contacts; largest |F_i - F_i(LAMMPS)| / sum |F_N|: {same:.3g}; "
      f"with one diameter 1e-9 larger in LAMMPS: {perturbed:.3g}")
assert same <= 1e-9, "the forces differ from LAMMPS's"
assert perturbed > 1e-9, "the comparison does not resolve a diameter changed by 1e-9"
PY
echo "PASS: per-disk forces as LAMMPS's"

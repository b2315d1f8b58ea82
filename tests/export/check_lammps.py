#!/usr/bin/env python3
"""Checks the LAMMPS files of `cohdem export` against the run file read with h5py.

  check_lammps.py dump RUN.h5 RUN.dump      one frame per state: time, step, box, N atoms, and per
                                            atom x y radius vx vy fx fy omegaz tqz mass
  check_lammps.py data RUN.h5 K FILE.data   state K: box, N atoms, diameter, x, y, velocities, and the
                                            density column that gives LAMMPS the disk's mass
  check_lammps.py from FILE.data RUN.h5     state 0 of a run started from FILE.data: the same disks
                                            (positions and diameters, in any order), at rest

Values are written with 17 significant digits, so they read back exactly; the mass through the
density column, to rounding (1e-15).
"""
import math
import sys

import h5py
import numpy as np

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def frames(path):
    """The dump's frames: (items {name: lines}, atom rows as an array, column names)."""
    with open(path) as f:
        lines = f.read().splitlines()
    out, k = [], 0
    while k < len(lines):
        items = {}
        while not lines[k].startswith("ITEM: ATOMS"):
            name = lines[k][len("ITEM: "):]
            k += 1
            body = []
            while not lines[k].startswith("ITEM:"):
                body.append(lines[k])
                k += 1
            items[name] = body
        columns = lines[k].split()[2:]
        n = int(items["NUMBER OF ATOMS"][0])
        rows = np.array([[float(w) for w in line.split()] for line in lines[k + 1:k + 1 + n]])
        out.append((items, rows, columns))
        k += 1 + n
    return out


def state(f, k):
    s = f["states"][sorted(f["states"])[k]]
    return s, s["particles"], s.attrs["cell_length"]


def check_dump(run_path, dump_path):
    with h5py.File(run_path, "r") as f:
        got = frames(dump_path)
        check(len(got) == len(f["states"]), f"{len(got)} frames for {len(f['states'])} states")
        for k, (items, rows, columns) in enumerate(got):
            s, p, (L1, L2) = state(f, k)
            n = p["sx"].shape[0]
            check(float(items["TIME"][0]) == s.attrs["time"], f"frame {k}: time")
            check(int(items["TIMESTEP"][0]) == s.attrs["step"], f"frame {k}: timestep")
            bounds = [float(w) for line in items["BOX BOUNDS pp pp pp"] for w in line.split()]
            check(bounds == [0, L1, 0, L2, -0.5, 0.5], f"frame {k}: box {bounds}")
            check(rows.shape == (n, len(columns)), f"frame {k}: {rows.shape[0]} atoms, {n} disks")
            col = {name: rows[:, q] for q, name in enumerate(columns)}
            want = {"id": np.arange(1, n + 1), "type": np.ones(n), "x": p["sx"][:] * L1, "y": p["sy"][:] * L2,
                    "z": np.zeros(n), "radius": p["diameter"][:] / 2, "vx": p["vx"][:], "vy": p["vy"][:],
                    "vz": np.zeros(n), "fx": p["fx"][:], "fy": p["fy"][:], "fz": np.zeros(n),
                    "omegaz": p["omega"][:], "tqz": p["torque"][:], "mass": p["mass"][:]}
            check(set(columns) == set(want), f"frame {k}: columns {columns}")
            for name in columns:
                check(name in want and np.array_equal(col[name], want[name]), f"frame {k}: column {name} differs")
        print(f"{dump_path}: {len(got)} frames as in {run_path}")


def read_data(path):
    """Box, Atoms rows and Velocities rows of a data file of atom_style sphere."""
    box, atoms, velocities, section = {}, [], [], None
    with open(path) as f:
        next(f)
        for line in f:
            words = line.split("#")[0].split()
            if not words:
                continue
            if words[0] in ("Atoms", "Velocities"):
                section = words[0]
            elif section is None and words[-1] in ("xhi", "yhi", "zhi"):
                box[words[-1]] = (float(words[0]), float(words[1]))
            elif section is None and words[-1] == "atoms":
                box["atoms"] = int(words[0])
            elif section == "Atoms":
                atoms.append([float(w) for w in words])
            elif section == "Velocities":
                velocities.append([float(w) for w in words])
    return box, np.array(atoms), np.array(velocities)


def check_data(run_path, k, data_path):
    box, atoms, vel = read_data(data_path)
    with h5py.File(run_path, "r") as f:
        s, p, (L1, L2) = state(f, k)
        n = p["sx"].shape[0]
        check(box.get("atoms") == n and atoms.shape == (n, 7) and vel.shape == (n, 7), f"{data_path}: {n} atoms")
        check(box["xhi"] == (0, L1) and box["yhi"] == (0, L2) and box["zhi"] == (-0.5, 0.5), f"{data_path}: box")
        check(np.array_equal(atoms[:, 0], np.arange(1, n + 1)) and np.array_equal(vel[:, 0], atoms[:, 0]), "ids")
        check(np.array_equal(atoms[:, 1], np.ones(n)), "types")
        check(np.array_equal(atoms[:, 2], p["diameter"][:]), "diameters")
        check(np.array_equal(atoms[:, 4], p["sx"][:] * L1) and np.array_equal(atoms[:, 5], p["sy"][:] * L2), "x, y")
        check(np.array_equal(atoms[:, 6], np.zeros(n)), "z")
        # What LAMMPS's read_data makes of the density column: mass = 4/3 pi r^3 density.
        mass = 4.0 / 3.0 * math.pi * (atoms[:, 2] / 2) ** 3 * atoms[:, 3]
        check(np.allclose(mass, p["mass"][:], rtol=1e-15, atol=0), "mass from the density column")
        check(np.array_equal(vel[:, 1], p["vx"][:]) and np.array_equal(vel[:, 2], p["vy"][:]), "vx, vy")
        check(np.array_equal(vel[:, 6], p["omega"][:]) and not vel[:, 3:6].any(), "omega as wz, the rest 0")
        print(f"{data_path}: state {k} of {run_path}, {n} disks")


def check_from(data_path, run_path):
    box, atoms, _ = read_data(data_path)
    with h5py.File(run_path, "r") as f:
        s, p, (L1, L2) = state(f, 0)
        check((L1, L2) == (box["xhi"][1] - box["xhi"][0], box["yhi"][1] - box["yhi"][0]), "cell = the box")
        got = sorted(zip(p["sx"][:] * L1, p["sy"][:] * L2, p["diameter"][:]))
        want = sorted(zip(atoms[:, 4] - box["xhi"][0], atoms[:, 5] - box["yhi"][0], atoms[:, 2]))
        check(len(got) == len(want) and np.allclose(got, want, rtol=1e-14, atol=1e-14), "the file's disks")
        check(not p["vx"][:].any() and not p["vy"][:].any() and not p["omega"][:].any(), "at rest")
        print(f"{run_path}: state 0 holds the {len(want)} disks of {data_path}")


if sys.argv[1] == "dump":
    check_dump(sys.argv[2], sys.argv[3])
elif sys.argv[1] == "data":
    check_data(sys.argv[2], int(sys.argv[3]), sys.argv[4])
else:
    check_from(sys.argv[2], sys.argv[3])
sys.exit(1 if failures else 0)

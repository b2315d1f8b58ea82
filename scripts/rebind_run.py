#!/usr/bin/env python3
"""Binds the states of a hand-edited run file (format 5) to it again, for tests and checks that
build an input by hand (a damaged or extreme state): the table of checksums is cut to the states
linked, each state's arrays checksum is recomputed and written (its attribute and its row of the
table), and every file is sealed again. cohdem never does this: an edit it did not make is what
its checksums are there to catch. The checksums are recomputed here from their definition in
docs/FILE_FORMAT.md ("Seals and checksums"), by code of its own.

usage: rebind_run.py RUN.h5 [--check]
  --check: change nothing; exit 1 unless every checksum and seal already holds as recomputed.
"""
import hashlib
import os
import sys

import h5py
import numpy as np

SEAL_BYTES = 512
# The columns in the order of the field tables (docs/FILE_FORMAT.md).
COLUMNS = {
    "particles": ["sx", "sy", "vx", "vy", "theta", "omega", "diameter", "mass", "inertia", "fx", "fy", "torque"],
    "contacts": ["i", "j", "state", "normal_force", "tangential_force", "rolling_moment"],
    "timeseries": ["time", "L1", "L2", "sigma1", "sigma2", "kinetic", "max_force", "max_moment", "z"],
}


def arrays_checksum(state):
    """SHA-256 over each array: its path, a zero byte, its length (8 bytes little-endian), its
    little-endian bytes."""
    h = hashlib.sha256()
    for group, names in COLUMNS.items():
        for name in names:
            values = np.asarray(state[group][name][()])
            values = values.astype(values.dtype.newbyteorder("<"), copy=False)
            h.update(f"{group}/{name}".encode() + b"\0")
            h.update(len(values).to_bytes(8, "little"))
            h.update(values.tobytes())
    return h.hexdigest()


def seal_of(path):
    data = open(path, "rb").read()
    header = f"cohdem-seal 1\nsize {len(data)}\nsha256 {hashlib.sha256(data[SEAL_BYTES:]).hexdigest()}\n".encode()
    return header.ljust(SEAL_BYTES, b"\0"), data[:SEAL_BYTES]


def seal(path):
    header, _ = seal_of(path)
    with open(path, "r+b") as f:
        f.write(header)


def state_files(run_path):
    """Index -> state file path, from the links."""
    out = {}
    folder = os.path.dirname(os.path.abspath(run_path))
    with h5py.File(run_path, "r") as f:
        for name in sorted(f["states"]):
            link = f["states"].get(name, getlink=True)
            out[int(name)] = os.path.join(folder, link.filename)
    return out


def main(run_path, check=False):
    files = state_files(run_path)
    sums = {}
    problems = []
    for k, path in files.items():
        with h5py.File(path, "r" if check else "r+") as s:
            sums[k] = arrays_checksum(s)
            stored = s.attrs["checksum"]
            stored = stored.decode() if isinstance(stored, bytes) else stored
            if check and stored != sums[k]:
                problems.append(f"state {k:05d}: checksum {stored}, recomputed {sums[k]}")
            if not check:
                s.attrs["checksum"] = sums[k]
                s.attrs["index"] = np.int32(k)
    with h5py.File(run_path, "r" if check else "r+") as f:
        table = f["state_checksums"]
        if check:
            rows = [r.decode() for r in table[()]]
            if rows != [sums[k] for k in sorted(sums)]:
                problems.append("the run file's table differs from the recomputed checksums")
        else:
            table.resize((len(sums),))
            for k in sorted(sums):
                table[k] = sums[k].encode()
    for path in list(files.values()) + [run_path]:
        if check:
            header, stored = seal_of(path)
            if header != stored:
                problems.append(f"{path}: its seal differs from the recomputed one")
        else:
            seal(path)
    for p in problems:
        print(p)
    if check:
        print(f"{run_path}: {len(files)} states, " + ("every checksum and seal as recomputed" if not problems
                                                      else f"{len(problems)} differences"))
    return 1 if problems else 0


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if a != "--check"]
    if len(args) != 1:
        sys.exit(__doc__)
    sys.exit(main(args[0], check="--check" in sys.argv[1:]))

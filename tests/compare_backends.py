#!/usr/bin/env python3
"""Exit 0 when two run files of the same scene, written by two backends (a GPU and CPU cores),
hold the same states to rounding: the same number of states, each with the same contacts (the
pairs (i, j) with h < 0) and the same Phi to a relative tolerance (default 1e-10). Prints, per
state, the relative difference of Phi and the largest of the disks' positions, so that where
rounding makes trajectories part the figures say how far.
usage: compare_backends.py A.h5 B.h5 [PHI_TOLERANCE]"""
import sys

import h5py
import numpy as np

CONTACT = 2  # the contact bit of contacts/state (kernels/contact_params.hpp)


def contacts(state):
    c = state["contacts"]
    touching = (c["state"][()] & CONTACT) != 0
    return set(zip(c["i"][()][touching].tolist(), c["j"][()][touching].tolist()))


def main(a_path, b_path, tolerance):
    failed = False
    with h5py.File(a_path, "r") as a, h5py.File(b_path, "r") as b:
        names_a, names_b = sorted(a["states"]), sorted(b["states"])
        if names_a != names_b:
            print(f"different states: {len(names_a)} and {len(names_b)}")
            return 1
        for name in names_a:
            sa, sb = a["states"][name], b["states"][name]
            phi_a, phi_b = sa.attrs["summary"][0], sb.attrs["summary"][0]
            rel = abs(phi_a - phi_b) / abs(phi_a)
            dx = max(np.max(np.abs(sa["particles"][k][()] - sb["particles"][k][()])) for k in ("sx", "sy"))
            ca, cb = contacts(sa), contacts(sb)
            same = ca == cb
            print(f"state {name} {sa.attrs['label']}: Phi {phi_a:.12f} / {phi_b:.12f} (relative {rel:.2e}), "
                  f"largest reduced displacement {dx:.2e}, contacts {len(ca)} / {len(cb)}"
                  f"{'' if same else f' ({len(ca ^ cb)} differ)'}")
            if rel > tolerance or not same:
                failed = True
    print("FAIL: the backends part" if failed else f"the backends agree: same contacts, Phi within {tolerance:g}")
    return 1 if failed else 0


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        print(__doc__)
        sys.exit(2)
    sys.exit(main(sys.argv[1], sys.argv[2], float(sys.argv[3]) if len(sys.argv) == 4 else 1e-10))

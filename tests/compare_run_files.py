#!/usr/bin/env python3
"""Exit 0 when two run files hold the same states, bit for bit (wall-clock times aside: the
attributes wall_seconds and *_seconds; and the runs' identity, which names their scene's text, its
output settings among them)."""
import sys

import h5py
import numpy as np

IGNORED = {"wall_seconds", "identity"}


def items(group, prefix=""):
    for name, attr in group.attrs.items():
        if name not in IGNORED and not name.endswith("_seconds"):
            yield prefix + "@" + name, attr
    for name, obj in group.items():
        path = prefix + "/" + name
        if isinstance(obj, h5py.Dataset):
            yield path, obj[()]
        else:
            yield from items(obj, path)


def main(a_path, b_path):
    with h5py.File(a_path, "r") as a, h5py.File(b_path, "r") as b:
        ia, ib = dict(items(a["states"])), dict(items(b["states"]))
        if ia.keys() != ib.keys():
            print("different contents:", sorted(set(ia) ^ set(ib))[:10])
            return 1
        for key in sorted(ia):
            x, y = np.asarray(ia[key]), np.asarray(ib[key])
            if x.shape != y.shape or x.tobytes() != y.tobytes():
                print("differs:", key)
                return 1
        print(f"identical: {len(a['states'])} states")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))

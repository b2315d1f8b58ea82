#!/usr/bin/python3
"""The stress control's own parameter at its limit (docs/VALIDATION.md, ctest label validation):
the first state of type-1 samples with rolling resistance, N = 200, three seeds, under two cell
masses inside the massless limit, must not move by more than the scatter between the seeds.
With masses outside the limit (--masses 1 0.1, the former shipped cell) it fails: the heavier
cell carries the compression past P and the sample ends denser.

  tests/control_limit.py COHDEM [--masses 0.01 0.001] [--n 200] [--seeds 1 2 3]
"""
import argparse
import os
import subprocess
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "scripts"))
import convergence  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("cohdem")
ap.add_argument("--masses", type=float, nargs=2, default=[0.01, 0.001])
ap.add_argument("--n", type=int, default=200)
ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
args = ap.parse_args()

phi = {m: [] for m in args.masses}
with tempfile.TemporaryDirectory() as out:
    for m in args.masses:
        name = f"cell_mass_{m:g}"
        convergence.SETTINGS[name] = {"numerics": {"cell_mass": m, "cell_mass_unit": "F1_T0"}}
        for seed in args.seeds:
            scene, directory = convergence.scene_for("type1_R", name, seed, args.n, "first", out)
            os.makedirs(directory)
            path = os.path.join(directory, "scene.toml")
            with open(path, "w") as f:
                f.write(convergence.toml_text(scene))
            run = subprocess.run([args.cohdem, "--threads", "1", "run", path], capture_output=True, text=True)
            if run.returncode != 0:
                sys.exit(f"control_limit: cell_mass {m:g} seed {seed}: exit {run.returncode}\n{run.stderr}")
            (h5,) = [f for f in os.listdir(directory) if f.startswith("type1") and f.endswith(".h5")]
            first = convergence.read_run(os.path.join(directory, h5))["program"][0]
            if not first["equilibrated"]:
                sys.exit(f"control_limit: cell_mass {m:g} seed {seed}: the first state missed equilibrium")
            phi[m].append(first["phi"])

a, b = (np.array(phi[m]) for m in args.masses)
shift = float(np.mean(a - b))  # paired by seed
scatter = float(max(a.std(ddof=1), b.std(ddof=1)))
print(f"control_limit: Phi {a.mean():.4f} at cell_mass {args.masses[0]:g}, {b.mean():.4f} at "
      f"{args.masses[1]:g}: shift {shift:+.4f} (paired, {len(a)} seeds), scatter between seeds {scatter:.4f}")
if abs(shift) > scatter:
    print("control_limit: FAILED: the first state moves with the cell's mass by more than the scatter")
    sys.exit(1)
print("control_limit: the first state stays within the scatter")

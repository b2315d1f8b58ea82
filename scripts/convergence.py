#!/usr/bin/python3
"""Convergence study of the numerical choices (docs/ACCURACY.md): the same samples run under each
setting, their states compared with those of the reference setting.

  scripts/convergence.py run    --cohdem build/apps/cohdem [--n 200] [--seeds 1 2 3]
                                [--families type1,...] [--settings shipped,pure,...] [--program first|full]
  scripts/convergence.py report [--out out/convergence] [--json FILE]

`run` writes one scene per (family, setting, seed) under --out and runs it with `cohdem run`,
one thread; a run that is complete says so and one that was interrupted resumes from its last
saved state, so the whole study can be stopped and started again at will. `report` reads every
run file independently of cohdem (h5py): Phi, z, z+, z-, z0 and x0 at the first compression state
(mean and sample-to-sample standard deviation over the seeds), Phi(P*), B and G along the program,
the consolidation fit where `cohdem analyze` stored one, and the wall time per sample.
"""
import argparse
import json
import os
import subprocess
import sys
import tomllib

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

def merge(base, change):
    out = {k: dict(v) if isinstance(v, dict) else v for k, v in base.items()}
    for section, values in change.items():
        out.setdefault(section, {}).update(values)
    return out


# Sample families: the default scene's material and protocol with these changes.
FAMILIES = {
    "type1": {"sample": {"type": "type1"}, "material": {"mu_R": 0.0}},
    "type1_R": {"sample": {"type": "type1"}, "material": {"mu_R": 0.005}},
    "type2": {"sample": {"type": "type2"}, "material": {"mu_R": 0.0}},
    "type2_R": {"sample": {"type": "type2"}, "material": {"mu_R": 0.005}},
    # "The fluid as a granular gas" (MODEL.md section 6): a gas that moves, as in
    # scenes/cohesionless_cycle.toml (docs/VALIDATION.md); the setting "gas_0" starts it at rest.
    "cohesionless": {"sample": {"type": "cohesionless", "gas_V0_over_VP": 10.0}, "material": {"F0": 0.0, "mu_R": 0.0},
                     "program": {"P_over_KN": 1e-5, "P_over_KN_max": 1.33e-3}},
    "cohesionless_R": {"sample": {"type": "cohesionless", "gas_V0_over_VP": 10.0},
                       "material": {"F0": 0.0, "mu_R": 0.005}, "program": {"P_over_KN": 1e-5, "P_over_KN_max": 1.33e-3}},
}

# Numerical settings, each a change of the shipped numerics (scenes/default.toml).
AIDS_OFF = {"numerics": {"local_damping": 0.0}, "material": {"tangential_damping": 0.0, "rolling_damping": 0.0}}
SETTINGS = {
    "shipped": {},  # scenes/default.toml as it is
    # The numerics shipped before this study: local damping from the start, both dashpots.
    "old_default": {"numerics": {"local_damping": 0.3, "local_damping_settle_time": 0.0},
                    "material": {"tangential_damping": 0.3, "rolling_damping": 0.3}},
    "pure": AIDS_OFF,
    "no_local_damping": {"numerics": {"local_damping": 0.0}},
    "no_dashpots": {"material": {"tangential_damping": 0.0, "rolling_damping": 0.0}},
    "cell_mass_0.1": {"numerics": {"cell_mass": 0.1}},
    "cell_mass_0.01": {"numerics": {"cell_mass": 0.01}},
    "dt_0.05": {"numerics": {"dt_fraction": 0.05}},
    "tolerance_0.1": {"equilibrium": {"force": 1e-6, "moment": 1e-6, "stress": 1e-6, "kinetic": 5e-9}},
    "check_10": {"numerics": {"check_every": 10}},
    "mc_1000": {"sample": {"mc_sweeps": 1000}},
    # Local damping only once the contact network has held for the settle time (in T0), no dashpots.
    "gated_1": merge(AIDS_OFF, {"numerics": {"local_damping": 0.3, "local_damping_settle_time": 1.0}}),
    "gated_5": merge(AIDS_OFF, {"numerics": {"local_damping": 0.3, "local_damping_settle_time": 5.0}}),
    # A weaker damping once the gate opens: the network may still close gaps while it rings down.
    "gated_5_ld_0.1": merge(AIDS_OFF, {"numerics": {"local_damping": 0.1, "local_damping_settle_time": 5.0}}),
    "gated_5_ld_0.03": merge(AIDS_OFF, {"numerics": {"local_damping": 0.03, "local_damping_settle_time": 5.0}}),
    "gated_5_dashpots": {"numerics": {"local_damping_settle_time": 5.0}},
    # The candidate default (gated_5) with one choice moved towards its limit.
    "gated_5_dt_0.05": merge(AIDS_OFF, {"numerics": {"local_damping": 0.3, "local_damping_settle_time": 5.0,
                                                     "dt_fraction": 0.05}}),
    "gated_5_dt_0.025": merge(AIDS_OFF, {"numerics": {"local_damping": 0.3, "local_damping_settle_time": 5.0,
                                                      "dt_fraction": 0.025}}),
    "gated_5_tolerance_0.1": merge(AIDS_OFF, {"numerics": {"local_damping": 0.3, "local_damping_settle_time": 5.0},
                                              "equilibrium": {"force": 1e-6, "moment": 1e-6, "stress": 1e-6,
                                                              "kinetic": 5e-9}}),
    "gated_5_check_10": merge(AIDS_OFF, {"numerics": {"local_damping": 0.3, "local_damping_settle_time": 5.0,
                                                      "check_every": 10}}),
    "gated_5_cell_mass_0.1": merge(AIDS_OFF, {"numerics": {"local_damping": 0.3, "local_damping_settle_time": 5.0,
                                                           "cell_mass": 0.1}}),
    # A light cell may ring instead of settling: a budget of 1000 T0 reports that soon.
    "gated_5_cell_mass_0.01": merge(AIDS_OFF, {"numerics": {"local_damping": 0.3, "local_damping_settle_time": 5.0,
                                                            "cell_mass": 0.01}, "program": {"max_time": 1000.0}}),
    # A light cell whose own mode is damped: M c stays 0.1 (F1/a) T0, so the strain-rate cap still
    # binds at the start of a compression from rest (docs/ACCURACY.md, "Cell inertia").
    "gated_5_cell_mass_0.01_damped": merge(AIDS_OFF, {"numerics": {"local_damping": 0.3,
                                                                   "local_damping_settle_time": 5.0,
                                                                   "cell_mass": 0.01, "cell_damping": 10.0},
                                                      "program": {"max_time": 1000.0}}),
    "gated_5_cell_mass_0.001_damped": merge(AIDS_OFF, {"numerics": {"local_damping": 0.3,
                                                                    "local_damping_settle_time": 5.0,
                                                                    "cell_mass": 0.001, "cell_damping": 100.0},
                                                       "program": {"max_time": 1000.0}}),
    "gated_5_mc_1000": merge(AIDS_OFF, {"numerics": {"local_damping": 0.3, "local_damping_settle_time": 5.0},
                                        "sample": {"mc_sweeps": 1000}}),
    "gated_20": merge(AIDS_OFF, {"numerics": {"local_damping": 0.3, "local_damping_settle_time": 20.0}}),
    "gated_50": merge(AIDS_OFF, {"numerics": {"local_damping": 0.3, "local_damping_settle_time": 50.0}}),
    # The cell's inertia and the strain-rate cap (docs/ACCURACY.md, "Cell inertia").
    **{f"cell_mass_{m:g}": {"numerics": {"cell_mass": m}} for m in (0.001, 0.003, 0.01, 0.03, 0.3, 3.0, 10.0, 30.0, 100.0)},
    # The cell's mass as a fraction of the grains' total mass (cell_mass_unit = "sample").
    **{f"sample_mass_{m:g}": {"numerics": {"cell_mass_unit": "sample", "cell_mass": m}}
       for m in (0.0208, 0.0417, 0.0833, 0.167, 0.333)},
    "I_a_0.01": {"numerics": {"inertia_number": 0.01}},
    # Readings of MODEL.md section 6 that its text leaves open (docs/VALIDATION.md): the type-2
    # agitation spinning the disks too, and a cohesionless gas that moves as its compression starts.
    "rotation": {"sample": {"agitation": "translation_rotation"}},
    # The published cell, perturbed by k parts in 10^6: the same aggregate (the aggregation runs in a
    # fixed cell), a trajectory that differs from the stress control on. The spread of these is the
    # spread that the compression from P* = 0 makes of one aggregate (docs/VALIDATION.md).
    **{f"perturbed_{k}": {"numerics": {"cell_mass_unit": "sample", "cell_mass": (1.0 + k * 1e-6) / 12.0}}
       for k in range(1, 6)},
    **{f"gas_{v:g}": {"sample": {"gas_V0_over_VP": v}} for v in (0.0, 1.0, 3.0, 10.0, 30.0)},
    # The two stress controls of docs/SCENES.md: the massless limit (the built-in default) and the
    # published protocol of the shipped scenes (as "shipped", named).
    "massless": {"numerics": {"cell_mass": 0.01, "cell_mass_unit": "F1_T0"}},
    "published": {"numerics": {"cell_mass": 1.0 / 12.0, "cell_mass_unit": "sample"}},
    # Every choice at its limit at once: no aid, half the time step, tolerances ten times tighter,
    # a check every 10 steps.
    "reference": merge(AIDS_OFF, {"numerics": {"dt_fraction": 0.05, "check_every": 10},
                                  "equilibrium": {"force": 1e-6, "moment": 1e-6, "stress": 1e-6,
                                                  "kinetic": 5e-9}}),
}


def toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    return repr(v)


def toml_text(scene):
    lines = []
    for section, values in scene.items():
        lines.append(f"[{section}]")
        lines += [f"{k} = {toml_value(v)}" for k, v in values.items()]
        lines.append("")
    return "\n".join(lines)


def scene_for(family, setting, seed, n, program, out):
    with open(os.path.join(ROOT, "scenes", "default.toml"), "rb") as f:
        scene = tomllib.load(f)
    scene["analysis"] = {"at_end": False}
    scene["program"].update({"moduli": program == "full"})  # B and G along the program
    if "P_over_KN" in FAMILIES[family].get("program", {}):
        for key in ("P_star", "P_star_max"):
            scene["program"].pop(key, None)
    scene = merge(scene, FAMILIES[family])
    scene = merge(scene, SETTINGS[setting])
    # A setting that gives the cell's mass gives it in (F1 / a) T0^2 unless it names the unit:
    # the shipped scenes' mass is in units of the sample's (docs/SCENES.md).
    if "cell_mass" in SETTINGS[setting].get("numerics", {}):
        scene["numerics"]["cell_mass_unit"] = SETTINGS[setting]["numerics"].get("cell_mass_unit", "F1_T0")
    scene["sample"].update({"N": n, "seed": seed, "samples": 1})
    if program == "first":  # the first compression state only
        p = scene["program"]
        if "P_over_KN" in p:
            p["P_over_KN_max"] = p["P_over_KN"]
        else:
            p["P_star_max"] = p["P_star"]
        p["decompress"] = False
    # A folder per seed: one writer per output folder, and the seeds run side by side (--jobs).
    directory = os.path.join(out, f"N{n}_{program}", family, setting, f"seed{seed}")
    scene["output"] = {"directory": directory, "progress_seconds": 60.0, "timeseries_every": 100}
    return scene, directory


def run_one(args, family, setting, seed):
    scene, directory = scene_for(family, setting, seed, args.n, args.program, args.out)
    os.makedirs(directory, exist_ok=True)
    path = os.path.join(directory, f"scene_s{seed}.toml")
    with open(path, "w") as f:
        f.write(toml_text(scene))
    env = dict(os.environ, OMP_NUM_THREADS=str(args.threads), OMP_PROC_BIND="false")
    with open(os.path.join(directory, f"log_s{seed}.txt"), "a") as log:
        rc = subprocess.call([args.cohdem, "--threads", str(args.threads), "run", path],
                             stdout=log, stderr=subprocess.STDOUT, env=env)
    print(f"== {family} {setting} seed {seed} N {args.n} ({args.program}): exit {rc}", flush=True)
    return rc


def command_run(args):
    """Every (seed, family, setting) of the study, --jobs of them at a time (one thread each)."""
    from concurrent.futures import ThreadPoolExecutor
    tasks = [(family, setting, seed) for seed in args.seeds for family in args.families.split(",")
             for setting in args.settings.split(",")]
    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        codes = list(pool.map(lambda t: run_one(args, *t), tasks))
    return max(codes, default=0)


# --- report: independent of cohdem ---------------------------------------------------------

def rattler_fraction(n, i, j, fn, zero):
    """Disks with fewer than two force-carrying pairs, removed iteratively."""
    carrying = np.abs(fn) > zero
    i, j = i[carrying], j[carrying]
    alive = np.ones(n, bool)
    while True:
        keep = alive[i] & alive[j]
        count = np.bincount(i[keep], minlength=n) + np.bincount(j[keep], minlength=n)
        drop = alive & (count < 2)
        if not drop.any():
            return 1.0 - alive.mean()
        alive &= ~drop


def state_measures(s, f0, a, pressure_unit):
    n = len(s["particles/sx"])
    d = s["particles/diameter"][:]
    L = s.attrs["cell_length"]
    phi = np.sum(np.pi * d * d / 4) / (L[0] * L[1])
    fn = s["contacts/normal_force"][:]
    p = s.attrs["pressure"]
    zero = 1e-5 * max(f0, p * a)
    z = 2 * len(fn) / n
    moduli = s["moduli"].attrs if "moduli" in s else None
    # The stage's path: the largest mean stress over P (the overshoot of the cell) and the largest
    # compression rate, from the time series.
    ts = s["timeseries"] if "timeseries" in s else None
    overshoot = rate = float("nan")
    if ts is not None and len(ts["time"]) > 2 and p > 0:
        overshoot = float(np.max(0.5 * (ts["sigma1"][:] + ts["sigma2"][:])) / p)
        t, l1 = ts["time"][:], ts["L1"][:]
        rate = float(np.max(-np.diff(np.log(l1)) / np.diff(t)))
    stable = moduli is not None and bool(moduli["stable"])
    return {"P": p / pressure_unit, "phi": phi, "z": z, "z_plus": 2 * np.sum(fn > zero) / n,
            "B": float(moduli["B"]) if stable else float("nan"),
            "G": float(moduli["G"]) if stable else float("nan"),
            "z_minus": 2 * np.sum(fn < -zero) / n, "z_zero": 2 * np.sum(np.abs(fn) <= zero) / n,
            "x0": rattler_fraction(n, s["contacts/i"][:], s["contacts/j"][:], fn, zero),
            "overshoot": overshoot, "rate": rate,
            "equilibrated": bool(s.attrs["equilibrated"]), "stage_time": s.attrs["stage_time"],
            "wall": s.attrs["wall_seconds"], "label": s.attrs["label"]}


def read_run(path):
    import h5py
    with h5py.File(path, "r") as f:
        scene = tomllib.loads(f.attrs["scene"])
        f0 = scene["material"].get("F0", 1.0)
        a = scene.get("grains", {}).get("d_max", 1.0)
        unit = f0 / a if f0 > 0 else scene["material"].get("K_N", 1e5)
        states = [f["states"][k] for k in sorted(f["states"].keys())]
        program = [state_measures(s, f0, a, unit) for s in states
                   if s.attrs["label"].startswith(("compression", "decompression"))]
        wall = float(sum(s.attrs["wall_seconds"] for s in states))
        # The consolidation fit, where `cohdem analyze` stored one (scripts/accuracy_study.sh).
        fit = {k: float(f["analysis"].attrs[k]) for k in ("lambda", "phi_M", "alpha", "P0")} \
            if "analysis" in f and "lambda" in f["analysis"].attrs else None
    seed = int(path.rsplit("_s", 1)[1].split(".")[0])
    return {"program": program, "wall": wall, "seed": seed, "fit": fit}


def collect(out):
    runs = {}
    for top, _, files in os.walk(out):
        for name in files:
            if name.endswith(".h5") and "_s" in name:
                rel = os.path.relpath(top, out).split(os.sep)  # N.._program, family, setting[, seedK]
                if len(rel) == 4:
                    rel = rel[:3]
                if len(rel) != 3:
                    continue
                try:
                    r = read_run(os.path.join(top, name))
                except (OSError, KeyError):
                    continue  # being written
                if r["program"]:
                    runs.setdefault(tuple(rel), []).append(r)
    return runs


def command_report(args):
    runs = collect(args.out)
    rows = []
    keys = ["phi", "z", "z_plus", "z_minus", "z_zero", "x0", "overshoot", "rate"]
    for (study, family, setting), samples in sorted(runs.items()):
        first = [s["program"][0] for s in samples]
        row = {"study": study, "family": family, "setting": setting, "samples": len(samples),
               "equilibrated": all(f["equilibrated"] for f in first),
               "wall": float(np.mean([s["wall"] for s in samples])),
               "first_time": float(np.mean([f["stage_time"] for f in first]))}
        for k in keys:
            v = np.array([f[k] for f in first])
            row[k] = float(v.mean())
            row[k + "_std"] = float(v.std(ddof=1)) if len(v) > 1 else float("nan")
        row["per_seed"] = {str(s["seed"]): {k: s["program"][0][k] for k in keys} for s in samples}
        row["curves"] = {str(s["seed"]): [(p["P"], p["phi"], p["B"], p["G"]) for p in s["program"]]
                         for s in samples}
        row["fits"] = {str(s["seed"]): s["fit"] for s in samples if s["fit"]}
        rows.append(row)
    print(f"{'study':<10} {'family':<13} {'setting':<17} {'n':>2} {'eq':>3} {'Phi':>15} {'z':>13} "
          f"{'z+':>6} {'z-':>6} {'z0':>6} {'x0':>6} {'s/P':>6} {'rate':>6} {'T_first':>8} {'wall_s':>8}")
    for r in rows:
        print(f"{r['study']:<10} {r['family']:<13} {r['setting']:<17} {r['samples']:>2} "
              f"{'yes' if r['equilibrated'] else 'NO':>3} {r['phi']:>7.4f}+-{r['phi_std']:<6.4f} "
              f"{r['z']:>6.3f}+-{r['z_std']:<5.3f} {r['z_plus']:>6.3f} {r['z_minus']:>6.3f} {r['z_zero']:>6.3f} "
              f"{r['x0']:>6.3f} {r['overshoot']:>6.2f} {r['rate']:>6.3f} {r['first_time']:>8.1f} {r['wall']:>8.1f}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=1)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run")
    r.add_argument("--cohdem", default=os.path.join(ROOT, "build", "apps", "cohdem"))
    r.add_argument("--n", type=int, default=200)
    r.add_argument("--seeds", type=int, nargs="+", default=[1])
    r.add_argument("--families", default=",".join(FAMILIES))
    r.add_argument("--settings", default=",".join(SETTINGS))
    r.add_argument("--program", choices=["first", "full"], default="first")
    r.add_argument("--threads", type=int, default=1)
    r.add_argument("--jobs", type=int, default=1, help="samples run side by side (one per core at most)")
    r.add_argument("--out", default=os.path.join(ROOT, "out", "convergence"))
    p = sub.add_parser("report")
    p.add_argument("--out", default=os.path.join(ROOT, "out", "convergence"))
    p.add_argument("--json")
    args = ap.parse_args()
    for name in getattr(args, "families", "").split(",") if args.command == "run" else []:
        if name not in FAMILIES:
            sys.exit(f"convergence.py: unknown family '{name}' (known: {', '.join(FAMILIES)})")
    for name in getattr(args, "settings", "").split(",") if args.command == "run" else []:
        if name not in SETTINGS:
            sys.exit(f"convergence.py: unknown setting '{name}' (known: {', '.join(SETTINGS)})")
    sys.exit({"run": command_run, "report": command_report}[args.command](args) or 0)


if __name__ == "__main__":
    main()

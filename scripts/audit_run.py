#!/usr/bin/python3
"""Independent audit of a run file: every relaxed state's static forces, balances and stress
recomputed from the saved raw arrays (positions, diameters, cell, contact history) with the
contact law written again here, then compared with what cohdem stored and with the equilibrium
criteria (docs/FILE_FORMAT.md says what each array holds).

  scripts/audit_run.py RUN.h5 [RUN2.h5 ...]

Exit status 0 when every stored value agrees and every state marked equilibrated meets its
criteria on the static forces; 1 otherwise.
"""
import sys
import tomllib

import h5py
import numpy as np

# Agreement of a recomputed value with the stored one, relative to the force scale F1.
AGREE = 1e-8


def law(scene):
    m, g, e = scene.get("material", {}), scene.get("grains", {}), scene.get("equilibrium", {})
    k_n = m.get("K_N", 1e5)
    a = g.get("d_max", 1.0)
    return {"k_n": k_n, "f0": m.get("F0", 1.0), "d0": m.get("D0", 1e-3), "mu": m.get("mu", 0.5),
            "mu_r": m.get("mu_R", 0.0), "a": a,
            "tol": {k: e.get(k, d) for k, d in (("force", 1e-5), ("moment", 1e-5), ("stress", 1e-5))}}


def static_normal(h, p):
    elastic = np.where(h < 0, -p["k_n"] * h, 0.0)
    if p["f0"] == 0:
        return elastic, elastic
    adhesion = np.where(h <= 0, -p["f0"], np.where(h < p["d0"], -p["f0"] * (1 - h / p["d0"]), 0.0))
    return elastic + adhesion, elastic


def audit_state(s, p):
    L = s.attrs["cell_length"]
    sx, sy = s["particles/sx"][:], s["particles/sy"][:]
    radius = 0.5 * s["particles/diameter"][:]
    n = len(sx)
    c = s["contacts"]
    i, j = c["i"][:], c["j"][:]
    fn_stored, ft, gamma = c["normal_force"][:], c["tangential_force"][:], c["rolling_moment"][:]
    ds = np.stack([sx[j] - sx[i], sy[j] - sy[i]], axis=1)
    ds = np.where(ds >= 0.5, ds - 1, ds)
    ds = np.where(ds < -0.5, ds + 1, ds)
    r = ds * L
    dist = np.hypot(r[:, 0], r[:, 1])
    nrm = r / dist[:, None]
    tan = np.stack([-nrm[:, 1], nrm[:, 0]], axis=1)
    h = dist - radius[i] - radius[j]
    fn, fne = static_normal(h, p)
    pressure = s.attrs["pressure"]
    f1 = max(p["f0"], pressure * p["a"])
    problems = []

    def agree(name, mine, stored, scale):
        err = np.max(np.abs(mine - stored)) if np.size(mine) else 0.0
        if not err <= AGREE * scale:
            problems.append(f"{name} differs by {err:.3g} (scale {scale:.3g})")

    agree("static normal force", fn, fn_stored, f1)
    if np.any(np.abs(ft) > p["mu"] * fne * (1 + 1e-9) + 1e-300):
        problems.append("a tangential force exceeds mu F_N^e")
    if np.any(np.abs(gamma) > p["mu_r"] * fne * (1 + 1e-9) + 1e-300):
        problems.append("a rolling moment exceeds mu_R F_N^e")
    # Net static force and moment per disk; force on j from i is F_N n + F_T t.
    f_pair = fn[:, None] * nrm + ft[:, None] * tan
    force = np.zeros((n, 2))
    moment = np.zeros(n)
    for a in range(2):
        force[:, a] = np.bincount(j, f_pair[:, a], n) - np.bincount(i, f_pair[:, a], n)
    moment += np.bincount(i, -radius[i] * ft + gamma, n) + np.bincount(j, -radius[j] * ft - gamma, n)
    stress = (f_pair.T @ r) / (L[0] * L[1])
    max_force = np.max(np.hypot(force[:, 0], force[:, 1])) if n else 0.0
    max_moment = np.max(np.abs(moment)) if n else 0.0
    stress_error = max(abs(stress[0, 0] - pressure), abs(stress[1, 1] - pressure))
    total = np.stack([s["particles/fx"][:], s["particles/fy"][:]], axis=1)
    dash_f = np.max(np.hypot(*(total - force).T)) if n else 0.0
    dash_m = np.max(np.abs(s["particles/torque"][:] - moment)) if n else 0.0
    measures = {"max_static_force": max_force, "max_static_moment": max_moment, "stress_error": stress_error,
                "max_dashpot_force": dash_f, "max_dashpot_moment": dash_m}
    for name, mine in measures.items():
        if name in s.attrs:
            scale = f1 / p["a"] if name == "stress_error" else f1 * (p["a"] if "moment" in name else 1)
            agree(name, mine, s.attrs[name], scale)
    holds = [max_force < p["tol"]["force"] * f1, max_moment < p["tol"]["moment"] * f1 * p["a"],
             stress_error < p["tol"]["stress"] * f1 / p["a"]]
    crit = s.attrs["criteria"]
    if s.attrs["equilibrated"] and not all(holds):
        problems.append("marked equilibrated, but the static criteria do not hold: force, moment, stress = "
                        + ", ".join(str(bool(x)) for x in holds))
    for k in range(3):
        # The criterion's own verdict is taken on its own arithmetic: a value within rounding
        # of its tolerance may fall either side.
        tol_scale = [p["tol"]["force"] * f1, p["tol"]["moment"] * f1 * p["a"], p["tol"]["stress"] * f1 / p["a"]][k]
        value = [max_force, max_moment, stress_error][k]
        if bool(crit[k]) != holds[k] and abs(value - tol_scale) > 1e-6 * tol_scale:
            problems.append(f"criterion {k + 1} stored as {bool(crit[k])}, recomputed {holds[k]}")
    return measures, f1, problems


def audit(path):
    failures = 0
    with h5py.File(path, "r") as f:
        p = law(tomllib.loads(f.attrs["scene"]))
        print(f"{path}:")
        print(f"{'state':>5} {'label':<28} {'eq':>3} {'F/tol':>8} {'M/tol':>8} {'S/tol':>8} {'dashF/tol':>9} {'dashM/tol':>9}  verdict")
        for k in sorted(f["states"].keys()):
            s = f["states"][k]
            if "max_static_force" not in s.attrs or np.isnan(s.attrs["max_static_force"]):
                continue  # not a relaxation
            m, f1, problems = audit_state(s, p)
            ft, mt, st = p["tol"]["force"] * f1, p["tol"]["moment"] * f1 * p["a"], p["tol"]["stress"] * f1 / p["a"]
            print(f"{k:>5} {s.attrs['label']:<28} {'yes' if s.attrs['equilibrated'] else 'no':>3} "
                  f"{m['max_static_force'] / ft:>8.3f} {m['max_static_moment'] / mt:>8.3f} {m['stress_error'] / st:>8.3f} "
                  f"{m['max_dashpot_force'] / ft:>9.3g} {m['max_dashpot_moment'] / mt:>9.3g}  "
                  + ("ok" if not problems else "; ".join(problems)))
            failures += bool(problems)
    return failures


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    failures = sum(audit(path) for path in sys.argv[1:])
    print(f"audit: {failures} state(s) with problems")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()

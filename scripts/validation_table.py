#!/usr/bin/python3
"""The initial states of the six sample families beside the model's published table
(docs/VALIDATION.md): N = 1400, the shipped protocol of scenes/default.toml, the first
equilibrium state of each sample.

  scripts/validation_table.py run    [--cohdem build/apps/cohdem] [--seeds 11 12 13 14] [--jobs 2]
                                     [--setting shipped] [--n 1400] [--out out/validation]
  scripts/validation_table.py report [--setting shipped] [--n 1400] [--out out/validation] [--markdown]

`run` writes one scene per (family, seed) with scripts/convergence.py's families and settings and
runs it with `cohdem run`, --jobs samples side by side, one thread each; it is resumable (a
complete sample says so, an interrupted one resumes from its last saved state). `report` reads the
run files with h5py, independently of cohdem, and prints Phi and z of the first compression state
(mean and sample-to-sample standard deviation) beside the published values, with the verdict of
docs/VALIDATION.md: Phi within max(3 published standard deviations, 0.0033), z within 0.1. It
exits 1 when a family disagrees, 2 when a family has no finished sample.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import convergence  # noqa: E402  (the families, the scenes and the reader of run files)

# The published table of initial states: mean and sample-to-sample standard deviation of Phi
# over 4-5 samples, and z where the table gives it (about). N = 1400.
PUBLISHED = {
    "cohesionless": (0.811, 0.001, None),
    "cohesionless_R": (0.805, 0.002, None),
    "type1": (0.723, 0.001, 3.1),
    "type1_R": (0.688, 0.001, 3.0),
    "type2": (0.472, 0.008, 3.1),
    "type2_R": (0.524, 0.008, 3.0),
}
LABELS = {
    "cohesionless": "cohesionless, mu_R = 0 (P/K_N = 1e-5)",
    "cohesionless_R": "cohesionless, mu_R/a = 0.005",
    "type1": "type 1, mu_R = 0 (P* = 0.01)",
    "type1_R": "type 1, mu_R/a = 0.005",
    "type2": "type 2, mu_R = 0",
    "type2_R": "type 2, mu_R/a = 0.005",
}
PHI_FLOOR = 0.0033  # the Phi tolerance where three published deviations are smaller
Z_TOLERANCE = 0.1


def command_run(args):
    args.families = ",".join(PUBLISHED)
    args.settings = args.setting
    args.program = "first"
    args.threads = 1
    return convergence.command_run(args)


def first_states(out, n, setting):
    runs = convergence.collect(out)
    return {family: [r["program"][0] for r in runs.get((f"N{n}_first", family, setting), [])]
            for family in PUBLISHED}


def command_report(args):
    states = first_states(args.out, args.n, args.setting)
    rows, worst = [], 0
    for family, (phi_pub, sd_pub, z_pub) in PUBLISHED.items():
        done = [s for s in states[family] if s["equilibrated"]]
        if not done:
            rows.append((LABELS[family], len(states[family]), "-", f"{phi_pub:.3f} ({sd_pub:.3f})", "-",
                         f"{z_pub}" if z_pub else "", "no finished sample"))
            worst = max(worst, 2)
            continue
        phi = np.array([s["phi"] for s in done])
        z = np.array([s["z"] for s in done])
        sd = phi.std(ddof=1) if len(phi) > 1 else float("nan")
        tol = max(3 * sd_pub, PHI_FLOOR)
        phi_ok = abs(phi.mean() - phi_pub) <= tol
        z_ok = z_pub is None or abs(z.mean() - z_pub) <= Z_TOLERANCE
        verdict = "agrees" if phi_ok and z_ok else \
            "disagrees: " + ", ".join(w for w, ok in (("Phi", phi_ok), ("z", z_ok)) if not ok)
        worst = max(worst, 0 if phi_ok and z_ok else 1)
        rows.append((LABELS[family], len(done), f"{phi.mean():.4f} ({sd:.4f})", f"{phi_pub:.3f} ({sd_pub:.3f})",
                     f"{z.mean():.2f}", f"about {z_pub}" if z_pub else "",
                     f"{verdict} (dPhi {phi.mean() - phi_pub:+.4f}, tolerance {tol:.4f})"))
    head = ("family", "samples", "cohdem Phi (sd)", "published Phi (sd)", "cohdem z", "published z", "verdict")
    if args.markdown:
        print("| " + " | ".join(head) + " |")
        print("|" + "---|" * len(head))
        for r in rows:
            print("| " + " | ".join(str(c) for c in r) + " |")
    else:
        widths = [max(len(str(r[k])) for r in rows + [head]) for k in range(len(head))]
        for r in [head] + rows:
            print("  ".join(str(c).ljust(w) for c, w in zip(r, widths)))
    return worst


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run")
    r.add_argument("--cohdem", default=os.path.join(convergence.ROOT, "build", "apps", "cohdem"))
    r.add_argument("--seeds", type=int, nargs="+", default=[11, 12, 13, 14])
    r.add_argument("--jobs", type=int, default=2, help="samples side by side, one thread each")
    p = sub.add_parser("report")
    p.add_argument("--markdown", action="store_true")
    for q in (r, p):
        q.add_argument("--setting", default="shipped", choices=sorted(convergence.SETTINGS))
        q.add_argument("--n", type=int, default=1400)
        q.add_argument("--out", default=os.path.join(convergence.ROOT, "out", "validation"))
    args = ap.parse_args()
    sys.exit({"run": command_run, "report": command_report}[args.command](args) or 0)


if __name__ == "__main__":
    main()

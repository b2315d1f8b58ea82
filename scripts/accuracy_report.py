#!/usr/bin/python3
"""The speed/accuracy trade of the numerical settings (docs/ACCURACY.md), from the JSON that
`scripts/convergence.py report --json` writes: per family and setting, the deviation of the first
compression state from the reference setting beside the sample-to-sample scatter and the wall
time, as a Markdown table and a Pareto plot.

  scripts/accuracy_report.py STUDY.json [--reference reference] [--plot docs/images/accuracy_pareto.png]
"""
import argparse
import json
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("study")
    ap.add_argument("--reference", default="reference")
    ap.add_argument("--reference-for", action="append", default=[], metavar="FAMILY=SETTING",
                    help="another reference for one family (e.g. where the first cannot be run)")
    ap.add_argument("--plot")
    args = ap.parse_args()
    with open(args.study) as f:
        rows = json.load(f)
    by = {(r["study"], r["family"], r["setting"]): r for r in rows}
    reference_of = dict(x.split("=", 1) for x in args.reference_for)

    def paired(r, ref, key):
        """Mean and standard error of the per-seed differences from the reference."""
        seeds = sorted(set(r["per_seed"]) & set(ref["per_seed"]))
        d = [r["per_seed"][s][key] - ref["per_seed"][s][key] for s in seeds]
        if not d:
            return math.nan, math.nan, 0
        mean = sum(d) / len(d)
        if len(d) < 2:
            return mean, math.nan, 1
        var = sum((x - mean) ** 2 for x in d) / (len(d) - 1)
        return mean, math.sqrt(var / len(d)), len(d)

    print("| study | family | setting | samples | Phi (first state) | scatter of Phi | dPhi vs reference (paired, seeds) | "
          "z | dz (paired) | z0 | T to first state (T0) | wall s / sample |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    points = {}
    for (study, family, setting), r in sorted(by.items()):
        reference = reference_of.get(family, args.reference)
        ref = by.get((study, family, reference))
        d_phi, e_phi, pairs = paired(r, ref, "phi") if ref else (math.nan, math.nan, 0)
        d_z, e_z, _ = paired(r, ref, "z") if ref else (math.nan, math.nan, 0)
        scatter = r["phi_std"]
        print(f"| {study} | {family} | {setting} | {r['samples']} | {r['phi']:.4f} | {scatter:.4f} | "
              f"{d_phi:+.4f} +- {e_phi:.4f} ({pairs}) | {r['z']:.3f} | {d_z:+.3f} +- {e_z:.3f} | {r['z_zero']:.3f} | "
              f"{r['first_time']:.0f} | {r['wall']:.1f} |")
        if ref:
            points.setdefault((study, family), []).append((r["wall"], abs(d_phi), setting, r["phi_std"]))
    if args.plot and points:
        n = len(points)
        fig, axes = plt.subplots(1, n, figsize=(4.2 * n, 3.8), squeeze=False)
        for ax, ((study, family), pts) in zip(axes[0], sorted(points.items())):
            # The reference's scatter, or (a reference of one seed) the median of the others'.
            finite = sorted(x[3] for x in pts if x[3] == x[3])
            own = by[(study, family, reference_of.get(family, args.reference))]["phi_std"]
            scatter = own if own == own else (finite[len(finite) // 2] if finite else math.nan)
            for wall, dev, setting, _ in pts:
                ax.scatter(wall, max(dev, 1e-5), color="C3" if setting == reference_of.get(family, args.reference) else "C0")
                ax.annotate(setting, (wall, max(dev, 1e-5)), fontsize=6, xytext=(3, 2), textcoords="offset points")
            if scatter == scatter:
                ax.axhline(scatter, color="grey", ls="--", lw=0.8, label="sample scatter")
                ax.legend(fontsize=7, loc="upper right")
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel("wall time per sample (s, 1 thread)")
            ax.set_ylabel("|Phi - Phi_reference| at the first state (1e-5: equal)")
            ax.set_title(f"{family} ({study})", fontsize=9)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=120)


if __name__ == "__main__":
    main()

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
import matplotlib.ticker  # noqa: E402


def mean_error(values):
    """Mean and standard error of the mean (NaN error for a single value)."""
    v = [x for x in values if x == x]
    if not v:
        return math.nan, math.nan
    m = sum(v) / len(v)
    if len(v) < 2:
        return m, math.nan
    return m, math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1) / len(v))


def spread(values):
    """Sample-to-sample standard deviation (NaN below two values)."""
    v = [x for x in values if x == x]
    if len(v) < 2:
        return math.nan
    m = sum(v) / len(v)
    return math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1))


def rms(values):
    v = [x for x in values if x == x]
    return math.sqrt(sum(x * x for x in v) / len(v)) if v else math.nan


def along_program(by, reference_of, default_reference):
    """Whole programs: per setting and seed, the rms over the states of the difference from the
    reference's same state (Phi; B and G relative), and the difference of the fitted lambda and
    Phi_M; their means over the seeds with standard errors, and the reference's own scatter."""
    rows = [(k, r) for k, r in sorted(by.items()) if max(len(c) for c in r["curves"].values()) > 1]
    if not rows:
        return
    print()
    print("| study | family | setting | seeds | rms dPhi(P*), paired | rms of the mean curves' dPhi | rms dB/B | "
          "rms dG/G | dlambda | dPhi_M | lambda (spread) | Phi_M (spread) | wall s / sample |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for (study, family, setting), r in rows:
        reference = reference_of.get(family, default_reference)
        ref = by.get((study, family, reference))
        if ref is None:
            continue
        d_phi, d_b, d_g, d_lam, d_pm = [], [], [], [], []
        for seed in sorted(set(r["curves"]) & set(ref["curves"])):
            a, b = r["curves"][seed], ref["curves"][seed]
            m = min(len(a), len(b))
            pairs = [(x, y) for x, y in zip(a[:m], b[:m]) if abs(x[0] - y[0]) <= 1e-9 * abs(y[0]) + 1e-300]
            d_phi.append(rms([x[1] - y[1] for x, y in pairs]))
            d_b.append(rms([(x[2] - y[2]) / y[2] for x, y in pairs if y[2] == y[2] and y[2] != 0]))
            d_g.append(rms([(x[3] - y[3]) / y[3] for x, y in pairs if y[3] == y[3] and y[3] != 0]))
            fa, fb = r.get("fits", {}).get(seed), ref.get("fits", {}).get(seed)
            if fa and fb:
                d_lam.append(fa["lambda"] - fb["lambda"])
                d_pm.append(fa["phi_M"] - fb["phi_M"])
        # The bias: the setting's mean curve over its seeds against the reference's, state by state
        # (a chaotic trajectory makes each paired difference a fresh draw; the means average it).
        mean_phi = []
        seeds = sorted(set(r["curves"]) & set(ref["curves"]))
        if seeds:
            m = min(min(len(r["curves"][k]), len(ref["curves"][k])) for k in seeds)
            for q in range(m):
                a = sum(r["curves"][k][q][1] for k in seeds) / len(seeds)
                b = sum(ref["curves"][k][q][1] for k in seeds) / len(seeds)
                mean_phi.append(a - b)
        lam = [f["lambda"] for f in r.get("fits", {}).values()]
        pm = [f["phi_M"] for f in r.get("fits", {}).values()]

        def show(values, digits):
            m, e = mean_error(values)
            return f"{m:+.{digits}f} +- {e:.{digits}f}"

        def show_spread(values, digits):
            m, _ = mean_error(values)
            return f"{m:.{digits}f} ({spread(values):.{digits}f})"

        print(f"| {study} | {family} | {setting} | {len(d_phi)} | {show(d_phi, 4)} | {rms(mean_phi):.4f} | {show(d_b, 3)} | "
              f"{show(d_g, 3)} | {show(d_lam, 3)} | {show(d_pm, 4)} | {show_spread(lam, 3)} | "
              f"{show_spread(pm, 4)} | {r['wall']:.0f} |")
    # The reference's own scatter along the program: per state the standard deviation over seeds.
    for (study, family, setting), r in rows:
        if setting != reference_of.get(family, default_reference):
            continue
        curves = list(r["curves"].values())
        m = min(len(c) for c in curves)
        phi_sd = rms([spread([c[k][1] for c in curves]) for k in range(m)])
        b_sd = rms([spread([c[k][2] for c in curves]) / abs(curves[0][k][2]) for k in range(m) if curves[0][k][2]])
        g_sd = rms([spread([c[k][3] for c in curves]) / abs(curves[0][k][3]) for k in range(m) if curves[0][k][3]])
        print(f"\nscatter of the reference ({study} {family} {setting}, {len(curves)} seeds): Phi(P*) {phi_sd:.4f}, "
              f"B {b_sd:.3f}, G {g_sd:.3f} (relative), rms over {m} states")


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
        if ref and study.endswith("_first"):
            points.setdefault((study, family), []).append((r["wall"], abs(d_phi), setting, r["phi_std"],
                                                           abs(d_z), r["z_std"]))
    along_program(by, reference_of, args.reference)
    if args.plot and points:
        n = len(points)
        columns = min(n, 4)
        lines = (n + columns - 1) // columns
        fig, axes = plt.subplots(lines, columns, figsize=(4.2 * columns, 3.8 * lines), squeeze=False)
        for ax in axes.flat[n:]:
            ax.set_visible(False)
        for ax, ((study, family), pts) in zip(axes.flat, sorted(points.items())):
            reference = reference_of.get(family, args.reference)
            ref = by[(study, family, reference)]

            def scatter_of(own, column):
                """The reference's scatter, or (a reference of one seed) the median of the others'."""
                finite = sorted(x[column] for x in pts if x[column] == x[column])
                return own if own == own else (finite[len(finite) // 2] if finite else math.nan)

            for wall, dev, setting, _, dev_z, _ in pts:
                colour = "C3" if setting == reference else "C0"
                ax.scatter(wall, max(dev, 1e-5), color=colour, marker="o", s=18)
                ax.scatter(wall, max(dev_z, 1e-5), color=colour, marker="x", s=18, alpha=0.6)
                ax.annotate(setting, (wall, max(dev, 1e-5)), fontsize=6, xytext=(3, 2), textcoords="offset points")
            phi_scatter, z_scatter = scatter_of(ref["phi_std"], 3), scatter_of(ref["z_std"], 5)
            if phi_scatter == phi_scatter:
                ax.axhline(phi_scatter, color="grey", ls="--", lw=0.8, label="scatter of Phi")
            if z_scatter == z_scatter:
                ax.axhline(z_scatter, color="grey", ls=":", lw=0.8, label="scatter of z")
            ax.scatter([], [], color="k", marker="o", s=18, label="|dPhi|")
            ax.scatter([], [], color="k", marker="x", s=18, label="|dz|")
            ax.legend(fontsize=6, loc="upper right")
            ax.set_xscale("log")
            ax.set_yscale("log")
            walls = [x[0] for x in pts]
            ax.set_xlim(min(walls) / 2, max(walls) * 2)  # at least a decade: readable ticks
            ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
            ax.set_xlabel("wall time per sample (s, 1 thread)")
            ax.set_ylabel("deviation at the first state (1e-5: equal)")
            ax.set_title(f"{family} ({study}), reference {reference}", fontsize=8)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=120)


if __name__ == "__main__":
    main()

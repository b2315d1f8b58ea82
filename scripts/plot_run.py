#!/usr/bin/python3
"""Plots the analysis of cohdem run files (written by `cohdem analyze`) as PNG files.

usage: plot_run.py RUN.h5 [RUN2.h5 ...] -o DIR [--states K,K,...]

Writes into DIR, one figure each, skipping (with a line saying why) those whose data are absent:
  phi_vs_pressure.png      Phi vs P*, one line per branch of the loading program and per file
  inverse_phi_fit.png      1/Phi vs ln P* on the compression branch, with the fit of /analysis
  coordination.png         z, z+, z-, z0 vs P*
  force_distribution.png   p(F_N) and p(F_N/P*) of the chosen states
  scattering_function.png  I(k) of the chosen states, with the power law k^-d_F of the fit
  moduli.png               B, G, B_voigt, B_reuss vs P* of the mechanically stable states
  yield_surface.png        a yield-surface probe's failure points, (p, q) / p_c over the files, with
                           the modified Cam-clay ellipse fitted per consolidation level and to all

The chosen states are those given by --states (group numbers of /states, the same in every
file), by default the lowest, middle and highest P* of the analysed compression states of each
file. Everything is plotted against the reduced pressure of the analysis (P* or P/K_N).
Bad input (missing file, not a run file, no analysis, a chosen state without analysis) is
reported on stderr and exits with status 2. Needs only matplotlib, h5py and numpy.
"""

import argparse
import itertools
import os
import sys
import tomllib
from dataclasses import dataclass

import matplotlib

matplotlib.use("Agg")  # no display needed

import h5py  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

DPI = 150
plt.rcParams.update({"font.size": 11, "legend.fontsize": 9, "axes.grid": True, "grid.alpha": 0.3})

# Line style by branch, marker by file; colour by quantity, or by file when there is one quantity.
BRANCH_LINESTYLE = {"compression": "-", "decompression": "--", "unload": ":", "reload": "-."}
FILE_MARKERS = "osD^vP*Xph"


class RunError(Exception):
    """Bad input: the message names the file and the problem."""


class Skip(Exception):
    """A plot whose data are absent: the message says which."""


@dataclass
class State:
    index: int  # number of the group in /states
    branch: str  # first word of the label
    analysis: dict  # attributes of the analysis group
    data: dict  # its datasets
    moduli: dict | None  # attributes of the moduli group, if any

    @property
    def p(self):
        return float(self.analysis["pressure_reduced"])

    def value(self, name):
        return float(self.analysis.get(name, np.nan))


@dataclass
class Run:
    path: str
    stem: str
    pressure_name: str  # "P*" or "P/K_N"
    states: list  # the analysed states, in order of saving
    fit: dict | None  # attributes of /analysis, the consolidation-curve fit
    probe: list  # a probe's states, in order: (p0, theta, sigma_11, sigma_22, failed)
    ocr: float  # the scene's path.OCR
    reduced: float  # the reduced pressure of a unit absolute one (P* = a P / F0, ...), NaN if unknown


# ----------------------------------------------------------------------------------- reading


def text(value):
    """h5py gives variable-length strings as str, fixed-length ones as bytes."""
    return value.decode() if isinstance(value, bytes) else str(value)


def read_run(path):
    if not os.path.exists(path):
        raise RunError(f"{path}: no such file")
    if not os.path.isfile(path):
        raise RunError(f"{path}: not a file")
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        reason = (str(e).splitlines() or [""])[0]
        raise RunError(f"{path}: not a cohdem run file (cannot be read as HDF5: {reason})") from e
    with f:
        if text(f.attrs.get("format", "")) != "cohdem-run":
            raise RunError(f"{path}: not a cohdem run file (no format = \"cohdem-run\")")
        try:
            groups = sorted(f.get("states", {}).items(), key=lambda item: int(item[0]))
            states = [read_state(name, g) for name, g in groups if "analysis" in g]
            fit = dict(f["analysis"].attrs) if "analysis" in f else None
            probe = [probe_point(g) for _, g in groups
                     if "path_point" in g.attrs and text(g.attrs.get("label", "")).startswith("probe")]
            scene = tomllib.loads(text(f.attrs.get("scene", "")))
            ratios = [float(g["analysis"].attrs["pressure_reduced"]) / float(g.attrs["pressure"]) for _, g in groups
                      if "analysis" in g and float(g.attrs.get("pressure", 0)) > 0]
        except (OSError, KeyError, ValueError) as e:
            raise RunError(f"{path}: truncated or corrupt run file ({e})") from e
    if not states:
        raise RunError(f"{path}: no analysis in it (no state has an analysis group; run `cohdem analyze`)")
    stem = os.path.splitext(os.path.basename(path))[0]
    ocr = float(scene.get("path", {}).get("OCR", 1.0))
    return Run(path, stem, text(states[0].analysis.get("pressure_name", "P*")), states, fit, probe, ocr,
               ratios[0] if ratios else np.nan)


def probe_point(g):
    """path_point (docs/FILE_FORMAT.md): x, theta, p0, sigma_11, sigma_22, sigma_12, mask, strain, failed."""
    _, theta, p0, s11, s22, _, _, _, failed = (float(v) for v in g.attrs["path_point"])
    return p0, theta, s11, s22, failed != 0


def read_state(name, g):
    a = g["analysis"]
    analysis = {k: (text(v) if isinstance(v, (str, bytes)) else v) for k, v in a.attrs.items()}
    data = {k: d[()] for k, d in a.items() if isinstance(d, h5py.Dataset)}
    moduli = dict(g["moduli"].attrs) if "moduli" in g else None
    branch = (text(g.attrs.get("label", "")).split() or [""])[0]
    return State(int(name), branch, analysis, data, moduli)


def chosen_states(run, indices):
    """The states given by number, or the lowest, middle and highest P* of the compression."""
    if indices is not None:
        by_index = {s.index: s for s in run.states}
        missing = [k for k in indices if k not in by_index]
        if missing:
            raise RunError(f"{run.path}: state {missing[0]} has no analysis (or does not exist)")
        return [by_index[k] for k in indices]
    pool = [s for s in run.states if s.branch == "compression"] or run.states
    pool = sorted(pool, key=lambda s: s.p)
    return [pool[i] for i in sorted({0, len(pool) // 2, len(pool) - 1})]


# ---------------------------------------------------------------------------------- plotting


def pressure_tex(run):
    return {"P*": "P^*", "P/K_N": "P/K_N"}.get(run.pressure_name, run.pressure_name)


def pm(value, error):
    """'value ± error', rounded to the second significant digit of the error."""
    if not np.isfinite(value):
        return "n.d."
    if not np.isfinite(error) or error <= 0:
        return f"{value:.4g}"
    digits = max(0, 1 - int(np.floor(np.log10(error))))
    return f"{value:.{digits}f} ± {error:.{digits}f}"


def state_label(run, state, several_runs):
    label = f"${pressure_tex(run)}$ = {state.p:.4g} (state {state.index})"
    return f"{run.stem}: {label}" if several_runs else label


def branch_segments(states, y_of, positive_y=False):
    """(branch, x, y) for each stretch of consecutive states of one branch, from the state the
    previous stretch ended in, so that a decompression or an unload-reload loop is drawn closed."""
    previous = []
    for branch, group in itertools.groupby(states, key=lambda s: s.branch):
        group = list(group)
        x = np.array([s.p for s in previous + group])
        y = np.array([y_of(s) for s in previous + group], dtype=float)
        ok = np.isfinite(x) & np.isfinite(y) & (x > 0) & ((y > 0) if positive_y else True)
        if ok[len(previous):].any():
            yield branch, x[ok], y[ok]
        previous = group[-1:]


def plot_branches(ax, runs, quantities, positive_y=False):
    """Plots each quantity (label, state -> value) of each run, per branch, with its legend;
    returns whether anything was drawn."""
    colour_by_file = len(quantities) == 1
    branches = []
    for fi, run in enumerate(runs):
        for qi, (_, y_of) in enumerate(quantities):
            colour = f"C{fi if colour_by_file else qi}"
            for branch, x, y in branch_segments(run.states, y_of, positive_y):
                ax.plot(x, y, color=colour, ls=BRANCH_LINESTYLE.get(branch, "-"),
                        marker=FILE_MARKERS[fi % len(FILE_MARKERS)], ms=4)
                if branch not in branches:
                    branches.append(branch)
    style_legend(ax, runs, quantities, branches, colour_by_file)
    return bool(branches)


def style_legend(ax, runs, quantities, branches, colour_by_file):
    """One entry per quantity (colour), per branch (line style) and per file (marker)."""
    grey = "0.35"
    handles = []
    if not colour_by_file:
        handles += [Line2D([], [], color=f"C{i}", label=q[0]) for i, q in enumerate(quantities)]
    handles += [Line2D([], [], color=grey, ls=BRANCH_LINESTYLE.get(b, "-"), label=b) for b in branches]
    if len(runs) > 1:
        handles += [Line2D([], [], ls="none", marker=FILE_MARKERS[i % len(FILE_MARKERS)],
                           color=f"C{i}" if colour_by_file else grey, label=r.stem)
                    for i, r in enumerate(runs)]
    if handles:
        ax.legend(handles=handles)


def add_title(fig, runs):
    if len(runs) == 1:
        fig.suptitle(runs[0].stem, fontsize=10)


def plot_phi(runs):
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    if not plot_branches(ax, runs, [(r"$\Phi$", lambda s: s.value("phi"))]):
        raise Skip("no analysed state at positive pressure")
    ax.set(xscale="log", xlabel=f"${pressure_tex(runs[0])}$", ylabel=r"packing fraction $\Phi$")
    return fig


def consolidation_curve(fit, x):
    """The fit of MODEL.md section 7: 1/Phi = 1/phi0 - lambda ln{ (x/P0) [1 - exp(-(P1/x)^alpha)]^(1/alpha) }."""
    lam, alpha, p0, p1 = (float(fit[k]) for k in ("lambda", "alpha", "P0", "P1"))
    cutoff = (-np.expm1(-(p1 / x) ** alpha)) ** (1.0 / alpha)
    return 1.0 / float(fit["phi0"]) - lam * np.log(x / p0 * cutoff)


def fit_label(run, several_runs):
    def value(key):
        return pm(float(run.fit.get(key, np.nan)), float(run.fit.get(key + "_error", np.nan)))
    lines = [f"{run.stem}: fit" if several_runs else "fit",
             rf"$\lambda$ = {value('lambda')}",
             rf"$\Phi_M$ = {value('phi_M')}",
             rf"$\alpha$ = {value('alpha')}",
             rf"$P_0$ = {float(run.fit['P0']):.4g}"]
    return "\n".join(lines)


def has_fit(run):
    return run.fit is not None and all(np.isfinite(float(run.fit.get(k, np.nan)))
                                       for k in ("lambda", "alpha", "P0", "P1", "phi0"))


def plot_inverse_phi_fit(runs):
    if not any(has_fit(r) for r in runs):
        raise Skip("no consolidation-curve fit (/analysis) in the run files")
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    for fi, run in enumerate(runs):
        colour = f"C{fi}"
        comp = [s for s in run.states if s.branch == "compression" and s.p > 0 and s.value("phi") > 0]
        if not comp:
            continue
        p = np.array([s.p for s in comp])
        ax.plot(np.log(p), [1.0 / s.value("phi") for s in comp], ls="none", ms=4,
                marker=FILE_MARKERS[fi % len(FILE_MARKERS)],
                color=colour, label=f"{run.stem}: compression" if len(runs) > 1 else "compression")
        if has_fit(run):
            p0 = float(run.fit["P0"])
            x = np.geomspace(p0, max(p.max(), p0), 200)
            ax.plot(np.log(x), consolidation_curve(run.fit, x), color=colour, label=fit_label(run, len(runs) > 1))
            ax.axvline(np.log(p0), color=colour, ls=":", lw=1)
            ax.annotate("$P_0$", (np.log(p0), 0.03), xycoords=("data", "axes fraction"),
                        xytext=(3, 0), textcoords="offset points", va="bottom", color=colour)
    pt = pressure_tex(runs[0])
    ax.set(xlabel=rf"$\ln({pt})$" if "/" in pt else rf"$\ln {pt}$", ylabel=r"$1/\Phi$")
    ax.legend()
    return fig


def plot_coordination(runs):
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    quantities = [(label, lambda s, k=k: s.value(k)) for label, k in
                  [("$z$", "z"), ("$z_+$", "z_plus"), ("$z_-$", "z_minus"), ("$z_0$", "z_zero")]]
    if not plot_branches(ax, runs, quantities):
        raise Skip("no analysed state at positive pressure")
    ax.set(xscale="log", xlabel=f"${pressure_tex(runs[0])}$", ylabel="coordination number")
    return fig


def stable_modulus(name):
    """state -> modulus, NaN (not drawn) where absent or unstable (its moduli are meaningless)."""
    def value(s):
        stable = s.moduli is not None and int(s.moduli.get("stable", 0)) == 1
        return float(s.moduli.get(name, np.nan)) if stable else np.nan
    return value


def plot_moduli(runs):
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    quantities = [(label, stable_modulus(k)) for label, k in
                  [("$B$", "B"), ("$G$", "G"), ("$B^V$ (Voigt)", "B_voigt"), ("$B^R$ (Reuss)", "B_reuss")]]
    if not plot_branches(ax, runs, quantities, positive_y=True):
        raise Skip("no analysed state with stable moduli at positive pressure")
    ax.set(xscale="log", yscale="log", xlabel=f"${pressure_tex(runs[0])}$",
           ylabel="elastic modulus (force/length)")
    return fig


def chosen_curves(runs, chosen):
    """(run, state, colour) of every chosen state, coloured alike in every per-state plot."""
    pairs = [(run, s) for run, states in zip(runs, chosen) for s in states]
    return [(run, s, f"C{i % 10}") for i, (run, s) in enumerate(pairs)]


def plot_force_distribution(runs, chosen):
    pt = pressure_tex(runs[0])
    cohesive = runs[0].pressure_name == "P*"
    panels = [("fn", "$F_N/F_0$" if cohesive else "$F_N$"),
              ("fn_over_p", f"$F_N/{pt}$" if cohesive else f"$F_N/({pt})$")]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.6))
    drawn = False
    for ax, (name, xlabel) in zip(axes, panels):
        for run, s, colour in chosen_curves(runs, chosen):
            edges, counts = s.data.get(name + "_edges"), s.data.get(name + "_counts")
            if edges is None or counts is None or len(edges) != len(counts) + 1:
                continue
            # Empty bins left out, as the density is drawn on a log scale to show the tails.
            ax.stairs(np.where(counts > 0, counts, np.nan), edges, baseline=None,
                      color=colour, label=state_label(run, s, len(runs) > 1))
            drawn = True
        ax.axvline(0, color="0.5", lw=0.8)
        ax.set(yscale="log", xlabel=xlabel, ylabel=f"probability density of {xlabel}")
        if ax.get_legend_handles_labels()[0]:
            ax.legend()
    if not drawn:
        raise Skip("no force histogram (fn_edges, fn_counts) in the chosen states")
    return fig


def plot_scattering(runs, chosen):
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    drawn = False
    for run, s, colour in chosen_curves(runs, chosen):
        k, intensity = s.data.get("k"), s.data.get("I")
        if k is None or intensity is None or len(k) != len(intensity):
            continue
        ok = (k > 0) & (intensity > 0)
        ax.plot(k[ok], intensity[ok], color=colour, lw=1.2, label=state_label(run, s, len(runs) > 1))
        draw_power_law(ax, s, colour)
        drawn = True
    if not drawn:
        raise Skip("no scattering function (k, I) in the chosen states")
    ax.set(xscale="log", yscale="log", xlabel="wave number $k$ (1/length)", ylabel="$I(k)$")
    ax.legend()
    return fig


def draw_power_law(ax, s, colour):
    """The fit I = I_fit_prefactor k^-d_F over k_fit_range, as a broad pale band under the data."""
    k_range = np.asarray(s.analysis.get("k_fit_range", [np.nan, np.nan]), dtype=float)
    d_f, prefactor = s.value("d_F"), s.value("I_fit_prefactor")
    if not (np.all(np.isfinite(k_range)) and np.all(k_range > 0) and np.isfinite(d_f) and np.isfinite(prefactor)):
        return
    k = np.geomspace(*k_range, 50)
    label = rf"fit: $d_F$ = {pm(d_f, s.value('d_F_error'))}, $\xi$ = {pm(s.value('xi'), s.value('xi_error'))}"
    ax.plot(k, prefactor * k ** -d_f, color=colour, lw=6, alpha=0.3, solid_capstyle="butt", zorder=1, label=label)


# -------------------------------------------------------------------------------------- main


def failure_brackets(run):
    """Each probe direction of a run: (p_c, theta, p, q, half-bracket) at its failure, absolute;
    the bracket runs from the last state held (the start, isotropic at p0, if none) to the failed
    one. Directions that never failed give nothing."""
    out, current = [], None
    for p0, theta, s11, s22, failed in run.probe:
        if current is None or current["theta"] != theta or current["p0"] != p0 or current["done"]:
            current = {"p0": p0, "theta": theta, "held": (p0, 0.0), "done": False}
        p, q = 0.5 * (s11 + s22), 0.5 * (s22 - s11)
        if failed:
            (hp, hq), current["done"] = current["held"], True
            out.append((p0 * run.ocr, theta, 0.5 * (hp + p), 0.5 * (hq + q), 0.5 * np.hypot(p - hp, q - hq)))
        else:
            current["held"] = (p, q)
    return out


def surface_radius(m, t, s, theta):
    """Distance from (s, 0) along theta (degrees) to the modified Cam-clay surface of a normally
    consolidated sample: the ellipse q^2 = m^2 (p + t)(1 - p) below its top p = (1 - t) / 2, the
    critical-state line q = m (p + t) above; inf where the ray never meets it. Broadcasts."""
    c, sn = np.cos(np.radians(theta)), np.abs(np.sin(np.radians(theta)))
    top = 0.5 * (1 - t)
    a, b, d = sn * sn + m * m * c * c, m * m * c * (1 - 2 * s - t), m * m * (s + t) * (1 - s)
    with np.errstate(invalid="ignore", divide="ignore"):
        r_ellipse = (b + np.sqrt(b * b + 4 * a * d)) / (2 * a)
        on_ellipse = (r_ellipse >= 0) & (s + r_ellipse * c <= top)
        slope = sn - m * c
        r_line = np.where(slope > 0, m * (s + t) / slope, np.inf)
        on_line = (r_line >= 0) & (s + r_line * c >= top)
    return np.where(on_ellipse, r_ellipse, np.where(on_line, r_line, np.inf))


def cam_clay(points):
    """(M, t, rms): least squares of the failure points' distances from their start against
    surface_radius, on a grid of 0.01 then of 1e-4 about its best; None for fewer than 2 points.
    points: rows (p', q', theta, s)."""
    pts = np.asarray(points, dtype=float)
    if len(pts) < 2:
        return None
    measured = np.hypot(pts[:, 0] - pts[:, 3], pts[:, 1])

    def best(ms, ts):
        mm, tt = np.meshgrid(ms, ts, indexing="ij")
        misses = surface_radius(mm[..., None], tt[..., None], pts[:, 3], pts[:, 2]) - measured
        cost = np.sum(misses ** 2, axis=-1)
        k = np.unravel_index(np.argmin(cost), cost.shape)
        return mm[k], tt[k], cost[k]
    m, t, cost = best(np.arange(0.01, 4.0 + 1e-9, 0.01), np.arange(0.0, 4.0 + 1e-9, 0.01))
    if not np.isfinite(cost):
        return None
    m, t, cost = best(np.arange(max(m - 0.01, 1e-4), m + 0.01 + 1e-9, 1e-4), np.arange(max(t - 0.01, 0), t + 0.01 + 1e-9, 1e-4))
    return m, t, float(np.sqrt(cost / len(pts)))


def draw_surface(ax, fit, style, colour, label):
    """The failure surface (the ellipse left of its top, the critical-state line right of it),
    and, faint, the rest of the yield ellipse down to the consolidation point."""
    m, t, rms = fit
    top = 0.5 * (1 - t)

    def ellipse(x):
        return m * np.sqrt(np.clip((x + t) * (1 - x), 0, None))
    x = np.linspace(-t, top, 200)
    x_line = np.linspace(top, ax.get_xlim()[1], 50)
    ax.plot(np.concatenate([x, x_line]), np.concatenate([ellipse(x), m * (x_line + t)]), style, color=colour,
            label=f"{label}: M = {m:.3f}, t = {t:.3f}, rms {rms:.2g}")
    x_rest = np.linspace(top, 1, 50)
    ax.plot(x_rest, ellipse(x_rest), style, color=colour, alpha=0.35)


def plot_yield_surface(runs):
    groups = {}
    for run in runs:
        for pc, theta, p, q, half in failure_brackets(run):
            groups.setdefault((round(pc, 12), theta, 1.0 / run.ocr), []).append((p / pc, q / pc, half / pc))
    if not groups:
        raise Skip("no failed probe direction (no [path] of type \"probe\", or none failed)")
    levels = sorted({pc for pc, _, _ in groups})
    reduced = runs[0].reduced
    fig, ax = plt.subplots(figsize=(7.2, 5.4))
    rows = {}
    for k, pc in enumerate(levels):
        pts = []
        for (level, theta, start), members in sorted(groups.items()):
            if level != pc:
                continue
            v = np.array(members)
            error = v[:, :2].std(axis=0, ddof=1) / np.sqrt(len(v)) if len(v) > 1 else np.zeros(2)
            pts.append((*v[:, :2].mean(axis=0), *error, theta, start))
        rows[pc] = np.array(pts)
        name = f"$p_c$ = {pc:.4g}" if not np.isfinite(reduced) else f"${pressure_tex(runs[0])}_c$ = {pc * reduced:.4g}"
        ax.errorbar(rows[pc][:, 0], rows[pc][:, 1], xerr=rows[pc][:, 2], yerr=rows[pc][:, 3],
                    fmt=FILE_MARKERS[k % len(FILE_MARKERS)], color=f"C{k}", capsize=3, label=f"{name}: failure points")
    ax.axhline(0, color="0.5", lw=0.8)
    ax.plot([1], [0], "k+", ms=10)
    ax.set_xlim(min(-0.2, ax.get_xlim()[0]), max(1.2, ax.get_xlim()[1]))
    for k, pc in enumerate(levels):
        fit = cam_clay(rows[pc][:, [0, 1, 4, 5]])
        if fit:
            draw_surface(ax, fit, ":", f"C{k}", "fit" if len(levels) == 1 else f"fit at level {k + 1}")
    if len(levels) > 1:
        fit = cam_clay(np.concatenate([rows[pc][:, [0, 1, 4, 5]] for pc in levels]))
        if fit:
            draw_surface(ax, fit, "-", "k", "all levels")
    ax.set(xlabel=r"$p / p_c$", ylabel=r"$q / p_c$",
           title="failure points and the modified Cam-clay surface\n"
                 r"ellipse $q'^2 = M^2 (p' + t)(1 - p')$, critical-state line $q' = M (p' + t)$")
    ax.legend(loc="best", fontsize=8)
    return fig


def parse_args(argv):
    parser = argparse.ArgumentParser(description="Plots the analysis of cohdem run files as PNG files.")
    parser.add_argument("runs", nargs="+", metavar="RUN.h5", help="run files written by `cohdem analyze`")
    parser.add_argument("-o", dest="outdir", required=True, metavar="DIR", help="directory for the PNG files")
    parser.add_argument("--states", metavar="K,K,...", type=state_list,
                        help="numbers of the states for the force and scattering plots")
    return parser.parse_args(argv)


def state_list(value):
    try:
        return [int(k) for k in value.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a comma-separated list of state numbers: {value!r}") from None


def main(argv):
    args = parse_args(argv)
    runs = [read_run(path) for path in args.runs]
    chosen = [chosen_states(run, args.states) for run in runs]
    try:
        os.makedirs(args.outdir, exist_ok=True)
    except OSError as e:
        raise RunError(f"{args.outdir}: cannot create the output directory ({e.strerror})") from e
    plots = [("phi_vs_pressure", lambda: plot_phi(runs)),
             ("inverse_phi_fit", lambda: plot_inverse_phi_fit(runs)),
             ("coordination", lambda: plot_coordination(runs)),
             ("force_distribution", lambda: plot_force_distribution(runs, chosen)),
             ("scattering_function", lambda: plot_scattering(runs, chosen)),
             ("moduli", lambda: plot_moduli(runs)),
             ("yield_surface", lambda: plot_yield_surface(runs))]
    for name, make in plots:
        try:
            fig = make()
            add_title(fig, runs)
            fig.tight_layout()
            path = os.path.join(args.outdir, name + ".png")
            fig.savefig(path, dpi=DPI)
            print(f"wrote {path}")
        except Skip as e:
            print(f"skipped {name}: {e}")
        finally:
            plt.close("all")


if __name__ == "__main__":
    try:
        main(sys.argv[1:])
    except RunError as e:
        print(f"{os.path.basename(sys.argv[0])}: {e}", file=sys.stderr)
        sys.exit(2)

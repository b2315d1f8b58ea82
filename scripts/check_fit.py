#!/usr/bin/python3
"""An independent check of cohdem's consolidation fit (docs/NUMERICS.md, "Consolidation fit").

Reads the compression states of run files analysed by `cohdem analyze`, refits the two-regime
model with scipy's bounded least squares on an even grid of ln P0, averages over P0 with the same
likelihood weights, and prints the result beside the fit stored in /analysis.

usage: scripts/check_fit.py RUN.h5 ...
"""
import sys

import h5py
import numpy as np

try:
    from scipy.optimize import least_squares
except ImportError:
    sys.exit("check_fit.py needs scipy (Debian: python3-scipy)")

MINIMUM_POINTS = 8  # kConsolidationMinimumPoints
GENTLEST = 0.7      # regime I's slope at most 0.7 lambda
GRID_PER_STEP = 12  # cohdem refines to 12 per step where it matters; here everywhere


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def compression_curve(path):
    """P* and Phi of the analysed compression states, as cohdem analyze takes them."""
    x, phi = [], []
    with h5py.File(path, "r") as f:
        for g in f["states"].values():
            if "analysis" not in g or not text(g.attrs.get("label", "")).startswith("compression"):
                continue
            a = g["analysis"].attrs
            p = float(a["pressure_reduced"])
            if p > 0 and (not x or p > x[-1]):
                x.append(p)
                phi.append(float(a["phi"]))
        stored = dict(f["analysis"].attrs) if "analysis" in f else {}
    return np.array(x), np.array(phi), stored


def inverse_phi(x, log_p0, lam, inv_phi_m, alpha, inv_phi0, slope):
    """The formula from P0 on, a straight line in ln x of slope `slope` below, joined at P0."""
    def formula(log_ratio):
        u = np.exp(np.minimum(alpha * ((inv_phi0 - inv_phi_m) / lam - log_ratio), 700))
        bracket = np.where(u > 30, -np.exp(-np.minimum(u, 700)), np.log(-np.expm1(-np.minimum(u, 30))))
        return inv_phi0 - lam * (log_ratio + bracket / alpha)
    log_ratio = np.log(x) - log_p0
    return np.where(log_ratio >= 0, formula(np.maximum(log_ratio, 0)), formula(0.0) - slope * log_ratio)


def fit_at(x, phi, log_p0, starts):
    """Least squares in Phi at one P0; q = (lambda, 1/Phi_M, ln alpha, 1/Phi0 - 1/Phi_M, s/lambda)."""
    def residuals(q):
        return 1 / inverse_phi(x, log_p0, q[0], q[1], np.exp(q[2]), q[1] + q[3], q[0] * q[4]) - phi
    lower, upper = [1e-6, 1.0, -4.0, 1e-9, 0.0], [np.inf, np.inf, 4.0, np.inf, GENTLEST]
    best = None
    for q in starts:
        r = least_squares(residuals, np.clip(q, lower, upper), bounds=(lower, upper), x_scale="jac")
        if best is None or r.cost < best.cost:
            best = r
    return best.x, 2 * best.cost


def check(path):
    x, phi, stored = compression_curve(path)
    print(f"{path}: {len(x)} compression states")
    if len(x) < MINIMUM_POINTS:
        print("  too few for a fit")
        return
    lo, hi = np.log(x[0]), np.log(x[-MINIMUM_POINTS])
    step = np.log(x[-1] / x[0]) / (len(x) - 1)
    grid = np.linspace(lo, hi, max(int(np.ceil((hi - lo) / step * GRID_PER_STEP)), 0) + 1)
    steepest = max(-(1 / phi[k + 3] - 1 / phi[k]) / np.log(x[k + 3] / x[k]) for k in range(len(x) - 3))
    inv_phi_m = 1 / min(phi.max() + 0.01, 0.999)
    fits = []
    for log_p0 in grid:
        level = np.interp(log_p0, np.log(x), 1 / phi)
        # Three values of alpha at the first point (lambda and alpha trade off along a long
        # valley), then one fresh start and the neighbour's fit.
        alphas = (0.3, 1, 3) if not fits else (1,)
        starts = [[steepest, inv_phi_m, np.log(a), max(level - inv_phi_m, 1e-3), GENTLEST / 2] for a in alphas]
        q, cost = fit_at(x, phi, log_p0, starts + [fits[-1][1]] if fits else starts)
        fits.append((log_p0, q, cost))
    costs = np.array([c for _, _, c in fits])
    variance = costs.min() / (len(x) - 6)
    w = np.exp(-(costs - costs.min()) / (2 * variance))
    w[[0, -1]] *= 0.5  # trapezoid rule in ln P0
    w /= w.sum()
    q = np.array([f[1] for f in fits])
    log_p0 = w @ grid
    lam, inv_m, log_alpha = w @ q[:, 0], w @ q[:, 1], w @ q[:, 2]
    level = w @ (q[:, 1] + q[:, 3] + q[:, 0] * grid)  # 1/Phi0 + lambda ln P0 does not depend on P0
    mine = {"lambda": lam, "phi_M": 1 / inv_m, "alpha": np.exp(log_alpha), "P0": np.exp(log_p0),
            "phi0": 1 / (level - lam * log_p0), "regime_I_slope": w @ (q[:, 0] * q[:, 4])}
    print(f"  {'':16} {'cohdem':>24} {'check':>10}   difference / cohdem's error")
    for name, value in mine.items():
        theirs, error = float(stored.get(name, np.nan)), float(stored.get(name + "_error", np.nan))
        if np.isfinite(error) and error > 0:
            print(f"  {name:16} {theirs:>12.5g} +- {error:<9.2g} {value:>10.5g}   {(value - theirs) / error:+.2f}")
        else:
            print(f"  {name:16} {theirs:>12.5g} {'':12} {value:>10.5g}")


def main(paths):
    if not paths:
        sys.exit(__doc__)
    for p in paths:
        check(p)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

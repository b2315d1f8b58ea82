#!/usr/bin/python3
"""Writes contact_law.txt next to this script: golden data of the contact law.

The law is evaluated here from its equations, docs/MODEL.md section 3 with the choices of
docs/NUMERICS.md ("Integration": the tangential and rolling increments are the half-step
velocities times dt, the normal dashpot reads the velocity predicted at the end of the step;
the optional dashpots are off, as in the model's law). It does not share code with the kernels.

The inputs are doubles, written with 17 significant digits so that a reader gets the same bits.
The law is then evaluated in 50-digit decimal arithmetic on the exact values of those doubles:
each expected number is the model's value for the stored inputs, rounded once. What a kernel may
differ by is its own rounding, hence the tolerances written into the file.

The configuration is fixed and built without transcendental functions of the platform's library
(only IEEE-exact arithmetic and square roots), so a rerun writes a byte-identical file.

Usage: /usr/bin/python3 tests/golden/make_contact_golden.py
"""
import math
import os
from decimal import Decimal, getcontext

getcontext().prec = 50

OUTPUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "contact_law.txt")

# Units: a (largest diameter) = 1, m (mass of a disk of diameter a) = 1, F0 = 1 where adhesive.
A_UNIT = 1.0
# What a kernel may differ by, relative to each quantity's scale. The kernel rounds the reduced
# separation s_j - s_i (inexactly across the boundary), a gap error of about L 2^-53 = 1.4e-15 a
# in this cell, which K_N turns into 1.4e-10 F0 on each normal force: about 1.4e-12 of the force
# scale (the most compressed contact carries 100 F0). Measured: up to 6.7e-11 F0.
RELATIVE_TOLERANCE = 1e-11
# Pairs with a gap below this are candidates (the Verlet list's skin): many are out of reach.
CANDIDATE_GAP = 0.5 * A_UNIT


# --- deterministic numbers -------------------------------------------------------------------

class SplitMix64:
    """A fixed stream of pseudo-random numbers, the same on every platform and Python."""

    MASK = (1 << 64) - 1

    def __init__(self, seed):
        self.state = seed & self.MASK

    def next_u64(self):
        self.state = (self.state + 0x9E3779B97F4A7C15) & self.MASK
        z = self.state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & self.MASK
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & self.MASK
        return z ^ (z >> 31)

    def uniform(self, lo, hi):
        return lo + (hi - lo) * ((self.next_u64() >> 11) * 2.0 ** -53)


# --- material ----------------------------------------------------------------------------------

def damping_ratio(restitution):
    """zeta = -ln e / sqrt(pi^2 + ln^2 e) (MODEL.md section 3), in decimal arithmetic."""
    log_e = Decimal(restitution).ln()
    pi = Decimal(math.pi)
    return float(-log_e / (pi * pi + log_e * log_e).sqrt())


def default_material(adhesive):
    """The default material of MODEL.md with rolling resistance mu_R / a = 0.005.

    One entry per parameter of the contact law (kernels/contact_param_table.hpp), each written
    to the file: the reader takes every parameter from it.
    """
    k_n = 1e5  # kappa = a K_N / F0 = 1e5
    return {
        "k_n": k_n,
        "k_t": k_n,                         # K_T / K_N = 1
        "k_r": k_n * A_UNIT * A_UNIT / 1e4,  # K_R = 1e-4 K_N a^2
        "mu": 0.5,
        "mu_r": 0.005 * A_UNIT,
        "f0": 1.0 if adhesive else 0.0,
        "d0": 1e-3 * A_UNIT,
        "zeta": damping_ratio(0.015),        # e_N = 0.015
        "zeta_t": 0.0,                       # the optional dashpots are off, as in the model's
        "zeta_r": 0.0,                       # law: the evaluation below has none
    }


# --- configuration -----------------------------------------------------------------------------
# Small clusters ("motifs") of disks on a 4 x 4 grid of sites; the sites of the first row and
# column sit on the cell's boundary, so their bonds cross it. Each bond of a chain is given by
# its gap h, its direction (a vector, normalized here) and what its history should make of it:
#   ("law", rho_t, rho_r): a contact whose trial tangential force is rho_t mu F_N^e and trial
#       rolling moment rho_r mu_R F_N^e (|rho| > 1: clipped, sliding or at the rolling limit);
#   ("held", f_t, gamma): a pair that carries this history but is no longer in contact;
#   ("none",): no history.
# The gaps are in units of a; D0 = 1e-3 a, and h0 = F0 / K_N = 1e-5 a is the rest overlap.
H0 = -1e-5
MOTIFS = [
    # row 0 (on the boundary y = 0)
    [(-3e-5, (1, 1), ("law", 0.4, -0.3))],                   # touching, across both boundaries
    [(-1e-3, (1, 6), ("law", -0.7, 0.6))],                   # the most compressed contact
    [(-5e-5, (-1, 5), ("law", 1.6, 0.2))],                   # sliding
    [(-2e-4, (2, 5), ("law", -2.5, 1.3))],                   # sliding and at the rolling limit
    # row 1
    [(-1e-4, (6, 1), ("law", 0.1, -1.5))],                   # at the rolling limit
    [(0.4e-3, (2, 1), ("none",))],                           # distant attraction
    [(0.85e-3, (-1, 1), ("none",))],                         # distant attraction near its end
    [(0.2e-3, (1, 2), ("held", 0.3, 1e-3))],                 # opened into a distant pair
    # row 2
    [(H0, (5, -2), ("law", 0.8, 0.5))],                      # at the rest overlap, touching
    [(1.6e-3, (1, -1), ("held", -0.2, -2e-3))],              # opened beyond reach
    [(3e-3, (0, 1), ("none",))],                             # just out of reach
    [(-4e-5, (1, 0), ("law", -0.5, 0.8)),                    # a bent chain of three
     (-1.5e-4, (-1, 3), ("law", 1.2, -0.4))],
    # row 3
    [(H0, (-6, 1), ("law", -1.3, 1.2))],                     # at the rest overlap, sliding
    [(-6e-5, (-3, -1), ("law", 0.3, -1.1)),                  # rolling limit, then distant
     (0.5e-3, (1, -2), ("none",))],
    [(-2e-5, (1, 0), ("law", -0.2, 0.0)),                    # a chain of four ending in a pair
     (-7e-5, (1, 4), ("law", -1.4, -1.25)),                  # that opens into a distant one
     (0.6e-3, (-3, 2), ("held", -0.05, 4e-4))],
    [(-1.2e-4, (-1, -2), ("law", 0.9, 0.7)),                 # touching, then opened out of reach
     (5e-3, (3, -1), ("held", 0.15, -6e-4))],
]
GRID = 4
CELL_REST = 12.6 * A_UNIT
CELL_STRAIN = (0.012, -0.008)   # slightly strained: L_a = (1 + eps_a) L
STRAIN_RATE = (-0.03, 0.02)     # dL_a/dt / L_a
SEED = 20240611


def unit(direction):
    dx, dy = float(direction[0]), float(direction[1])
    norm = math.sqrt(dx * dx + dy * dy)
    return dx / norm, dy / norm


def fold(x):
    """Reduced coordinate in [0, 1)."""
    s = x - math.floor(x)
    return s if s < 1.0 else 0.0


def build_configuration():
    rng = SplitMix64(SEED)
    lengths = (CELL_REST * (1.0 + CELL_STRAIN[0]), CELL_REST * (1.0 + CELL_STRAIN[1]))
    centers, diameters, bonds = [], [], []  # bonds: (disk a, disk b, history spec)
    for number, chain in enumerate(MOTIFS):
        column, row = number % GRID, number // GRID
        first = len(centers)
        d = [rng.uniform(0.5, 1.0) * A_UNIT for _ in range(len(chain) + 1)]
        points = [(0.0, 0.0)]
        for k, (gap, direction, spec) in enumerate(chain):
            ux, uy = unit(direction)
            reach = 0.5 * (d[k] + d[k + 1]) + gap
            points.append((points[-1][0] + reach * ux, points[-1][1] + reach * uy))
            bonds.append((first + k, first + k + 1, spec))
        # The motif's centroid on its site: sites of column 0 and row 0 lie on the boundary.
        cx = sum(p[0] for p in points) / len(points)
        cy = sum(p[1] for p in points) / len(points)
        site = (column * lengths[0] / GRID, row * lengths[1] / GRID)
        for p, dk in zip(points, d):
            centers.append((site[0] + p[0] - cx, site[1] + p[1] - cy))
            diameters.append(dk)
    n = len(centers)
    # Shuffled storage order, so that pairs are not neighbours in the arrays.
    order = list(range(n))
    for k in range(n - 1, 0, -1):
        m = rng.next_u64() % (k + 1)
        order[k], order[m] = order[m], order[k]
    slot_of = {old: new for new, old in enumerate(order)}
    disks = []
    for new, old in enumerate(order):
        d = diameters[old]
        mass = (d / A_UNIT) ** 2
        vx, vy = rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05)
        disks.append({
            "sx": fold(centers[old][0] / lengths[0]),
            "sy": fold(centers[old][1] / lengths[1]),
            "vx": vx,
            "vy": vy,
            # What the dashpot sees differs from the half-step velocity by a kick dt/2 a(t).
            "pvx": vx + rng.uniform(-0.01, 0.01),
            "pvy": vy + rng.uniform(-0.01, 0.01),
            "omega": rng.uniform(-0.1, 0.1),
            "diameter": d,
            "mass": mass,
            "inertia": mass * d * d / 8.0,
        })
    designed = {}
    for a, b, spec in bonds:
        i, j = sorted((slot_of[a], slot_of[b]))
        designed[(i, j)] = spec
    cell = {"length": lengths, "rate": STRAIN_RATE}
    return disks, cell, designed


def nearest_image(ds):
    return ds - math.floor(ds + 0.5)


def float_geometry(cell, di, dj):
    """Separation, unit normal, tangent and gap in double precision (to set up histories)."""
    rx = cell["length"][0] * nearest_image(dj["sx"] - di["sx"])
    ry = cell["length"][1] * nearest_image(dj["sy"] - di["sy"])
    dist = math.sqrt(rx * rx + ry * ry)
    nx, ny = rx / dist, ry / dist
    return rx, ry, (nx, ny), (-ny, nx), dist - 0.5 * (di["diameter"] + dj["diameter"])


def candidate_pairs(disks, cell, designed, material, dt):
    """Every pair within the candidate gap, with the history its design asks for."""
    pairs = []
    n = len(disks)
    for i in range(n):
        for j in range(i + 1, n):
            di, dj = disks[i], disks[j]
            rx, ry, normal, tangent, gap = float_geometry(cell, di, dj)
            if gap >= CANDIDATE_GAP:
                continue
            spec = designed.get((i, j), ("none",))
            if (i, j) not in designed:
                assert gap > 2.0 * material["d0"], "an undesigned pair interacts: %d %d gap %g" % (i, j, gap)
            f_t, gamma = 0.0, 0.0
            if spec[0] == "held":
                f_t, gamma = spec[1], spec[2]
            elif spec[0] == "law":
                # The history that puts this step's trial values where the design wants them.
                elastic = -material["k_n"] * gap
                ux, uy = cell["rate"][0] * rx, cell["rate"][1] * ry
                slip_rate = ((dj["vx"] - di["vx"] + ux) * tangent[0] + (dj["vy"] - di["vy"] + uy) * tangent[1]
                             - 0.5 * di["diameter"] * di["omega"] - 0.5 * dj["diameter"] * dj["omega"])
                f_t = spec[1] * material["mu"] * elastic + material["k_t"] * slip_rate * dt
                gamma = (spec[2] * material["mu_r"] * elastic
                         + material["k_r"] * (di["omega"] - dj["omega"]) * dt)
            pairs.append({"i": i, "j": j, "f_t": f_t, "gamma": gamma})
    assert all(any(p["i"] == i and p["j"] == j for p in pairs) for (i, j) in designed)
    return pairs


# --- the law, in decimal arithmetic ----------------------------------------------------------
D = Decimal  # exact value of a double
ZERO = D(0)
HALF = D("0.5")
MARGIN = D("1e-6")  # distance kept from every threshold (relative; 1e-9 a for gaps): rounding crosses none


def exact_image(ds):
    """Nearest image of a reduced separation in (-1, 1), and whether it crossed the boundary."""
    assert abs(abs(ds) - HALF) > D("1e-3"), "pair at half the cell"
    if ds >= HALF:
        return ds - 1, True
    if ds < -HALF:
        return ds + 1, True
    return ds, False


def clamp(value, bound):
    return max(-bound, min(bound, value))


def pair_law(mat, cell, dt, di, dj, pair):
    """Everything the model says of one pair at this step, exact for the given inputs."""
    k_n, k_t, k_r = D(mat["k_n"]), D(mat["k_t"]), D(mat["k_r"])
    mu, mu_r, f0, d0, zeta = D(mat["mu"]), D(mat["mu_r"]), D(mat["f0"]), D(mat["d0"]), D(mat["zeta"])
    step = D(dt)
    cross = False
    lever = []
    for axis, key in ((0, "sx"), (1, "sy")):
        image, crossed = exact_image(D(dj[key]) - D(di[key]))
        lever.append(D(cell["length"][axis]) * image)
        cross = cross or crossed
    sep_x, sep_y = lever
    dist = (sep_x * sep_x + sep_y * sep_y).sqrt()
    e_x, e_y = sep_x / dist, sep_y / dist           # normal, from i to j
    t_x, t_y = -e_y, e_x                            # normal turned by +90 degrees
    rad_i, rad_j = D(di["diameter"]) / 2, D(dj["diameter"]) / 2
    gap = dist - rad_i - rad_j
    attracts = f0 > 0
    reach = d0 if attracts else ZERO
    old_t, old_g = D(pair["f_t"]), D(pair["gamma"])
    had_history = old_t != 0 or old_g != 0
    out = {"crossed": cross, "gap": gap, "had_history": had_history, "sep": (sep_x, sep_y)}
    assert abs(gap) > MARGIN * D("1e-3") and abs(gap - reach) > MARGIN * D("1e-3")

    zero_out = {"state": 0, "f_n": ZERO, "f_t": ZERO, "gamma": ZERO, "force": (ZERO, ZERO),
                "static_force": (ZERO, ZERO), "torque_i": ZERO, "torque_j": ZERO,
                "static_torque_i": ZERO, "static_torque_j": ZERO, "sep": (ZERO, ZERO)}
    if gap >= reach:  # out of reach: nothing, and the history is forgotten
        out.update(zero_out)
        out["regime"] = "out_of_reach"
        return out
    if gap >= 0:      # distant attraction: -F0 (1 - h / D0) along the normal, nothing else
        pull = -f0 * (1 - gap / d0)
        out.update(zero_out)
        force = (pull * e_x, pull * e_y)
        out.update({"state": 1, "f_n": pull, "force": force, "static_force": force, "sep": (sep_x, sep_y)})
        out["regime"] = "distant"
        return out

    # In contact.
    elastic = -k_n * gap
    adhesion = -f0
    # Affine flow of the cell at the separation, (dL/dt) L^-1 r.
    flow_x, flow_y = D(cell["rate"][0]) * sep_x, D(cell["rate"][1]) * sep_y
    # Normal dashpot on the velocity predicted at the end of the step.
    opening_rate = ((D(dj["pvx"]) - D(di["pvx"]) + flow_x) * e_x + (D(dj["pvy"]) - D(di["pvy"]) + flow_y) * e_y)
    m_i, m_j = D(di["mass"]), D(dj["mass"])
    reduced_mass = m_i * m_j / (m_i + m_j)
    alpha_n = 2 * zeta * (reduced_mass * k_n).sqrt()
    viscous = -alpha_n * opening_rate
    # Velocity of j's contact point relative to i's, half-step velocities: v + omega z x lever,
    # with the levers R_i n on i and -R_j n on j (z x n = t).
    w_i, w_j = D(di["omega"]), D(dj["omega"])
    point_i = (D(di["vx"]) + w_i * rad_i * t_x, D(di["vy"]) + w_i * rad_i * t_y)
    point_j = (D(dj["vx"]) - w_j * rad_j * t_x, D(dj["vy"]) - w_j * rad_j * t_y)
    rel_x = point_j[0] - point_i[0] + flow_x
    rel_y = point_j[1] - point_i[1] + flow_y
    slip = (rel_x * t_x + rel_y * t_y) * step      # du_T of the step
    trial_t = old_t - k_t * slip
    coulomb = mu * elastic                          # the elastic part only
    sliding = abs(trial_t) > coulomb
    assert abs(abs(trial_t) - coulomb) > MARGIN * coulomb, "tangential force at the Coulomb bound"
    spring_t = clamp(trial_t, coulomb)
    if mu_r > 0:
        trial_g = old_g - k_r * (w_i - w_j) * step
        rolling_bound = mu_r * elastic
        at_limit = abs(trial_g) > rolling_bound
        assert abs(abs(trial_g) - rolling_bound) > MARGIN * rolling_bound, "rolling moment at its bound"
        spring_g = clamp(trial_g, rolling_bound)
    else:
        at_limit, spring_g = False, ZERO
    static_n = elastic + adhesion
    total_n = static_n + viscous

    def on_j(normal_part):  # force on j from i
        return (normal_part * e_x + spring_t * t_x, normal_part * e_y + spring_t * t_y)

    def torques(force_on_j, moment):
        # Moment of the force at the contact point about each centre, plus the rolling moment.
        lever_i, lever_j = (rad_i * e_x, rad_i * e_y), (-rad_j * e_x, -rad_j * e_y)
        about_i = lever_i[0] * (-force_on_j[1]) - lever_i[1] * (-force_on_j[0])
        about_j = lever_j[0] * force_on_j[1] - lever_j[1] * force_on_j[0]
        return about_i + moment, about_j - moment

    force, static_force = on_j(total_n), on_j(static_n)
    torque_i, torque_j = torques(force, spring_g)
    static_torque_i, static_torque_j = torques(static_force, spring_g)
    state = 2 | (4 if sliding else 0) | (8 if at_limit else 0)
    out.update({"state": state, "f_n": static_n, "f_t": spring_t, "gamma": spring_g, "force": force,
                "static_force": static_force, "torque_i": torque_i, "torque_j": torque_j,
                "static_torque_i": static_torque_i, "static_torque_j": static_torque_j,
                "sep": (sep_x, sep_y), "regime": "contact", "sliding": sliding, "at_limit": at_limit})
    return out


def regime_tags(mat, result):
    """Which of the regimes the golden data must cover this pair falls in."""
    tags = []
    if result["regime"] == "out_of_reach":
        tags.append("out_of_reach")
    elif result["regime"] == "distant":
        tags.append("distant")
    else:
        tags.append("sliding" if result["sliding"] else "stick")
        if result["at_limit"]:
            tags.append("rolling_limit")
        if mat["f0"] > 0 and abs(result["gap"] + D(mat["f0"]) / D(mat["k_n"])) < D("1e-12"):
            tags.append("rest_overlap")
    if result["state"] and result["crossed"]:
        tags.append("periodic")
    if result["had_history"] and not result["state"] & 2:
        tags.append("opened")
    return tags


REGIMES_ADHESIVE = ["out_of_reach", "distant", "stick", "sliding", "rolling_limit", "periodic",
                    "rest_overlap", "opened"]
REGIMES_COHESIONLESS = ["out_of_reach", "stick", "sliding", "rolling_limit", "periodic", "opened"]


def evaluate_case(mat, cell, dt, disks, pairs):
    results = [pair_law(mat, cell, dt, disks[p["i"]], disks[p["j"]], p) for p in pairs]
    n = len(disks)
    net = [[ZERO, ZERO, ZERO, ZERO, ZERO, ZERO] for _ in range(n)]  # fx fy t, static fx fy t
    load = [[ZERO, ZERO] for _ in range(n)]  # sum of |pair force| and |pair torque| per disk
    stress, static_stress = [[ZERO] * 2 for _ in range(2)], [[ZERO] * 2 for _ in range(2)]
    conditioning = ZERO
    area = D(cell["length"][0]) * D(cell["length"][1])
    for p, r in zip(pairs, results):
        for k, sign, torque, static_torque in ((p["j"], 1, "torque_j", "static_torque_j"),
                                               (p["i"], -1, "torque_i", "static_torque_i")):
            net[k][0] += sign * r["force"][0]
            net[k][1] += sign * r["force"][1]
            net[k][2] += r[torque]
            net[k][3] += sign * r["static_force"][0]
            net[k][4] += sign * r["static_force"][1]
            net[k][5] += r[static_torque]
            load[k][0] += abs(r["force"][0]) + abs(r["force"][1])
            load[k][1] += abs(r[torque])
        for a in range(2):
            for b in range(2):
                stress[a][b] += r["force"][a] * r["sep"][b] / area
                static_stress[a][b] += r["static_force"][a] * r["sep"][b] / area
        conditioning += (abs(r["force"][0]) + abs(r["force"][1])) * (abs(r["sep"][0]) + abs(r["sep"][1])) / area
    tags = [regime_tags(mat, r) for r in results]
    required = REGIMES_ADHESIVE if mat["f0"] > 0 else REGIMES_COHESIONLESS
    for regime in required:
        count = sum(regime in t for t in tags)
        assert count >= 2, "regime %s occurs %d times" % (regime, count)

    def largest(values):
        return max([abs(v) for v in values] + [ZERO])

    scales = {
        "f_n": largest(r["f_n"] for r in results),
        "f_t": largest(r["f_t"] for r in results),
        "gamma": largest(r["gamma"] for r in results),
        "force": largest(c for r in results for c in r["force"]),
        "torque": largest(c for r in results for c in (r["torque_i"], r["torque_j"])),
        "separation": largest(c for r in results for c in r["sep"]),
        # Net values cancel: their scale is what was summed.
        "disk_force": largest(added[0] for added in load),
        "disk_torque": largest(added[1] for added in load),
        "stress": conditioning,
    }
    if mat["mu_r"] == 0:
        scales["gamma"] = D(1)  # identically zero
    return results, tags, net, stress, static_stress, scales


# --- output -------------------------------------------------------------------------------------

def num(x):
    x = float(x)
    return "%.17g" % (x if x != 0.0 else 0.0)


HEADER = """\
# Golden data of the contact law of cohdem (docs/MODEL.md section 3, docs/NUMERICS.md).
# Written by tests/golden/make_contact_golden.py, which evaluates the law from its equations in
# 50-digit arithmetic on the exact values of the inputs below; do not edit, rerun the script.
# Read by tests/test_contact_golden.cpp.
#
# Lines: a keyword, then space-separated fields. '#' starts a comment line. Numbers are doubles
# with 17 significant digits. Units: a (largest diameter) = 1, m (mass of a disk of diameter a) =
# 1, F0 = 1 (where adhesive). Each case runs from `case NAME` to `end_case`:
#   param NAME VALUE      a member of ContactParams, each one (kernels/contact_param_table.hpp);
#                         the optional dashpots zeta_t, zeta_r are 0, as in the model's law
#   dt VALUE              the step: increments are the half-step velocities times dt
#   cell L1 L2 RATE1 RATE2        lengths and strain rates dL_a/dt / L_a
#   tolerance QUANTITY REL SCALE  |computed - expected| <= REL * SCALE for that quantity
#   disks N, then N lines
#     disk K SX SY VX VY PVX PVY OMEGA DIAMETER MASS INERTIA
#       reduced position, half-step velocity (relative to the affine flow), velocity predicted
#       at the end of the step (read by the normal dashpot), half-step angular velocity
#   pairs P, then P lines, sorted by (i, j), i < j
#     pair P I J F_T GAMMA            history: tangential spring force and rolling moment
#   P lines of expected pair outputs
#     expect_pair P STATE TAGS F_N F_T GAMMA FX FY TORQUE_I TORQUE_J RX RY
#       STATE: 0 out of reach, 1 distant (0 <= h < D0), 2 contact, +4 sliding (F_T clipped at
#       mu F_N^e), +8 at the rolling limit (Gamma clipped at mu_R F_N^e). TAGS: the regimes the
#       pair stands for, joined by '+' (out_of_reach distant stick sliding rolling_limit periodic
#       rest_overlap opened). F_N: static normal force F_N^e + F_N^a (compression positive);
#       F_T, GAMMA: new history; FX FY: total force on j from i (dashpot included); TORQUE_I,
#       TORQUE_J: torques on i and j; RX RY: nearest-image r_j - r_i (zeros out of reach).
#       Tolerances: f_n f_t gamma force torque separation.
#   N lines of expected per-disk sums over the pairs
#     expect_disk K FX FY TORQUE STATIC_FX STATIC_FY STATIC_TORQUE
#       net force and torque (total, then static: no dashpot). Tolerances: disk_force disk_torque.
#   expect_stress XX XY YX YY          (1/A) sum over pairs F^a r^b, total pair forces
#   expect_static_stress XX XY YX YY   the same with the static pair forces. Tolerance: stress.
# The tolerance, 1e-11 of a quantity's scale, covers the kernel's rounding: it rounds the reduced
# separation s_j - s_i at the cell's scale, a gap error of about L 2^-53 = 1.4e-15 a here, which
# K_N turns into 1.4e-10 F0, about 1.4e-12 of the largest normal force.
# Scales: the largest magnitude of the quantity in the case; for the per-disk sums, the largest
# sum of the magnitudes added on a disk; for the stress, (1/A) sum |F|_1 |r|_1 over the pairs.
"""


def write_case(lines, name, mat, cell, dt, disks, pairs):
    results, tags, net, stress, static_stress, scales = evaluate_case(mat, cell, dt, disks, pairs)
    lines.append("")
    lines.append("case %s" % name)
    for key, value in mat.items():
        lines.append("param %s %s" % (key, num(value)))
    lines.append("dt %s" % num(dt))
    lines.append("cell %s %s %s %s" % tuple(num(v) for v in (*cell["length"], *cell["rate"])))
    for quantity, scale in scales.items():
        lines.append("tolerance %s %s %s" % (quantity, num(RELATIVE_TOLERANCE), num(scale)))
    lines.append("disks %d" % len(disks))
    for k, d in enumerate(disks):
        fields = [d[key] for key in ("sx", "sy", "vx", "vy", "pvx", "pvy", "omega", "diameter", "mass", "inertia")]
        lines.append("disk %d %s" % (k, " ".join(num(v) for v in fields)))
    lines.append("pairs %d" % len(pairs))
    for p_id, p in enumerate(pairs):
        lines.append("pair %d %d %d %s %s" % (p_id, p["i"], p["j"], num(p["f_t"]), num(p["gamma"])))
    for p_id, (r, t) in enumerate(zip(results, tags)):
        fields = [r["f_n"], r["f_t"], r["gamma"], r["force"][0], r["force"][1], r["torque_i"], r["torque_j"],
                  r["sep"][0], r["sep"][1]]
        lines.append("expect_pair %d %d %s %s" % (p_id, r["state"], "+".join(t), " ".join(num(v) for v in fields)))
    for k, sums in enumerate(net):
        lines.append("expect_disk %d %s" % (k, " ".join(num(v) for v in sums)))
    lines.append("expect_stress %s" % " ".join(num(stress[a][b]) for a in range(2) for b in range(2)))
    lines.append("expect_static_stress %s" % " ".join(num(static_stress[a][b]) for a in range(2) for b in range(2)))
    lines.append("end_case")
    counts = {}
    for t in tags:
        for tag in t:
            counts[tag] = counts.get(tag, 0) + 1
    return counts


def main():
    disks, cell, designed = build_configuration()
    adhesive = default_material(True)
    m_min = min(d["mass"] for d in disks)
    dt = 0.1 * math.sqrt(m_min / adhesive["k_n"])  # dt_fraction 0.1, that of the shipped scenes
    pairs = candidate_pairs(disks, cell, designed, adhesive, dt)
    assert len(pairs) % 8 != 0, "keep a partial group of eight pairs at the end"
    lines = [HEADER.rstrip("\n"), "format cohdem_contact_golden 1"]
    report = []
    for name, mat in (("adhesive_rolling", adhesive), ("cohesionless_rolling", default_material(False))):
        counts = write_case(lines, name, mat, cell, dt, disks, pairs)
        report.append("%s: %s" % (name, ", ".join("%s %d" % kv for kv in sorted(counts.items()))))
    with open(OUTPUT, "w", newline="\n") as out:
        out.write("\n".join(lines) + "\n")
    print("wrote %s: %d disks, %d pairs" % (OUTPUT, len(disks), len(pairs)))
    for line in report:
        print(line)


if __name__ == "__main__":
    main()

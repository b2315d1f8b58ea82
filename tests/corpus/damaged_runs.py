"""Damaged run files: values no saved state can hold, missing pieces, truncated and bit-flipped
files, each given to the commands that read run files (info, render, analyze, moduli, and a
resume by `cohdem run`). Each must be refused (exit 2) naming what is damaged, without writing
anything: no picture, no result stored into the file, no state appended. Bit flips at random
places may land where they change nothing that is checked; those cases only must not crash or
hang, and must not write into the damaged file.
"""
import os
import random
import shutil
import subprocess
import threading

import h5py
import numpy as np

from corpus import Case

# P* = 1: its state of 200 disks is mechanically stable on every CPU tried (the contact kernel's
# lanes, and so the trajectory's rounding, differ between CPUs; at P* = 0.1 that state was stable on
# one and not on another, and then no moduli could be stored to damage).
SCENE = """[sample]
type = "type1"
N = {N}
[program]
P_star = 1
P_star_max = 2
steps_per_decade = 3
decompress = false
moduli = false
[analysis]
at_end = false
[output]
directory = "out"
progress_seconds = 1e9
"""
RUN = "out/type1_s1.h5"
LAST = 1  # the equilibrated compression state, the one every command reads
STATE_FILE = f"{RUN}.states/{LAST:05d}.h5"


_made = threading.Lock()  # cases are set up by several threads


def equilibrated_run(ctx, n=40):
    """A run of n disks, two states, whose last is equilibrated and has contacts, made once.
    (n = 200: its last state is also mechanically stable, so that its moduli are stored.)"""
    folder = os.path.join(ctx.work, f"_damaged_source_{n}")
    with _made:
        if not os.path.exists(os.path.join(folder, "scene.toml")):
            _make_run(ctx, folder, n)
    return folder


def _make_run(ctx, folder, n):
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "scene.toml"), "w") as f:
        f.write(SCENE.replace("{N}", str(n)))
    subprocess.run([ctx.cohdem, "--threads", "1", "run", "scene.toml"], cwd=folder, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL, timeout=300, check=True)
    with h5py.File(os.path.join(folder, RUN), "r") as f:
        if len(f[f"states/{LAST:05d}/contacts/i"]) == 0 or not f[f"states/{LAST:05d}"].attrs["equilibrated"]:
            raise RuntimeError("the source run has no equilibrated state with contacts")


def copy_run(source, folder):
    shutil.copy(os.path.join(source, "scene.toml"), folder)
    shutil.copytree(os.path.join(source, "out"), os.path.join(folder, "out"))
    # A resume takes the lock anew: the lock file is the one thing it may create.
    os.remove(os.path.join(folder, "out", ".cohdem.lock"))


def set_value(dataset, index, value):
    def damage(folder):
        with h5py.File(os.path.join(folder, STATE_FILE), "r+") as f:
            f[dataset][index] = value
    return damage


def set_attr(name, value, file=STATE_FILE, group="/"):
    def damage(folder):
        with h5py.File(os.path.join(folder, file), "r+") as f:
            f[group].attrs[name] = value
    return damage


def swap_pairs(folder):
    """Two pairs out of (i, j) order."""
    with h5py.File(os.path.join(folder, STATE_FILE), "r+") as f:
        i, j = f["contacts/i"][:], f["contacts/j"][:]
        i[[0, -1]], j[[0, -1]] = i[[-1, 0]], j[[-1, 0]]
        f["contacts/i"][:], f["contacts/j"][:] = i, j


def shorten(dataset):
    def damage(folder):
        with h5py.File(os.path.join(folder, STATE_FILE), "r+") as f:
            values = f[dataset][:-1]
            del f[dataset]
            f[dataset] = values
    return damage


def delete(path, file=STATE_FILE):
    def damage(folder):
        with h5py.File(os.path.join(folder, file), "r+") as f:
            del f[path]
    return damage


def delete_attr(name):
    def damage(folder):
        with h5py.File(os.path.join(folder, STATE_FILE), "r+") as f:
            del f.attrs[name]
    return damage


def remove_file(name):
    return lambda folder: os.remove(os.path.join(folder, name))


def overwrite(name, content):
    def damage(folder):
        with open(os.path.join(folder, name), "wb") as f:
            f.write(content)
    return damage


def truncate(name, fraction):
    def damage(folder):
        path = os.path.join(folder, name)
        os.truncate(path, int(os.path.getsize(path) * fraction))
    return damage


def flip_bits(name, seed, count=20):
    """`count` random bits flipped in the last quarter of the file (where the arrays are)."""
    def damage(folder):
        path = os.path.join(folder, name)
        data = bytearray(open(path, "rb").read())
        rng = random.Random(seed)
        for _ in range(count):
            at = rng.randrange(3 * len(data) // 4, len(data))
            data[at] ^= 1 << rng.randrange(8)
        open(path, "wb").write(bytes(data))
    return damage


# name, damage, the words the message must hold (None: a bit flip, whose effect is not known).
DAMAGES = [
    ("contact_j_out_of_range", set_value("contacts/j", 0, 10**6), "contacts.j[0] = 1000000 is outside [0, 40)"),
    ("contact_i_negative", set_value("contacts/i", 0, -5), "contacts.i[0] = -5 is outside [0, 40)"),
    ("contact_i_equals_j", set_value("contacts/j", 0, 0), "has i >= j"),
    ("contacts_unsorted", swap_pairs, "not after contacts"),
    ("contact_state_zero", set_value("contacts/state", 0, 0), "contacts.state[0] = 0 is not a pair state"),
    ("contact_state_bits", set_value("contacts/state", 0, 3), "contacts.state[0] = 3 is not a pair state"),
    ("contact_force_nan", set_value("contacts/normal_force", 0, np.nan), "contacts.normal_force[0] = nan"),
    ("mass_zero", set_value("particles/mass", 3, 0.0), "particles.mass[3] = 0 is not positive"),
    ("inertia_negative", set_value("particles/inertia", 3, -1.0), "particles.inertia[3] = -1 is not positive"),
    ("diameter_zero", set_value("particles/diameter", 0, 0.0), "particles.diameter[0] = 0 is not positive"),
    ("position_nan", set_value("particles/sx", 5, np.nan), "particles.sx[5] = nan is not finite"),
    ("position_outside", set_value("particles/sy", 5, 2.5), "particles.sy[5] = 2.5 is outside [0, 1)"),
    ("velocity_inf", set_value("particles/vx", 5, np.inf), "particles.vx[5] = inf is not finite"),
    ("cell_length_zero", set_attr("cell_length", np.array([0.0, 1.0])), "cell_length[0] = 0"),
    ("cell_length_negative", set_attr("cell_length", np.array([5.0, -3.0])), "cell_length[1] = -3"),
    ("time_inf", set_attr("time", np.inf), "time = inf is not finite"),
    ("pressure_nan", set_attr("pressure", np.nan), "pressure = nan is not finite"),
    ("step_negative", set_attr("step", np.int64(-7)), "step = -7 is negative"),
    ("column_short", shorten("particles/fx"), "particle arrays of unequal lengths"),
    ("column_missing", delete("particles/omega"), "missing dataset 'omega'"),
    ("contacts_missing", delete("contacts"), "missing group 'contacts'"),
    ("attribute_wrong_size", set_attr("summary", np.zeros(2)), "attribute 'summary' has the wrong size"),
    ("attribute_missing", delete_attr("label"), "missing attribute 'label'"),
    ("state_file_missing", remove_file(STATE_FILE), "which is missing"),
    ("state_file_junk", overwrite(STATE_FILE, b"not an HDF5 file at all\n" * 40), "cannot be read"),
    ("state_file_truncated", truncate(STATE_FILE, 0.5), STATE_FILE),
    ("run_file_truncated", truncate(RUN, 0.5), "truncated or corrupt"),
    ("run_file_junk", overwrite(RUN, b"\x89HDF\r\n\x1a\n" + b"\x00" * 100), RUN),
    ("run_file_empty", overwrite(RUN, b""), "not an HDF5 file"),
    ("format_version", set_attr("format_version", np.int32(99), file=RUN), "unsupported format_version 99"),
    ("not_a_run_file", set_attr("format", "something else", file=RUN), "not a cohdem run file"),
    ("state_link_missing", delete(f"states/{LAST:05d}", file=RUN), None),
] + [(f"state_file_bits_{seed}", flip_bits(STATE_FILE, seed), None) for seed in range(6)] + [
    (f"run_file_bits_{seed}", flip_bits(RUN, seed), None) for seed in range(2)]

# Each command that reads a run file, and what it may create (never in the run's files).
COMMANDS = [
    ("info", ["info", RUN], ()),
    ("render", ["render", RUN, "-o", "picture.png", "--state", str(LAST)], ()),
    ("analyze", ["analyze", RUN], ()),
    ("moduli", ["moduli", RUN, "--state", str(LAST)], ()),
    ("resume", ["--threads", "1", "run", "scene.toml"], ("out/.cohdem.lock",)),
]


def damaged_moduli(ctx, dataset, value):
    """The state's moduli computed, then one of their values damaged."""
    def setup(folder):
        copy_run(equilibrated_run(ctx, 200), folder)
        subprocess.run([ctx.cohdem, "--threads", "1", "moduli", RUN, "--state", str(LAST)], cwd=folder,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=60, check=True)
        set_value(f"moduli/{dataset}", 0, value)(folder)
    return setup


def cases(ctx):
    # The stored moduli are read by the picture of the elastic response.
    increments = ["render", RUN, "-o", "increments.png", "--state", str(LAST), "--kind", "increments"]
    out = [Case("moduli_pair_out_of_range-render", increments, setup=damaged_moduli(ctx, "pairs", 10**6),
                message="moduli/pairs[0] = 1000000 is outside [0, "),
           Case("moduli_increment_nan-render", increments, setup=damaged_moduli(ctx, "dF_N", np.nan),
                message="moduli/dF_N[0] is not finite")]
    for damage_name, damage, words in DAMAGES:
        for command_name, args, may_create in COMMANDS:
            def setup(folder, damage=damage):
                copy_run(equilibrated_run(ctx), folder)
                damage(folder)

            flips = words is None
            # A lost link makes a shorter, valid run: the resume recomputes that state (exit 0,
            # and writes); the other readers run on what is left.
            ran_ok = damage_name == "state_link_missing"
            out.append(Case(f"{damage_name}-{command_name}", args, setup=setup,
                            expect=(0, 2, 3) if flips or ran_ok else (2,),
                            message=None if flips else words,
                            untouched=not (ran_ok or flips) or command_name == "info",
                            may_create=may_create, timeout=120.0 if ran_ok else 30.0))
    return out

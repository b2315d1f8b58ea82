"""Damaged runs (run file format 5: every file sealed, each state bound to its run), each given to
the commands that read runs: info, render, analyze, moduli, and a resume by `cohdem run`. Each
damage must be refused (exit 2), naming what is damaged, without writing anything (a resume may
create only its lock file): no picture, no result stored, no state appended; none may hang, crash,
or show the text of a library (`filesystem error`, `H5F`, `H5G`, `H5D`, `errno =`, `buf =`).

The families of cases (NAME-COMMAND):

- Values and structure of a saved state, and attributes of the run file, edited with h5py
  (contact_j_out_of_range, position_nan, column_missing, format_version, ...; the moduli of a
  state, moduli_*-render), in two variants. `rebound`: the edit, then scripts/rebind_run.py,
  which recomputes the state's checksum and reseals every file, so that the check of the value
  itself speaks (`contacts.j[0] = 1000000 is outside [0, 40)`); run under every command.
  `raw`: the edit as it is, which the file's seal refuses first (the message expected is the one
  of the file's length and checksum against its seal, found from the damaged file); run under one
  command each, in turn, so that every command meets both files' seals.
- Pieces missing or replaced by other bytes: a state file missing, junk, truncated; the run file
  truncated, junk, empty.
- On a run that still has states to append (`ext`: 5 states made, cut to 0..2 by `cohdem repair
  --truncate-after 2`): a state file from another run (the same scene, seed 2); two state files
  swapped; a link to another state of the run, to an absolute path (another run's state file, or a
  copy of its own), through `..`; the folder of states a symbolic link (to another run's folder:
  refused by identity; to its own folder moved away: the readers read it, a resume refuses it); a
  state file with other arrays than the run saved (a copy that checks by itself, or whose checksum
  attribute is stale); a FIFO or a folder in place of a state file; a state file missing or
  truncated, state 0 or 1; NaN in a position of an earlier state (0 or 1) and in a row of a
  state's time series (rebound and raw). A resume must check every saved state before it
  computes: its message must end with the way out (`cohdem repair RUN --truncate-after K`, or
  start again) and `nothing was written`; render and moduli are asked for the damaged state.
- Stale temporaries that are none of cohdem's (a FIFO or a folder at RUN.h5.tmp, or at the
  .tmp of the next state a resume appends): the resume refuses; the readers run. A regular stale
  .tmp is cohdem's: the resume replaces it and completes to the states of the uninterrupted run.
- Permission denied (an unreadable states folder, state file, run file), run as user 65534
  through setpriv: root reads through every mode (skipped, with a note, without setpriv).
- The way out itself: `cohdem repair` after a damaged state keeps the whole ones, and the resume
  after it computes the states of the uninterrupted run; a repair that would keep a damaged state
  is refused.
- Bit flips, in the run file and in a state file, run under one command each in turn: 1 to 20
  bits anywhere (24 seeds each), 1 to 3 bits in the seal's text (3 seeds), 1 to 20 in its zero
  padding only (2 seeds), and one bit each of the seal's text that leaves a whitespace or a byte
  after its last field (`size_space`, `size_newline`, `last_newline`). Each must be refused, but
  where every flipped byte lies in the zero padding (then it may run, and must not write into the
  flipped file, but for analyze and moduli, which store their results into a whole file and seal
  it anew); past the seal the checksum speaks. And the format-4 run file of
  tests/data/bitflip-run-file/ (20 bits flipped; HDF5 once crashed reading it) under every command.
- Copies and renames, which must keep a run whole: `cp -r` and `rsync -a` (skipped without rsync)
  of a run folder to another place, and the output folder renamed (`-o moved`): info and render
  read it, and a resume completes it to the states of the uninterrupted run
  (tests/compare_run_files.py).

The cases use the further checks of corpus.Case: more message substrings, a message or the outcome
allowed found from the damaged file, a check after the run, running as another user.
"""
import os
import random
import shutil
import stat
import subprocess
import sys
import threading

import h5py
import numpy as np

import corpus
from corpus import Case

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import rebind_run  # noqa: E402  (scripts/rebind_run.py: recomputes checksums, reseals)

COMPARE = os.path.join(ROOT, "tests", "compare_run_files.py")
REPRO = os.path.join(ROOT, "tests", "data", "bitflip-run-file")
RSYNC = shutil.which("rsync")
SETPRIV = corpus.SETPRIV

# P* = 1: its state of 200 disks is mechanically stable on every CPU tried (the contact kernel's
# lanes, and so the trajectory's rounding, differ between CPUs; at P* = 0.1 that state was stable on
# one and not on another, and then no moduli could be stored to damage).
SCENE = """[sample]
type = "type1"
N = {N}
seed = {SEED}
[program]
P_star = 1
P_star_max = {P_MAX}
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
STATES = f"{RUN}.states"
LAST = 1  # the equilibrated compression state, the one every command reads
SEAL_BYTES = 512


def state_file(k):
    return f"{STATES}/{k:05d}.h5"


STATE_FILE = state_file(LAST)


# ---------------------------------------------------------------------------------------------
# Source runs, made once each.

_made = {}
_made_lock = threading.RLock()  # cases are set up by several threads; sources use sources


def _once(ctx, name, make):
    with _made_lock:
        if name not in _made:
            folder = os.path.join(ctx.work, f"_source_{name}")
            shutil.rmtree(folder, ignore_errors=True)
            os.makedirs(folder)
            make(folder)
            _made[name] = folder
        return _made[name]


def _cohdem(ctx, folder, *args, timeout=300):
    p = subprocess.run([ctx.cohdem, *args], cwd=folder, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       timeout=timeout, check=False)
    if p.returncode != 0:
        raise RuntimeError(f"cohdem {' '.join(args)}: exit {p.returncode}: "
                           f"{p.stdout.decode(errors='replace').strip().splitlines()[-1:]}")


def _make_run(ctx, folder, n, seed=1, p_max=2):
    with open(os.path.join(folder, "scene.toml"), "w") as f:
        f.write(SCENE.replace("{N}", str(n)).replace("{SEED}", str(seed)).replace("{P_MAX}", str(p_max)))
    _cohdem(ctx, folder, "--threads", "1", "run", "scene.toml")
    with h5py.File(os.path.join(folder, f"out/type1_s{seed}.h5"), "r") as f:
        if len(f[f"states/{LAST:05d}/contacts/i"]) == 0 or not f[f"states/{LAST:05d}"].attrs["equilibrated"]:
            raise RuntimeError("the source run has no equilibrated state with contacts")


def equilibrated_run(ctx, n=40):
    """A complete run of n disks, two states, whose last is equilibrated and has contacts.
    (n = 200: its last state is also mechanically stable, and its moduli are stored.)"""
    def make(folder):
        _make_run(ctx, folder, n)
        if n == 200:
            _cohdem(ctx, folder, "--threads", "1", "moduli", RUN, "--state", str(LAST), timeout=120)
    return _once(ctx, f"run{n}", make)


def long_run(ctx, seed=1):
    """The uninterrupted run of 40 disks, P* = 1 to 10: five states."""
    return _once(ctx, f"long_s{seed}", lambda folder: _make_run(ctx, folder, 40, seed=seed, p_max=10))


def extendable_run(ctx):
    """long_run cut to states 0..2 by `cohdem repair`: a resume has two states to append."""
    def make(folder):
        copy_run(long_run(ctx), folder, keep_lock=True)
        _cohdem(ctx, folder, "repair", RUN, "--truncate-after", "2")
    return _once(ctx, "ext", make)


def copy_run(source, folder, keep_lock=False):
    shutil.copy(os.path.join(source, "scene.toml"), folder)
    shutil.copytree(os.path.join(source, "out"), os.path.join(folder, "out"), symlinks=True)
    if not keep_lock:
        # A resume takes the lock anew: the lock file is the one thing it may create.
        os.remove(os.path.join(folder, "out", ".cohdem.lock"))


def compare_with(reference, path):
    """Problems unless the run file at path holds the states of reference, bit for bit."""
    p = subprocess.run([sys.executable, COMPARE, reference, path], stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, timeout=60, check=False)
    if p.returncode != 0:
        return [f"compare_run_files.py {os.path.basename(path)}: exit {p.returncode}: "
                f"{p.stdout.decode(errors='replace').strip()[-300:]}"]
    return []


# ---------------------------------------------------------------------------------------------
# Seals.

def seal_header(path):
    """(sealed size, length of the seal's text) of a sealed file."""
    with open(path, "rb") as f:
        block = f.read(SEAL_BYTES)
    text = block.split(b"\0", 1)[0]
    size = int(text.split(b"\n")[1].split()[1])
    return size, len(text)


def seal_message(path, shown):
    """What the seal says of the file at path (after its damage), the file named as `shown`."""
    sealed, _ = seal_header(path)
    size = os.path.getsize(path)
    if size < sealed:
        return f"{shown}: truncated or corrupt: it holds {size} of the {sealed} bytes it was written with"
    if size > sealed:
        return f"{shown}: damaged: it holds {size} bytes, more than the {sealed} it was written with"
    return f"{shown}: damaged: its bytes differ from those it was written with (their SHA-256 checksum does not match"


def shown_as(file):
    """How a message names a file: the run file by its path, a state file by its state and path."""
    if file == RUN:
        return RUN
    return f"state {os.path.basename(file)[:5]} ({file})"


def rebind(folder):
    """scripts/rebind_run.py on the run: checksums recomputed, every file resealed. Where the
    checksum cannot be computed (an array deleted), every file is only resealed."""
    run = os.path.join(folder, RUN)
    try:
        rebind_run.main(run)
    except (KeyError, ValueError, TypeError):
        for name in sorted(os.listdir(os.path.join(folder, STATES))):
            rebind_run.seal(os.path.join(folder, STATES, name))
        rebind_run.seal(run)


def reseal_run_file(folder):
    rebind_run.seal(os.path.join(folder, RUN))


# ---------------------------------------------------------------------------------------------
# Damages.

def set_value(dataset, index, value, file=STATE_FILE):
    def damage(folder):
        with h5py.File(os.path.join(folder, file), "r+") as f:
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


def shorten(dataset, file=STATE_FILE):
    def damage(folder):
        with h5py.File(os.path.join(folder, file), "r+") as f:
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


# h5py edits of a state file, or of the run file: name, damage, file, the message after a rebind.
EDITS = [
    ("contact_j_out_of_range", set_value("contacts/j", 0, 10**6), STATE_FILE,
     "contacts.j[0] = 1000000 is outside [0, 40)"),
    ("contact_i_negative", set_value("contacts/i", 0, -5), STATE_FILE, "contacts.i[0] = -5 is outside [0, 40)"),
    ("contact_i_equals_j", set_value("contacts/j", 0, 0), STATE_FILE, "has i >= j"),
    ("contacts_unsorted", swap_pairs, STATE_FILE, "not after contacts"),
    ("contact_state_zero", set_value("contacts/state", 0, 0), STATE_FILE, "contacts.state[0] = 0 is not a pair state"),
    ("contact_state_bits", set_value("contacts/state", 0, 3), STATE_FILE, "contacts.state[0] = 3 is not a pair state"),
    ("contact_force_nan", set_value("contacts/normal_force", 0, np.nan), STATE_FILE, "contacts.normal_force[0] = nan"),
    ("mass_zero", set_value("particles/mass", 3, 0.0), STATE_FILE, "particles.mass[3] = 0 is not positive"),
    ("inertia_negative", set_value("particles/inertia", 3, -1.0), STATE_FILE,
     "particles.inertia[3] = -1 is not positive"),
    ("diameter_zero", set_value("particles/diameter", 0, 0.0), STATE_FILE, "particles.diameter[0] = 0 is not positive"),
    ("position_nan", set_value("particles/sx", 5, np.nan), STATE_FILE, "particles.sx[5] = nan is not finite"),
    ("position_outside", set_value("particles/sy", 5, 2.5), STATE_FILE, "particles.sy[5] = 2.5 is outside [0, 1)"),
    ("velocity_inf", set_value("particles/vx", 5, np.inf), STATE_FILE, "particles.vx[5] = inf is not finite"),
    ("cell_length_zero", set_attr("cell_length", np.array([0.0, 1.0])), STATE_FILE, "cell_length[0] = 0"),
    ("cell_length_negative", set_attr("cell_length", np.array([5.0, -3.0])), STATE_FILE, "cell_length[1] = -3"),
    ("time_inf", set_attr("time", np.inf), STATE_FILE, "time = inf is not finite"),
    ("pressure_nan", set_attr("pressure", np.nan), STATE_FILE, "pressure = nan is not finite"),
    ("step_negative", set_attr("step", np.int64(-7)), STATE_FILE, "step = -7 is negative"),
    ("column_short", shorten("particles/fx"), STATE_FILE, "particle arrays of unequal lengths"),
    ("column_missing", delete("particles/omega"), STATE_FILE, "missing dataset 'omega'"),
    ("contacts_missing", delete("contacts"), STATE_FILE, "missing group 'contacts'"),
    ("attribute_wrong_size", set_attr("summary", np.zeros(2)), STATE_FILE, "attribute 'summary' has the wrong size"),
    ("attribute_missing", delete_attr("label"), STATE_FILE, "missing attribute 'label'"),
    ("format_version", set_attr("format_version", np.int32(99), file=RUN), RUN, "unsupported format_version 99"),
    ("not_a_run_file", set_attr("format", "something else", file=RUN), RUN, "not a cohdem run file"),
    # Rebound, a lost link makes a shorter, valid run: the resume recomputes that state (exit 0,
    # and writes); the other readers run on what is left (render and moduli: no state 1).
    ("state_link_missing", delete(f"states/{LAST:05d}", file=RUN), RUN, None),
]

# Other damages, one variant: name, damage, the words the message must hold.
PIECES = [
    ("state_file_missing", remove_file(STATE_FILE), "which is missing"),
    ("state_file_junk", overwrite(STATE_FILE, b"not an HDF5 file at all\n" * 40),
     f"{shown_as(STATE_FILE)}: not a cohdem state file (not an HDF5 file)"),
    ("state_file_truncated", truncate(STATE_FILE, 0.5), f"{shown_as(STATE_FILE)}: truncated or corrupt: it holds"),
    ("run_file_truncated", truncate(RUN, 0.5), f"{RUN}: truncated or corrupt: it holds"),
    ("run_file_junk", overwrite(RUN, b"\x89HDF\r\n\x1a\n" + b"\x00" * 100), RUN),
    ("run_file_empty", overwrite(RUN, b""), "not an HDF5 file"),
]


def commands(state=LAST):
    """Each command that reads a run, and what it may create (never in the run's files); render
    and moduli are asked for `state`."""
    return [
        ("info", ["info", RUN], ()),
        ("render", ["render", RUN, "-o", "picture.png", "--state", str(state)], ()),
        ("analyze", ["analyze", RUN], ()),
        ("moduli", ["moduli", RUN, "--state", str(state)], ()),
        ("resume", ["--threads", "1", "run", "scene.toml"], ("out/.cohdem.lock",)),
    ]


COMMANDS = commands()
NOTHING_WRITTEN = "nothing was written"


def way_out(first_damaged):
    """What a refused resume says last, when state `first_damaged` is the first one damaged."""
    if first_damaged == 0:
        return ("the way out is to start the run again", NOTHING_WRITTEN)
    return (f"`cohdem repair {RUN} --truncate-after {first_damaged - 1}` keeps them", NOTHING_WRITTEN)


# ---------------------------------------------------------------------------------------------
# Families of cases.

def edit_cases(ctx):
    """EDITS and PIECES on the complete two-state run of 40 disks (200 for the moduli)."""
    out = []
    for n, (name, damage, file, words) in enumerate(EDITS):
        for command_name, args, may_create in COMMANDS:
            def setup(folder, damage=damage):
                copy_run(equilibrated_run(ctx), folder)
                damage(folder)
                rebind(folder)
            ran_ok = words is None
            out.append(Case(f"{name}-rebound-{command_name}", args, setup=setup,
                             expect=(0, 2, 3) if ran_ok else (2,), message=words,
                             untouched=not ran_ok or command_name == "info", may_create=may_create,
                             timeout=120.0 if ran_ok else 30.0))
        # raw: one command each, in turn.
        command_name, args, may_create = COMMANDS[n % len(COMMANDS)]

        def raw_setup(folder, damage=damage):
            copy_run(equilibrated_run(ctx), folder)
            damage(folder)
        out.append(Case(f"{name}-raw-{command_name}", args, setup=raw_setup, may_create=may_create,
                         message_of=lambda folder, file=file: seal_message(os.path.join(folder, file), shown_as(file)),
                         timeout=30.0))
    for name, damage, words in PIECES:
        for command_name, args, may_create in COMMANDS:
            def setup(folder, damage=damage):
                copy_run(equilibrated_run(ctx), folder)
                damage(folder)
            out.append(Case(f"{name}-{command_name}", args, setup=setup, message=words, may_create=may_create,
                             timeout=30.0))
    # The stored moduli are read by the picture of the elastic response.
    increments = ["render", RUN, "-o", "increments.png", "--state", str(LAST), "--kind", "increments"]
    for name, dataset, value, words in [
            ("moduli_pair_out_of_range", "pairs", 10**6, "moduli/pairs[0] = 1000000 is outside [0, "),
            ("moduli_increment_nan", "dF_N", np.nan, "moduli/dF_N[0] is not finite")]:
        for variant in ("rebound", "raw"):
            def setup(folder, dataset=dataset, value=value, variant=variant):
                copy_run(equilibrated_run(ctx, 200), folder)
                set_value(f"moduli/{dataset}", 0, value)(folder)
                if variant == "rebound":
                    rebind(folder)
            out.append(Case(f"{name}-{variant}-render", increments, setup=setup,
                             message=words if variant == "rebound" else None,
                             message_of=None if variant == "rebound" else
                             (lambda folder: seal_message(os.path.join(folder, STATE_FILE), shown_as(STATE_FILE)))))
    return out


def relink(k, target):
    """The run file's link of state k pointed at target; only the run file resealed (a rebind
    would follow the link and rewrite the file it points to)."""
    def damage(folder):
        with h5py.File(os.path.join(folder, RUN), "r+") as f:
            del f[f"states/{k:05d}"]
            f[f"states/{k:05d}"] = h5py.ExternalLink(target(folder) if callable(target) else target, "/")
        reseal_run_file(folder)
    return damage


def ext_cases(ctx):
    """Damages of a run that still has states to append (states 0..2 of 5)."""
    def other_run(folder):
        """A copy of the run of seed 2, inside the case's folder (so that `untouched` sees it)."""
        shutil.copytree(os.path.join(long_run(ctx, 2), "out"), os.path.join(folder, "other"))

    def foreign_state(folder):
        shutil.copy(os.path.join(long_run(ctx, 2), "out/type1_s2.h5.states/00001.h5"),
                    os.path.join(folder, state_file(1)))

    def swap(a, b):
        def damage(folder):
            pa, pb = os.path.join(folder, state_file(a)), os.path.join(folder, state_file(b))
            os.rename(pa, pa + ".x")
            os.rename(pb, pa)
            os.rename(pa + ".x", pb)
        return damage

    def link_absolute_other(folder):
        other_run(folder)
        relink(1, os.path.join(folder, "other/type1_s2.h5.states/00001.h5"))(folder)

    def own_copy_outside(folder):
        os.makedirs(os.path.join(folder, "other"))
        shutil.copy(os.path.join(folder, state_file(1)), os.path.join(folder, "other/00001.h5"))

    def link_absolute_own(folder):
        own_copy_outside(folder)
        relink(1, os.path.join(folder, "other/00001.h5"))(folder)

    def link_dotdot(folder):
        own_copy_outside(folder)
        relink(1, "../other/00001.h5")(folder)

    def states_symlink_other(folder):
        other_run(folder)
        shutil.rmtree(os.path.join(folder, STATES))
        os.symlink("../other/type1_s2.h5.states", os.path.join(folder, STATES))

    def states_symlink_own(folder):
        os.rename(os.path.join(folder, STATES), os.path.join(folder, "own_states"))
        os.symlink("../own_states", os.path.join(folder, STATES))

    def other_arrays(folder):
        """State 1 changed and rebound, then the run file as it was: a state file that checks by
        itself, but holds other arrays than the run saved."""
        run = os.path.join(folder, RUN)
        kept = open(run, "rb").read()
        with h5py.File(os.path.join(folder, state_file(1)), "r+") as f:
            f["particles/sx"][5] = f["particles/sx"][5] * (1 + 1e-12) + 1e-12
        rebind(folder)
        with open(run, "wb") as f:
            f.write(kept)

    def stale_checksum(folder):
        """State 1 changed and its file resealed, its checksum attribute not recomputed."""
        with h5py.File(os.path.join(folder, state_file(1)), "r+") as f:
            f["particles/sx"][5] = f["particles/sx"][5] * (1 + 1e-12) + 1e-12
        rebind_run.seal(os.path.join(folder, state_file(1)))

    def replace_by(kind, k=1):
        def damage(folder):
            path = os.path.join(folder, state_file(k))
            os.remove(path)
            os.mkfifo(path) if kind == "fifo" else os.mkdir(path)
        return damage

    def rebound(*damages):
        def damage(folder):
            for d in damages:
                d(folder)
            rebind(folder)
        return damage

    belongs = "belongs to another run"
    swapped = "of this run (its index), in the place of state"
    outside = "outside the run's own folder"
    symlink = f"its folder of states {STATES} is a symbolic link"
    # name, damage, first damaged state, message, message of the resume (None: the same), the
    # readers run (exit 0) and only the resume refuses.
    families = [
        ("foreign_state_file", foreign_state, 1, belongs, None, False),
        ("states_swapped_0_1", swap(0, 1), 0, swapped, None, False),
        ("states_swapped_1_2", swap(1, 2), 1, swapped, None, False),
        ("link_to_other_state", relink(1, "type1_s1.h5.states/00002.h5"), 1,
         "is state 00002 of this run (its index), in the place of state 00001", None, False),
        ("link_absolute_other_run", link_absolute_other, 1, outside, None, False),
        ("link_absolute_own_copy", link_absolute_own, 1, outside, None, False),
        ("link_dotdot", link_dotdot, 1, outside, None, False),
        ("states_folder_symlink_other_run", states_symlink_other, 0, belongs, symlink, False),
        ("states_folder_symlink_own", states_symlink_own, 1, None, symlink, True),
        ("state_other_arrays", other_arrays, 1, "holds other arrays than the run saved as state 00001", None, False),
        ("state_stale_checksum", stale_checksum, 1, "its arrays differ from those it was saved with", None, False),
        ("state_file_fifo", replace_by("fifo"), 1, "is a FIFO (named pipe), not a regular file", None, False),
        ("state_file_folder", replace_by("folder"), 1, "is a folder, not a regular file", None, False),
        ("earlier_state0_missing", remove_file(state_file(0)), 0, "which is missing", None, False),
        ("earlier_state1_missing", remove_file(state_file(1)), 1, "which is missing", None, False),
        ("earlier_state1_truncated", truncate(state_file(1), 0.5), 1,
         f"{shown_as(state_file(1))}: truncated or corrupt: it holds", None, False),
        ("earlier_state0_position_nan-rebound", rebound(set_value("particles/sx", 5, np.nan, file=state_file(0))),
         0, "state 00000 is damaged: particles.sx[5] = nan is not finite", None, False),
        ("earlier_state1_position_nan-rebound", rebound(set_value("particles/sx", 5, np.nan, file=state_file(1))),
         1, "state 00001 is damaged: particles.sx[5] = nan is not finite", None, False),
        ("earlier_state0_position_nan-raw", set_value("particles/sx", 5, np.nan, file=state_file(0)), 0,
         None, None, False),
        # The time series of a state: its rows are read by info, analyze and the picture.
        ("timeseries_time_nan-rebound", rebound(set_value("timeseries/time", 0, np.nan, file=state_file(1))),
         1, "state 00001", None, False),
        ("timeseries_time_nan-raw", set_value("timeseries/time", 0, np.nan, file=state_file(1)), 1,
         None, None, False),
        ("timeseries_column_short-rebound", rebound(shorten("timeseries/L1", file=state_file(1))), 1,
         "state 00001", None, False),
    ]
    raw_files = {"earlier_state0_position_nan-raw": state_file(0), "timeseries_time_nan-raw": state_file(1)}
    also_of = {"timeseries_time_nan-rebound": ("timeseries/time",),
               "timeseries_column_short-rebound": ("time-series columns have unequal lengths",)}
    out = []
    for name, damage, first, words, resume_words, readers_run in families:
        for command_name, args, may_create in commands(state=first if first > 0 else 0):
            resume = command_name == "resume"

            def setup(folder, damage=damage):
                copy_run(extendable_run(ctx), folder)
                damage(folder)
            message = resume_words if resume and resume_words else words
            message_of = None
            if name in raw_files:
                file = raw_files[name]
                message_of = (lambda folder, file=file: seal_message(os.path.join(folder, file), shown_as(file)))
            also = tuple(also_of.get(name, ()))
            if resume:
                also += way_out(first) if resume_words is None else (NOTHING_WRITTEN,)
            runs_ok = readers_run and not resume
            out.append(Case(f"{name}-{command_name}", args, setup=setup, expect=(0,) if runs_ok else (2,),
                             message=message, message_of=message_of, also=also,
                             untouched=not runs_ok or command_name in ("info", "render"),
                             may_create=("picture.png",) if runs_ok else may_create, timeout=30.0))
    return out


def stale_tmp_cases(ctx):
    """Temporaries at the paths where a resume writes: none of cohdem's (a FIFO, a folder): the
    resume refuses, the readers run; cohdem's own (a regular file): replaced, the run completes."""
    out = []
    places = [("run", f"{RUN}.tmp"), ("next_state", f"{state_file(3)}.tmp")]
    for place, tmp in places:
        for kind in ("fifo", "folder"):
            def setup(folder, tmp=tmp, kind=kind):
                copy_run(extendable_run(ctx), folder)
                path = os.path.join(folder, tmp)
                os.mkfifo(path) if kind == "fifo" else os.mkdir(path)

            def kept(folder, rc, tmp=tmp, kind=kind):
                mode = os.lstat(os.path.join(folder, tmp)).st_mode
                if (stat.S_ISFIFO if kind == "fifo" else stat.S_ISDIR)(mode):
                    return []
                return [f"{tmp} is no longer a {kind}"]
            for command_name, args, may_create in COMMANDS:
                if command_name == "resume":
                    out.append(Case(f"stale_tmp_{kind}_{place}-resume", args, setup=setup,
                                     message=f"{tmp}: is a {'FIFO (named pipe)' if kind == 'fifo' else 'folder'}",
                                     also=("none of cohdem's", NOTHING_WRITTEN), may_create=may_create,
                                     check=kept, timeout=30.0))
                else:
                    out.append(Case(f"stale_tmp_{kind}_{place}-{command_name}", args, setup=setup, expect=(0,),
                                     untouched=command_name in ("info", "render"), may_create=("picture.png",),
                                     check=kept, timeout=30.0))

        def setup(folder, tmp=tmp):
            copy_run(extendable_run(ctx), folder)
            with open(os.path.join(folder, tmp), "wb") as f:
                f.write(b"left by a resume that was killed\n" * 100)

        def completed(folder, rc, tmp=tmp):
            problems = compare_with(os.path.join(long_run(ctx), RUN), os.path.join(folder, RUN))
            if os.path.lexists(os.path.join(folder, tmp)):
                problems.append(f"{tmp} is still there")
            return problems
        out.append(Case(f"stale_tmp_regular_{place}-resume", ["--threads", "1", "run", "scene.toml"], setup=setup,
                         expect=(0,), untouched=False, check=completed, timeout=60.0))
    return out


def permission_cases(ctx):
    """An unreadable states folder, state file or run file, read by user 65534."""
    if os.geteuid() == 0 and not SETPRIV:
        print("damaged_runs: no setpriv: the cases of permissions are skipped (root reads through every mode)")
        return []
    out = []
    for name, target, first in [("states_folder_unreadable", STATES, 0), ("state_file_unreadable", state_file(1), 1),
                                ("run_file_unreadable", RUN, 0)]:
        def setup(folder, target=target):
            copy_run(extendable_run(ctx), folder)
            # The way to the folder open to user 65534, the run's files too; then the one closed.
            for up in (ctx.work, os.path.dirname(folder)):
                os.chmod(up, os.stat(up).st_mode | 0o111)
            subprocess.run(["chmod", "-R", "a+rwX", folder], check=True)
            os.chmod(os.path.join(folder, target), 0)
        for command_name, args, may_create in commands(state=max(first, 1)):
            also = way_out(1) if command_name == "resume" and target == state_file(1) else ()
            out.append(Case(f"{name}-{command_name}", args, setup=setup, message="permission denied", also=also,
                             may_create=may_create, as_nobody=True, timeout=30.0))
    return out


def repair_cases(ctx):
    """The way out of a damaged state: `cohdem repair` keeps the whole states, and the resume
    after it computes the dropped ones as the uninterrupted run did."""
    resume = ["--threads", "1", "run", "scene.toml"]

    def damaged_state(k):
        def setup(folder):
            copy_run(extendable_run(ctx), folder)
            set_value("particles/sx", 5, np.nan, file=state_file(k))(folder)
            rebind(folder)
        return setup
    damaged_state_1, damaged_state_2 = damaged_state(1), damaged_state(2)

    def resumed(folder, rc):
        if rc != 0:
            return []
        p = subprocess.run([ctx.cohdem, *resume], cwd=folder, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           timeout=120, check=False)
        if p.returncode != 0:
            return [f"the resume after the repair: exit {p.returncode}: "
                    f"{p.stdout.decode(errors='replace').strip().splitlines()[-1:]}"]
        return compare_with(os.path.join(long_run(ctx), RUN), os.path.join(folder, RUN))
    return [
        Case("way_out_repair_then_resume", ["repair", RUN, "--truncate-after", "1"], setup=damaged_state_2,
              expect=(0,), untouched=False, check=resumed, timeout=60.0),
        Case("repair_keeping_a_damaged_state", ["repair", RUN, "--truncate-after", "1"], setup=damaged_state_1,
              message="state 00001 is damaged: particles.sx[5] = nan is not finite",
              also=("the states kept must be whole", NOTHING_WRITTEN), may_create=("out/.cohdem.lock",), timeout=30.0),
        # Nothing after state 2 to drop, but state 2 is kept, and damaged.
        Case("repair_keeping_a_damaged_last_state", ["repair", RUN, "--truncate-after", "2"], setup=damaged_state_2,
              message="state 00002 is damaged: particles.sx[5] = nan is not finite",
              also=("the states kept must be whole",), may_create=("out/.cohdem.lock",), timeout=30.0),
    ]


def flip(data, seed, start=0, end=None, most=20):
    """1 to `most` random bits flipped in data[start:end] (anywhere: the whole of it):
    (the bytes, the positions flipped)."""
    rng = random.Random(seed)
    data = bytearray(data)
    end = len(data) if end is None else end
    at = []
    for _ in range(rng.randint(1, most)):
        i = rng.randrange(start, end)
        data[i] ^= 1 << rng.randrange(8)
        at.append(i)
    return bytes(data), at


def flip_cases(ctx):
    """Random bit flips in the run file and in a state file of the complete two-state run, and the
    format-4 run file of tests/data/bitflip-run-file/."""
    def flipped(file, how):
        """(the file's text length of its seal, its bytes flipped, the positions flipped)."""
        path = os.path.join(equilibrated_run(ctx), file)
        original = open(path, "rb").read()
        text_length = seal_header(path)[1]
        return (text_length, *how(original, text_length))

    def one_bit(where, bit):
        def how(original, text_length):
            i = where(original[:text_length])
            d = bytearray(original)
            d[i] ^= 1 << bit
            return bytes(d), [i]
        return how
    # Anywhere (24 seeds); in the seal's text; in its zero padding only: name, which command, how.
    flips = [(f"bits_{seed}", seed, lambda data, n, seed=seed: flip(data, seed)) for seed in range(24)]
    flips += [(f"seal_text_bits_{seed}", seed, lambda data, n, seed=seed: flip(data, 100 + seed, 0, n, most=3))
              for seed in range(3)]
    flips += [(f"seal_padding_bits_{seed}", 3 + seed, lambda data, n, seed=seed: flip(data, 200 + seed, n, SEAL_BYTES))
              for seed in range(2)]
    # One bit of the seal's text that leaves it whitespace, or a byte after its last field: the
    # space after `size` made '0', the newline after the size a vertical tab, the last newline 0x0b.
    flips += [("seal_text_size_space", 0, one_bit(lambda text: text.index(b"size ") + 4, 4)),
              ("seal_text_size_newline", 0, one_bit(lambda text: text.index(b"\nsha256"), 0)),
              ("seal_text_last_newline", 0, one_bit(lambda text: len(text) - 1, 0))]
    out = []
    for file, tag in [(RUN, "run_file"), (STATE_FILE, "state_file")]:
        for name, rotation, how in flips:
            command_name, args, may_create = COMMANDS[rotation % len(COMMANDS)]

            def setup(folder, file=file, how=how):
                copy_run(equilibrated_run(ctx), folder)
                with open(os.path.join(folder, file), "wb") as f:
                    f.write(flipped(file, how)[1])

            def decide(folder, file=file, how=how, command_name=command_name):
                text_length, _, at = flipped(file, how)
                if all(text_length <= i < SEAL_BYTES for i in at):  # the padding only: it may run
                    return dict(expect=(0, 2, 3), untouched=command_name == "info")
                if all(i >= SEAL_BYTES for i in at):  # past the seal: its checksum speaks
                    return dict(message=seal_message(os.path.join(folder, file), shown_as(file)))
                return {}  # in the seal's text: any refusal

            def intact(folder, rc, file=file, how=how, stores=command_name in ("analyze", "moduli")):
                path = os.path.join(folder, file)
                with open(path, "rb") as f:
                    if f.read() == flipped(file, how)[1]:
                        return []
                # Flips in the padding only leave a whole file, into which analyze and moduli store
                # their results: then sealed anew.
                if rc == 0 and stores and rebind_run.seal_of(path)[0] == rebind_run.seal_of(path)[1]:
                    return []
                return [f"it wrote into the flipped file {file}"]
            out.append(Case(f"{tag}_{name}-{command_name}", args, setup=setup, decide=decide, may_create=may_create,
                             check=intact, timeout=30.0))

    def repro(folder):
        os.makedirs(os.path.join(folder, "out"))
        shutil.copy(os.path.join(REPRO, "type1_s1.h5"), os.path.join(folder, RUN))
        shutil.copytree(os.path.join(REPRO, "type1_s1.h5.states"), os.path.join(folder, STATES))
        subprocess.run(["chmod", "-R", "u+w", folder], check=True)
        # Its scene is its root attribute, readable where the flips are not.
        with h5py.File(os.path.join(folder, RUN), "r") as f:
            scene = f.attrs["scene"]
        with open(os.path.join(folder, "scene.toml"), "w") as f:
            f.write(scene.decode() if isinstance(scene, bytes) else scene)
    for command_name, args, may_create in COMMANDS:
        out.append(Case(f"format4_bitflip_repro-{command_name}", args, setup=repro,
                         message=f"{RUN}: damaged: its HDF5 structure is corrupt", may_create=may_create,
                         timeout=30.0))
    return out


def copy_cases(ctx):
    """A run copied (cp -r, rsync -a) or its folder renamed: still whole, and a resume completes it
    to the states of the uninterrupted run."""
    resume = ["--threads", "1", "run", "scene.toml"]
    reference = lambda: os.path.join(long_run(ctx), RUN)  # noqa: E731
    ways = [("cp", ["cp", "-r"])]
    if RSYNC:
        ways.append(("rsync", ["rsync", "-a"]))
    else:
        print("damaged_runs: no rsync: the cases of a copy by rsync are skipped")
    out = []
    for way, tool in ways:
        def setup(folder, tool=tool):
            source = extendable_run(ctx)
            shutil.copy(os.path.join(source, "scene.toml"), folder)
            subprocess.run(tool + [os.path.join(source, "out") + ("/" if tool[0] == "rsync" else ""),
                                   os.path.join(folder, "out")], check=True)
        out.append(Case(f"copied_by_{way}-info", ["info", RUN], setup=setup, expect=(0,), message="3 states",
                         timeout=30.0))
        out.append(Case(f"copied_by_{way}-resume", resume, setup=setup, expect=(0,), untouched=False,
                         check=lambda folder, rc: compare_with(reference(), os.path.join(folder, RUN)),
                         timeout=60.0))

    def renamed(folder):
        copy_run(extendable_run(ctx), folder, keep_lock=True)
        os.rename(os.path.join(folder, "out"), os.path.join(folder, "moved"))
    moved = "moved/type1_s1.h5"
    out += [
        Case("renamed_folder-info", ["info", moved], setup=renamed, expect=(0,), message="3 states", timeout=30.0),
        Case("renamed_folder-render", ["render", moved, "-o", "picture.png", "--state", "2"], setup=renamed,
              expect=(0,), may_create=("picture.png",), timeout=30.0),
        Case("renamed_folder-resume", resume + ["-o", "moved"], setup=renamed, expect=(0,), untouched=False,
              check=lambda folder, rc: compare_with(reference(), os.path.join(folder, moved)), timeout=60.0),
    ]
    return out


def cases(ctx):
    return (edit_cases(ctx) + ext_cases(ctx) + stale_tmp_cases(ctx) + permission_cases(ctx) + repair_cases(ctx)
            + flip_cases(ctx) + copy_cases(ctx))

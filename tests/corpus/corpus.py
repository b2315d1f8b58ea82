"""The input corpus: cases, their expectations and the runner shared by every part of it.

A part is a module of this folder with a function `cases(ctx)` that returns a list of `Case`;
`run_corpus.py` finds every such module (scenes.py, command_lines.py, and any added beside them,
such as damaged run files), runs each case in a folder of its own and checks the outcome.

A full disk is no bad input and has no case here: `run`, `export` and `render` writing into a
full filesystem (exit 1, the file named, every file written before intact) are checked by
tests/full_disk.sh, which mounts a small tmpfs for them.
"""
import dataclasses
import hashlib
import os
import shutil
import signal
import stat
import subprocess
import tempfile
import time
from typing import Callable, Dict, List, Optional, Sequence, Union

# Outcomes, as printed in the counts.
REFUSED, RAN, CRASHED, HUNG, OTHER = "refused", "run", "crashed", "hung", "other"
# No message may show a library's own text: the program says every problem in words.
LIBRARY_TEXT = ("filesystem error", "H5F", "H5G", "H5D", "errno =", "buf =", "terminate called")
# Cases `as_nobody` run as this user, for whom permissions apply (root reads through every mode).
SETPRIV = shutil.which("setpriv")
NOBODY = 65534


@dataclasses.dataclass
class Case:
    """One command line of cohdem, run in a fresh folder.

    args:     the arguments after `cohdem`.
    files:    name -> text (str) or content (bytes), written into the folder first.
    setup:    called with the folder after `files` are written (to copy or damage a run file).
    expect:   the exit statuses that pass (2: refused; 0 or 3: it ran).
    message:  text that the output (stdout and stderr) must contain: the key or the option named.
    untouched: True: the folder must be left exactly as it was (nothing written, nothing changed),
              but for the paths in `may_create` (the output folder and its lock, which a run makes
              before its preparation can fail).
    timeout:  seconds; past them the case counts as hung.
    also:     further substrings that the output must hold (beside `message`).
    message_of: called with the folder after `setup`: a substring the output must hold, found
              from the files set up (a damaged file's lengths, say).
    decide:   called with the folder after `setup`: fields of the case (expect, message,
              untouched) as found from the files set up (whether a bit flip can pass).
    check:    called with the folder and the exit status after the run: a list of problems.
    as_nobody: run as user 65534 (setpriv) when this process is root, for whom permissions
              apply.
    """
    name: str
    args: Sequence[str]
    files: Dict[str, Union[str, bytes]] = dataclasses.field(default_factory=dict)
    setup: Optional[Callable[[str], None]] = None
    expect: Sequence[int] = (2,)
    message: Optional[str] = None
    untouched: bool = True
    may_create: Sequence[str] = ()
    timeout: float = 20.0
    env: Dict[str, str] = dataclasses.field(default_factory=dict)
    also: Sequence[str] = ()
    message_of: Optional[Callable[[str], str]] = None
    decide: Optional[Callable[[str], dict]] = None
    check: Optional[Callable[[str, Optional[int]], List[str]]] = None
    as_nobody: bool = False


def refused(name, args, message, **kw) -> Case:
    """A case that must exit 2 at once, naming `message`, writing nothing."""
    return Case(name, args, expect=(2,), message=message, untouched=True, **kw)


def runs(name, args, message=None, timeout=60.0, **kw) -> Case:
    """A case that must run to its end: equilibrated (0) or its budget reported (3)."""
    return Case(name, args, expect=(0, 3), message=message, untouched=False, timeout=timeout, **kw)


class Context:
    """What the parts share: the program, a scratch folder, and run files made once."""

    def __init__(self, cohdem: str, work: str):
        self.cohdem = cohdem
        self.work = work
        self._small_run = None

    def small_run_file(self) -> str:
        """A small complete run file (type 1, N = 10, two states), made on first use; copy it
        before damaging it."""
        if self._small_run is None:
            folder = os.path.join(self.work, "_small_run")
            os.makedirs(folder, exist_ok=True)
            with open(os.path.join(folder, "scene.toml"), "w") as f:
                f.write('[sample]\ntype = "type1"\nN = 10\nmc_sweeps = 5\n'
                        "[program]\nP_star = 0.01\nP_star_max = 0.02\nsteps_per_decade = 4\nmax_time = 2\n"
                        'on_failure = "continue"\n[output]\ndirectory = "out"\nprogress_seconds = 1e9\n')
            subprocess.run([self.cohdem, "--threads", "1", "run", "scene.toml"], cwd=folder,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=120, check=False)
            self._small_run = os.path.join(folder, "out", "type1_s1.h5")
            if not os.path.exists(self._small_run):
                raise RuntimeError("the small run file could not be made")
        return self._small_run


def _tree(folder: str) -> Dict[str, str]:
    """Every path under folder, with a digest of its content (folders: 'dir'; a FIFO, socket or
    device by its kind, never opened: a FIFO opened for reading waits for a writer for ever)."""
    out = {}
    for root, dirs, files in os.walk(folder):
        for d in dirs:
            out[os.path.relpath(os.path.join(root, d), folder)] = "dir"
        for f in files:
            p = os.path.join(root, f)
            try:
                mode = os.stat(p).st_mode
                if not stat.S_ISREG(mode):
                    out[os.path.relpath(p, folder)] = "fifo" if stat.S_ISFIFO(mode) else "special"
                    continue
            except OSError:
                pass
            try:
                with open(p, "rb") as fh:
                    out[os.path.relpath(p, folder)] = hashlib.sha1(fh.read()).hexdigest()
            except OSError:
                out[os.path.relpath(p, folder)] = "unreadable"
    return out


@dataclasses.dataclass
class Result:
    case: Case
    part: str
    rc: Optional[int]
    outcome: str
    seconds: float
    output: str
    problems: List[str]


def outcome_of(rc: Optional[int]) -> str:
    if rc is None:
        return HUNG
    if rc < 0 or rc >= 128:  # a signal (abort 134, segfault 139) or a kill
        return CRASHED
    if rc == 2:
        return REFUSED
    if rc in (0, 3):
        return RAN
    return OTHER


def run_case(ctx: Context, part: str, case: Case) -> Result:
    folder = os.path.join(ctx.work, part, case.name)
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    problems = []
    try:
        for name, content in case.files.items():
            path = os.path.join(folder, name)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "wb") as f:
                f.write(content if isinstance(content, bytes) else content.encode())
        if case.setup:
            case.setup(folder)
        found_message = case.message_of(folder) if case.message_of else None
        if case.decide:
            case = dataclasses.replace(case, **case.decide(folder))
    except Exception as e:  # a part's own failure, not the program's
        return Result(case, part, None, OTHER, 0.0, "", [f"setup failed: {e}"])
    command = [ctx.cohdem, *case.args]
    if case.as_nobody and os.geteuid() == 0 and SETPRIV:
        command = [SETPRIV, f"--reuid={NOBODY}", f"--regid={NOBODY}", "--clear-groups", *command]
    before = _tree(folder)
    env = dict(os.environ, OMP_NUM_THREADS="1", OMP_PROC_BIND="false")
    env.update(case.env)
    start = time.monotonic()
    rc = None
    with tempfile.TemporaryFile() as log:
        proc = subprocess.Popen(command, cwd=folder, stdout=log, stderr=subprocess.STDOUT,
                                stdin=subprocess.DEVNULL, env=env, start_new_session=True)
        try:
            rc = proc.wait(timeout=case.timeout)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
            rc = None
        log.seek(0)
        output = log.read().decode("utf-8", "replace")
    seconds = time.monotonic() - start
    outcome = outcome_of(rc)
    if rc is None:
        problems.append(f"hung: no exit within {case.timeout:g} s")
    elif rc not in case.expect and outcome != CRASHED:
        problems.append(f"exit status {rc}, expected {' or '.join(map(str, case.expect))}")
    for text in [case.message, found_message, *case.also]:
        if text is not None and text not in output:
            problems.append(f"the message does not contain {text!r}")
    for text in LIBRARY_TEXT:
        if text in output:
            problems.append(f"the message shows a library's text {text!r}")
    if case.untouched:
        after = {k: v for k, v in _tree(folder).items() if k not in case.may_create or k in before}
        if after != before:
            changed = sorted(k for k in set(before) | set(after) if before.get(k) != after.get(k))
            problems.append("it wrote or changed: " + ", ".join(changed[:5]))
    if case.check and rc is not None:
        try:
            problems += case.check(folder, rc)
        except Exception as e:  # noqa: BLE001  (the check's own failure, said as such)
            problems.append(f"the check after the run failed: {e}")
    if outcome == CRASHED:
        problems.append(f"crashed: exit status {rc} (a signal)")
    return Result(case, part, rc, outcome, seconds, output, problems)

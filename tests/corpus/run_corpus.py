#!/usr/bin/env python3
"""Runs the input corpus: every case of every part (a module of this folder with `cases(ctx)`),
each in a folder of its own, and checks its exit status, its message and that a refused input
wrote nothing. Prints each failure and the counts: refused / run / crashed / hung.

usage: run_corpus.py COHDEM [--part NAME ...] [--only TEXT] [--jobs J] [--keep] [--list | --write DIR]
Exit status 0 when every case passes, 1 otherwise.
"""
import argparse
import collections
import concurrent.futures
import importlib
import os
import pkgutil
import shutil
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # nothing written into the source tree
sys.path.insert(0, HERE)
import corpus  # noqa: E402


def parts(only=None):
    """The modules of this folder that define cases(ctx), by name (only those named in `only`)."""
    found = {}
    for info in pkgutil.iter_modules([HERE]):
        if info.name in ("corpus", "run_corpus") or (only and info.name not in only):
            continue
        module = importlib.import_module(info.name)
        if hasattr(module, "cases"):
            found[info.name] = module
    return dict(sorted(found.items()))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("cohdem")
    ap.add_argument("--part", action="append", help="only these parts (module names)")
    ap.add_argument("--jobs", type=int, default=3,
                    help="cases at a time (most of a case's time is the program waiting, not computing)")
    ap.add_argument("--only", help="only the cases whose name contains this")
    ap.add_argument("--verbose", action="store_true", help="a line for every case: exit status, seconds, last output")
    ap.add_argument("--keep", action="store_true", help="keep the scratch folder and print its path")
    ap.add_argument("--list", action="store_true", help="list the cases and exit")
    ap.add_argument("--write", metavar="DIR",
                    help="write every case's files into DIR/PART/NAME/ and DIR/cases.tsv (part, name, expected exit "
                         "statuses, message, arguments), run nothing")
    args = ap.parse_args()
    cohdem = os.path.abspath(args.cohdem)
    work = tempfile.mkdtemp(prefix="cohdem_corpus_")
    ctx = corpus.Context(cohdem, work)
    selected = []
    for name, module in parts(args.part).items():
        cases = module.cases(ctx)
        names = [c.name for c in cases]
        dup = {n for n in names if names.count(n) > 1}
        if dup:
            sys.exit(f"run_corpus: part {name} repeats case names: {sorted(dup)}")
        selected += [(name, c) for c in cases if not args.only or args.only in c.name]
    if args.write:
        os.makedirs(args.write, exist_ok=True)
        with open(os.path.join(args.write, "cases.tsv"), "w") as tsv:
            tsv.write("part\tname\texpect\tmessage\targs\n")
            for part, c in selected:
                folder = os.path.join(args.write, part, c.name)
                os.makedirs(folder, exist_ok=True)
                for name, content in c.files.items():
                    with open(os.path.join(folder, name), "wb") as f:
                        f.write(content if isinstance(content, bytes) else content.encode())
                if c.setup:
                    c.setup(folder)
                tsv.write(f"{part}\t{c.name}\t{'|'.join(map(str, c.expect))}\t{c.message or ''}\t"
                          f"{' '.join(repr(a) for a in c.args)}\n")
        print(f"run_corpus: {len(selected)} cases written into {args.write}")
        shutil.rmtree(work, ignore_errors=True)
        return 0
    if args.list:
        for part, c in selected:
            print(f"{part}/{c.name}: cohdem {' '.join(c.args)} -> {c.expect} {c.message or ''}")
        shutil.rmtree(work, ignore_errors=True)
        return 0
    # The longest first, so that the pool ends together.
    selected.sort(key=lambda pc: -pc[1].timeout)
    results = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        for r in pool.map(lambda pc: corpus.run_case(ctx, *pc), selected):
            results.append(r)
    if args.verbose:
        for r in sorted(results, key=lambda r: (r.part, r.case.name)):
            last = (r.output.strip().splitlines() or [""])[-1]
            print(f"{r.part}/{r.case.name}: exit {r.rc}, {r.seconds:.1f} s: {last[:200]}")
    counts = collections.Counter(r.outcome for r in results)
    failed = [r for r in results if r.problems]
    for r in sorted(failed, key=lambda r: (r.part, r.case.name)):
        tail = r.output.strip().splitlines()[-3:]
        print(f"FAIL {r.part}/{r.case.name} [{r.outcome}, {r.seconds:.1f} s]: {'; '.join(r.problems)}")
        print(f"     cohdem {' '.join(r.case.args)}")
        for line in tail:
            print(f"     | {line[:300]}")
    by_part = collections.Counter(r.part for r in results)
    print("parts: " + ", ".join(f"{p} {n}" for p, n in sorted(by_part.items())))
    print(f"input corpus: {len(results)} cases: refused {counts[corpus.REFUSED]} / run {counts[corpus.RAN]} / "
          f"crashed {counts[corpus.CRASHED]} / hung {counts[corpus.HUNG]} / other {counts[corpus.OTHER]}; "
          f"{len(failed)} failed")
    if args.keep:
        print(f"scratch folder: {work}")
    else:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

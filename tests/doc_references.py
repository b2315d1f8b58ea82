#!/usr/bin/python3
"""Every reference that the code, the scripts, the scenes and the documents make must resolve:

- a repository path (`docs/X.md`, `host/dynamics/simulation.cpp`, `tests/corpus/`, ...) must exist;
- a document named alone (`ACCURACY.md`) must be one of docs/ or the top folder;
- a section cited beside its document (`ACCURACY.md, "Cell inertia"`, `(NUMERICS.md, "Stress
  control")`, `ARCHITECTURE.md "Layers"`) must be a heading of that document (the heading may go
  on after the cited words, as "Local damping of the relaxations (`numerics.local_damping`)");
- `MODEL.md section N` must be a numbered section of docs/MODEL.md.

usage: doc_references.py [SOURCE_DIR]   (default: the repository this script is in)
Prints each unresolved reference as FILE:LINE: what, and exits 1 if there is one.
"""
import os
import re
import subprocess
import sys

ROOTS = ("docs", "scripts", "host", "kernels", "render", "apps", "tests", "scenes", "cmake", ".ci")
SOURCE_SUFFIXES = (".md", ".cpp", ".hpp", ".h", ".py", ".sh", ".toml", ".txt", ".cmake")
# A path of the repository: one of its top folders, then name characters, not preceded by a
# name character or a slash (so that /tmp/docs/x or out/docs/x is not one).
PATH = re.compile(r"(?<![\w/.$-])((?:%s)/[\w.+/-]*[\w/])" % "|".join(re.escape(r) for r in ROOTS))
DOC = r"([A-Z][A-Z_]*\.md)"
# `X.md`, "Section" / X.md, "Section" / X.md "Section" / (X.md, "Section"; ...
SECTION = re.compile(DOC + r"`?,?\s+\"([^\"]+)\"")
MODEL_SECTION = re.compile(r"MODEL\.md,? section (\d+)")
BARE_DOC = re.compile(r"(?<![\w/.-])" + DOC)
# Paths that name what a run or a build makes, not a file of the repository.
GENERATED = re.compile(r"^(build|build-\w+|out)/")


def repository_files(root):
    """The files git tracks or would track; outside a git checkout, every file but the builds'."""
    run = subprocess.run(["git", "-C", root, "ls-files", "--cached", "--others", "--exclude-standard"],
                         capture_output=True, text=True)
    if run.returncode == 0:
        return [f for f in run.stdout.split("\n") if f and os.path.isfile(os.path.join(root, f))]
    found = []
    for folder, dirs, names in os.walk(root):
        rel = os.path.relpath(folder, root)
        dirs[:] = [d for d in dirs if not (rel == "." and (GENERATED.match(d + "/") or d.startswith(".git")))]
        found += [os.path.normpath(os.path.join(rel, n)) for n in names]
    return found


def headings(path):
    found = []
    with open(path, encoding="utf-8") as f:
        for line in f:
            m = re.match(r"#+\s+(.*?)\s*$", line)
            if m:
                found.append(m.group(1))
    return found


def normalise(text):
    return re.sub(r"\s+", " ", text.replace("`", "")).strip().lower()


def heading_matches(cited, heading):
    c, h = normalise(cited), normalise(heading)
    return h == c or (h.startswith(c) and not h[len(c)].isalnum())


def document_path(root, name):
    for folder in ("docs", ""):
        p = os.path.join(root, folder, name)
        if os.path.isfile(p):
            return p
    return None


def check(root):
    problems = []
    files = [f for f in repository_files(root) if f.endswith(SOURCE_SUFFIXES) or "/" not in f]
    heading_cache = {}

    def sections_of(name):
        if name not in heading_cache:
            p = document_path(root, name)
            heading_cache[name] = headings(p) if p else None
        return heading_cache[name]

    model_sections = {m.group(1) for h in (sections_of("MODEL.md") or []) for m in [re.match(r"(\d+)\.", h)] if m}
    for rel in files:
        if rel in ("tests/doc_references.py", "tests/doc_references_fails.sh"):  # their own examples
            continue
        try:
            with open(os.path.join(root, rel), encoding="utf-8") as f:
                lines = f.read().split("\n")
        except UnicodeDecodeError:
            continue
        # A reference may break across lines: each line is read with the next one joined.
        for k, line in enumerate(lines):
            where = f"{rel}:{k + 1}"
            for m in PATH.finditer(line):
                p = m.group(1).rstrip(".")
                quoted = line[m.start() - 1:m.start()] == "`"
                # Prose such as "the host/device boundary" is no path: a path names a file (with
                # its suffix), a folder (with its slash), or stands in backquotes.
                if not (quoted or p.endswith("/") or "." in p.rsplit("/", 1)[-1]):
                    continue
                if GENERATED.match(p) or any(c in p for c in "*{}<>"):
                    continue
                # "host/scene/scene.hpp/.cpp": the two files.
                stem, _, other = p.partition("/.")
                names = [stem] + ([stem.rsplit(".", 1)[0] + "." + other] if other else [])
                for name in names:
                    if not os.path.exists(os.path.join(root, name)):
                        problems.append(f"{where}: no path {name}")
            for m in BARE_DOC.finditer(line):
                if m.group(1) != "X.md" and sections_of(m.group(1)) is None:
                    problems.append(f"{where}: no document {m.group(1)}")
            joined = line + " " + (lines[k + 1].lstrip(" #/*-") if k + 1 < len(lines) else "")
            for m in SECTION.finditer(joined):
                if m.start() >= len(line):
                    continue  # found again on the next line
                doc, cited = m.group(1), m.group(2)
                found = sections_of(doc)
                if found is not None and not any(heading_matches(cited, h) for h in found):
                    problems.append(f"{where}: no section \"{cited}\" in {doc}")
            for m in MODEL_SECTION.finditer(line):
                if m.group(1) not in model_sections:
                    problems.append(f"{where}: no section {m.group(1)} in MODEL.md")
    return problems


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    problems = check(root)
    for p in problems:
        print(p)
    print(f"doc references: {len(problems)} unresolved")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

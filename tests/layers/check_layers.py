#!/usr/bin/env python3
"""The layers of the tree and the directions they may depend in (docs/ARCHITECTURE.md, "Layers").

Fails, naming the file, the line and the rule, when
  - an #include "..." of a project header crosses the allowed direction;
  - a layer includes a third-party header it must not see (dynamics and protocol: no CHOLMOD,
    FFTW or OSMesa; render: no project header at all);
  - a host layer's CMake library links, directly or through the libraries it links, a library
    outside its allowed layers: dynamics and protocol must link without CHOLMOD, FFTW or OSMesa.

usage: check_layers.py SOURCE_DIR
"""
import os
import re
import sys

# Each folder and the folders its files may include (besides itself). apps/ and tests/ may
# include every layer.
ALLOWED = {
    "kernels": set(),
    "render": set(),
    "host/scene": {"kernels"},
    "host/state": {"kernels"},
    "host/dynamics": {"kernels", "host/scene", "host/state"},
    "host/io": {"kernels", "host/scene", "host/state"},
    "host/protocol": {"kernels", "host/scene", "host/state", "host/dynamics", "host/io"},
    "host/elastic": {"kernels", "host/scene", "host/state"},
    "host/analysis": {"kernels", "host/scene", "host/state", "host/io"},
    "host/pictures": {"kernels", "host/scene", "host/state", "host/io", "host/elastic", "render"},
}
# The CMake library of each layer.
LIBRARY = {folder: "cohdem_" + folder.split("/")[-1] for folder in ALLOWED}

# Third-party headers and libraries kept out of the layers below the ones that need them.
HEAVY_HEADERS = {
    "CHOLMOD": re.compile(r"^(suitesparse/)?cholmod"),
    "FFTW": re.compile(r"^fftw3"),
    "OSMesa/OpenGL": re.compile(r"^(GL/|osmesa|GLES)"),
}
HEAVY_LIBRARIES = {"cohdem::cholmod": "CHOLMOD", "PkgConfig::FFTW3": "FFTW", "PkgConfig::OSMESA": "OSMesa"}
LIGHT_LAYERS = {"kernels", "host/scene", "host/state", "host/dynamics", "host/io", "host/protocol"}

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
LINK = re.compile(r"target_link_libraries\(\s*(\S+)(.*?)\)", re.S)


def layer_of(path):
    """The layer a project path ("host/io/run_file.hpp") belongs to, or None."""
    for folder in sorted(ALLOWED, key=len, reverse=True):
        if path.startswith(folder + "/"):
            return folder
    return None


def check_includes(src, problems):
    for folder in ALLOWED:
        root = os.path.join(src, folder)
        for dirpath, _, files in os.walk(root):
            for name in sorted(files):
                if not name.endswith((".hpp", ".cpp", ".h")):
                    continue
                path = os.path.join(dirpath, name)
                rel = os.path.relpath(path, src)
                own = layer_of(rel)
                with open(path, encoding="utf-8") as f:
                    for number, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        bracket, target = m.groups()
                        where = f"{rel}:{number}: #include {bracket}{target}"
                        if bracket == '"':
                            if "/" not in target:  # a file beside this one
                                continue
                            to = layer_of(target)
                            if to is None:
                                problems.append(f"{where}: not a header of any layer")
                            elif to != own and to not in ALLOWED[own]:
                                problems.append(f"{where}: {own}/ may include only {sorted(ALLOWED[own]) or 'itself'}")
                        elif own in LIGHT_LAYERS or own == "render":
                            for what, pattern in HEAVY_HEADERS.items():
                                if pattern.match(target) and not (own == "render" and what == "OSMesa/OpenGL"):
                                    problems.append(f"{where}: {own}/ must not depend on {what}")


def link_graph(src):
    """target -> the libraries its target_link_libraries name, over every CMakeLists.txt."""
    graph = {}
    for dirpath, _, files in os.walk(src):
        if "CMakeLists.txt" not in files or os.path.relpath(dirpath, src).startswith(("build", "out", ".")):
            continue
        with open(os.path.join(dirpath, "CMakeLists.txt"), encoding="utf-8") as f:
            text = re.sub(r"#[^\n]*", "", f.read())
        for target, rest in LINK.findall(text):
            deps = [w for w in rest.split() if w not in ("PUBLIC", "PRIVATE", "INTERFACE")]
            graph.setdefault(target, set()).update(deps)
    return graph


def check_links(src, problems):
    graph = link_graph(src)
    library_layer = {lib: folder for folder, lib in LIBRARY.items()}
    for folder, lib in LIBRARY.items():
        if lib not in graph and folder != "kernels":
            problems.append(f"{folder}/CMakeLists.txt: no target_link_libraries for {lib}")
            continue
        seen, pending = set(), [lib]
        while pending:
            t = pending.pop()
            for d in graph.get(t, ()):
                if d not in seen:
                    seen.add(d)
                    pending.append(d)
        for d in sorted(seen):
            if d in library_layer and library_layer[d] != folder and library_layer[d] not in ALLOWED[folder]:
                problems.append(f"{lib} links {d}: {folder}/ may depend only on {sorted(ALLOWED[folder]) or 'itself'}")
            if folder in LIGHT_LAYERS and d in HEAVY_LIBRARIES:
                problems.append(f"{lib} links {d}: {folder}/ must link without {HEAVY_LIBRARIES[d]}")


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    src = sys.argv[1]
    problems = []
    check_includes(src, problems)
    check_links(src, problems)
    for p in problems:
        print("FAIL:", p)
    if problems:
        return 1
    print(f"layers: {len(ALLOWED)} folders, every include and link in the allowed direction")
    return 0


if __name__ == "__main__":
    sys.exit(main())

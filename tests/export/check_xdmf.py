#!/usr/bin/env python3
"""Opens an XDMF file of `cohdem export --xdmf` with ParaView's XDMF reader (VTK's vtkXdmfReader)
and checks, state by state, what it reads against the run file read with h5py: one time step per
state at the state's time; the disks as N points at (L1 sx, L2 sy, 0) with the radius, velocity,
force, omega, torque and mass of the run file; the contacts as one line per interacting pair
from disk i to disk j, with F_N, F_T, Gamma and state. Every comparison is exact: the reader
evaluates the same double products the file writes down.

usage: check_xdmf.py RUN.h5 RUN.xdmf
"""
import sys

import h5py
import numpy as np
from paraview import servermanager, simple
from paraview.vtk.util.numpy_support import vtk_to_numpy

run_path, xdmf_path = sys.argv[1], sys.argv[2]
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def blocks(data):
    """The leaves of the multiblock by name ("disks", "contacts")."""
    out = {}
    it = data.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        out[it.GetCurrentMetaData().Get(data.NAME())] = it.GetCurrentDataObject()
        it.GoToNextItem()
    return out


def array(attributes, name):
    a = attributes.GetArray(name)
    return None if a is None else vtk_to_numpy(a)


def check_lines(k, lines, c, points):
    """One line per pair, from point i to point j, on the disks' points, with the pair's values."""
    cells = lines.GetNumberOfCells()
    ends = np.array([[lines.GetCell(q).GetPointId(0), lines.GetCell(q).GetPointId(1)] for q in range(cells)])
    check(np.array_equal(ends, np.column_stack([c["i"][:], c["j"][:]])), f"state {k}: lines do not join i to j")
    check(np.array_equal(vtk_to_numpy(lines.GetPoints().GetData()), points),
          f"state {k}: the lines' points are not the disks'")
    cd = lines.GetCellData()
    for label, dataset in [("F_N", "normal_force"), ("F_T", "tangential_force"), ("Gamma", "rolling_moment"),
                           ("state", "state")]:
        a = array(cd, label)
        check(a is not None and np.array_equal(a, c[dataset][:]), f"state {k}: cell array {label} differs")


reader = simple.XDMFReader(FileNames=[xdmf_path])
reader.UpdatePipelineInformation()
times = list(reader.TimestepValues)
with h5py.File(run_path, "r") as f:
    names = sorted(f["states"])
    check(len(times) == len(names), f"{len(times)} time steps for {len(names)} states")
    for k, name in enumerate(names):
        if k >= len(times):
            break
        s = f["states"][name]
        p, c = s["particles"], s["contacts"]
        L1, L2 = s.attrs["cell_length"]
        check(times[k] == s.attrs["time"], f"state {k}: time {times[k]} != {s.attrs['time']}")
        reader.UpdatePipeline(times[k])
        got = blocks(servermanager.Fetch(reader))
        disks = got.get("disks")
        n = p["sx"].shape[0]
        check(disks is not None and disks.GetNumberOfPoints() == n,
              f"state {k}: {disks.GetNumberOfPoints() if disks else 'no'} disk points, {n} disks")
        if disks is None:
            continue
        xyz = vtk_to_numpy(disks.GetPoints().GetData())
        expected = np.column_stack([p["sx"][:] * L1, p["sy"][:] * L2, np.zeros(n)])
        check(np.array_equal(xyz, expected), f"state {k}: positions differ from (L1 sx, L2 sy, 0)")
        pd = disks.GetPointData()
        for label, want in [("radius", p["diameter"][:] / 2), ("omega", p["omega"][:]), ("torque", p["torque"][:]),
                            ("mass", p["mass"][:]),
                            ("velocity", np.column_stack([p["vx"][:], p["vy"][:], np.zeros(n)])),
                            ("force", np.column_stack([p["fx"][:], p["fy"][:], np.zeros(n)]))]:
            a = array(pd, label)
            check(a is not None and np.array_equal(a, want), f"state {k}: point array {label} differs")
        m = c["i"].shape[0]
        lines = got.get("contacts")
        cells = 0 if lines is None else lines.GetNumberOfCells()
        check(cells == m, f"state {k}: {cells} lines, {m} contacts")
        if m > 0 and lines is not None:
            check_lines(k, lines, c, expected)
        print(f"state {k}: t = {times[k]:.6g}, {n} disks, {m} contacts")
sys.exit(1 if failures else 0)

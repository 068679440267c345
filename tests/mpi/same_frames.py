#!/usr/bin/env python3
"""Exits 0 when two run folders' frames hold bitwise the same points and point arrays.

usage: same_frames.py RUN_A RUN_B
Each folder's series.pvd lists its frames (.vtu, or .pvtu with one piece per MPI rank); the
frames are paired in order and read with VTK's own readers, so a .pvtu is checked as ParaView
reads it. Points are matched by position (pieces come in rank order, a serial frame in lattice
order), then every array must be equal bit for bit, as must the field data of the frame.
"""
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPUnstructuredGridReader, vtkXMLUnstructuredGridReader


def frames(run):
    root = ET.parse(Path(run) / "series.pvd").getroot()
    return [Path(run) / d.get("file") for d in root.iter("DataSet")]


def read(path):
    r = vtkXMLPUnstructuredGridReader() if path.suffix == ".pvtu" else vtkXMLUnstructuredGridReader()
    r.SetFileName(str(path))
    r.Update()
    g = r.GetOutput()
    pts = vtk_to_numpy(g.GetPoints().GetData())
    order = np.lexsort((pts[:, 0], pts[:, 1]))
    pd = g.GetPointData()
    arrays = {pd.GetArrayName(k): vtk_to_numpy(pd.GetArray(k))[order] for k in range(pd.GetNumberOfArrays())}
    fd = g.GetFieldData()
    fields = {fd.GetArrayName(k): vtk_to_numpy(fd.GetArray(k)).copy() for k in range(fd.GetNumberOfArrays())}
    return pts[order], arrays, fields


def main(a, b):
    fa, fb = frames(a), frames(b)
    if len(fa) != len(fb) or not fa:
        sys.exit(f"frames: {len(fa)} in {a}, {len(fb)} in {b}")
    for x, y in zip(fa, fb):
        (pa, aa, ta), (pb, ab, tb) = read(x), read(y)
        if pa.shape != pb.shape or not np.array_equal(pa, pb):
            sys.exit(f"{x.name} / {y.name}: the points differ ({len(pa)} / {len(pb)})")
        if aa.keys() != ab.keys() or ta.keys() != tb.keys():
            sys.exit(f"{x.name} / {y.name}: arrays {sorted(aa)} / {sorted(ab)}")
        for name in aa:  # bit for bit: compare the bytes
            if aa[name].tobytes() != ab[name].tobytes():
                d = np.max(np.abs(aa[name].astype(float) - ab[name].astype(float)))
                sys.exit(f"{x.name} / {y.name}: '{name}' differs (max |difference| {d:.3g})")
        for name in ta:
            if ta[name].tobytes() != tb[name].tobytes():
                sys.exit(f"{x.name} / {y.name}: field '{name}' differs")
    print(f"same: {len(fa)} frames, {len(pa)} points, arrays {sorted(aa)}")


if __name__ == "__main__":
    main(*sys.argv[1:3])

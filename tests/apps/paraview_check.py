"""Opens a run's XDMF file in ParaView and compares what ParaView reads with h5py.

    pvpython --force-offscreen-rendering tests/apps/paraview_check.py RUN.xmf RUN.h5

For the first, middle and last frame: the number of points and lines, the points'
coordinates, radius, kind and velocity, each line's two bodies, normal force and
network, all equal to the run file's values read with h5py (float32 compared exactly).
The stored network is also checked against the rule of docs/analyses.md recomputed here.
Prints one line per frame checked; exits 1 with the first mismatch.
"""
import sys

import h5py
import numpy as np
from paraview import servermanager
from paraview.simple import OpenDataFile
from vtkmodules.util.numpy_support import vtk_to_numpy


def fail(message):
    print(f"paraview_check: {message}")
    sys.exit(1)


def expect_equal(what, got, want):
    got, want = np.asarray(got), np.asarray(want)
    if got.shape != want.shape:
        fail(f"{what}: ParaView has shape {got.shape}, h5py {want.shape}")
    if not np.array_equal(got, want):
        bad = np.flatnonzero(got.ravel() != want.ravel())[0]
        fail(f"{what}: value {bad} is {got.ravel()[bad]} in ParaView, {want.ravel()[bad]} in h5py")


def array(attributes, name, rows):
    """A ParaView array as numpy; a grid without cells has none (an empty frame)."""
    a = attributes.GetArray(name)
    if a is None and rows == 0:
        return np.zeros(0)
    if a is None:
        fail(f"ParaView has no array {name}")
    return vtk_to_numpy(a)


def blocks(data):
    """The two grids of a frame, in file order: bodies, then contacts."""
    out = []
    it = data.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        out.append(it.GetCurrentDataObject())
        it.GoToNextItem()
    return out


def cell_points(grid):
    ids = []
    for c in range(grid.GetNumberOfCells()):
        p = grid.GetCell(c).GetPointIds()
        ids.append([p.GetId(j) for j in range(p.GetNumberOfIds())])
    return np.array(ids, dtype=np.int64).reshape(-1, 2)


def main(xmf, h5):
    reader = OpenDataFile(xmf)
    if reader is None:
        fail(f"ParaView cannot open {xmf}")
    with h5py.File(h5, "r") as f:
        t = f["frames/time"][:]
        off = f["frames/contact_offset"][:]
        if len(reader.TimestepValues) != len(t):
            fail(f"{len(reader.TimestepValues)} time steps in ParaView, {len(t)} frames in the file")
        expect_equal("time steps", np.array(reader.TimestepValues), t)
        radius = f["bodies/radius"][:]
        kind = f["bodies/kind"][:]
        body_a = f["contacts/body_a"]
        body_b = f["contacts/body_b"]
        lines_seen = 0
        for k in sorted({0, len(t) // 2, len(t) - 1}):
            reader.UpdatePipeline(t[k])
            grids = blocks(servermanager.Fetch(reader))
            if len(grids) != 2:
                fail(f"frame {k}: {len(grids)} grids, expected bodies and contacts")
            bodies, contacts = grids
            xy = f["frames/position"][k]
            expect_equal(f"frame {k} body points", vtk_to_numpy(bodies.GetPoints().GetData())[:, :2], xy)
            expect_equal(f"frame {k} vertices", bodies.GetNumberOfCells(), len(radius))
            pd = bodies.GetPointData()
            expect_equal(f"frame {k} radius", vtk_to_numpy(pd.GetArray("radius")), radius)
            expect_equal(f"frame {k} kind", vtk_to_numpy(pd.GetArray("kind")), kind)
            expect_equal(f"frame {k} velocity", vtk_to_numpy(pd.GetArray("velocity")), f["frames/velocity"][k])
            rows = slice(off[k], off[k + 1])
            a, b = body_a[rows], body_b[rows]
            m = off[k + 1] - off[k]
            expect_equal(f"frame {k} lines", contacts.GetNumberOfCells(), m)
            lines_seen += m
            ends = cell_points(contacts)
            expect_equal(f"frame {k} line starts", ends[:, 0], a)
            expect_equal(f"frame {k} line ends", ends[:, 1], np.where(b >= 0, b, a))
            cd = contacts.GetCellData()
            fn = f["contacts/normal_force"][rows]
            expect_equal(f"frame {k} normal_force", array(cd, "normal_force", m), fn)
            network = array(cd, "network", m)
            expect_equal(f"frame {k} network", network, f["contacts/network"][rows])
            # Bearing: f_n above the frame's mean, summed in double in file order (cumsum is sequential).
            mean = np.cumsum(fn.astype(np.float64))[-1] / m if m else 0.0
            rule = np.where(fn.astype(np.float64) > mean, 1, 2)
            expect_equal(f"frame {k} network against the rule", network, rule)
            print(f"frame {k}: t = {t[k]:.4g} s, {len(radius)} points, {m} lines "
                  f"({int((network == 1).sum())} bearing) agree with h5py")
        if lines_seen == 0:
            fail("no contact in the frames checked: the run is too small to test the lines")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        fail("usage: paraview_check.py RUN.xmf RUN.h5")
    main(sys.argv[1], sys.argv[2])

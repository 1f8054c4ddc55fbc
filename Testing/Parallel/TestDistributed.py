# SPDX-License-Identifier: BSD-3-Clause
"""RidgeValleyLines on a mesh that ParaView distributes across MPI ranks, against the serial result.

Serial reference (one process, pvpython):
    pvpython TestDistributed.py PLUGIN MESH.ply --write-reference REF.vtp
Distributed run and comparison (N ranks):
    mpirun -np N pvbatch TestDistributed.py PLUGIN MESH.ply --reference REF.vtp [--output OUT.vtp]
Client/server (a pvserver running under MPI, this script as the client):
    pvpython TestDistributed.py PLUGIN MESH.ply --reference REF.vtp --server localhost:PORT

The distributed pipeline is reader (OpenDataFile) -> RedistributeDataSet -> RidgeValleyLines (all
defaults, as a ParaView user would apply them), or with --stages the four stage proxies. Checks: the
mesh really is split (every rank holds cells), ridges and valleys agree with the serial ones
(precision and recall within 0.5 % of the diagonal), the same number of polylines, connected lines
and dangling line ends (a seam at a piece border would add ends), no duplicated points, and
whole-line strengths (each of the strongest serial lines lies on one distributed line at least as strong).
"""
import argparse
import sys
import time

from paraview import servermanager as sm
from paraview.simple import *  # noqa: F401,F403 (proxies are created at runtime)
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter
from vtkmodules.util.numpy_support import vtk_to_numpy
import numpy as np

parser = argparse.ArgumentParser()
parser.add_argument("plugin")
parser.add_argument("mesh")
parser.add_argument("--write-reference")
parser.add_argument("--reference")
parser.add_argument("--output")
parser.add_argument("--server", help="host:port of a pvserver to connect to")
parser.add_argument("--stages", action="store_true",
                    help="the four stage proxies (fit -> curvature -> extractor -> strength) "
                         "instead of RidgeValleyLines")
parser.add_argument("--tolerance", type=float, default=0.005, help="fraction of the diagonal")
args = parser.parse_args()

if args.server:
    host, port = args.server.rsplit(":", 1)
    Connect(host, int(port))  # noqa: F405
    LoadPlugin(args.plugin, remote=True, ns=globals())  # noqa: F405
    ranks = sm.ActiveConnection.GetNumberOfDataPartitions()
else:
    LoadPlugin(args.plugin, remote=False, ns=globals())  # noqa: F405
    ranks = sm.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()

reader = OpenDataFile(args.mesh)  # noqa: F405 (ParaView picks the reader: PLY, OBJ, STL, VTP)
source = RedistributeDataSet(Input=reader) if ranks > 1 else reader
t0 = time.time()
if args.stages:  # the proxies from the plugin, with their defaults (those of RidgeValleyLines)
    fit = CSRBFImplicitFitter(Input=source)  # noqa: F821
    curvature = ImplicitCurvature(Input=source, Fit=fit)  # noqa: F821
    lines = RidgeStrengthFilter(Input=RidgeValleyExtractor(Input=curvature))  # noqa: F821
else:
    lines = RidgeValleyLines(Input=source)  # noqa: F821
lines.UpdatePipeline()
seconds = time.time() - t0
result = sm.Fetch(lines)
print(f"{ranks} rank(s): {result.GetNumberOfCells()} polylines, {result.GetNumberOfPoints()} points "
      f"in {seconds:.1f} s")

def write(data, path):
    w = vtkXMLPolyDataWriter()
    w.SetFileName(path)
    w.SetInputData(data)
    w.Write()


if args.write_reference:
    write(result, args.write_reference)
    print("reference written")
    sys.exit(0)

failures = []


def check(ok, message):
    print(("ok    " if ok else "FAIL  ") + message)
    if not ok:
        failures.append(message)


# The mesh is split: every rank holds part of it, and lines come from more than one rank.
cells = [sm.Fetch(source, rank).GetNumberOfCells() for rank in range(ranks)]
check(ranks > 1 and all(c > 0 for c in cells), f"mesh cells per rank {cells}")
polylines = [sm.Fetch(lines, rank).GetNumberOfCells() for rank in range(ranks)]
check(sum(1 for c in polylines if c > 0) > 1, f"polylines per rank {polylines}")

r = vtkXMLPolyDataReader()
r.SetFileName(args.reference)
r.Update()
reference = r.GetOutput()

from ridgevalley import vtkRidgeValleyAccuracy  # noqa: E402

diag = vtkRidgeValleyAccuracy.Diagonal(reference)
for cls, name in ((1, "ridges"), (2, "valleys")):
    res = [0.0] * 5
    vtkRidgeValleyAccuracy.Compare(result, reference, cls, args.tolerance * diag, 0.0, 0.0, res)
    check(res[0] >= 0.99 and res[1] >= 0.99,
          f"{name}: precision {res[0]:.4f}, recall {res[1]:.4f}, mean distance {res[2] / diag:.2e} diag")


def summary(data):
    pts = vtk_to_numpy(data.GetPoints().GetData())
    conn = vtk_to_numpy(data.GetLines().GetConnectivityArray())
    offsets = vtk_to_numpy(data.GetLines().GetOffsetsArray())
    keys = np.round(pts / (1e-9 * diag)).astype(np.int64)
    unique, inverse = np.unique(keys, axis=0, return_inverse=True)
    inverse = inverse.reshape(-1)
    ends = []
    for c in range(len(offsets) - 1):
        a, b = inverse[conn[offsets[c]]], inverse[conn[offsets[c + 1] - 1]]
        if a != b:
            ends += [a, b]
    degree = np.bincount(np.array(ends, dtype=np.int64), minlength=len(unique)) if ends else np.zeros(1)
    line_id = vtk_to_numpy(data.GetCellData().GetArray("LineId"))
    per_line = set(int(l) for l in line_id)
    return {
        "polylines": data.GetNumberOfCells(),
        "points": data.GetNumberOfPoints(),
        "duplicate points": data.GetNumberOfPoints() - len(unique),
        "dangling ends": int(np.sum(degree == 1)),
        "lines": len(per_line),
    }


a, b = summary(reference), summary(result)
for key in ("polylines", "points", "lines", "dangling ends"):
    slack = max(2, int(0.002 * a[key]))
    check(abs(a[key] - b[key]) <= slack, f"{key}: serial {a[key]}, distributed {b[key]} (slack {slack})")
check(b["duplicate points"] == a["duplicate points"],
      f"duplicate points: serial {a['duplicate points']}, distributed {b['duplicate points']}")


def point_lines(data):
    """Points and, per point, the LineId of a polyline through it."""
    pts = vtk_to_numpy(data.GetPoints().GetData())
    conn = vtk_to_numpy(data.GetLines().GetConnectivityArray())
    offsets = vtk_to_numpy(data.GetLines().GetOffsetsArray())
    line_id = vtk_to_numpy(data.GetCellData().GetArray("LineId"))
    strength = vtk_to_numpy(data.GetCellData().GetArray("Strength"))
    owner = np.full(len(pts), -1, dtype=np.int64)
    per_line = {}
    for c in range(len(offsets) - 1):
        owner[conn[offsets[c]:offsets[c + 1]]] = int(line_id[c])
        per_line[int(line_id[c])] = float(strength[c])
    return pts, owner, per_line


# Whole-line strengths: each of the strongest serial lines is, in the distributed output, part of
# one line at least as strong (a line cut at a process border would have a fraction of it). Two
# lines may join where the slightly different fits of the pieces make one more crossing.
sp, sowner, sstrength = point_lines(reference)
dp, downer, dstrength = point_lines(result)
strongest = sorted(sstrength, key=lambda l: -sstrength[l])[:10]
worst = 1.0
for l in strongest:
    mine = sp[sowner == l]
    nearest = np.empty(len(mine), dtype=np.int64)
    for i in range(0, len(mine), 256):
        d2 = ((mine[i:i + 256, None, :] - dp[None, :, :]) ** 2).sum(axis=2)
        nearest[i:i + 256] = np.argmin(d2, axis=1)
    ids, counts = np.unique(downer[nearest], return_counts=True)
    match = int(ids[np.argmax(counts)])
    worst = min(worst, dstrength.get(match, 0.0) / sstrength[l])
check(len(strongest) > 0 and worst > 0.99,
      f"strongest {len(strongest)} lines: serial T {[round(sstrength[l], 2) for l in strongest]}, "
      f"lowest distributed / serial T of the line holding them {worst:.4f}")

if args.output:
    write(result, args.output)
if args.server:
    Disconnect()  # noqa: F405
if failures:
    print(f"DISTRIBUTED TEST FAILED ({len(failures)} check(s))")
    sys.exit(1)
print("distributed test OK")

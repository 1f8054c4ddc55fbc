# SPDX-License-Identifier: BSD-3-Clause
"""pvpython benchmark: RidgeValleyLines with no SMP setting against VTK_SMP_BACKEND_IN_USE=Sequential.

    ridgevalley-benchmark --sizes 1e5 --write-mesh mesh.vtp
    pvpython benchmark-pvpython-threads.py PLUGIN mesh.vtp [RUNS]

Runs the one-step filter with its defaults in fresh pvpython processes (PVPYTHON, else the one on
PATH), alternately without any SMP
setting (the filters' own choice: every core) and with VTK_SMP_BACKEND_IN_USE=Sequential, RUNS times
each (default 3). Prints one JSON object: the filter's seconds per run (the pipeline update, the
read excluded), the medians, their ratio (sequential / default) and whether both gave the same
lines (points, polylines and every cell array, compared exactly).
"""
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile

CHILD = r"""
import hashlib, sys, time
from paraview.simple import *
from paraview import servermanager as sm
LoadPlugin(sys.argv[1], remote=False, ns=globals())
reader = OpenDataFile(sys.argv[2])
reader.UpdatePipeline()
lines = RidgeValleyLines(Input=reader)
t0 = time.time()
lines.UpdatePipeline()
seconds = time.time() - t0
data = sm.Fetch(lines)
from vtkmodules.util.numpy_support import vtk_to_numpy
digest = hashlib.sha256()
digest.update(vtk_to_numpy(data.GetPoints().GetData()).tobytes())
digest.update(vtk_to_numpy(data.GetLines().GetConnectivityArray()).tobytes())
digest.update(vtk_to_numpy(data.GetLines().GetOffsetsArray()).tobytes())
cd = data.GetCellData()
for i in range(cd.GetNumberOfArrays()):
    digest.update(vtk_to_numpy(cd.GetArray(i)).tobytes())
print("RESULT %.6f %d %s" % (seconds, data.GetNumberOfCells(), digest.hexdigest()))
"""


def run(child, plugin, mesh, sequential):
    env = dict(os.environ)
    env.pop("VTK_SMP_BACKEND_IN_USE", None)
    if sequential:
        env["VTK_SMP_BACKEND_IN_USE"] = "Sequential"
    pvpython = os.environ.get("PVPYTHON") or shutil.which("pvpython")
    out = subprocess.run([pvpython, child, plugin, mesh], env=env, check=True,
                         capture_output=True, text=True).stdout
    line = [x for x in out.splitlines() if x.startswith("RESULT ")][-1].split()
    return float(line[1]), int(line[2]), line[3]


def main():
    plugin, mesh = sys.argv[1], sys.argv[2]
    runs = int(sys.argv[3]) if len(sys.argv) > 3 else 3
    results = {"default": [], "sequential": []}
    with tempfile.NamedTemporaryFile("w", suffix=".py") as child:
        child.write(CHILD)
        child.flush()
        for _ in range(runs):
            for name in ("default", "sequential"):
                results[name].append(run(child.name, plugin, mesh, name == "sequential"))
    medians = {k: statistics.median(r[0] for r in v) for k, v in results.items()}
    digests = {r[2] for v in results.values() for r in v}
    print(json.dumps({
        "mesh": mesh,
        "default_seconds": [round(r[0], 3) for r in results["default"]],
        "sequential_seconds": [round(r[0], 3) for r in results["sequential"]],
        "ratio": round(medians["sequential"] / medians["default"], 3),
        "polylines": results["default"][0][1],
        "same_lines": len(digests) == 1,
    }))


if __name__ == "__main__":
    main()

# SPDX-License-Identifier: BSD-3-Clause
"""Distributed benchmark: RidgeValleyLines under MPI, per-rank stage times, memory and communication.

    ridgevalley-benchmark --sizes 2e6 --write-mesh mesh.vtp
    mpirun -np R pvbatch benchmark-distributed.py PLUGIN mesh.vtp

The mesh is read on rank 0 and spread by RedistributeDataSet (as a ParaView user would); then
RidgeValleyLines runs with its defaults. Prints one JSON object: ranks, total wall seconds of the
pipeline update (read and redistribution included, measured on rank 0) and per rank: mesh cells,
stage seconds (fit, curvature, tracing, strength; the filter's StageSeconds field data), received
bytes (its ReceivedBytes) and peak resident memory (getrusage, the whole pvbatch process).
Set VTK_SMP_BACKEND_IN_USE=Sequential to measure one thread per rank.
"""
import json
import sys
import time

from paraview import servermanager as sm
from paraview.simple import *  # noqa: F401,F403

plugin, mesh = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())  # noqa: F405
ranks = sm.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()

reader = OpenDataFile(mesh)  # noqa: F405
source = RedistributeDataSet(Input=reader) if ranks > 1 else reader  # noqa: F405
lines = RidgeValleyLines(Input=source)  # noqa: F405,F821
t0 = time.time()
lines.UpdatePipeline()
wall = time.time() - t0

PROBE = """
import resource
from vtkmodules.vtkParallelCore import vtkMultiProcessController
from vtkmodules.vtkCommonCore import vtkDoubleArray
c = vtkMultiProcessController.GetGlobalController()
values = [c.GetLocalProcessId() if c else 0, self.GetInputDataObject(0, 0).GetNumberOfCells(),
          resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0]
for name, v in zip(("rank", "cells", "peak_rss_mb"), values):
    a = vtkDoubleArray()
    a.SetName(name)
    a.InsertNextValue(v)
    self.GetOutput().AddColumn(a)
"""
mesh_probe = ProgrammableFilter(Input=source, OutputDataSetType="vtkTable", Script=PROBE)  # noqa: F405
lines_probe = ProgrammableFilter(Input=lines, OutputDataSetType="vtkTable", Script=PROBE)  # noqa: F405
per_rank = []
for r in range(ranks):
    out = sm.Fetch(lines, r)
    fd = out.GetFieldData()
    stage = fd.GetArray("StageSeconds")
    cells = sm.Fetch(mesh_probe, r).GetColumnByName("cells").GetValue(0)
    rss = sm.Fetch(lines_probe, r).GetColumnByName("peak_rss_mb").GetValue(0)
    per_rank.append({
        "rank": r,
        "mesh_cells": int(cells),
        "fit_seconds": round(stage.GetValue(0), 2),
        "curvature_seconds": round(stage.GetValue(1), 2),
        "tracing_seconds": round(stage.GetValue(2), 3),
        "strength_seconds": round(stage.GetValue(3), 3),
        "received_mb": round(fd.GetArray("ReceivedBytes").GetValue(0) / 2**20, 1),
        "peak_rss_mb": round(rss, 0),
        "polylines": out.GetNumberOfCells(),
    })
print(json.dumps({"ranks": ranks, "mesh": mesh, "wall_seconds": round(wall, 1), "per_rank": per_rank}))

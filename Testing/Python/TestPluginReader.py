# SPDX-License-Identifier: BSD-3-Clause
"""pvpython: the plugin's reader is offered for .ply and .off (File > Open lists it beside the stock
reader) and reads a PLY of triangle strips with its triangles, which the stock PLY reader drops.

    pvpython TestPluginReader.py PLUGIN WORK_DIR
"""
import os
import sys

from paraview.simple import LoadPlugin, PLYReader
from paraview import servermanager

plugin, work = sys.argv[1:3]
LoadPlugin(plugin, remote=False, ns=globals())
os.makedirs(work, exist_ok=True)
path = os.path.join(work, "strips.ply")
with open(path, "w") as f:
    f.write("ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
            "property float z\nelement tristrips 1\nproperty list int int vertex_indices\nend_header\n"
            "0 0 0\n1 0 0\n0 1 0\n0 0 1\n9 0 2 1 3 -1 1 2 3 0\n")

# Registered as a reader of .ply and .off (the hint File > Open reads).
prototype = servermanager.ProxyManager().SMProxyManager.GetPrototypeProxy("sources", "TriangleMeshReader")
factory = prototype.GetHints().FindNestedElementByName("ReaderFactory")
assert factory is not None and factory.GetAttribute("extensions") == "ply off"

ours = RidgeValleyMeshReader(FileName=path)  # noqa: F821 (from the plugin)
ours.UpdatePipeline()
info = ours.GetDataInformation()
assert (info.GetNumberOfPoints(), info.GetNumberOfCells()) == (4, 2), (info.GetNumberOfPoints(),
                                                                       info.GetNumberOfCells())
stock = PLYReader(FileNames=[path])
stock.UpdatePipeline()
print("stock PLY reader: %d cells; RidgeValley reader: %d points, %d strips"
      % (stock.GetDataInformation().GetNumberOfCells(), info.GetNumberOfPoints(), info.GetNumberOfCells()))
print("reader test OK")

# SPDX-License-Identifier: BSD-3-Clause
"""Example: ridge and valley lines of a mesh file with pvpython or pvbatch.

    pvpython example_lines_from_mesh.py PLUGIN MESH OUTPUT.vtp [THRESHOLD]

PLUGIN is build/lib/paraview-plugins/RidgeValley/RidgeValley.so (or set PV_PLUGIN_PATH and pass "-").
"""
import sys

from paraview.simple import LoadPlugin, OpenDataFile, SaveData
from paraview import servermanager

plugin, mesh_file, output = sys.argv[1:4]
threshold = float(sys.argv[4]) if len(sys.argv) > 4 else 0.5
if plugin != "-":
    LoadPlugin(plugin, remote=False, ns=globals())

# The plugin's reader for PLY (triangle strips too) and OFF, ParaView's for the other formats.
if mesh_file.lower().endswith((".ply", ".off")):
    mesh = RidgeValleyMeshReader(FileName=mesh_file)  # noqa: F821 (from the plugin)
else:
    mesh = OpenDataFile(mesh_file)
lines = RidgeValleyLines(Input=mesh, Threshold=threshold)  # noqa: F821 (from the plugin)
lines.SmoothingLevels = 0  # drop finest fit levels for smoother lines on noisy scans
SaveData(output, proxy=lines)

data = servermanager.Fetch(lines)
types = data.GetCellData().GetArray("FeatureType")
ridges = sum(1 for i in range(data.GetNumberOfCells()) if types.GetValue(i) == 1)
print("%s: %d ridge and %d valley polylines with strength >= %g written to %s"
      % (mesh_file, ridges, data.GetNumberOfCells() - ridges, threshold, output))

# SPDX-License-Identifier: BSD-3-Clause
"""pvpython: RidgeValleyLines on a mesh with a cell point id past the last point gives an error
message and an empty output, and the same pvpython process then computes lines on a good mesh.

Usage: pvpython TestBadInput.py PLUGIN_LIBRARY
"""
import sys

from paraview.simple import LoadPlugin, Sphere, Transform, TrivialProducer
from paraview import servermanager
from paraview.vtk import vtkPolyData, vtkPoints, vtkCellArray

LoadPlugin(sys.argv[1], remote=False, ns=globals())

# A tetrahedron's surface whose last triangle refers to point 9 of 4.
points = vtkPoints()
for p in ((0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)):
    points.InsertNextPoint(p)
cells = vtkCellArray()
for t in ((0, 2, 1), (0, 1, 3), (1, 2, 3), (0, 3, 9)):
    cells.InsertNextCell(3)
    for i in t:
        cells.InsertCellPoint(i)
bad = vtkPolyData()
bad.SetPoints(points)
bad.SetPolys(cells)
source = TrivialProducer()
source.GetClientSideObject().SetOutput(bad)

lines = RidgeValleyLines(Input=source)
lines.UpdatePipeline()
out = servermanager.Fetch(lines)
assert out.GetNumberOfPoints() == 0 and out.GetNumberOfCells() == 0, "output not empty"

# An ellipsoid, whose ridges lie on its principal planes.
ellipsoid = Transform(Input=Sphere(ThetaResolution=160, PhiResolution=80))
ellipsoid.Transform.Scale = [1.0, 0.7, 0.5]
good = RidgeValleyLines(Input=ellipsoid, Threshold=0.5)
good.UpdatePipeline()
assert servermanager.Fetch(good).GetNumberOfCells() > 0, "no lines on the ellipsoid"
print("bad id: empty output and still running")

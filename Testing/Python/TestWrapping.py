# SPDX-License-Identifier: BSD-3-Clause
"""Plain VTK Python (no plugin): the wrapped RidgeValley classes in a pipeline.

Run with /usr/bin/python3 or pvpython and PYTHONPATH holding the build's python3/dist-packages.
"""
import math

import vtkmodules.vtkCommonDataModel  # noqa: F401  (VTK's own classes first)
from ridgevalley import (vtkCSRBFImplicitFunction, vtkImplicitSurfaceSource,
                         vtkPolynomialImplicitFunction, vtkRidgeValleyLines)

surface = vtkPolynomialImplicitFunction()
surface.SetToDodecahedronLike()
source = vtkImplicitSurfaceSource()
source.SetImplicitFunction(surface)
source.SetSampleDimensions(50, 50, 50)
source.SetModelBounds(-1.15, 1.15, -1.15, 1.15, -1.15, 1.15)

lines = vtkRidgeValleyLines()
lines.SetInputConnection(source.GetOutputPort())
lines.SetThreshold(0.5)
lines.Update()
out = lines.GetOutput()
assert out.GetNumberOfCells() > 0, "no lines"
assert out.GetCellData().GetArray("Strength") is not None

# The fitted function from Python: value and derivatives in one call, and a round trip through the
# fit polydata.
fit = lines.GetFitter().GetImplicitFunction()
assert isinstance(fit, vtkCSRBFImplicitFunction)
jet = [0.0] * 35
fit.EvaluateDerivatives([1.0, 0.0, 0.0], 4, jet)
assert abs(jet[0]) < 1e-2 and jet[1] > 0, jet[:4]  # on the surface, gradient pointing outwards (+x)
again = vtkCSRBFImplicitFunction()
assert again.SetFitData(lines.GetFitter().GetOutput())
assert again.EvaluateFunction(0.3, 0.2, 0.1) == fit.EvaluateFunction(0.3, 0.2, 0.1)
assert fit.EvaluateFunction(0.0, 0.0, 0.0) < 0  # inside
print("wrapping OK: %d lines, F(1,0,0) = %g, |grad F| = %g"
      % (out.GetNumberOfCells(), jet[0], math.sqrt(sum(g * g for g in jet[1:4]))))

# From a file to numpy arrays (ridgevalley.lines), and a bad file as a Python exception.
import os  # noqa: E402
import tempfile  # noqa: E402

from vtkmodules.vtkIOPLY import vtkPLYWriter  # noqa: E402
from ridgevalley.lines import lines_from_file  # noqa: E402

work = tempfile.mkdtemp()
mesh_file = os.path.join(work, "fig5.ply")
writer = vtkPLYWriter()
writer.SetInputConnection(source.GetOutputPort())
writer.SetFileName(mesh_file)
writer.Write()
arrays = lines_from_file(mesh_file, Threshold=0.5)
m = len(arrays["feature_type"])
assert m == out.GetNumberOfCells(), (m, out.GetNumberOfCells())
assert arrays["offsets"].shape == (m + 1,) and arrays["offsets"][-1] == len(arrays["connectivity"])
assert arrays["points"].shape == (out.GetNumberOfPoints(), 3)
assert set(arrays["feature_type"]) <= {1, 2} and arrays["strength"].min() >= 0.5
assert arrays["curvature"].shape == (out.GetNumberOfPoints(),)
bad_file = os.path.join(work, "bad.off")
with open(bad_file, "w") as f:
    f.write("OFF\n4000000000 1 0\n")
try:
    lines_from_file(bad_file)
    raise AssertionError("no exception for a bad file")
except RuntimeError as error:
    assert "declares 4000000000 vertices" in str(error), str(error)
print("numpy lines: %d polylines" % m)

# SPDX-License-Identifier: BSD-3-Clause
"""pvpython: load the RidgeValley plugin and run the five proxies by their XML names.

Usage: pvpython TestPluginProxies.py PLUGIN_LIBRARY
"""
import sys

from paraview.simple import (GetActiveViewOrCreate, GetColorTransferFunction, LoadPlugin, Show,
                             Sphere, Transform)
from paraview import servermanager

# The proxies appear in this namespace under their XML names.
LoadPlugin(sys.argv[1], remote=False, ns=globals())

# An ellipsoid: its ridges lie on the principal planes.
sphere = Sphere(ThetaResolution=160, PhiResolution=80)
ellipsoid = Transform(Input=sphere)
ellipsoid.Transform.Scale = [1.0, 0.7, 0.5]

fit = CSRBFImplicitFitter(Input=ellipsoid)
curvature = ImplicitCurvature(Input=ellipsoid, Fit=fit)
extractor = RidgeValleyExtractor(Input=curvature)
strength = RidgeStrengthFilter(Input=extractor, Threshold=0.5)
strength.UpdatePipeline()

fit_data = servermanager.Fetch(fit)
assert fit_data.GetNumberOfPoints() > 0, "the fit has no centres"
assert fit_data.GetPointData().GetArray("Coefficient") is not None

curv = servermanager.Fetch(curvature)
for name in ("MaxCurvature", "MinCurvature", "MaxDirection", "MinDirection", "MaxCurvatureDerivative",
             "MinCurvatureDerivative", "ProjectionDistance", "IsValid", "Normals"):
    assert curv.GetPointData().GetArray(name) is not None, name
kmax = curv.GetPointData().GetArray("MaxCurvature").GetRange()
# ParaView's Sphere has radius 0.5: the ellipsoid is (0.5, 0.35, 0.25), k_max peaks at a / c^2 = 8.
assert 7.5 < kmax[1] < 8.5, kmax

lines = servermanager.Fetch(strength)
assert lines.GetNumberOfCells() > 0, "no lines"
assert lines.GetCellData().GetArray("Strength") is not None
assert lines.GetCellData().GetArray("FeatureType") is not None
assert lines.GetPointData().GetArray("Thickness") is not None

# The one-step filter gives the same kind of result, and a new threshold does not refit.
one = RidgeValleyLines(Input=ellipsoid, Threshold=0.5)
one.UpdatePipeline()
n_before = servermanager.Fetch(one).GetNumberOfCells()
assert n_before > 0
one.Threshold = 1000.0
one.UpdatePipeline()
assert servermanager.Fetch(one).GetNumberOfCells() == 0
# The lines' display defaults (Plugin/vtkRidgeValleyPluginSettings.cxx), without rendering: their
# own representation, 3 px wide, coloured by FeatureType through a categorical map whose legend
# says "ridge" and "valley"; the mesh's display keeps ParaView's defaults.
one.Threshold = 0.5
view = GetActiveViewOrCreate("RenderView")
mesh_display = Show(ellipsoid, view)
for source in (one, strength, extractor):
    display = Show(source, view)
    assert display.GetXMLName() == "RidgeValleyLinesRepresentation", display.GetXMLName()
    assert display.LineWidth == 3.0, display.LineWidth
    assert list(display.ColorArrayName) == ["CELLS", "FeatureType"], display.ColorArrayName
assert mesh_display.GetXMLName() == "GeometryRepresentation" and mesh_display.LineWidth == 1.0
lut = GetColorTransferFunction("FeatureType")
assert lut.InterpretValuesAsCategories == 1
assert list(lut.Annotations) == ["1", "ridge", "2", "valley"], lut.Annotations
assert len(lut.IndexedColors) == 6 and lut.IndexedColors[2] > lut.IndexedColors[0], lut.IndexedColors
print("RidgeValley proxies OK: %d centres, %d lines" % (fit_data.GetNumberOfPoints(), n_before))

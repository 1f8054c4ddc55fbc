# SPDX-License-Identifier: BSD-3-Clause
"""Run inside the ParaView GUI (paraview --script=...): apply RidgeValleyLines to a mesh and show it.

Environment: RIDGEVALLEY_GUI_MESH (input mesh), RIDGEVALLEY_GUI_OUT (output directory).
"""
import os

from paraview.simple import (GetActiveViewOrCreate, OpenDataFile, Render, ResetCamera, SaveScreenshot,
                             Show, ColorBy)

out = os.environ["RIDGEVALLEY_GUI_OUT"]
mesh = OpenDataFile(os.environ["RIDGEVALLEY_GUI_MESH"])
# The proxy comes from the plugin loaded with --plugins=RidgeValley.
from paraview.simple import RidgeValleyLines  # noqa: E402
lines = RidgeValleyLines(Input=mesh, Threshold=0.3)
view = GetActiveViewOrCreate("RenderView")
Show(mesh, view)
display = Show(lines, view)
ColorBy(display, ("CELLS", "FeatureType"))
display.LineWidth = 3.0
ResetCamera(view)
Render(view)
with open(os.path.join(out, "lines.txt"), "w") as f:
    f.write("%d\n" % lines.GetDataInformation().GetNumberOfCells())
SaveScreenshot(os.path.join(out, "view.png"), view, ImageResolution=[800, 800])

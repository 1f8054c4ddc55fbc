# SPDX-License-Identifier: BSD-3-Clause
"""Run inside the ParaView GUI (paraview --script=...): open a mesh, apply RidgeValleyLines and show
both as the GUI's Apply does, with ParaView's default display settings (nothing set here).

Environment: RIDGEVALLEY_GUI_MESH (input mesh), RIDGEVALLEY_GUI_OUT (output directory).
"""
import os

from paraview.simple import (GetActiveViewOrCreate, GetDisplayProperties, OpenDataFile, Render,
                             ResetCamera, SaveScreenshot, Show)

out = os.environ["RIDGEVALLEY_GUI_OUT"]
mesh = OpenDataFile(os.environ["RIDGEVALLEY_GUI_MESH"])
# The proxy comes from the plugin loaded with --plugins=RidgeValley.
from paraview.simple import RidgeValleyLines  # noqa: E402
lines = RidgeValleyLines(Input=mesh, Threshold=float(os.environ.get("RIDGEVALLEY_GUI_THRESHOLD", "0.3")))
view = GetActiveViewOrCreate("RenderView")
Show(mesh, view)
display = Show(lines, view)
ResetCamera(view)
Render(view)
with open(os.path.join(out, "lines.txt"), "w") as f:
    f.write("%d\n" % lines.GetDataInformation().GetNumberOfCells())
# What the defaults gave: the array the lines are coloured by, and whether the mesh is still shown.
with open(os.path.join(out, "display.txt"), "w") as f:
    f.write("%s %s %d\n" % (display.ColorArrayName[0], display.ColorArrayName[1],
                             GetDisplayProperties(mesh, view).Visibility))
SaveScreenshot(os.path.join(out, "view.png"), view, ImageResolution=[800, 800])

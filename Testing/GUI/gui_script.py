# SPDX-License-Identifier: BSD-3-Clause
"""Run inside the ParaView GUI (paraview --script=...): open a mesh, apply RidgeValleyLines and show
both as the GUI's Apply does, with ParaView's default display settings (nothing set here).

Environment: RIDGEVALLEY_GUI_MESH (input mesh), RIDGEVALLEY_GUI_OUT (output directory).
"""
import os

from paraview.simple import (GetActiveViewOrCreate, GetColorTransferFunction, GetDisplayProperties,
                             OpenDataFile, Render, ResetCamera, SaveScreenshot, Show)

out = os.environ["RIDGEVALLEY_GUI_OUT"]
mesh = OpenDataFile(os.environ["RIDGEVALLEY_GUI_MESH"])
# The proxy comes from the plugin loaded with --plugins=RidgeValley.
from paraview.simple import RidgeValleyLines  # noqa: E402
lines = RidgeValleyLines(Input=mesh)  # the filter's defaults too
view = GetActiveViewOrCreate("RenderView")
Show(mesh, view)
display = Show(lines, view)
# What Apply does after showing: the colour legends by the application's setting (default: shown
# for what is coloured, hidden otherwise).
from paraview.modules.vtkRemotingViews import vtkSMTransferFunctionManager  # noqa: E402
try:
    from paraview.modules.vtkRemotingSettings import vtkPVGeneralSettings  # noqa: E402
except ImportError:
    from paraview.modules.vtkRemotingViews import vtkPVGeneralSettings  # noqa: E402
legends = {vtkPVGeneralSettings.AUTOMATICALLY_SHOW_AND_HIDE_SCALAR_BARS:
           vtkSMTransferFunctionManager.HIDE_UNUSED_SCALAR_BARS |
           vtkSMTransferFunctionManager.SHOW_USED_SCALAR_BARS,
           vtkPVGeneralSettings.AUTOMATICALLY_HIDE_SCALAR_BARS:
           vtkSMTransferFunctionManager.HIDE_UNUSED_SCALAR_BARS}
mode = legends.get(vtkPVGeneralSettings.GetInstance().GetScalarBarMode(), 0)
vtkSMTransferFunctionManager().UpdateScalarBars(view.SMProxy, mode)
ResetCamera(view)
Render(view)
lut = GetColorTransferFunction("FeatureType")
from paraview.modules.vtkRemotingViews import vtkSMTransferFunctionProxy  # noqa: E402
from paraview import servermanager  # noqa: E402
bar = vtkSMTransferFunctionProxy.FindScalarBarRepresentation(lut.SMProxy, view.SMProxy)
bar = servermanager._getPyProxy(bar) if bar else None
with open(os.path.join(out, "lines.txt"), "w") as f:
    f.write("%d\n" % lines.GetDataInformation().GetNumberOfCells())
# What the defaults gave: the array the lines are coloured by, whether the mesh is still shown, the
# lines' display and width, and the colour map's categories and legend.
with open(os.path.join(out, "display.txt"), "w") as f:
    f.write("%s %s %d %s %g %d %s %s %s\n" % (
        display.ColorArrayName[0], display.ColorArrayName[1],
        GetDisplayProperties(mesh, view).Visibility, display.GetXMLName(), display.LineWidth,
        lut.InterpretValuesAsCategories, ",".join(lut.Annotations),
        bar.Visibility if bar else "no-legend", bar.Title if bar else "-"))
SaveScreenshot(os.path.join(out, "view.png"), view, ImageResolution=[800, 800])

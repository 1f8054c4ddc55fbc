# SPDX-License-Identifier: BSD-3-Clause
"""From a mesh file to numpy arrays of its ridge and valley lines (VTK Python, no ParaView).

    from ridgevalley.lines import lines_from_file
    lines = lines_from_file("scan.ply", Threshold=1.0)
    lines["points"]        # (n, 3) float64: the line points
    lines["offsets"]       # (m + 1,) int64: polyline i is connectivity[offsets[i]:offsets[i + 1]]
    lines["connectivity"]  # int64 point ids
    lines["feature_type"]  # (m,) 1 ridge, 2 valley
    lines["strength"]      # (m,) T = integral of |k| ds of the polyline's line
    lines["line_id"]       # (m,) the connected line each polyline belongs to
    lines["curvature"]     # (n,) k_max on ridges, k_min on valleys

Keyword arguments are vtkRidgeValleyLines settings by name (Threshold, NoiseAdaptation,
SmoothingLevels, ...); the defaults are the filter's. A file that cannot be read or used raises
RuntimeError with the filters' message.
"""
import numpy
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.util.vtkConstants import VTK_STRING

from .RidgeValleyFilters import vtkRidgeValleyLines, vtkTriangleMeshReader


def line_arrays(polydata):
    """The arrays above from the output of vtkRidgeValleyLines (empty arrays if it has no lines)."""
    if polydata.GetNumberOfLines() == 0:
        empty = numpy.zeros(0)
        return {"points": numpy.zeros((0, 3)), "offsets": numpy.zeros(1, dtype="int64"),
                "connectivity": numpy.zeros(0, dtype="int64"), "feature_type": empty.astype("int32"),
                "strength": empty, "line_id": empty.astype("int32"), "curvature": empty}
    cells = polydata.GetLines()

    def cell_array(name):
        return vtk_to_numpy(polydata.GetCellData().GetArray(name)).copy()

    return {
        "points": vtk_to_numpy(polydata.GetPoints().GetData()).astype("float64"),
        "offsets": vtk_to_numpy(cells.GetOffsetsArray()).astype("int64"),
        "connectivity": vtk_to_numpy(cells.GetConnectivityArray()).astype("int64"),
        "feature_type": cell_array("FeatureType"),
        "strength": cell_array("Strength"),
        "line_id": cell_array("LineId"),
        "curvature": vtk_to_numpy(polydata.GetPointData().GetArray("Curvature")).copy(),
    }


def lines_from_file(path, **settings):
    """Reads `path` (.ply .obj .stl .vtp .vtk .off), runs vtkRidgeValleyLines, returns line_arrays."""
    reader = vtkTriangleMeshReader()
    reader.SetFileName(path)
    lines = vtkRidgeValleyLines()
    lines.SetInputConnection(reader.GetOutputPort())
    for name, value in settings.items():
        setter = getattr(lines, "Set" + name, None)
        if setter is None:
            raise TypeError("vtkRidgeValleyLines has no setting %r" % name)
        setter(value)
    errors = []

    @calldata_type(VTK_STRING)
    def keep(caller, event, message):
        text = str(message).strip().splitlines()
        errors.append(text[-1].split("): ", 1)[-1] if text else "error")

    reader.AddObserver("ErrorEvent", keep)
    reader.Update()
    if errors:
        raise RuntimeError(errors[0])
    for algorithm in (lines, lines.GetFitter(), lines.GetCurvature(), lines.GetExtractor(),
                      lines.GetStrengthFilter()):
        algorithm.AddObserver("ErrorEvent", keep)
    lines.Update()
    if errors:
        raise RuntimeError(errors[0])
    return line_arrays(lines.GetOutput())

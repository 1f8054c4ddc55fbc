// SPDX-License-Identifier: BSD-3-Clause
// Rendering of a mesh with its ridge (blue) and valley (red) lines, as in the paper's figures.
#ifndef rvRender_h
#define rvRender_h

#include <string>

class vtkPolyData;

namespace rvapp
{
/// True if an X display is named (DISPLAY set), which rendering needs; NoDisplayReason says so.
bool HasDisplay();
extern const char* const NoDisplayReason;

/**
 * Writes a PNG of the grey mesh with the lines as tubes (blue ridges, red valleys, radius from the
 * Thickness array), seen from FrontView's direction turned by (azimuth, elevation) in degrees. Needs an X display (use xvfb-run).
 * Returns false with `error` set on failure.
 */
/// The view of a mesh's "front": `front` (unit, from the centre towards the camera) along the axis
/// of least spread of its points, on the side that holds more line length; `up` along the axis of
/// largest spread.
void FrontView(vtkPolyData* mesh, vtkPolyData* lines, double front[3], double up[3]);

bool RenderLines(vtkPolyData* mesh, vtkPolyData* lines, const std::string& png, int size,
  double azimuth, double elevation, std::string& error);
}

#endif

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
 * Thickness array), from direction (azimuth, elevation) in degrees. Needs an X display (use xvfb-run).
 * Returns false with `error` set on failure.
 */
bool RenderLines(vtkPolyData* mesh, vtkPolyData* lines, const std::string& png, int size,
  double azimuth, double elevation, std::string& error);
}

#endif

// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkAnalyticSurfaceMeshes
 * @brief   triangle meshes of the analytic test surfaces, projected onto them or as marching cubes left them
 *
 * Meshes for RidgeValley's accuracy checks of a vtkAnalyticSurfaceFunction:
 * - GRID: flying edges on a regular grid over GetSurfaceBounds() (the marching-cubes pattern of a
 *   scanner's or a CT's iso-surface);
 * - DECIMATED: a flying-edges mesh with three times the vertices reduced by quadric decimation
 *   (irregular triangles of varying size and shape, like a remeshed scan).
 * In both, every vertex is then moved onto F = 0 by Newton steps with the exact gradient (to 1e-13).
 * - MARCHING_CUBES: the GRID mesh with its vertices left where flying edges put them (linear
 *   interpolation of F along the grid edges: off the surface by O(h^2), a pattern that repeats with
 *   the grid, as in an iso-surface of a CT volume).
 * The vertex count is about the requested one (the grid size is calibrated on a coarse grid). Noise:
 * vtkImplicitSurfaceSource::AddNoise.
 */
#ifndef vtkAnalyticSurfaceMeshes_h
#define vtkAnalyticSurfaceMeshes_h

#include "RidgeValleyFiltersModule.h" // for export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for return type

class vtkAnalyticSurfaceFunction;
class vtkPolyData;

class RIDGEVALLEYFILTERS_EXPORT vtkAnalyticSurfaceMeshes : public vtkObject
{
public:
  static vtkAnalyticSurfaceMeshes* New();
  vtkTypeMacro(vtkAnalyticSurfaceMeshes, vtkObject);

  enum Triangulation
  {
    GRID = 0,
    DECIMATED = 1,
    MARCHING_CUBES = 2
  };
  static const char* GetTriangulationName(int triangulation);

  /// A mesh of about `vertices` vertices of f = 0 (at least a 16^3 grid), every vertex on it except
  /// with MARCHING_CUBES.
  static vtkSmartPointer<vtkPolyData> MakeMesh(
    vtkAnalyticSurfaceFunction* f, double vertices, int triangulation);

protected:
  vtkAnalyticSurfaceMeshes() = default;
  ~vtkAnalyticSurfaceMeshes() override = default;

private:
  vtkAnalyticSurfaceMeshes(const vtkAnalyticSurfaceMeshes&) = delete;
  void operator=(const vtkAnalyticSurfaceMeshes&) = delete;
};

#endif

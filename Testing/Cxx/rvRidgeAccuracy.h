// The project's accuracy check for ridge lines: reference lines from exact derivatives, comparison.
#ifndef rvRidgeAccuracy_h
#define rvRidgeAccuracy_h

#include "rvLineComparison.h"

#include "vtkSmartPointer.h"

class vtkPolyData;
class vtkImplicitFunction;

namespace rvtest
{
/// Segments of the lines of one FeatureType (1 ridge, 2 valley) whose Strength is >= minStrength
/// (no Strength array: all).
rv::SegmentSet Segments(vtkPolyData* lines, int type, double minStrength = 0.0);

/**
 * Reference ridge/valley lines of an analytic surface: a fine polygonisation (n^3 grid) whose vertices
 * are projected onto the surface and evaluated with the exact derivatives of `f` (4th order), traced
 * with the analytic second-derivative test (the paper's Fig. 5 left), strengths attached.
 */
vtkSmartPointer<vtkPolyData> ReferenceLines(vtkImplicitFunction* f, const double bounds[6], int n);

/// Bounding-box diagonal of a mesh.
double Diagonal(vtkPolyData* mesh);

/// Prints and returns the comparison of one class.
rv::LineComparison CompareClass(vtkPolyData* detected, vtkPolyData* reference, int type,
  double tolerance, double minStrength, const char* label);
} // namespace rvtest

#endif

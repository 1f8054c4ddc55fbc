// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkRidgeValleyAccuracy
 * @brief   RidgeValley's accuracy check: reference lines from exact derivatives, and line comparison
 *
 * ComputeReferenceLines() traces the ridge/valley lines of an analytic surface independently of any
 * fit: the vertices of a (fine) mesh of the surface are projected onto it and evaluated with the exact
 * derivatives of a vtkDifferentiableImplicitFunction up to 4th order, and the lines are traced with the
 * analytic second-derivative test (the paper's Fig. 5 left), without gap bridging, strengths attached.
 *
 * Compare() measures detected lines against reference lines of one class: precision = fraction of the
 * detected length within `tolerance` of the reference, recall = fraction of the reference length within
 * `tolerance` of the detection, and the mean distance of the matched detected length, considering only
 * lines above a strength threshold on each side (see rvLineComparison.h).
 *
 * CompareCurvatureFields() measures the curvature arrays of a vtkImplicitCurvature output against the
 * exact values of the surface at the projections of its points onto the surface: for k_max, k_min,
 * e_max and e_min the median absolute error over the points divided by the median exact magnitude
 * (the signs of e are aligned through the exact principal directions), and the fraction of points
 * where e has the wrong sign. Points that are invalid in either are left out.
 */
#ifndef vtkRidgeValleyAccuracy_h
#define vtkRidgeValleyAccuracy_h

#include "RidgeValleyFiltersModule.h" // for export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for return type

class vtkDifferentiableImplicitFunction;
class vtkPolyData;

class RIDGEVALLEYFILTERS_EXPORT vtkRidgeValleyAccuracy : public vtkObject
{
public:
  static vtkRidgeValleyAccuracy* New();
  vtkTypeMacro(vtkRidgeValleyAccuracy, vtkObject);

  /// Reference lines of the surface f = 0 traced on `mesh` (a mesh of that surface).
  static vtkSmartPointer<vtkPolyData> ComputeReferenceLines(
    vtkDifferentiableImplicitFunction* f, vtkPolyData* mesh);

  /**
   * Compares the lines of FeatureType `type` (1 ridge, 2 valley) with Strength >= minDetected
   * (detected) and >= minReference (reference). result: precision, recall, mean distance, detected
   * length, reference length. Different thresholds give a hysteresis when comparing salient lines:
   * a salient line should be matched by a line that is at least somewhat strong on the other side.
   */
  static void Compare(vtkPolyData* detected, vtkPolyData* reference, int type, double tolerance,
    double minDetected, double minReference, double result[5]);

  /// Relative errors of fitted curvature fields (see the class description).
  struct FieldErrors
  {
    double KMax = 0, KMin = 0;              ///< median |k - k_exact| / median |k_exact|
    double EMax = 0, EMin = 0;              ///< median |e - e_exact| / median |e_exact|
    double MedianEMax = 0, MedianEMin = 0;  ///< median |e_exact|
    double WrongSignEMax = 0, WrongSignEMin = 0; ///< fraction of points where sign(e) is wrong
    vtkIdType ComparedPoints = 0;
  };
  static FieldErrors CompareCurvatureFields(
    vtkDifferentiableImplicitFunction* f, vtkPolyData* curvature);

  /// Length of the bounding-box diagonal of a dataset's points.
  static double Diagonal(vtkPolyData* data);

protected:
  vtkRidgeValleyAccuracy() = default;
  ~vtkRidgeValleyAccuracy() override = default;

private:
  vtkRidgeValleyAccuracy(const vtkRidgeValleyAccuracy&) = delete;
  void operator=(const vtkRidgeValleyAccuracy&) = delete;
};

#endif

// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkRidgeStrengthFilter
 * @brief   strength of every ridge/valley line, thresholding, and thickness for rendering
 *
 * Stage 4 of RidgeValley (Ohtake, Belyaev & Seidel 2004, Section 3, "Thresholding" and "Thickness
 * adjustment"). Input: the polylines of vtkRidgeValleyExtractor with the point array Curvature and the
 * cell array FeatureType.
 *
 * A *line* is a connected component of polylines of one class: polylines meeting at a triple junction
 * (which share the junction point) form one line, so a Y-shaped crest counts as a whole. Its strength
 * is formula (5) summed over its polylines,
 *
 * \f[ T = \sum_i \frac{|k(p_i)| + |k(p_{i+1})|}{2} \|p_i - p_{i+1}\| \approx \int |k|\, ds \f]
 *
 * with k = k_max for ridges and k_min for valleys. T is dimensionless (curvature times length), hence
 * independent of the mesh's scale. Lines with T < Threshold (default 0: keep all) are dropped.
 *
 * Output: the kept polylines with cell arrays Strength (T of the polyline's line), LineId (0..m-1,
 * one per kept line) and FeatureType (the active cell scalars: ParaView colours by it on Apply), and point arrays passed from the input plus Thickness:
 * ThicknessScale * min(|k| / mean |k|, 4) * (mean segment length), mean values over the kept lines, so
 * that a segment's thickness interpolates its ends' and is proportional to the mean of their curvatures
 * with one coefficient for all segments, up to four times the mean (|k| at a sharp crease is as large as
 * the fit is tight, and would draw tubes wider than the part). At a triple junction the curvature is the mean of the three
 * crossings' (the extractor's), and each incident segment gets its own thickness from it.
 *
 * Errors (empty output): a Threshold that is not a number (NaN: the clamp of SetThreshold passes it);
 * lines without the point array Curvature.
 *
 * @sa vtkRidgeValleyExtractor vtkRidgeValleyLines
 */
#ifndef vtkRidgeStrengthFilter_h
#define vtkRidgeStrengthFilter_h

#include "RidgeValleyFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class vtkMultiProcessController;

class RIDGEVALLEYFILTERS_EXPORT vtkRidgeStrengthFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkRidgeStrengthFilter* New();
  vtkTypeMacro(vtkRidgeStrengthFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Lines with strength T below this are dropped (default 0).
  vtkSetClampMacro(Threshold, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Threshold, double);
  ///@}

  ///@{
  /// Mean thickness in units of the mean segment length (default 0.5).
  vtkSetClampMacro(ThicknessScale, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ThicknessScale, double);
  ///@}

  /// Lines (connected components) before and after thresholding in the last update.
  vtkGetMacro(NumberOfLines, vtkIdType);
  vtkGetMacro(NumberOfKeptLines, vtkIdType);

  ///@{
  /**
   * The controller of a distributed run (default: vtkMultiProcessController::GetGlobalController()).
   * With more than one process each connected line must be whole on one process (as
   * vtkRidgeValleyExtractor delivers them): strengths stay per line, LineId is numbered across
   * processes (rank r's ids follow those of ranks < r) and the thickness uses the means over all
   * processes, so the union of the outputs equals a serial run. Every process must execute the filter.
   */
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

protected:
  vtkRidgeStrengthFilter();
  ~vtkRidgeStrengthFilter() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// RequestData's work, which RequestData runs under vtkRidgeValleyGuard.
  int Process(vtkInformation*, vtkInformationVector**, vtkInformationVector*);

  double Threshold = 0.0;
  double ThicknessScale = 0.5;
  vtkIdType NumberOfLines = 0;
  vtkIdType NumberOfKeptLines = 0;

  vtkMultiProcessController* Controller = nullptr;

private:
  vtkRidgeStrengthFilter(const vtkRidgeStrengthFilter&) = delete;
  void operator=(const vtkRidgeStrengthFilter&) = delete;
};

#endif

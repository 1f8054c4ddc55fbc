// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkImplicitCurvature
 * @brief   curvatures, principal directions and curvature derivatives of an implicit surface at mesh
 *          vertices
 *
 * Stage 2 of RidgeValley (Ohtake, Belyaev & Seidel 2004, Section 2, "Estimating curvatures and their
 * derivatives"). Every vertex v of the input mesh (port 0) is projected onto F = 0 by Newton steps
 * (formula (1))
 *
 * \f[ v_{k+1} = v_k - F(v_k) \nabla F(v_k) / \|\nabla F(v_k)\|^2 \quad\text{until}\quad
 *     |F| / \|\nabla F\| < \varepsilon / d \f]
 *
 * where the threshold is measured in the paper's normalised frame (bounding-cube diagonal
 * d = 20 sqrt 3); in the input's units it is Precision * D / d^2 with D the mesh's bounding-cube
 * diagonal. Steps are clamped to 1 % of D; a vertex that moves farther than MaximumProjectionDistance * D,
 * hits MaximumIterations or meets a vanishing gradient is marked invalid.
 *
 * At the projection v̂, from F's derivatives: the unit normal n = grad F / |grad F|, the principal
 * curvatures k_max >= k_min and directions t_max, t_min = n x t_max, and
 *
 * \f[ e = \partial k / \partial t = (F_{ijl} t^i t^j t^l - 3 k F_{ij} t^i n^j) / \|\nabla F\| \f]
 *
 * for both pairs (see rvCurvature.h for the derivation). **Sign convention**: n is the outward normal
 * (F < 0 inside, VTK's convention), and curvature is positive where the surface is convex. The
 * paper prints formula (2) with +3k, which corresponds to the inward normal; with the outward normal the
 * sign of that term is minus (a sign error there would select curvature minima as ridges).
 *
 * The implicit function: input port 1 (optional) takes the fit polydata of vtkCSRBFImplicitFitter (so
 * the ParaView pipeline is Mesh -> Fit -> Curvature with the fit as second input); otherwise
 * SetImplicitFunction() gives any vtkImplicitFunction. A vtkDifferentiableImplicitFunction
 * (vtkCSRBFImplicitFunction, vtkPolynomialImplicitFunction) is differentiated analytically; any other
 * function falls back to central differences of its gradient with step FiniteDifferenceStep * D.
 * EvaluationLevel > 0 evaluates a CS-RBF fit's coarser F_k (the paper's Section 4 smoothing).
 *
 * Output: the input mesh (points unchanged unless ProjectPoints is on) with point arrays
 * - Normals (3): unit outward normal at v̂;
 * - MaxCurvature, MinCurvature: k_max >= k_min (1/length, input units);
 * - MaxDirection, MinDirection (3): unit t_max, t_min (sign arbitrary; e follows it);
 * - MaxCurvatureDerivative, MinCurvatureDerivative: e_max = dk_max/dt_max, e_min = dk_min/dt_min;
 * - ProjectionDistance: |v̂ - v|;
 * - IsValid (unsigned char 0/1): projection converged and principal directions defined;
 * - with ComputeSecondDerivatives: MaxCurvatureSecondDerivative, MinCurvatureSecondDerivative, the exact
 *   de/dt along the same directions (needs 4th derivatives; the paper's Fig. 5 left).
 * Values that could not be computed are NaN and IsValid is 0. A single summary warning reports the
 * number of vertices that failed (never one per vertex).
 *
 * Errors (empty output): no input points; no implicit function; an unusable fit on port 1.
 *
 * @warning Threaded with vtkSMPTools; the implicit function is evaluated from several threads (as VTK's
 * own vtkImplicitFunction array evaluation does), so it must be re-entrant.
 * @sa vtkCSRBFImplicitFitter vtkRidgeValleyExtractor
 */
#ifndef vtkImplicitCurvature_h
#define vtkImplicitCurvature_h

#include "RidgeValleyFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class vtkMultiProcessController;

class vtkCSRBFImplicitFunction;
class vtkImplicitFunction;

#include <cstdint> // for the private helpers
#include <vector>  // for the private helpers

namespace rv
{
struct SurfacePointParameters;
}

class RIDGEVALLEYFILTERS_EXPORT vtkImplicitCurvature : public vtkPolyDataAlgorithm
{
public:
  static vtkImplicitCurvature* New();
  vtkTypeMacro(vtkImplicitCurvature, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The implicit surface, used when input port 1 is not connected.
  virtual void SetImplicitFunction(vtkImplicitFunction*);
  vtkGetObjectMacro(ImplicitFunction, vtkImplicitFunction);
  ///@}

  /// Connects the fit polydata of vtkCSRBFImplicitFitter (input port 1).
  void SetFitConnection(vtkAlgorithmOutput* fit) { this->SetInputConnection(1, fit); }

  ///@{
  /// Evaluate a CS-RBF fit's F_k, levels 1..k only (0, default: all levels / the function's own).
  vtkSetClampMacro(EvaluationLevel, int, 0, 20);
  vtkGetMacro(EvaluationLevel, int);
  ///@}

  ///@{
  /// epsilon of the projection's stopping rule |F|/|grad F| < epsilon/d (default 1e-4, the paper's).
  vtkSetClampMacro(Precision, double, 1e-12, 1.0);
  vtkGetMacro(Precision, double);
  ///@}

  ///@{
  /// Newton iteration cap per vertex (default 20).
  vtkSetClampMacro(MaximumIterations, int, 1, 1000);
  vtkGetMacro(MaximumIterations, int);
  ///@}

  ///@{
  /// Projections moving a vertex farther than this fraction of the bounding-cube diagonal are failures
  /// (default 0.05).
  vtkSetClampMacro(MaximumProjectionDistance, double, 1e-6, 10.0);
  vtkGetMacro(MaximumProjectionDistance, double);
  ///@}

  ///@{
  /// Move the output points onto the surface (default off: the mesh keeps its points).
  vtkSetMacro(ProjectPoints, bool);
  vtkGetMacro(ProjectPoints, bool);
  vtkBooleanMacro(ProjectPoints, bool);
  ///@}

  ///@{
  /// Also output the exact de/dt arrays (default on, with SecondDerivativesAtCrossingsOnly: what the
  /// extractor's default derivative test reads; needs 4th derivatives).
  vtkSetMacro(ComputeSecondDerivatives, bool);
  vtkGetMacro(ComputeSecondDerivatives, bool);
  vtkBooleanMacro(ComputeSecondDerivatives, bool);
  ///@}

  ///@{
  /**
   * With ComputeSecondDerivatives, compute de/dt only where the analytic test of
   * vtkRidgeValleyExtractor reads it (default on): at both vertices of every mesh edge whose ends
   * are both ridge-dominated (k_max > |k_min|) or both valley-dominated and whose e changes sign
   * along it (after the extractor's flip of t at the second end). Elsewhere the two arrays hold NaN.
   * The other arrays are those of a run without second derivatives; the de/dt values are bitwise
   * those of a full run. The 4th-derivative evaluations are the expensive part, and only a fraction of
   * the vertices lie on such edges.
   */
  vtkSetMacro(SecondDerivativesAtCrossingsOnly, bool);
  vtkGetMacro(SecondDerivativesAtCrossingsOnly, bool);
  vtkBooleanMacro(SecondDerivativesAtCrossingsOnly, bool);
  ///@}

  ///@{
  /**
   * With ComputeSecondDerivatives on a CS-RBF fit: take F's 4th derivatives (what de/dt needs) from
   * central differences of exact 3rd derivatives at x +- h e_d, h = sigma_k / 10^4 of the evaluated
   * level k (rv::DifferenceFourth; the lower orders stay exact), instead of the exact 4th-order
   * evaluation (default on). The error is O(h), not O(h^2): the C^4 kernel's 5th derivatives jump
   * at its centres; on a 60^3 Fig. 5 fit de/dt is within 3.5e-6 (k_max) and 7.7e-5 (k_min) of the
   * largest |de/dt|, with no sign change (TestImplicitCurvature). Six 3rd-order evaluations cost less
   * than one 4th-order one (generic per-centre kernel tensors).
   */
  vtkSetMacro(DifferencedFourthDerivatives, bool);
  vtkGetMacro(DifferencedFourthDerivatives, bool);
  vtkBooleanMacro(DifferencedFourthDerivatives, bool);
  ///@}

  /// Vertices whose de/dt the last update computed (all with ComputeSecondDerivatives alone).
  vtkGetMacro(NumberOfSecondDerivativePoints, vtkIdType);

  ///@{
  /**
   * Sample the coarse levels of a CS-RBF fit (default off: every level at every point): each coarse
   * level is evaluated to 4th order once per cell of a grid of spacing = its support radius / 24 and
   * Taylor-expanded to the points in the cell (rv::SampledLevels). Faster, but the expansions of
   * neighbouring cells disagree slightly across the cell faces, and those steps enter the third
   * derivatives: e is then noisier than the fit itself (see Documentation/accuracy.md).
   */
  vtkSetMacro(SampleCoarseLevels, bool);
  vtkGetMacro(SampleCoarseLevels, bool);
  vtkBooleanMacro(SampleCoarseLevels, bool);
  ///@}

  ///@{
  /// Step of the finite-difference fallback, as a fraction of the bounding-cube diagonal (default 1e-3).
  vtkSetClampMacro(FiniteDifferenceStep, double, 1e-8, 0.1);
  vtkGetMacro(FiniteDifferenceStep, double);
  ///@}

  ///@{
  /// Vertices of the last update whose projection failed or whose directions are undefined.
  vtkGetMacro(NumberOfInvalidPoints, vtkIdType);
  ///@}

  vtkMTimeType GetMTime() override;

  ///@{
  /**
   * The controller of a distributed run: ParaView's (pvbatch, pvserver under MPI), by default
   * vtkMultiProcessController::GetGlobalController(). With more than one process the input is one
   * piece of a partitioned mesh and an empty piece gives an empty output without an error; every process must then execute the filter (as ParaView
   * does), including those with an empty piece. Set nullptr to process the local data alone.
   */
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

protected:
  vtkImplicitCurvature();
  ~vtkImplicitCurvature() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// RequestData's work, which RequestData runs under vtkRidgeValleyGuard.
  int Process(vtkInformation*, vtkInformationVector**, vtkInformationVector*);

  vtkImplicitFunction* ImplicitFunction = nullptr;
  int EvaluationLevel = 0;
  double Precision = 1e-4;
  int MaximumIterations = 20;
  double MaximumProjectionDistance = 0.05;
  bool ProjectPoints = false;
  bool ComputeSecondDerivatives = true;
  bool SecondDerivativesAtCrossingsOnly = true;
  bool DifferencedFourthDerivatives = true;
  vtkIdType NumberOfSecondDerivativePoints = 0;
  bool SampleCoarseLevels = false;
  double FiniteDifferenceStep = 1e-3;
  vtkIdType NumberOfInvalidPoints = 0;

  vtkMultiProcessController* Controller = nullptr;

private:
  vtkImplicitCurvature(const vtkImplicitCurvature&) = delete;
  void operator=(const vtkImplicitCurvature&) = delete;

  /// The fit of port 1 as a function, rebuilt only when that input changes.
  vtkCSRBFImplicitFunction* FitFunction;
  vtkMTimeType FitFunctionBuildTime = 0;

  struct SurfaceEvaluator;
  /// The fit on port 1 (fitData), else the function set; nullptr, with the error reported, if none.
  vtkImplicitFunction* ResolveFunction(vtkPolyData* fitData);
  /// How F is differentiated (D: the diagonal of the points' bounding cube).
  void MakeEvaluator(vtkImplicitFunction* function, const std::vector<double>& points, double D,
    SurfaceEvaluator& evaluator);
  rv::SurfacePointParameters ProjectionParameters(double D, bool analytic) const;
  struct OutputArrays;
  /// The vertices whose de/dt the extractor reads (SecondDerivativesAtCrossingsOnly), in the
  /// visiting order `visit` (one entry per vertex).
  std::vector<std::uint32_t> CrossingVertices(const OutputArrays& arrays,
    const std::vector<double>& points, const std::vector<std::int64_t>& triangles,
    const std::vector<unsigned char>& failure, const std::uint32_t* visit) const;
  /// The first pass over every vertex, in the order `visit` (false when aborted).
  bool EvaluateVertices(const SurfaceEvaluator& evaluator, const rv::SurfacePointParameters& pass,
    const std::vector<double>& points, const std::uint32_t* visit, OutputArrays& arrays,
    std::vector<unsigned char>& failure);
  /// de/dt (4th order) at the given vertices only (false when aborted).
  bool EvaluateSecondDerivatives(const SurfaceEvaluator& evaluator,
    const rv::SurfacePointParameters& params, const std::vector<double>& points,
    const std::vector<std::uint32_t>& vertices, OutputArrays& arrays);
  /// The one summary warning of the invalid vertices by cause; sets NumberOfInvalidPoints.
  void ReportInvalidPoints(const std::vector<unsigned char>& failure);
};

#endif

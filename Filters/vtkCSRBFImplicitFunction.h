// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCSRBFImplicitFunction
 * @brief   multi-level compactly supported RBF implicit surface, with analytic derivatives to 4th order
 *
 * The function fitted by vtkCSRBFImplicitFitter (Ohtake, Belyaev & Seidel, "Ridge-Valley Lines on Meshes
 * via Implicit Surface Fitting", SIGGRAPH 2004, Section 2; Ohtake, Belyaev & Seidel, "A multi-scale
 * approach to 3D scattered data interpolation with compactly supported basis functions", SMI 2003):
 *
 * \f[ F(x) = 1 + \sum_{k=1}^{n} \Big( \frac{\sum_{i \in P_k} g_i(x)\,\phi_i(x)}{\delta + \sum_{j \in P_k}
 *       \phi_j(x)} + \sum_{i \in P_k} \lambda_i \phi_i(x) \Big), \quad g_i(x) = s\, n_i \cdot (x - c_i),
 *       \quad \phi_i(x) = \psi(\|x - c_i\| / \sigma_k) \f]
 *
 * a partition-of-unity blend of local linear approximations plus CS-RBFs per level, with psi Wendland's
 * C^4 function psi_{3,2} normalised to psi(0) = 1, centres c_i with unit normals n_i and coefficients
 * lambda_i per level k, support radius sigma_k, blend floor delta (0.01: keeps F C^4 where a level's
 * support ends), and gradient scale s = 20 / (edge of the
 * input's bounding cube), which makes F equal to the paper's function in its normalised frame (bounding
 * cube diagonal 20 sqrt 3) while it is evaluated in the input's own coordinates.
 *
 * Sign convention (VTK's): F < 0 inside, F > 0 outside, the gradient points outwards; F = 1 far from the
 * data, where the gradient is zero.
 *
 * The function is built from the fit polydata (SetFitData), the format vtkCSRBFImplicitFitter writes:
 * points = centres of all levels (double precision), point arrays Normals, Coefficient, SupportRadius,
 * Level, field data CSRBFBaseValue, CSRBFGradientScale, CSRBFBlendFloor, CSRBFKernel ("WendlandC4"),
 * CSRBFFormatVersion.
 * A .vtp written with double precision and read back reproduces the fitter's F bit for bit (tested).
 * The fitter's output carries the fitter's function under the information key FITTED_FUNCTION():
 * SetFitData() of that very polydata, unmodified since, shares the function's model instead of
 * rebuilding it.
 *
 * SetEvaluationLevel(k) evaluates F_k (levels 1..k only) without refitting: the coarser, smoother
 * surfaces of the paper's Section 4. 0 (default) means all levels.
 *
 * @warning Evaluation is read-only and re-entrant (thread-safe).
 * @sa vtkCSRBFImplicitFitter vtkDifferentiableImplicitFunction vtkImplicitCurvature
 */
#ifndef vtkCSRBFImplicitFunction_h
#define vtkCSRBFImplicitFunction_h

#include "RidgeValleyFiltersModule.h" // for export macro
#include "vtkDifferentiableImplicitFunction.h"
#include "vtkSmartPointer.h" // for return type

#include <memory> // for std::shared_ptr

class vtkInformationObjectBaseKey;
class vtkPolyData;
namespace rv
{
class CSRBFModel;
}

class RIDGEVALLEYFILTERS_EXPORT vtkCSRBFImplicitFunction : public vtkDifferentiableImplicitFunction
{
public:
  static vtkCSRBFImplicitFunction* New();
  vtkTypeMacro(vtkCSRBFImplicitFunction, vtkDifferentiableImplicitFunction);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Builds the function from a fit polydata (see the class description). Returns false, with a
   * vtkErrorMacro naming the problem, when the polydata is not a valid fit; the function is then empty
   * (F = 1 everywhere). A null polydata empties the function silently.
   */
  bool SetFitData(vtkPolyData* fit);

  /**
   * Key of a fit polydata's information: the vtkCSRBFImplicitFunction that polydata defines, set by
   * vtkCSRBFImplicitFitter on its output. SetFitData() shares that function's model while the polydata
   * is the very object the model was made for and its modification time is unchanged.
   */
  static vtkInformationObjectBaseKey* FITTED_FUNCTION();

  /// The fit polydata of a model (the format SetFitData reads).
  static vtkSmartPointer<vtkPolyData> CreateFitData(const rv::CSRBFModel& model);

  ///@{
  /// Number of fitted levels n, and of centres over all levels.
  int GetNumberOfLevels() const;
  vtkIdType GetNumberOfCenters() const;
  ///@}

  ///@{
  /**
   * Evaluate F_k, the sum of levels 1..k only (the paper's Section 4 smoothing). 0, the default, and
   * values above the number of levels mean all levels.
   */
  vtkSetClampMacro(EvaluationLevel, int, 0, VTK_INT_MAX);
  vtkGetMacro(EvaluationLevel, int);
  ///@}

  /// Level actually evaluated (1..n), or 0 for an empty function.
  int GetEffectiveEvaluationLevel() const;

  /// Support radius of a level (1-based) in input units, 0 if out of range.
  double GetLevelSupportRadius(int level) const;

  using vtkDifferentiableImplicitFunction::EvaluateFunction;
  using vtkDifferentiableImplicitFunction::EvaluateGradient;
  double EvaluateFunction(double x[3]) override;
  int GetMaximumDerivativeOrder() const override { return 4; }
  void EvaluateJet(const double x[3], int order, rv::Jet& jet) const override;

  /// The numerical model (shared, immutable); null when empty.
  std::shared_ptr<const rv::CSRBFModel> GetModel() const { return this->Model; }

protected:
  vtkCSRBFImplicitFunction();
  ~vtkCSRBFImplicitFunction() override;

  int EvaluationLevel = 0;
  std::shared_ptr<const rv::CSRBFModel> Model;

private:
  friend class vtkCSRBFImplicitFitter;
  /// The fitter's model, known to be what `source` (its output) defines; marks `source` as shareable.
  void SetFittedModel(std::shared_ptr<const rv::CSRBFModel> model, vtkPolyData* source);
  // The polydata the model was made for (identity only, never dereferenced) and its MTime then.
  const void* FitSource = nullptr;
  vtkMTimeType FitSourceTime = 0;

  vtkCSRBFImplicitFunction(const vtkCSRBFImplicitFunction&) = delete;
  void operator=(const vtkCSRBFImplicitFunction&) = delete;
};

#endif

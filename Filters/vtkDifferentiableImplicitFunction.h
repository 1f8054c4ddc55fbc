// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDifferentiableImplicitFunction
 * @brief   an implicit function that also evaluates its higher derivatives analytically
 *
 * Abstract base of the implicit functions whose second, third and fourth partial derivatives are known
 * in closed form (vtkCSRBFImplicitFunction, vtkPolynomialImplicitFunction). vtkImplicitCurvature uses
 * EvaluateJet() for these; any other vtkImplicitFunction falls back to finite differences.
 *
 * Derivatives are taken in the function's own coordinates: the vtkImplicitFunction Transform is not
 * applied by EvaluateJet() (nor by EvaluateFunction/EvaluateGradient, as in VTK; only FunctionValue and
 * FunctionGradient apply it).
 *
 * Packed layout of EvaluateDerivatives (order o fills the first 1, 4, 10, 20 or 35 values):
 * F; Fx Fy Fz; Fxx Fxy Fxz Fyy Fyz Fzz; Fxxx Fxxy Fxxz Fxyy Fxyz Fxzz Fyyy Fyyz Fyzz Fzzz;
 * then the 15 fourth derivatives in the same lexicographic order (xxxx xxxy ... zzzz).
 *
 * @warning EvaluateJet(), EvaluateFunction() and EvaluateGradient() of every subclass are re-entrant:
 * they may be called from many threads at once (vtkImplicitFunction's array overloads use vtkSMPTools).
 */
#ifndef vtkDifferentiableImplicitFunction_h
#define vtkDifferentiableImplicitFunction_h

#include "RidgeValleyFiltersModule.h" // for export macro
#include "vtkImplicitFunction.h"

#include "rvJet.h" // for rv::Jet

class RIDGEVALLEYFILTERS_EXPORT vtkDifferentiableImplicitFunction : public vtkImplicitFunction
{
public:
  vtkTypeMacro(vtkDifferentiableImplicitFunction, vtkImplicitFunction);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Highest derivative order EvaluateJet() provides (at least 3).
  virtual int GetMaximumDerivativeOrder() const = 0;

  /// Value and derivatives up to `order` at x. Thread-safe.
  virtual void EvaluateJet(const double x[3], int order, rv::Jet& jet) const = 0;

  /// Wrappable form of EvaluateJet(): writes JetSize(order) values in the packed layout above.
  void EvaluateDerivatives(const double x[3], int order, double out[35]);

  using vtkImplicitFunction::EvaluateFunction;
  using vtkImplicitFunction::EvaluateGradient;
  double EvaluateFunction(double x[3]) override;
  void EvaluateGradient(double x[3], double g[3]) override;

protected:
  vtkDifferentiableImplicitFunction() = default;
  ~vtkDifferentiableImplicitFunction() override = default;

private:
  vtkDifferentiableImplicitFunction(const vtkDifferentiableImplicitFunction&) = delete;
  void operator=(const vtkDifferentiableImplicitFunction&) = delete;
};

#endif

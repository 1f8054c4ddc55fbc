// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPolynomialImplicitFunction
 * @brief   a polynomial implicit function F(x,y,z) = sum c x^i y^j z^k with exact derivatives
 *
 * For analytic tests and demos: its derivatives of every order are exact, so curvatures, their
 * derivatives and ridge lines computed from it are ground truth. Presets:
 * - SetToDodecahedronLike(): the paper's Fig. 5 surface x^6 + y^6 + z^6 + 20 (x^4 y^2 + y^4 z^2 +
 *   z^4 x^2) - 1;
 * - SetToEllipsoid(a, b, c): x^2/a^2 + y^2/b^2 + z^2/c^2 - 1.
 * Write surfaces so that F < 0 inside (VTK's convention), e.g. both presets above.
 *
 * @warning Re-entrant (thread-safe evaluation).
 */
#ifndef vtkPolynomialImplicitFunction_h
#define vtkPolynomialImplicitFunction_h

#include "RidgeValleyFiltersModule.h" // for export macro
#include "vtkDifferentiableImplicitFunction.h"

#include "rvPolynomial.h" // for rv::Polynomial

class RIDGEVALLEYFILTERS_EXPORT vtkPolynomialImplicitFunction : public vtkDifferentiableImplicitFunction
{
public:
  static vtkPolynomialImplicitFunction* New();
  vtkTypeMacro(vtkPolynomialImplicitFunction, vtkDifferentiableImplicitFunction);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Adds the term coefficient * x^i y^j z^k.
  void AddTerm(double coefficient, int i, int j, int k);
  void RemoveAllTerms();
  int GetNumberOfTerms() const { return static_cast<int>(this->Polynomial.GetTerms().size()); }

  void SetToDodecahedronLike();
  void SetToEllipsoid(double a, double b, double c);
  void SetToSphere(double r) { this->SetToEllipsoid(r, r, r); }

  /// Replaces the polynomial (C++ only).
  void SetPolynomial(const rv::Polynomial& p);
  const rv::Polynomial& GetPolynomial() const { return this->Polynomial; }

  using vtkDifferentiableImplicitFunction::EvaluateFunction;
  using vtkDifferentiableImplicitFunction::EvaluateGradient;
  double EvaluateFunction(double x[3]) override { return this->Polynomial.Evaluate(x); }
  int GetMaximumDerivativeOrder() const override { return 4; }
  void EvaluateJet(const double x[3], int order, rv::Jet& jet) const override
  {
    this->Polynomial.EvaluateJet(x, order, jet);
  }

protected:
  vtkPolynomialImplicitFunction() = default;
  ~vtkPolynomialImplicitFunction() override = default;

  rv::Polynomial Polynomial;

private:
  vtkPolynomialImplicitFunction(const vtkPolynomialImplicitFunction&) = delete;
  void operator=(const vtkPolynomialImplicitFunction&) = delete;
};

#endif

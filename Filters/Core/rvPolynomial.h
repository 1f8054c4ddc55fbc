// SPDX-License-Identifier: BSD-3-Clause
// RidgeValley numerical core (no VTK): polynomial implicit functions with exact derivatives.
#ifndef rvPolynomial_h
#define rvPolynomial_h

#include "rvJet.h"

#include <vector>

namespace rv
{

/// F(x, y, z) = sum_t Coefficient_t x^I_t y^J_t z^K_t, with exact derivatives of every order.
class Polynomial
{
public:
  struct Term
  {
    double Coefficient;
    int Powers[3];
  };

  void AddTerm(double coefficient, int i, int j, int k);
  void Clear() { this->Terms.clear(); }
  const std::vector<Term>& GetTerms() const { return this->Terms; }

  double Evaluate(const double x[3]) const;
  /// Value and derivatives up to `order` (0..4).
  void EvaluateJet(const double x[3], int order, Jet& jet) const;

  /// The paper's Fig. 5 surface: x^6 + y^6 + z^6 + 20 (x^4 y^2 + y^4 z^2 + z^4 x^2) - 1.
  static Polynomial DodecahedronLike();
  /// x^2/a^2 + y^2/b^2 + z^2/c^2 - 1 (a sphere for a = b = c).
  static Polynomial Ellipsoid(double a, double b, double c);

private:
  /// d^d/dx^d of x^p evaluated at x (0 when d > p).
  static double PowerDerivative(double x, int p, int d);

  std::vector<Term> Terms;
};

} // namespace rv

#endif

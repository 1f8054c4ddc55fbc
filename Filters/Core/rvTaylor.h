// SPDX-License-Identifier: BSD-3-Clause
// RidgeValley numerical core (no VTK): truncated Taylor arithmetic in three variables, for exact
// derivatives of closed-form functions up to fourth order.
#ifndef rvTaylor_h
#define rvTaylor_h

#include "rvJet.h"

#include <array>

namespace rv
{

/**
 * A polynomial of total degree <= 4 in the displacement d = (dx, dy, dz) from a point x: the Taylor
 * polynomial of a function at x, truncated after fourth order. Arithmetic on these truncates every
 * product at degree 4, so a closed-form expression evaluated on Taylor4 values yields the exact
 * derivatives of the expression at x up to fourth order (forward-mode automatic differentiation).
 *
 * Coefficient layout: the 35 monomials by degree (1; dx dy dz; ...), each degree in the Sym layout
 * of rvJet.h (xx xy xz yy yz zz, ...). The coefficient of dx^i dy^j dz^k is the derivative
 * d^(i+j+k) F / dx^i dy^j dz^k divided by i! j! k!.
 */
class Taylor4
{
public:
  static constexpr int Size = 35;
  std::array<double, Size> C{};

  Taylor4() = default;
  /// The constant c.
  explicit Taylor4(double c) { this->C[0] = c; }
  /// The coordinate `axis` around x_axis = value: value + d_axis.
  static Taylor4 Variable(int axis, double value);

  double Value() const { return this->C[0]; }
  /// Value and derivatives up to `order` (0..4) in the Jet layout.
  void ToJet(int order, Jet& jet) const;

  Taylor4& operator+=(const Taylor4& b);
  Taylor4& operator-=(const Taylor4& b);
  Taylor4& operator*=(double s);
};

Taylor4 operator+(Taylor4 a, const Taylor4& b);
Taylor4 operator-(Taylor4 a, const Taylor4& b);
Taylor4 operator-(Taylor4 a);
Taylor4 operator*(const Taylor4& a, const Taylor4& b);
Taylor4 operator*(Taylor4 a, double s);
Taylor4 operator*(double s, Taylor4 a);
Taylor4 operator+(Taylor4 a, double s);
Taylor4 operator+(double s, Taylor4 a);
Taylor4 operator-(Taylor4 a, double s);
Taylor4 operator-(double s, const Taylor4& a);
Taylor4 operator/(const Taylor4& a, const Taylor4& b);
Taylor4 operator/(double s, const Taylor4& a);

/// f(a) for a univariate f given by its value and first four derivatives at a's value.
Taylor4 Compose(const Taylor4& a, const std::array<double, 5>& derivatives);
Taylor4 exp(const Taylor4& a);
Taylor4 sqrt(const Taylor4& a);
Taylor4 sin(const Taylor4& a);
Taylor4 cos(const Taylor4& a);
Taylor4 Reciprocal(const Taylor4& a);

} // namespace rv

#endif

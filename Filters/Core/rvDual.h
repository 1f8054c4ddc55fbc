// SPDX-License-Identifier: BSD-3-Clause
// RidgeValley numerical core (no VTK): forward-mode dual numbers (value + one directional derivative).
#ifndef rvDual_h
#define rvDual_h

#include <cmath>

namespace rv
{

/// a + b eps with eps^2 = 0: carries a quantity and its derivative along one direction through any
/// smooth computation written for a generic scalar (used for d e / d t in rvCurvature.h).
struct Dual
{
  double V = 0.0; ///< value
  double D = 0.0; ///< directional derivative

  Dual() = default;
  Dual(double v, double d = 0.0) : V(v), D(d) {}
};

inline Dual operator+(Dual a, Dual b) { return { a.V + b.V, a.D + b.D }; }
inline Dual operator-(Dual a, Dual b) { return { a.V - b.V, a.D - b.D }; }
inline Dual operator-(Dual a) { return { -a.V, -a.D }; }
inline Dual operator*(Dual a, Dual b) { return { a.V * b.V, a.D * b.V + a.V * b.D }; }
inline Dual operator/(Dual a, Dual b) { return { a.V / b.V, (a.D * b.V - a.V * b.D) / (b.V * b.V) }; }
inline Dual& operator+=(Dual& a, Dual b) { return a = a + b; }
inline Dual& operator-=(Dual& a, Dual b) { return a = a - b; }
inline Dual& operator*=(Dual& a, Dual b) { return a = a * b; }
inline bool operator<(Dual a, Dual b) { return a.V < b.V; }
inline bool operator>(Dual a, Dual b) { return a.V > b.V; }

inline Dual sqrt(Dual a)
{
  const double s = std::sqrt(a.V);
  return { s, s > 0.0 ? a.D / (2.0 * s) : 0.0 };
}
inline Dual cos(Dual a) { return { std::cos(a.V), -std::sin(a.V) * a.D }; }
inline Dual sin(Dual a) { return { std::sin(a.V), std::cos(a.V) * a.D }; }
inline Dual atan2(Dual y, Dual x)
{
  const double r2 = x.V * x.V + y.V * y.V;
  return { std::atan2(y.V, x.V), r2 > 0.0 ? (x.V * y.D - y.V * x.D) / r2 : 0.0 };
}
inline double Value(Dual a) { return a.V; }
inline double Value(double a) { return a; }

} // namespace rv

#endif

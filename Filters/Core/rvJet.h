// SPDX-License-Identifier: BSD-3-Clause
// RidgeValley numerical core (no VTK): the derivatives of a scalar field at one point.
#ifndef rvJet_h
#define rvJet_h

#include <array>
#include <cstddef>

namespace rv
{

/**
 * Symmetric tensors in 3-D are stored by their independent components, ordered lexicographically over
 * sorted index tuples:
 *   order 2 (6):  xx xy xz yy yz zz
 *   order 3 (10): xxx xxy xxz xyy xyz xzz yyy yyz yzz zzz
 *   order 4 (15): xxxx xxxy xxxz xxyy xxyz xxzz xyyy xyyz xyzz xzzz yyyy yyyz yyzz yzzz zzzz
 * Sym2/Sym3/Sym4 map any (unsorted) index tuple to its slot.
 */
constexpr int Sym2(int a, int b)
{
  constexpr int table[3][3] = { { 0, 1, 2 }, { 1, 3, 4 }, { 2, 4, 5 } };
  return table[a][b];
}

constexpr int Sym3(int a, int b, int c)
{
  // Sort (a, b, c), then index the 10 sorted triples.
  int lo = a < b ? a : b;
  int hi = a < b ? b : a;
  int mid = c;
  if (c < lo)
  {
    mid = lo;
    lo = c;
  }
  else if (c > hi)
  {
    mid = hi;
    hi = c;
  }
  constexpr int table[3][3][3] = {
    { { 0, 1, 2 }, { -1, 3, 4 }, { -1, -1, 5 } },
    { { -1, -1, -1 }, { -1, 6, 7 }, { -1, -1, 8 } },
    { { -1, -1, -1 }, { -1, -1, -1 }, { -1, -1, 9 } },
  };
  return table[lo][mid][hi];
}

constexpr int Sym4(int a, int b, int c, int d)
{
  // Count how many indices are x, y, z: a sorted quadruple is fixed by (nx, ny).
  int n[3] = { 0, 0, 0 };
  ++n[a];
  ++n[b];
  ++n[c];
  ++n[d];
  // Sorted quadruples in lexicographic order, listed by (nx, ny):
  constexpr int table[5][5] = {
    // ny = 0  1   2   3   4
    { 14, 13, 12, 11, 10 }, // nx = 0: zzzz yzzz yyzz yyyz yyyy
    { 9, 8, 7, 6, -1 },     // nx = 1: xzzz xyzz xyyz xyyy
    { 5, 4, 3, -1, -1 },    // nx = 2: xxzz xxyz xxyy
    { 2, 1, -1, -1, -1 },   // nx = 3: xxxz xxxy
    { 0, -1, -1, -1, -1 },  // nx = 4: xxxx
  };
  return table[n[0]][n[1]];
}

/// Number of values a Jet of the given order holds (value, gradient, Hessian, ...): 1, 4, 10, 20, 35.
constexpr int JetSize(int order)
{
  constexpr int sizes[5] = { 1, 4, 10, 20, 35 };
  return sizes[order];
}

/**
 * Value and partial derivatives up to fourth order of a scalar field F at one point, in the field's own
 * coordinates. Only the orders that were requested from an evaluator are meaningful.
 */
struct Jet
{
  double Value = 0.0;
  std::array<double, 3> Gradient{};
  std::array<double, 6> Hessian{};  ///< Sym2 layout
  std::array<double, 10> Third{};   ///< Sym3 layout
  std::array<double, 15> Fourth{};  ///< Sym4 layout

  void Clear() { *this = Jet(); }

  double H(int a, int b) const { return this->Hessian[Sym2(a, b)]; }
  double T(int a, int b, int c) const { return this->Third[Sym3(a, b, c)]; }
  double Q(int a, int b, int c, int d) const { return this->Fourth[Sym4(a, b, c, d)]; }

  /// Packs the first JetSize(order) values into out: F, Fx Fy Fz, Hessian (Sym2), Third (Sym3), Fourth.
  void Pack(int order, double* out) const;
  /// Inverse of Pack.
  void Unpack(int order, const double* in);
};

/**
 * The jet at x + d from the jet at x (up to `order`, 1..4), by Taylor expansion truncated at the
 * jet's order: F' = F + F_a d_a + F_ab d_a d_b / 2 + F_abc d_a d_b d_c / 6 + F_abcd d^4 / 24,
 * F'_a = F_a + F_ab d_b + F_abc d_b d_c / 2 + F_abcd d^3 / 6, F'_ab = F_ab + F_abc d_c + F_abcd d^2 / 2,
 * F'_abc = F_abc + F_abcd d_d, F'_abcd = F_abcd. Exact for polynomials of degree <= order; otherwise
 * the k-th derivative is off by O(|d|^(order + 1 - k)) times the (order + 1)-th derivatives.
 */
void ShiftJet(const Jet& jet, const double d[3], int order, Jet& out);

/// Index triples (a, b, c) of each Sym3 slot and quadruples of each Sym4 slot, for loops over slots.
extern const std::array<std::array<int, 2>, 6> Sym2Indices;
extern const std::array<std::array<int, 3>, 10> Sym3Indices;
extern const std::array<std::array<int, 4>, 15> Sym4Indices;

/**
 * Fourth derivatives at x by central differences of third ones along the axes:
 * F_abcd ~ (F_abc(x + h e_d) - F_abc(x - h e_d)) / (2 h), d the last index of the slot (error
 * O(h^2) times the 6th derivatives where they exist). third(y, out) writes the third derivatives
 * (Sym3 layout, out.Third) of the field at y into the Jet out.
 */
template <typename Third>
void DifferenceFourth(Third&& third, const double x[3], double h, std::array<double, 15>& fourth)
{
  std::array<std::array<double, 10>, 3> plus, minus;
  for (int d = 0; d < 3; ++d)
  {
    double y[3] = { x[0], x[1], x[2] };
    Jet p, m;
    y[d] = x[d] + h;
    third(y, p);
    y[d] = x[d] - h;
    third(y, m);
    plus[d] = p.Third;
    minus[d] = m.Third;
  }
  for (std::size_t q = 0; q < Sym4Indices.size(); ++q)
  {
    const auto& i = Sym4Indices[q];
    const int t = Sym3(i[0], i[1], i[2]);
    fourth[q] = (plus[i[3]][t] - minus[i[3]][t]) / (2.0 * h);
  }
}

} // namespace rv

#endif

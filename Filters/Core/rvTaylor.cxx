// SPDX-License-Identifier: BSD-3-Clause
#include "rvTaylor.h"

#include <cmath>
#include <vector>

namespace rv
{

namespace
{
struct Monomial
{
  int Powers[3];
  int Degree;
};

/// The 35 monomials in the coefficient layout, with their factorial weights for ToJet.
struct MonomialTable
{
  std::array<Monomial, Taylor4::Size> Monomials{};
  std::array<double, Taylor4::Size> Factorial{}; ///< i! j! k!
  /// Products of monomials of total degree <= 4: (a, b, c) with monomial a * monomial b = c.
  std::vector<std::array<int, 3>> Products;

  MonomialTable()
  {
    int slot = 0;
    // Degree 0..4; within a degree, the sorted index tuples in lexicographic order (rvJet.h).
    this->Monomials[slot++] = { { 0, 0, 0 }, 0 };
    for (int degree = 1; degree <= 4; ++degree)
    {
      for (int a = 0; a < 3; ++a)
      {
        this->AddTuples(degree, a, 1, { 0, 0, 0 }, slot);
      }
    }
    for (int i = 0; i < Taylor4::Size; ++i)
    {
      const int* p = this->Monomials[i].Powers;
      this->Factorial[i] = Fact(p[0]) * Fact(p[1]) * Fact(p[2]);
    }
    for (int i = 0; i < Taylor4::Size; ++i)
    {
      for (int j = 0; j < Taylor4::Size; ++j)
      {
        if (this->Monomials[i].Degree + this->Monomials[j].Degree > 4)
        {
          continue;
        }
        const int p[3] = { this->Monomials[i].Powers[0] + this->Monomials[j].Powers[0],
          this->Monomials[i].Powers[1] + this->Monomials[j].Powers[1],
          this->Monomials[i].Powers[2] + this->Monomials[j].Powers[2] };
        this->Products.push_back({ i, j, this->Find(p) });
      }
    }
  }

  /// Sorted tuples of `degree` indices whose first `filled` entries are fixed with the first = a.
  void AddTuples(int degree, int first, int filled, std::array<int, 3> powers, int& slot)
  {
    ++powers[first];
    if (filled == degree)
    {
      this->Monomials[slot++] = { { powers[0], powers[1], powers[2] }, degree };
      return;
    }
    for (int next = first; next < 3; ++next)
    {
      this->AddTuples(degree, next, filled + 1, powers, slot);
    }
  }

  int Find(const int p[3]) const
  {
    for (int i = 0; i < Taylor4::Size; ++i)
    {
      const int* q = this->Monomials[i].Powers;
      if (q[0] == p[0] && q[1] == p[1] && q[2] == p[2])
      {
        return i;
      }
    }
    return -1;
  }

  static double Fact(int n) { return n <= 1 ? 1.0 : n * Fact(n - 1); }
};

const MonomialTable& Table()
{
  static const MonomialTable table;
  return table;
}
} // namespace

Taylor4 Taylor4::Variable(int axis, double value)
{
  Taylor4 t(value);
  t.C[1 + axis] = 1.0;
  return t;
}

void Taylor4::ToJet(int order, Jet& jet) const
{
  const MonomialTable& table = Table();
  jet.Value = this->C[0];
  double* slots[4] = { jet.Gradient.data(), jet.Hessian.data(), jet.Third.data(), jet.Fourth.data() };
  for (int d = 1; d <= order && d <= 4; ++d)
  {
    const int begin = JetSize(d - 1);
    for (int i = begin; i < JetSize(d); ++i)
    {
      slots[d - 1][i - begin] = this->C[i] * table.Factorial[i];
    }
  }
}

Taylor4& Taylor4::operator+=(const Taylor4& b)
{
  for (int i = 0; i < Size; ++i)
    this->C[i] += b.C[i];
  return *this;
}

Taylor4& Taylor4::operator-=(const Taylor4& b)
{
  for (int i = 0; i < Size; ++i)
    this->C[i] -= b.C[i];
  return *this;
}

Taylor4& Taylor4::operator*=(double s)
{
  for (double& c : this->C)
    c *= s;
  return *this;
}

Taylor4 operator+(Taylor4 a, const Taylor4& b)
{
  return a += b;
}
Taylor4 operator-(Taylor4 a, const Taylor4& b)
{
  return a -= b;
}
Taylor4 operator-(Taylor4 a)
{
  return a *= -1.0;
}
Taylor4 operator*(Taylor4 a, double s)
{
  return a *= s;
}
Taylor4 operator*(double s, Taylor4 a)
{
  return a *= s;
}
Taylor4 operator+(Taylor4 a, double s)
{
  a.C[0] += s;
  return a;
}
Taylor4 operator+(double s, Taylor4 a)
{
  a.C[0] += s;
  return a;
}
Taylor4 operator-(Taylor4 a, double s)
{
  a.C[0] -= s;
  return a;
}
Taylor4 operator-(double s, const Taylor4& a)
{
  return -a + s;
}

Taylor4 operator*(const Taylor4& a, const Taylor4& b)
{
  Taylor4 r;
  for (const std::array<int, 3>& p : Table().Products)
  {
    r.C[p[2]] += a.C[p[0]] * b.C[p[1]];
  }
  return r;
}

Taylor4 Compose(const Taylor4& a, const std::array<double, 5>& f)
{
  // f(a0 + u) = sum_k f^(k)(a0) u^k / k!, u = a - a0 (no constant term, so u^5 and up vanish).
  Taylor4 u = a;
  u.C[0] = 0.0;
  Taylor4 r(f[0]);
  Taylor4 power = u;
  const double inverseFactorial[5] = { 1.0, 1.0, 0.5, 1.0 / 6.0, 1.0 / 24.0 };
  for (int k = 1; k <= 4; ++k)
  {
    r += power * (f[k] * inverseFactorial[k]);
    if (k < 4)
    {
      power = power * u;
    }
  }
  return r;
}

Taylor4 exp(const Taylor4& a)
{
  const double e = std::exp(a.Value());
  return Compose(a, { e, e, e, e, e });
}

Taylor4 sqrt(const Taylor4& a)
{
  const double x = a.Value();
  const double s = std::sqrt(x);
  return Compose(a, { s, 0.5 / s, -0.25 / (s * x), 0.375 / (s * x * x), -0.9375 / (s * x * x * x) });
}

Taylor4 sin(const Taylor4& a)
{
  const double s = std::sin(a.Value()), c = std::cos(a.Value());
  return Compose(a, { s, c, -s, -c, s });
}

Taylor4 cos(const Taylor4& a)
{
  const double s = std::sin(a.Value()), c = std::cos(a.Value());
  return Compose(a, { c, -s, -c, s, c });
}

Taylor4 Reciprocal(const Taylor4& a)
{
  const double x = a.Value();
  const double r = 1.0 / x;
  return Compose(a, { r, -r * r, 2.0 * r * r * r, -6.0 * r * r * r * r, 24.0 * r * r * r * r * r });
}

Taylor4 operator/(const Taylor4& a, const Taylor4& b)
{
  return a * Reciprocal(b);
}

Taylor4 operator/(double s, const Taylor4& a)
{
  return s * Reciprocal(a);
}

} // namespace rv

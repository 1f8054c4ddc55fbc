// SPDX-License-Identifier: BSD-3-Clause
#include "rvPolynomial.h"

namespace rv
{

void Polynomial::AddTerm(double coefficient, int i, int j, int k)
{
  this->Terms.push_back(Term{ coefficient, { i, j, k } });
}

double Polynomial::PowerDerivative(double x, int p, int d)
{
  if (d > p)
  {
    return 0.0;
  }
  double factor = 1.0;
  for (int q = 0; q < d; ++q)
  {
    factor *= static_cast<double>(p - q);
  }
  double power = 1.0;
  for (int q = 0; q < p - d; ++q)
  {
    power *= x;
  }
  return factor * power;
}

double Polynomial::Evaluate(const double x[3]) const
{
  double value = 0.0;
  for (const Term& t : this->Terms)
  {
    value += t.Coefficient * PowerDerivative(x[0], t.Powers[0], 0) *
      PowerDerivative(x[1], t.Powers[1], 0) * PowerDerivative(x[2], t.Powers[2], 0);
  }
  return value;
}

void Polynomial::EvaluateJet(const double x[3], int order, Jet& jet) const
{
  jet.Clear();
  // d(term)/d(counts of x, y, z) = c * prod_a PowerDerivative(x_a, p_a, n_a).
  auto derivative = [&](int nx, int ny, int nz)
  {
    double sum = 0.0;
    for (const Term& t : this->Terms)
    {
      sum += t.Coefficient * PowerDerivative(x[0], t.Powers[0], nx) *
        PowerDerivative(x[1], t.Powers[1], ny) * PowerDerivative(x[2], t.Powers[2], nz);
    }
    return sum;
  };
  auto counts = [](const int* idx, int len, int n[3])
  {
    n[0] = n[1] = n[2] = 0;
    for (int q = 0; q < len; ++q)
    {
      ++n[idx[q]];
    }
  };
  int n[3];
  jet.Value = derivative(0, 0, 0);
  if (order >= 1)
  {
    for (int a = 0; a < 3; ++a)
    {
      jet.Gradient[a] = derivative(a == 0, a == 1, a == 2);
    }
  }
  if (order >= 2)
  {
    for (int i = 0; i < 6; ++i)
    {
      counts(Sym2Indices[i].data(), 2, n);
      jet.Hessian[i] = derivative(n[0], n[1], n[2]);
    }
  }
  if (order >= 3)
  {
    for (int i = 0; i < 10; ++i)
    {
      counts(Sym3Indices[i].data(), 3, n);
      jet.Third[i] = derivative(n[0], n[1], n[2]);
    }
  }
  if (order >= 4)
  {
    for (int i = 0; i < 15; ++i)
    {
      counts(Sym4Indices[i].data(), 4, n);
      jet.Fourth[i] = derivative(n[0], n[1], n[2]);
    }
  }
}

Polynomial Polynomial::DodecahedronLike()
{
  Polynomial p;
  p.AddTerm(1.0, 6, 0, 0);
  p.AddTerm(1.0, 0, 6, 0);
  p.AddTerm(1.0, 0, 0, 6);
  p.AddTerm(20.0, 4, 2, 0);
  p.AddTerm(20.0, 0, 4, 2);
  p.AddTerm(20.0, 2, 0, 4);
  p.AddTerm(-1.0, 0, 0, 0);
  return p;
}

Polynomial Polynomial::Ellipsoid(double a, double b, double c)
{
  Polynomial p;
  p.AddTerm(1.0 / (a * a), 2, 0, 0);
  p.AddTerm(1.0 / (b * b), 0, 2, 0);
  p.AddTerm(1.0 / (c * c), 0, 0, 2);
  p.AddTerm(-1.0, 0, 0, 0);
  return p;
}

} // namespace rv

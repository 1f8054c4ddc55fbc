// SPDX-License-Identifier: BSD-3-Clause
#include "rvJet.h"

#include <algorithm>

namespace rv
{

const std::array<std::array<int, 2>, 6> Sym2Indices = { {
  { 0, 0 },
  { 0, 1 },
  { 0, 2 },
  { 1, 1 },
  { 1, 2 },
  { 2, 2 },
} };

const std::array<std::array<int, 3>, 10> Sym3Indices = { {
  { 0, 0, 0 },
  { 0, 0, 1 },
  { 0, 0, 2 },
  { 0, 1, 1 },
  { 0, 1, 2 },
  { 0, 2, 2 },
  { 1, 1, 1 },
  { 1, 1, 2 },
  { 1, 2, 2 },
  { 2, 2, 2 },
} };

const std::array<std::array<int, 4>, 15> Sym4Indices = { {
  { 0, 0, 0, 0 },
  { 0, 0, 0, 1 },
  { 0, 0, 0, 2 },
  { 0, 0, 1, 1 },
  { 0, 0, 1, 2 },
  { 0, 0, 2, 2 },
  { 0, 1, 1, 1 },
  { 0, 1, 1, 2 },
  { 0, 1, 2, 2 },
  { 0, 2, 2, 2 },
  { 1, 1, 1, 1 },
  { 1, 1, 1, 2 },
  { 1, 1, 2, 2 },
  { 1, 2, 2, 2 },
  { 2, 2, 2, 2 },
} };

void Jet::Pack(int order, double* out) const
{
  out[0] = this->Value;
  if (order >= 1)
  {
    std::copy(this->Gradient.begin(), this->Gradient.end(), out + 1);
  }
  if (order >= 2)
  {
    std::copy(this->Hessian.begin(), this->Hessian.end(), out + 4);
  }
  if (order >= 3)
  {
    std::copy(this->Third.begin(), this->Third.end(), out + 10);
  }
  if (order >= 4)
  {
    std::copy(this->Fourth.begin(), this->Fourth.end(), out + 20);
  }
}

void Jet::Unpack(int order, const double* in)
{
  this->Clear();
  this->Value = in[0];
  if (order >= 1)
  {
    std::copy(in + 1, in + 4, this->Gradient.begin());
  }
  if (order >= 2)
  {
    std::copy(in + 4, in + 10, this->Hessian.begin());
  }
  if (order >= 3)
  {
    std::copy(in + 10, in + 20, this->Third.begin());
  }
  if (order >= 4)
  {
    std::copy(in + 20, in + 35, this->Fourth.begin());
  }
}

void ShiftJet(const Jet& j, const double d[3], int order, Jet& out)
{
  out = j;
  const bool h = order >= 2, t = order >= 3, q = order >= 4;
  // Contractions of the tensors with d, over full index ranges (symmetric slots via Sym*).
  double value = j.Value;
  for (int a = 0; a < 3; ++a)
  {
    value += j.Gradient[a] * d[a];
    for (int b = 0; h && b < 3; ++b)
    {
      value += j.H(a, b) * d[a] * d[b] / 2.0;
      for (int c = 0; t && c < 3; ++c)
      {
        value += j.T(a, b, c) * d[a] * d[b] * d[c] / 6.0;
        for (int e = 0; q && e < 3; ++e)
        {
          value += j.Q(a, b, c, e) * d[a] * d[b] * d[c] * d[e] / 24.0;
        }
      }
    }
  }
  out.Value = value;
  for (int a = 0; a < 3 && order >= 1; ++a)
  {
    double g = j.Gradient[a];
    for (int b = 0; h && b < 3; ++b)
    {
      g += j.H(a, b) * d[b];
      for (int c = 0; t && c < 3; ++c)
      {
        g += j.T(a, b, c) * d[b] * d[c] / 2.0;
        for (int e = 0; q && e < 3; ++e)
        {
          g += j.Q(a, b, c, e) * d[b] * d[c] * d[e] / 6.0;
        }
      }
    }
    out.Gradient[a] = g;
  }
  for (int i = 0; h && i < 6; ++i)
  {
    const int a = Sym2Indices[i][0], b = Sym2Indices[i][1];
    double v = j.Hessian[i];
    for (int c = 0; t && c < 3; ++c)
    {
      v += j.T(a, b, c) * d[c];
      for (int e = 0; q && e < 3; ++e)
      {
        v += j.Q(a, b, c, e) * d[c] * d[e] / 2.0;
      }
    }
    out.Hessian[i] = v;
  }
  for (int i = 0; t && i < 10; ++i)
  {
    const int a = Sym3Indices[i][0], b = Sym3Indices[i][1], c = Sym3Indices[i][2];
    double v = j.Third[i];
    for (int e = 0; q && e < 3; ++e)
    {
      v += j.Q(a, b, c, e) * d[e];
    }
    out.Third[i] = v;
  }
}

} // namespace rv

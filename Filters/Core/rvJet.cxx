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

} // namespace rv

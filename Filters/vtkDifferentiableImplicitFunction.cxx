// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDifferentiableImplicitFunction.h"

#include <algorithm>

void vtkDifferentiableImplicitFunction::EvaluateDerivatives(
  const double x[3], int order, double out[35])
{
  order = std::min(std::max(order, 0), std::min(4, this->GetMaximumDerivativeOrder()));
  rv::Jet jet;
  this->EvaluateJet(x, order, jet);
  jet.Pack(order, out);
}

double vtkDifferentiableImplicitFunction::EvaluateFunction(double x[3])
{
  rv::Jet jet;
  this->EvaluateJet(x, 0, jet);
  return jet.Value;
}

void vtkDifferentiableImplicitFunction::EvaluateGradient(double x[3], double g[3])
{
  rv::Jet jet;
  this->EvaluateJet(x, 1, jet);
  std::copy(jet.Gradient.begin(), jet.Gradient.end(), g);
}

void vtkDifferentiableImplicitFunction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumDerivativeOrder: " << this->GetMaximumDerivativeOrder() << "\n";
}

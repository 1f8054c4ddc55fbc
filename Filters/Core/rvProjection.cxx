// SPDX-License-Identifier: BSD-3-Clause
#include "rvProjection.h"

#include <cmath>

namespace rv
{

ProjectionResult ProjectOntoSurface(const JetFunction& f, const double start[3], double tolerance,
  int maxIterations, double maxStep, double maxDistance)
{
  Jet jet;
  return ProjectOntoSurface(f, start, tolerance, maxIterations, maxStep, maxDistance, 1, jet);
}

ProjectionResult ProjectOntoSurface(const JetFunction& f, const double start[3], double tolerance,
  int maxIterations, double maxStep, double maxDistance, int order, Jet& jet, double taylorRadius)
{
  ProjectionResult result;
  double x[3] = { start[0], start[1], start[2] };
  const bool taylor = taylorRadius > 0.0 && order >= 2;
  int evaluatedOrder = taylor ? order : 1;
  f(x, evaluatedOrder, jet);
  for (int it = 0; it <= maxIterations; ++it)
  {
    const double g2 = jet.Gradient[0] * jet.Gradient[0] + jet.Gradient[1] * jet.Gradient[1] +
      jet.Gradient[2] * jet.Gradient[2];
    if (!(g2 > 0.0) || !std::isfinite(g2) || !std::isfinite(jet.Value))
    {
      break;
    }
    const double gNorm = std::sqrt(g2);
    if (std::abs(jet.Value) / gNorm < tolerance)
    {
      result.Converged = true;
      break;
    }
    if (it == maxIterations)
    {
      break;
    }
    double scale = jet.Value / g2;
    const double step = std::abs(scale) * gNorm;
    if (maxStep > 0.0 && step > maxStep)
    {
      scale *= maxStep / step;
    }
    const double d[3] = { -scale * jet.Gradient[0], -scale * jet.Gradient[1],
      -scale * jet.Gradient[2] };
    for (int a = 0; a < 3; ++a)
    {
      x[a] += d[a];
    }
    result.Iterations = it + 1;
    if (taylor && it == 0 && std::abs(scale) * gNorm <= taylorRadius)
    {
      Jet shifted;
      ShiftJet(jet, d, order, shifted);
      jet = shifted;
      continue;
    }
    f(x, order, jet);
    evaluatedOrder = order;
  }
  if (evaluatedOrder < order)
  {
    f(x, order, jet); // converged (or failed) at the start point
  }
  double d2 = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    result.Point[a] = x[a];
    d2 += (x[a] - start[a]) * (x[a] - start[a]);
  }
  result.Distance = std::sqrt(d2);
  if (maxDistance > 0.0 && result.Distance > maxDistance)
  {
    result.Converged = false;
  }
  return result;
}

} // namespace rv

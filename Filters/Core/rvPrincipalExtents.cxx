// SPDX-License-Identifier: BSD-3-Clause
#include "rvPrincipalExtents.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace rv
{
PointMoments ComputePointMoments(const double* points, std::size_t numPoints, const double origin[3])
{
  PointMoments m{};
  for (std::size_t i = 0; i < numPoints; ++i)
  {
    const double* q = points + 3 * i;
    if (!std::isfinite(q[0]) || !std::isfinite(q[1]) || !std::isfinite(q[2]))
      continue;
    const double p[3] = { q[0] - origin[0], q[1] - origin[1], q[2] - origin[2] };
    m[0] += 1.0;
    m[1] += p[0];
    m[2] += p[1];
    m[3] += p[2];
    m[4] += p[0] * p[0];
    m[5] += p[0] * p[1];
    m[6] += p[0] * p[2];
    m[7] += p[1] * p[1];
    m[8] += p[1] * p[2];
    m[9] += p[2] * p[2];
  }
  return m;
}

std::array<double, 3> PrincipalExtents(const PointMoments& m)
{
  std::array<double, 3> extents{ 0.0, 0.0, 0.0 };
  const double n = m[0];
  if (n < 2.0)
    return extents;
  const Eigen::Vector3d mean(m[1] / n, m[2] / n, m[3] / n);
  Eigen::Matrix3d c;
  c << m[4] / n, m[5] / n, m[6] / n, m[5] / n, m[7] / n, m[8] / n, m[6] / n, m[8] / n, m[9] / n;
  c -= mean * mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(c, Eigen::EigenvaluesOnly);
  for (int k = 0; k < 3; ++k)
    extents[k] = std::sqrt(std::max(0.0, solver.eigenvalues()[2 - k]));
  return extents;
}
} // namespace rv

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

namespace
{
/// The mean (relative to the moments' origin) and the covariance of the points; m[0] >= 1.
Eigen::Matrix3d Covariance(const PointMoments& m, Eigen::Vector3d& mean)
{
  const double n = m[0];
  mean = Eigen::Vector3d(m[1] / n, m[2] / n, m[3] / n);
  Eigen::Matrix3d c;
  c << m[4] / n, m[5] / n, m[6] / n, m[5] / n, m[7] / n, m[8] / n, m[6] / n, m[8] / n, m[9] / n;
  c -= mean * mean.transpose();
  return c;
}
} // namespace

std::array<double, 3> PrincipalExtents(const PointMoments& m)
{
  std::array<double, 3> extents{ 0.0, 0.0, 0.0 };
  if (m[0] < 2.0)
    return extents;
  Eigen::Vector3d mean;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(
    Covariance(m, mean), Eigen::EigenvaluesOnly);
  for (int k = 0; k < 3; ++k)
    extents[k] = std::sqrt(std::max(0.0, solver.eigenvalues()[2 - k]));
  return extents;
}

void PrincipalFrame::ToFrame(const double* p, std::size_t n, double* q) const
{
  for (std::size_t i = 0; i < n; ++i)
  {
    const double d[3] = { p[3 * i] - this->Center[0], p[3 * i + 1] - this->Center[1],
      p[3 * i + 2] - this->Center[2] };
    for (int a = 0; a < 3; ++a)
      q[3 * i + a] = this->Axes[a][0] * d[0] + this->Axes[a][1] * d[1] + this->Axes[a][2] * d[2];
  }
}

void PrincipalFrame::FromFrame(const double* q, std::size_t n, double* p) const
{
  this->RotateFromFrame(q, n, p);
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a)
      p[3 * i + a] += this->Center[a];
}

void PrincipalFrame::RotateToFrame(const double* v, std::size_t n, double* w) const
{
  for (std::size_t i = 0; i < n; ++i)
  {
    const double* x = v + 3 * i;
    for (int a = 0; a < 3; ++a)
      w[3 * i + a] = this->Axes[a][0] * x[0] + this->Axes[a][1] * x[1] + this->Axes[a][2] * x[2];
  }
}

void PrincipalFrame::RotateFromFrame(const double* w, std::size_t n, double* v) const
{
  for (std::size_t i = 0; i < n; ++i)
  {
    const double* x = w + 3 * i;
    for (int a = 0; a < 3; ++a)
      v[3 * i + a] = this->Axes[0][a] * x[0] + this->Axes[1][a] * x[1] + this->Axes[2][a] * x[2];
  }
}

PrincipalFrame ComputePrincipalFrame(const double* points, std::size_t n)
{
  PrincipalFrame frame;
  const double origin[3] = { n > 0 ? points[0] : 0.0, n > 0 ? points[1] : 0.0,
    n > 0 ? points[2] : 0.0 };
  const PointMoments m = ComputePointMoments(points, n, origin);
  if (m[0] < 2.0)
    return frame;
  const double count = m[0];
  Eigen::Vector3d mean;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(Covariance(m, mean));
  for (int a = 0; a < 3; ++a)
    frame.Center[a] = origin[a] + mean[a];
  if (solver.info() != Eigen::Success)
    return frame;
  double spread[3];
  Eigen::Vector3d axes[3];
  for (int k = 0; k < 3; ++k)
  {
    spread[k] = std::sqrt(std::max(0.0, solver.eigenvalues()[2 - k]));
    axes[k] = solver.eigenvectors().col(2 - k);
  }
  constexpr double distinct = 0.01; // relative gap of two spreads that tells their axes apart
  if (!(spread[2] > 0.0) || spread[0] - spread[1] <= distinct * spread[0] ||
    spread[1] - spread[2] <= distinct * spread[1])
    return frame;
  // Third central moments along the axes fix their signs.
  double third[3] = { 0.0, 0.0, 0.0 };
  for (std::size_t i = 0; i < n; ++i)
  {
    const double* q = points + 3 * i;
    if (!std::isfinite(q[0]) || !std::isfinite(q[1]) || !std::isfinite(q[2]))
      continue;
    const Eigen::Vector3d d(q[0] - frame.Center[0], q[1] - frame.Center[1], q[2] - frame.Center[2]);
    for (int k = 0; k < 3; ++k)
    {
      const double t = axes[k].dot(d);
      third[k] += t * t * t;
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    third[k] /= count;
    if (!(std::abs(third[k]) > 1e-3 * spread[k] * spread[k] * spread[k]))
      return frame;
    if (third[k] < 0.0)
      axes[k] = -axes[k];
  }
  for (int k = 0; k < 3; ++k)
    for (int a = 0; a < 3; ++a)
      frame.Axes[k][a] = axes[k][a];
  frame.Identity = false;
  return frame;
}
} // namespace rv

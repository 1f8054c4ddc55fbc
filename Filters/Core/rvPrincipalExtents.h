// SPDX-License-Identifier: BSD-3-Clause
/**
 * The spread of a point set along its principal axes: the square roots of the eigenvalues of its
 * covariance, largest first. Used to tell a point set that spans a surface from one that lies on a
 * line (or in one point), which no surface fit can be made from.
 */
#ifndef rvPrincipalExtents_h
#define rvPrincipalExtents_h

#include <array>
#include <cstddef>

namespace rv
{
/// Sums that combine across pieces by addition: count, sum of x, y, z, and of xx, xy, xz, yy, yz, zz
/// (of the coordinates relative to an origin).
using PointMoments = std::array<double, 10>;

/// The moments of the finite points among `numPoints` x, y, z triples, relative to `origin` (any
/// point near the set, e.g. one of its points: it keeps the sums free of cancellation when the set
/// lies far from 0).
PointMoments ComputePointMoments(const double* points, std::size_t numPoints, const double origin[3]);

/// Standard deviations along the principal axes, descending; zeros for fewer than 2 points.
std::array<double, 3> PrincipalExtents(const PointMoments& moments);
} // namespace rv

#endif

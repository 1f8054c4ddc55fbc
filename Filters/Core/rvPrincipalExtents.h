// SPDX-License-Identifier: BSD-3-Clause
/**
 * The principal axes of a point set: the spread along them (the square roots of the eigenvalues of
 * its covariance, largest first), used to tell a point set that spans a surface from one that lies on
 * a line (or in one point), which no surface fit can be made from; and the frame they span, in which
 * the fit builds its octree so that the clustering turns with the points (a rigid motion of the
 * input moves the fitted function with it).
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

/**
 * An orthonormal frame of a point set: frame coordinates q = Axes (p - Center), Center the mean of
 * the points, the rows of Axes their principal axes in order of decreasing spread, each axis pointing
 * to the side where the points' third central moment along it is positive. Where the set does not
 * determine its axes -- two principal spreads within 1 % of each other (a shape of revolution, a
 * cube-symmetric one), or a third moment within 1e-3 spread^3 of 0 (a mirror-symmetric one) -- the
 * frame keeps the input axes (Axes = identity, Center = the mean): the result then is the input's own,
 * as without a frame, instead of depending on rounding.
 */
struct PrincipalFrame
{
  double Center[3] = { 0.0, 0.0, 0.0 };
  double Axes[3][3] = { { 1.0, 0.0, 0.0 }, { 0.0, 1.0, 0.0 }, { 0.0, 0.0, 1.0 } };
  bool Identity = true; ///< Axes is the identity (the input's axes kept)

  /// q = Axes (p - Center) for n points (3 doubles each; q may not alias p).
  void ToFrame(const double* p, std::size_t n, double* q) const;
  /// p = Axes^T q + Center.
  void FromFrame(const double* q, std::size_t n, double* p) const;
  /// Directions: w = Axes v, and back v = Axes^T w.
  void RotateToFrame(const double* v, std::size_t n, double* w) const;
  void RotateFromFrame(const double* w, std::size_t n, double* v) const;
};

/// The frame of the n points (3 doubles each; non-finite points ignored).
PrincipalFrame ComputePrincipalFrame(const double* points, std::size_t n);
} // namespace rv

#endif

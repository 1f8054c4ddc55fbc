// SPDX-License-Identifier: BSD-3-Clause
// RidgeValley numerical core (no VTK): curvatures, principal directions and their derivatives on an
// implicit surface F = 0, from the derivatives of F. The one place where the sign convention lives.
#ifndef rvCurvature_h
#define rvCurvature_h

#include "rvJet.h"
#include "rvProjection.h"

namespace rv
{

/**
 * Differential geometry of the level set of F through a point.
 *
 * Convention: n = grad F / |grad F| is the outward normal (VTK: F < 0 inside), and a curvature is
 * positive where the surface is convex (bends away from n): k = t^T H t / |grad F| for a unit tangent t,
 * so a sphere of radius R has k = 1/R. The shape operator restricted to the tangent plane, in an
 * orthonormal tangent basis (b1, b2), is M_ij = b_i^T H b_j / |grad F|; its eigenvalues are
 * k_max >= k_min with unit eigenvectors t_max, and t_min = n x t_max.
 *
 * Derivative of a principal curvature along its own direction (the paper's formula (2), derived for
 * this convention; the printed (2) has +3k, which holds for the inward normal):
 *
 *   e = dk/dt = ( F_ijl t^i t^j t^l - 3 k F_ij t^i n^j ) / |grad F|.
 *
 * The -3k F_tn term is the turning of the normal (2k) plus the change of |grad F| (k) along t. e's sign
 * follows t's (t -> -t flips e); de/dt does not depend on t's sign.
 *
 * Second derivatives de/dt (ComputeCurvatureSecondDerivatives) are exact: the same computation is
 * repeated on dual numbers seeded with the directional derivative along t (F's jet moves by
 * H t, T t, Q t), which needs F's fourth derivatives.
 */
struct SurfaceCurvature
{
  double Normal[3] = { 0.0, 0.0, 0.0 };
  double KMax = 0.0;
  double KMin = 0.0;
  double TMax[3] = { 0.0, 0.0, 0.0 };
  double TMin[3] = { 0.0, 0.0, 0.0 };
  double EMax = 0.0; ///< d k_max / d t_max
  double EMin = 0.0; ///< d k_min / d t_min
  double DEMax = 0.0; ///< d e_max / d t_max (only with second derivatives)
  double DEMin = 0.0; ///< d e_min / d t_min
  bool Valid = false; ///< gradient non-zero and principal directions defined (k_max > k_min)
};

/**
 * Curvature at a point from F's jet (order >= 3; >= 4 when secondDerivatives). `umbilicTolerance`:
 * directions count as undefined (Valid = false) when k_max - k_min <= umbilicTolerance.
 */
SurfaceCurvature ComputeCurvature(const Jet& jet, bool secondDerivatives, double umbilicTolerance);

/// Projection plus curvature: what vtkImplicitCurvature computes for every vertex.
struct SurfacePointParameters
{
  double Tolerance = 1e-9;        ///< |F| / |grad F| at which Newton stops (input units)
  int MaximumIterations = 20;
  double MaximumStep = 0.0;       ///< clamp of one Newton step (<= 0: none)
  double MaximumDistance = 0.0;   ///< projections farther than this are failures (<= 0: none)
  /// A first Newton step up to this long takes its jet by Taylor expansion (ProjectOntoSurface;
  /// <= 0: always evaluate).
  double TaylorRadius = 0.0;
  bool SecondDerivatives = false;
  double UmbilicTolerance = 0.0;
};

struct SurfacePoint
{
  ProjectionResult Projection;
  SurfaceCurvature Curvature;
};

SurfacePoint EvaluateSurfacePoint(
  const JetFunction& f, const double x[3], const SurfacePointParameters& params);

/**
 * A jet from first derivatives only, for implicit functions without analytic higher derivatives:
 * central differences of the gradient with step h give the Hessian (O(h^2)), second differences the
 * third derivatives (O(h^2)), third differences the fourth (O(h^2)); the results are symmetrised.
 * `value` and `gradient` evaluate F and grad F.
 */
void FiniteDifferenceJet(const std::function<double(const double*)>& value,
  const std::function<void(const double*, double*)>& gradient, const double x[3], double h,
  int order, Jet& jet);

} // namespace rv

#endif

// SPDX-License-Identifier: BSD-3-Clause
// RidgeValley numerical core (no VTK): Newton projection of a point onto F = 0 (paper, formula (1)).
#ifndef rvProjection_h
#define rvProjection_h

#include "rvJet.h"

#include <functional>

namespace rv
{

/// Evaluates F's jet up to `order` at x (thread-safe when the projection runs in parallel).
using JetFunction = std::function<void(const double x[3], int order, Jet& jet)>;

struct ProjectionResult
{
  double Point[3] = { 0.0, 0.0, 0.0 };
  int Iterations = 0;
  double Distance = 0.0; ///< |projected - start|
  bool Converged = false;
};

/**
 * v_{k+1} = v_k - F(v_k) grad F(v_k) / |grad F(v_k)|^2 until |F| / |grad F| < tolerance (a distance in
 * x's units), at most maxIterations steps. Each step is clamped to maxStep (a distance; <= 0: no clamp)
 * so that a start far from the surface, where the gradient is small, cannot jump away. Not converged:
 * a vanishing or non-finite gradient, the cap reached, or a total displacement above maxDistance
 * (<= 0: no bound).
 */
ProjectionResult ProjectOntoSurface(const JetFunction& f, const double start[3], double tolerance,
  int maxIterations, double maxStep = 0.0, double maxDistance = 0.0);

/**
 * As above, and also returns in `jet` the derivatives up to `order` at the final point. The start is
 * evaluated to first order only; every later iterate to `order`, so the jet the caller needs is the one
 * that confirmed convergence (one evaluation fewer than projecting first and evaluating after).
 *
 * With taylorRadius > 0 (and order >= 2) the start is evaluated to `order` instead, and a first Newton
 * step no longer than taylorRadius takes the jet at its end from the start's by Taylor expansion
 * (ShiftJet) instead of evaluating F again. A start already within the tolerance, or one such short
 * step away, then costs one evaluation instead of two. The shifted k-th derivatives are off by
 * O(step^(order + 1 - k)) times F's (order + 1)-th derivatives: with taylorRadius a small multiple of
 * the tolerance, the same order as evaluating anywhere within the tolerance of the surface, which
 * Newton's stopping rule already allows. Later steps evaluate F.
 */
ProjectionResult ProjectOntoSurface(const JetFunction& f, const double start[3], double tolerance,
  int maxIterations, double maxStep, double maxDistance, int order, Jet& jet,
  double taylorRadius = 0.0);

} // namespace rv

#endif

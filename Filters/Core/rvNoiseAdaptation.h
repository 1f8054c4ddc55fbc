// SPDX-License-Identifier: BSD-3-Clause
// RidgeValley numerical core (no VTK): when a mesh counts as noisy, and how a noisy mesh is then
// fitted, traced and thresholded (vtkRidgeValleyLines' NoiseAdaptation).
#ifndef rvNoiseAdaptation_h
#define rvNoiseAdaptation_h

#include <functional>
#include <vector>

namespace rv
{

/**
 * The vertex noise of a mesh measured against its fit F (F_k: the levels 1..k of the n fitted):
 * Sigma from the distances of sampled vertices to F_{n-1}, CoarseSigma the same against F_{n-2}
 * (0 with fewer than 3 levels), Spacing the mean edge length h. For Gaussian noise the median of
 * |distance| is 0.6745 sigma (SigmaFromMedianDistance).
 */
struct NoiseEstimate
{
  double Sigma = 0.0;
  double CoarseSigma = 0.0;
  double Spacing = 0.0;
};

double SigmaFromMedianDistance(double medianDistance);

/**
 * A mesh is noisy when sigma > 0.04 h (NoisySigma), or when sigma > 1e-4 h (ResidualFloor) and its
 * residual hardly shrinks from F_{n-2} to F_{n-1}: CoarseSigma < 8 sigma (ResidualRatio), slower
 * than third order in the cell size. The fitting error of a resolved surface falls faster (exact
 * meshes of the six analytic surfaces, 3e3-1e5 vertices, two triangulations: ratios 11-150, >= 24
 * from 6e3 vertices); vertices off the surface below the sampling scale (a mesher's interpolation
 * error, a scanner's texture) leave it near 1 (flying edges without projection: 0.9-7.5 from 6e3
 * vertices; igea 3.2, nefertiti 1.7).
 */
bool IsNoisy(const NoiseEstimate& noise);

/// The fitter settings that noise adaptation changes.
struct AdaptedFitSettings
{
  double SupportFactor = 0.0;
  double Regularization = 0.0;
  double RepresentativeFitRadius = 0.0;
  double MinimumBlendCellSize = 0.0;
};

/**
 * The settings of a fit: the user's (supportFactor, regularization) and the fitter's defaults
 * (representativeFitRadius, minimumBlendCellSize) on a mesh taken as exact; on a noisy one support
 * factor >= 8, regularization >= 2, representative-fit radius 4 and, above NoisySigma h, blending on
 * every level (the curvature comes from a coarse level, which needs its own tangent planes; a mesh
 * noisy only by its residual ratio keeps the default blend rule).
 */
AdaptedFitSettings FitSettingsFor(bool noisy, const NoiseEstimate& noise, double supportFactor,
  double regularization, double representativeFitRadius, double minimumBlendCellSize);

/**
 * The level F_k a noisy mesh is traced on: the finest below n whose octree cell edge
 * (support radius / (support factor sqrt 3)) is at least sigma / 0.05, but none coarser than level 5
 * (cells of 1/32 of the bounding cube). supportRadius(k) is level k's support radius (k = 1..n).
 */
int AdaptedEvaluationLevel(const NoiseEstimate& noise, int levels, double supportFactor,
  const std::function<double(int)>& supportRadius);

/// Line ends joined across up to this many mean edge lengths on a noisy mesh (rv::JoinLineEnds).
/// Fig. 5, 18,888 vertices, sigma 0.1 %, T >= 1 ridge recall, seeds 1 / 7 / 3: 0.898 / 0.911 /
/// 0.907 without, 0.908 / 0.911 / 0.907 with 2-4 (6: seed 7's precision 0.977 -> 0.972).
constexpr double NoisyJoinGaps = 3.0;

/// The strength threshold of the automatic setting (a negative Threshold) on a noise-adapted mesh;
/// 0 on a mesh taken as exact.
constexpr double AdaptedThreshold = 1.0;

/// Vertices sampled for the estimate (every (n / NoiseSamples)-th).
constexpr long long NoiseSamples = 4000;

} // namespace rv

#endif

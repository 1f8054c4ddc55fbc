// SPDX-License-Identifier: BSD-3-Clause
#include "rvNoiseAdaptation.h"

#include <algorithm>
#include <cmath>

namespace rv
{

namespace
{
constexpr double NoisySigma = 0.04;
constexpr double ResidualRatio = 8.0;
constexpr double ResidualFloor = 1e-4;
constexpr double NoisyRegularization = 2.0;
constexpr double NoisySupportFactor = 8.0;
constexpr double NoisyRepresentativeFitRadius = 4.0;
constexpr double SigmaPerCell = 0.05;
constexpr int CoarsestAdaptiveLevel = 5;
} // namespace

double SigmaFromMedianDistance(double medianDistance)
{
  return medianDistance / 0.6745;
}

bool IsNoisy(const NoiseEstimate& noise)
{
  const double sigma = noise.Sigma, h = noise.Spacing;
  return sigma > NoisySigma * h ||
    (sigma > ResidualFloor * h && noise.CoarseSigma > 0.0 && noise.CoarseSigma < ResidualRatio * sigma);
}

AdaptedFitSettings FitSettingsFor(bool noisy, const NoiseEstimate& noise, double supportFactor,
  double regularization, double representativeFitRadius, double minimumBlendCellSize)
{
  AdaptedFitSettings s;
  s.SupportFactor = noisy ? std::max(supportFactor, NoisySupportFactor) : supportFactor;
  s.Regularization = noisy ? std::max(regularization, NoisyRegularization) : regularization;
  s.RepresentativeFitRadius = noisy ? NoisyRepresentativeFitRadius : representativeFitRadius;
  const bool blendAll = noisy && noise.Sigma > NoisySigma * noise.Spacing;
  s.MinimumBlendCellSize = blendAll ? 0.0 : minimumBlendCellSize;
  return s;
}

int AdaptedEvaluationLevel(const NoiseEstimate& noise, int levels, double supportFactor,
  const std::function<double(int)>& supportRadius)
{
  const double toCell = 1.0 / (supportFactor * std::sqrt(3.0));
  int k = levels - 1;
  while (k > std::max(1, CoarsestAdaptiveLevel) && noise.Sigma > SigmaPerCell * supportRadius(k) * toCell)
  {
    --k;
  }
  return k;
}

} // namespace rv

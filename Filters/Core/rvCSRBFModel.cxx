// SPDX-License-Identifier: BSD-3-Clause
#include "rvCSRBFModel.h"

#include "rvLevelSums.h"
#include "rvWendland.h"

namespace rv
{

BigVector<std::size_t> CSRBFModel::AddLevel(
  double supportRadius, const std::vector<double>& centers, const std::vector<double>& normals)
{
  return this->AddLevel(supportRadius, centers.data(), normals.data(), centers.size() / 3);
}

BigVector<std::size_t> CSRBFModel::AddLevel(
  double supportRadius, const double* centers, const double* normals, std::size_t n)
{
  CSRBFLevel level;
  level.SupportRadius = supportRadius;
  BigVector<std::size_t> order = level.Grid.Build(centers, n, supportRadius);
  level.Centers.resize(3 * n);
  level.Normals.resize(3 * n);
  level.Coefficients.assign(n, 0.0);
  for (std::size_t j = 0; j < n; ++j)
  {
    for (int a = 0; a < 3; ++a)
    {
      level.Centers[3 * j + a] = centers[3 * order[j] + a];
      level.Normals[3 * j + a] = normals[3 * order[j] + a];
    }
  }
  this->Levels.push_back(std::move(level));
  return order;
}

std::size_t CSRBFModel::GetNumberOfCenters() const
{
  std::size_t n = 0;
  for (const auto& level : this->Levels)
  {
    n += level.GetNumberOfCenters();
  }
  return n;
}

double CSRBFModel::EvaluateValue(const double x[3], int numLevels) const
{
  // The same sums (AccumulateLevelSums, identical order for every derivative order) and the same
  // arithmetic as EvaluateJet, so both give bitwise the same value.
  numLevels = this->ClampLevels(numLevels);
  double value = 0.0;
  for (int k = 0; k < numLevels; ++k)
  {
    value += this->EvaluateLevelValue(k, x);
  }
  return value + this->BaseValue;
}

double CSRBFModel::EvaluateLevelValue(int k, const double x[3]) const
{
  LevelSums sums;
  AccumulateLevelSums(this->Levels[k], this->GradientScale, x, 0, sums);
  return sums.V[0] * (1.0 / (sums.V[1] + this->BlendFloor)) + sums.V[2];
}

double CSRBFModel::FitLevelValue(int k, const double x[3]) const
{
  LevelSums sums;
  AccumulateLevelValues(this->Levels[k], this->GradientScale, x, sums);
  return sums.V[0] * (1.0 / (sums.V[1] + this->BlendFloor)) + sums.V[2];
}

double CSRBFModel::FitValue(const double x[3], int numLevels) const
{
  numLevels = this->ClampLevels(numLevels);
  double value = 0.0;
  for (int k = 0; k < numLevels; ++k)
  {
    value += this->FitLevelValue(k, x);
  }
  return value + this->BaseValue;
}

namespace
{
void ToJet(const LevelSums& sums, int which, int order, Jet& j)
{
  j.Clear();
  j.Value = sums.V[which];
  if (order >= 1)
    for (int a = 0; a < 3; ++a)
      j.Gradient[a] = sums.G[which][a];
  if (order >= 2)
    for (int k = 0; k < 6; ++k)
      j.Hessian[k] = sums.H[which][k];
  if (order >= 3)
    for (int k = 0; k < 10; ++k)
      j.Third[k] = sums.T[which][k];
}
} // namespace

void CSRBFModel::AccumulateLevel(int k, const double x[3], int order, Jet& acc) const
{
  const CSRBFLevel& level = this->Levels[k];
  Jet blend, density, rbf;
  if (order <= 3)
  {
    LevelSums sums;
    AccumulateLevelSums(level, this->GradientScale, x, order, sums);
    ToJet(sums, 0, order, blend);
    ToJet(sums, 1, order, density);
    ToJet(sums, 2, order, rbf);
  }
  else
  {
    const double sigma2 = level.SupportRadius * level.SupportRadius;
    const double invSigma = 1.0 / level.SupportRadius;
    const double gs = this->GradientScale;
    const double* c = level.Centers.data();
    const double* nrm = level.Normals.data();
    const double* lambda = level.Coefficients.data();
    // Orders 0-3 from the lane sums (so they agree bitwise with every lower order), the fourth
    // derivatives from the generic kernel jets.
    LevelSums sums;
    AccumulateLevelSums(level, gs, x, 3, sums);
    Jet phi, blend4, density4, rbf4;
    level.Grid.ForEachNearbyRange(x,
      [&](std::size_t begin, std::size_t end)
      {
        for (std::size_t i = begin; i < end; ++i)
        {
          const double u[3] = { x[0] - c[3 * i], x[1] - c[3 * i + 1], x[2] - c[3 * i + 2] };
          const double r2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
          if (r2 < sigma2)
          {
            KernelJetInRange(u, r2, invSigma, order, phi);
            const double m[3] = { gs * nrm[3 * i], gs * nrm[3 * i + 1], gs * nrm[3 * i + 2] };
            AccumulateLinearTimesKernel(u, m, phi, order, blend4);
            AccumulateScaled(1.0, phi, order, density4);
            AccumulateScaled(lambda[i], phi, order, rbf4);
          }
        }
      });
    ToJet(sums, 0, 3, blend);
    ToJet(sums, 1, 3, density);
    ToJet(sums, 2, 3, rbf);
    blend.Fourth = blend4.Fourth;
    density.Fourth = density4.Fourth;
    rbf.Fourth = rbf4.Fourth;
  }
  density.Value += this->BlendFloor;
  Jet q;
  QuotientJet(blend, density, order, q);
  // acc += q + rbf, value summed as (q + rbf) to match EvaluateValue.
  const double value = q.Value + rbf.Value;
  q.Value = 0.0;
  rbf.Value = 0.0;
  AccumulateScaled(1.0, q, order, acc);
  AccumulateScaled(1.0, rbf, order, acc);
  acc.Value += value;
}

void CSRBFModel::EvaluateJet(const double x[3], int order, Jet& jet, int numLevels) const
{
  numLevels = this->ClampLevels(numLevels);
  jet.Clear();
  for (int k = 0; k < numLevels; ++k)
  {
    this->AccumulateLevel(k, x, order, jet);
  }
  jet.Value += this->BaseValue;
}

} // namespace rv

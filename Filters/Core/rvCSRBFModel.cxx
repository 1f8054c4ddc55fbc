#include "rvCSRBFModel.h"

#include "rvWendland.h"

namespace rv
{

std::vector<std::size_t> CSRBFModel::AddLevel(
  double supportRadius, const std::vector<double>& centers, const std::vector<double>& normals)
{
  CSRBFLevel level;
  level.SupportRadius = supportRadius;
  const std::size_t n = centers.size() / 3;
  std::vector<std::size_t> order = level.Grid.Build(centers.data(), n, supportRadius);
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
  // Same arithmetic and summation order as EvaluateJet, so both give bitwise the same value.
  numLevels = this->ClampLevels(numLevels);
  double value = 0.0;
  const double gs = this->GradientScale;
  for (int k = 0; k < numLevels; ++k)
  {
    const CSRBFLevel& level = this->Levels[k];
    const double sigma2 = level.SupportRadius * level.SupportRadius;
    const double invSigma = 1.0 / level.SupportRadius;
    const double* c = level.Centers.data();
    const double* nrm = level.Normals.data();
    const double* lambda = level.Coefficients.data();
    double blend = 0.0, density = 0.0, rbf = 0.0;
    level.Grid.ForEachNearbyRange(x,
      [&](std::size_t begin, std::size_t end)
      {
        for (std::size_t i = begin; i < end; ++i)
        {
          const double u0 = x[0] - c[3 * i], u1 = x[1] - c[3 * i + 1], u2 = x[2] - c[3 * i + 2];
          const double r2 = u0 * u0 + u1 * u1 + u2 * u2;
          if (r2 < sigma2)
          {
            const double phi = WendlandC4::Value(std::sqrt(r2) * invSigma);
            const double g = (gs * nrm[3 * i]) * u0 + (gs * nrm[3 * i + 1]) * u1 +
              (gs * nrm[3 * i + 2]) * u2;
            blend += g * phi;
            density += 1.0 * phi;
            rbf += lambda[i] * phi;
          }
        }
      });
    value += blend * (1.0 / (density + this->BlendFloor)) + rbf;
  }
  return value + this->BaseValue;
}

void CSRBFModel::AccumulateLevel(int k, const double x[3], int order, Jet& acc) const
{
  const CSRBFLevel& level = this->Levels[k];
  const double sigma2 = level.SupportRadius * level.SupportRadius;
  const double invSigma = 1.0 / level.SupportRadius;
  const double gs = this->GradientScale;
  const double* c = level.Centers.data();
  const double* nrm = level.Normals.data();
  const double* lambda = level.Coefficients.data();
  Jet blend, density, rbf, phi;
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
          AccumulateLinearTimesKernel(u, m, phi, order, blend);
          AccumulateScaled(1.0, phi, order, density);
          AccumulateScaled(lambda[i], phi, order, rbf);
        }
      }
    });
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

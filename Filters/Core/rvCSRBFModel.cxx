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

namespace
{
/**
 * Jets (order <= 3) of the three sums of a level at x, in one pass over its neighbours:
 * blend = sum g_i phi_i, density = sum phi_i, rbf = sum lambda_i phi_i, with the kernel tensors written
 * out component by component (phi_a = A u_a, phi_ab = A d_ab + B u_a u_b, phi_abc = B (d u + d u + d u)
 * + C u_a u_b u_c, C u^3 = (C r) u^3 / r; rvWendland.h) so the loop is branch-free. Values are summed
 * exactly as in CSRBFModel::EvaluateValue.
 */
struct LevelSums
{
  double V[3] = { 0.0, 0.0, 0.0 };   // blend, density, rbf values
  double G[3][3] = {};               // [sum][a]
  double H[3][6] = {};
  double T[3][10] = {};
};

void AccumulateLevelFast(const CSRBFLevel& level, double gs, const double x[3], int order, LevelSums& acc)
{
  const double sigma2 = level.SupportRadius * level.SupportRadius;
  const double invSigma = 1.0 / level.SupportRadius;
  const double invSigma2 = invSigma * invSigma;
  const double invSigma4 = invSigma2 * invSigma2;
  const double invSigma5 = invSigma4 * invSigma;
  const double* c = level.Centers.data();
  const double* nrm = level.Normals.data();
  const double* lambda = level.Coefficients.data();
  level.Grid.ForEachNearbyRange(x,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t i = begin; i < end; ++i)
      {
        const double ux = x[0] - c[3 * i], uy = x[1] - c[3 * i + 1], uz = x[2] - c[3 * i + 2];
        const double r2 = ux * ux + uy * uy + uz * uz;
        if (!(r2 < sigma2))
        {
          continue;
        }
        const double r = std::sqrt(r2);
        const double s = r * invSigma;
        const double t = 1.0 - s;
        const double t2 = t * t;
        const double t4 = t2 * t2;
        const double phi = t4 * t2 * (35.0 * s * s + 18.0 * s + 3.0) * (1.0 / 3.0);
        const double mx = gs * nrm[3 * i], my = gs * nrm[3 * i + 1], mz = gs * nrm[3 * i + 2];
        const double g = mx * ux + my * uy + mz * uz;
        const double w = lambda[i];
        acc.V[0] += g * phi;
        acc.V[1] += phi;
        acc.V[2] += w * phi;
        if (order < 1)
        {
          continue;
        }
        const double A = -(56.0 / 3.0) * (5.0 * s + 1.0) * t4 * t * invSigma2;
        const double p[3] = { A * ux, A * uy, A * uz };
        const double m[3] = { mx, my, mz };
        for (int a = 0; a < 3; ++a)
        {
          acc.G[0][a] += m[a] * phi + g * p[a];
          acc.G[1][a] += p[a];
          acc.G[2][a] += w * p[a];
        }
        if (order < 2)
        {
          continue;
        }
        const double B = 560.0 * t4 * invSigma4;
        const double h[6] = { A + B * ux * ux, B * ux * uy, B * ux * uz, A + B * uy * uy, B * uy * uz,
          A + B * uz * uz };
        const double hm[6] = { 2 * mx * p[0], mx * p[1] + my * p[0], mx * p[2] + mz * p[0],
          2 * my * p[1], my * p[2] + mz * p[1], 2 * mz * p[2] };
        for (int k = 0; k < 6; ++k)
        {
          acc.H[0][k] += g * h[k] + hm[k];
          acc.H[1][k] += h[k];
          acc.H[2][k] += w * h[k];
        }
        if (order < 3)
        {
          continue;
        }
        const double C = r > 0.0 ? -2240.0 * t2 * t * invSigma5 / r : 0.0;
        const double Cx = C * ux, Cy = C * uy, Cz = C * uz;
        const double q[10] = {
          3 * B * ux + Cx * ux * ux,  // xxx
          B * uy + Cx * ux * uy,      // xxy
          B * uz + Cx * ux * uz,      // xxz
          B * ux + Cx * uy * uy,      // xyy
          Cx * uy * uz,               // xyz
          B * ux + Cx * uz * uz,      // xzz
          3 * B * uy + Cy * uy * uy,  // yyy
          B * uz + Cy * uy * uz,      // yyz
          B * uy + Cy * uz * uz,      // yzz
          3 * B * uz + Cz * uz * uz,  // zzz
        };
        // m_a phi_bc + m_b phi_ac + m_c phi_ab for each sorted (a, b, c); h in Sym2 order.
        const double qm[10] = {
          3 * mx * h[0],                       // xxx
          2 * mx * h[1] + my * h[0],           // xxy
          2 * mx * h[2] + mz * h[0],           // xxz
          mx * h[3] + 2 * my * h[1],           // xyy
          mx * h[4] + my * h[2] + mz * h[1],   // xyz
          mx * h[5] + 2 * mz * h[2],           // xzz
          3 * my * h[3],                       // yyy
          2 * my * h[4] + mz * h[3],           // yyz
          my * h[5] + 2 * mz * h[4],           // yzz
          3 * mz * h[5],                       // zzz
        };
        for (int k = 0; k < 10; ++k)
        {
          acc.T[0][k] += g * q[k] + qm[k];
          acc.T[1][k] += q[k];
          acc.T[2][k] += w * q[k];
        }
      }
    });
}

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
    AccumulateLevelFast(level, this->GradientScale, x, order, sums);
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
    Jet phi;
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

// SPDX-License-Identifier: BSD-3-Clause
#include "rvAnalyticSurface.h"

#include "rvTaylor.h"

#include <cmath>
#include <cstring>

namespace rv
{

namespace
{
using std::cos;
using std::exp;
using std::sin;
using std::sqrt;

constexpr double BlobCenters[4][3] = { { -0.6875, -0.25, 0.0 }, { 0.625, -0.3125, 0.125 },
  { 0.0625, 0.625, -0.125 }, { 0.0, 0.0625, 0.6875 } };
constexpr double BlobWidths[4] = { 0.38, 0.42, 0.35, 0.33 };

constexpr int NumberOfBumps = 7;
/// Bump directions (normalised at use), heights and the common angular width.
constexpr double BumpDirections[NumberOfBumps][3] = { { 1, 0.2, 0.1 }, { -0.3, 1, 0.2 },
  { 0.1, -0.2, 1 }, { -1, -0.4, 0.5 }, { 0.4, -1, -0.6 }, { 0.2, 0.6, -1 }, { -0.5, -0.3, -0.8 } };
constexpr double BumpHeights[NumberOfBumps] = { 0.12, 0.1, 0.14, 0.09, 0.11, 0.13, 0.1 };
constexpr double BumpWidth = 0.35;

/// F on a generic scalar (double, or Taylor4 for derivatives).
template <typename S>
S Value(AnalyticSurfaceKind kind, const S x[3])
{
  switch (kind)
  {
    case AnalyticSurfaceKind::DodecahedronLike:
    {
      const S x2 = x[0] * x[0], y2 = x[1] * x[1], z2 = x[2] * x[2];
      return x2 * x2 * x2 + y2 * y2 * y2 + z2 * z2 * z2 +
        20.0 * (x2 * x2 * y2 + y2 * y2 * z2 + z2 * z2 * x2) - 1.0;
    }
    case AnalyticSurfaceKind::Ellipsoid:
      return x[0] * x[0] + x[1] * x[1] * (1.0 / (0.75 * 0.75)) + x[2] * x[2] * (1.0 / (0.5 * 0.5)) -
        1.0;
    case AnalyticSurfaceKind::Blob:
    {
      S sum(0.0);
      for (int i = 0; i < 4; ++i)
      {
        const S dx = x[0] - BlobCenters[i][0], dy = x[1] - BlobCenters[i][1],
                dz = x[2] - BlobCenters[i][2];
        sum += exp((dx * dx + dy * dy + dz * dz) * (-0.5 / (BlobWidths[i] * BlobWidths[i])));
      }
      return 0.5 - sum;
    }
    case AnalyticSurfaceKind::Torus:
    {
      // rho^2 is floored so that F stays finite on the axis (far from the surface).
      const S rho2 = x[0] * x[0] + x[1] * x[1] + 1e-12;
      const S rho = sqrt(rho2);
      const S cos2phi = (x[0] * x[0] - x[1] * x[1]) / rho2;
      const S radial = (rho - (1.0 + 0.15 * cos2phi)) * (1.0 / 0.55);
      const S vertical = x[2] * (1.0 / 0.65);
      return radial * radial + vertical * vertical - 1.0;
    }
    case AnalyticSurfaceKind::BumpySphere:
    {
      const S r = sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + 1e-12);
      const S inv = 1.0 / r;
      S bumps(0.0);
      for (int j = 0; j < NumberOfBumps; ++j)
      {
        const double* d = BumpDirections[j];
        const double dn = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        const S u0 = x[0] * inv - d[0] / dn, u1 = x[1] * inv - d[1] / dn, u2 = x[2] * inv - d[2] / dn;
        bumps += BumpHeights[j] * exp((u0 * u0 + u1 * u1 + u2 * u2) * (-0.5 / (BumpWidth * BumpWidth)));
      }
      return r - 1.0 - bumps;
    }
    case AnalyticSurfaceKind::BumpyEllipsoid:
      return x[0] * x[0] + x[1] * x[1] * (1.0 / (0.8 * 0.8)) + x[2] * x[2] * (1.0 / (0.6 * 0.6)) - 1.0 +
        0.2 * sin(6.0 * x[0]) * sin(6.0 * x[1]) * sin(6.0 * x[2]);
  }
  return S(0.0);
}
} // namespace

const char* AnalyticSurface::Name(AnalyticSurfaceKind kind)
{
  switch (kind)
  {
    case AnalyticSurfaceKind::DodecahedronLike:
      return "fig5";
    case AnalyticSurfaceKind::Ellipsoid:
      return "ellipsoid";
    case AnalyticSurfaceKind::Blob:
      return "blob";
    case AnalyticSurfaceKind::Torus:
      return "torus";
    case AnalyticSurfaceKind::BumpySphere:
      return "bumpy-sphere";
    case AnalyticSurfaceKind::BumpyEllipsoid:
      return "bumpy-ellipsoid";
  }
  return "";
}

bool AnalyticSurface::FromName(const char* name, AnalyticSurfaceKind& kind)
{
  for (int i = 0; i < NumberOfAnalyticSurfaces; ++i)
  {
    const auto k = static_cast<AnalyticSurfaceKind>(i);
    if (name && std::strcmp(name, Name(k)) == 0)
    {
      kind = k;
      return true;
    }
  }
  return false;
}

double AnalyticSurface::Evaluate(const double x[3]) const
{
  return Value(this->Kind, x);
}

void AnalyticSurface::EvaluateJet(const double x[3], int order, Jet& jet) const
{
  const Taylor4 t[3] = { Taylor4::Variable(0, x[0]), Taylor4::Variable(1, x[1]),
    Taylor4::Variable(2, x[2]) };
  Value(this->Kind, t).ToJet(order, jet);
}

void AnalyticSurface::GetBounds(double bounds[6]) const
{
  double half[3] = { 1.15, 1.15, 1.15 };
  switch (this->Kind)
  {
    case AnalyticSurfaceKind::DodecahedronLike:
      break;
    case AnalyticSurfaceKind::Ellipsoid:
      half[0] = 1.05;
      half[1] = 0.8;
      half[2] = 0.55;
      break;
    case AnalyticSurfaceKind::Blob:
      half[0] = half[1] = half[2] = 1.35;
      break;
    case AnalyticSurfaceKind::Torus:
      half[0] = 1.75;
      half[1] = 1.45;
      half[2] = 0.7;
      break;
    case AnalyticSurfaceKind::BumpySphere:
      half[0] = half[1] = half[2] = 1.2;
      break;
    case AnalyticSurfaceKind::BumpyEllipsoid:
      half[0] = 1.1;
      half[1] = 0.9;
      half[2] = 0.7;
      break;
  }
  for (int a = 0; a < 3; ++a)
  {
    bounds[2 * a] = -half[a];
    bounds[2 * a + 1] = half[a];
  }
}

} // namespace rv

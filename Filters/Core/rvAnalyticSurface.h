// SPDX-License-Identifier: BSD-3-Clause
// RidgeValley numerical core (no VTK): closed-form test surfaces with exact derivatives to 4th order.
#ifndef rvAnalyticSurface_h
#define rvAnalyticSurface_h

#include "rvJet.h"

namespace rv
{

/**
 * The analytic surfaces of the accuracy checks, each F(x) = 0 with F < 0 inside (outward gradient),
 * of unit size (bounding boxes within [-1.75, 1.75]^3), smooth wherever they are evaluated:
 * - DodecahedronLike: the paper's Fig. 5 surface x^6 + y^6 + z^6 + 20 (x^4 y^2 + y^4 z^2 + z^4 x^2) = 1;
 * - Ellipsoid: x^2 + (y / 0.75)^2 + (z / 0.5)^2 = 1;
 * - Blob: four merged Gaussians, 0.5 - sum_i exp(-|x - p_i|^2 / (2 s_i^2)) = 0 (round lobes joined
 *   by creases, a shape on which curvature derivatives are small next to the curvature);
 * - Torus: an oval ring, R(phi) = 1 + 0.15 cos 2 phi, with a fat elliptic tube of half-axes 0.55
 *   (radial) and 0.65 (z): ((rho - R(phi)) / 0.55)^2 + (z / 0.65)^2 = 1, rho^2 = x^2 + y^2 (valleys
 *   on the inner side);
 * - BumpySphere: |x| = 1 + sum_j a_j exp(-|x/|x| - d_j|^2 / (2 w^2)), seven smooth bumps;
 * - BumpyEllipsoid: x^2 + (y / 0.8)^2 + (z / 0.6)^2 - 1 + 0.2 sin 6x sin 6y sin 6z = 0.
 * Derivatives come from truncated Taylor arithmetic (rvTaylor.h): exact up to rounding.
 */
enum class AnalyticSurfaceKind
{
  DodecahedronLike,
  Ellipsoid,
  Blob,
  Torus,
  BumpySphere,
  BumpyEllipsoid
};

constexpr int NumberOfAnalyticSurfaces = 6;

class AnalyticSurface
{
public:
  explicit AnalyticSurface(AnalyticSurfaceKind kind = AnalyticSurfaceKind::DodecahedronLike)
    : Kind(kind)
  {
  }

  AnalyticSurfaceKind GetKind() const { return this->Kind; }
  /// Short name: fig5, ellipsoid, blob, torus, bumpy-sphere, bumpy-ellipsoid.
  static const char* Name(AnalyticSurfaceKind kind);
  /// The kind of a Name(), or false if none has it.
  static bool FromName(const char* name, AnalyticSurfaceKind& kind);

  double Evaluate(const double x[3]) const;
  /// Value and derivatives up to `order` (0..4) at x. Re-entrant.
  void EvaluateJet(const double x[3], int order, Jet& jet) const;
  /// A box that contains the surface with a margin of a few percent (xmin xmax ymin ymax zmin zmax).
  void GetBounds(double bounds[6]) const;

private:
  AnalyticSurfaceKind Kind;
};

} // namespace rv

#endif

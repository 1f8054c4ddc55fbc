// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkAnalyticSurfaceFunction
 * @brief   closed-form test surfaces with exact derivatives up to fourth order
 *
 * The surfaces of RidgeValley's accuracy checks (rv::AnalyticSurface): the paper's Fig. 5
 * dodecahedron-like surface, an ellipsoid, a blob of four merged Gaussians, an oval torus with an
 * elliptic tube, a sphere with seven smooth bumps and an ellipsoid with sinusoidal bumps. Each is
 * F = 0 with F < 0 inside (VTK's convention) and of unit size; GetSurfaceBounds() gives a box that
 * holds it, for vtkImplicitSurfaceSource. Derivatives are exact (truncated Taylor arithmetic), so
 * curvatures, curvature derivatives and lines computed from them are ground truth.
 *
 * @warning Re-entrant (thread-safe evaluation).
 */
#ifndef vtkAnalyticSurfaceFunction_h
#define vtkAnalyticSurfaceFunction_h

#include "RidgeValleyFiltersModule.h" // for export macro
#include "vtkDifferentiableImplicitFunction.h"

#include "rvAnalyticSurface.h" // for rv::AnalyticSurface

class RIDGEVALLEYFILTERS_EXPORT vtkAnalyticSurfaceFunction : public vtkDifferentiableImplicitFunction
{
public:
  static vtkAnalyticSurfaceFunction* New();
  vtkTypeMacro(vtkAnalyticSurfaceFunction, vtkDifferentiableImplicitFunction);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Surface
  {
    DODECAHEDRON_LIKE = 0,
    ELLIPSOID,
    BLOB,
    TORUS,
    BUMPY_SPHERE,
    BUMPY_ELLIPSOID
  };

  ///@{
  /// The surface (default DODECAHEDRON_LIKE).
  void SetSurface(int surface);
  int GetSurface() const { return static_cast<int>(this->Function.GetKind()); }
  ///@}

  /// Selects a surface by its short name (fig5, ellipsoid, blob, torus, bumpy-sphere,
  /// bumpy-ellipsoid); false if no surface has that name.
  bool SetSurfaceByName(const char* name);
  const char* GetSurfaceName() const { return rv::AnalyticSurface::Name(this->Function.GetKind()); }

  /// A box holding the surface (xmin xmax ymin ymax zmin zmax).
  void GetSurfaceBounds(double bounds[6]) const { this->Function.GetBounds(bounds); }

  using vtkDifferentiableImplicitFunction::EvaluateFunction;
  using vtkDifferentiableImplicitFunction::EvaluateGradient;
  double EvaluateFunction(double x[3]) override { return this->Function.Evaluate(x); }
  int GetMaximumDerivativeOrder() const override { return 4; }
  void EvaluateJet(const double x[3], int order, rv::Jet& jet) const override
  {
    this->Function.EvaluateJet(x, order, jet);
  }

protected:
  vtkAnalyticSurfaceFunction() = default;
  ~vtkAnalyticSurfaceFunction() override = default;

  rv::AnalyticSurface Function;

private:
  vtkAnalyticSurfaceFunction(const vtkAnalyticSurfaceFunction&) = delete;
  void operator=(const vtkAnalyticSurfaceFunction&) = delete;
};

#endif

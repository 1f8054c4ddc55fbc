// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkImplicitSurfaceSource
 * @brief   triangle mesh of the zero set of an implicit function, outward oriented
 *
 * Samples the implicit function on a regular grid of SampleDimensions over ModelBounds and extracts the
 * zero level set with flying edges. Every triangle is then oriented so that its normal agrees with the
 * function's gradient (outwards for VTK's F < 0 inside convention), points are merged. With
 * ProjectVertices (default on) every vertex is then moved onto F = 0 by Newton steps: flying edges
 * places vertices by linear interpolation along grid edges, an O(h^2) error that repeats with the grid
 * period and shows up in third derivatives as ripples; projected vertices make a clean mesh. Optionally
 * each vertex is displaced by Gaussian noise of standard deviation NoiseLevel (relative to the bounding
 * box diagonal of the result) per coordinate, with a fixed Seed for reproducibility.
 *
 * Used for the analytic test surfaces, the built-in demo (the paper's Fig. 5 surface) and the
 * benchmark's scale series.
 *
 * Pieces: asked for piece p > 0 of several (a distributed pipeline), the output is empty; piece 0 is
 * the whole mesh.
 */
#ifndef vtkImplicitSurfaceSource_h
#define vtkImplicitSurfaceSource_h

#include "RidgeValleyFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class vtkImplicitFunction;

class RIDGEVALLEYFILTERS_EXPORT vtkImplicitSurfaceSource : public vtkPolyDataAlgorithm
{
public:
  static vtkImplicitSurfaceSource* New();
  vtkTypeMacro(vtkImplicitSurfaceSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The function whose zero set is meshed (required).
  void SetImplicitFunction(vtkImplicitFunction* f);
  vtkGetObjectMacro(ImplicitFunction, vtkImplicitFunction);
  ///@}

  ///@{
  /// Sampling box (default -1.2..1.2 on each axis) and grid dimensions (default 64^3).
  vtkSetVector6Macro(ModelBounds, double);
  vtkGetVector6Macro(ModelBounds, double);
  vtkSetVector3Macro(SampleDimensions, int);
  vtkGetVector3Macro(SampleDimensions, int);
  ///@}

  ///@{
  /// Move the vertices onto F = 0 (default on).
  vtkSetMacro(ProjectVertices, bool);
  vtkGetMacro(ProjectVertices, bool);
  vtkBooleanMacro(ProjectVertices, bool);
  ///@}

  ///@{
  /// Gaussian vertex noise, relative to the bounding diagonal (default 0), and its seed (default 1).
  vtkSetClampMacro(NoiseLevel, double, 0.0, 1.0);
  vtkGetMacro(NoiseLevel, double);
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  ///@}

  vtkMTimeType GetMTime() override;

  /// What NoiseLevel and Seed do, for any mesh: every coordinate of every point displaced by Gaussian
  /// noise of standard deviation level * (bounding-box diagonal), from a generator seeded with seed;
  /// level <= 0 leaves the mesh alone.
  static void AddNoise(vtkPolyData* mesh, double level, int seed);

protected:
  vtkImplicitSurfaceSource();
  ~vtkImplicitSurfaceSource() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// RequestData's work, which RequestData runs under vtkRidgeValleyGuard.
  int Process(vtkInformation*, vtkInformationVector**, vtkInformationVector*);

  vtkImplicitFunction* ImplicitFunction = nullptr;
  double ModelBounds[6] = { -1.2, 1.2, -1.2, 1.2, -1.2, 1.2 };
  int SampleDimensions[3] = { 64, 64, 64 };
  bool ProjectVertices = true;
  double NoiseLevel = 0.0;
  int Seed = 1;

private:
  vtkImplicitSurfaceSource(const vtkImplicitSurfaceSource&) = delete;
  void operator=(const vtkImplicitSurfaceSource&) = delete;
};

#endif

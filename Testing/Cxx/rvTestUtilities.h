// SPDX-License-Identifier: BSD-3-Clause
// Shared helpers of the RidgeValley GTest suites.
#ifndef rvTestUtilities_h
#define rvTestUtilities_h

#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

class vtkImplicitFunction;
class vtkPolyData;

namespace rvtest
{
/**
 * Every VTK error or warning printed during a test fails it (as VTK's own test policy does), unless a
 * ScopedExpectMessages is alive: then messages are collected for the test to inspect.
 */
class ScopedExpectMessages
{
public:
  ScopedExpectMessages();
  ~ScopedExpectMessages();
  bool HasError(const std::string& substring) const;
  bool HasWarning(const std::string& substring) const;
  int NumberOfErrors() const;
  int NumberOfWarnings() const;
  std::string All() const;
};

/// Installs the capturing output window (called by main).
void InstallVTKMessagePolicy();

/// Base fixture of every suite: TearDown fails the test on any VTK error or warning it did not expect.
class Test : public testing::Test
{
protected:
  void SetUp() override;
  void TearDown() override;
};

/// Outward-oriented triangle mesh of f = 0 over bounds, sampled on an n^3 grid.
vtkSmartPointer<vtkPolyData> MeshImplicit(
  vtkImplicitFunction* f, const double bounds[6], int n, double noise = 0.0, int seed = 1);

/// Sampling box used for the paper's Fig. 5 surface x^6+y^6+z^6+20(x^4y^2+y^4z^2+z^4x^2) = 1.
extern const double Figure5Bounds[6];

/// The lines of vtkRidgeValleyLines with default settings (a copy of its output).
vtkSmartPointer<vtkPolyData> RidgeValleyLines(vtkPolyData* mesh);

/// Icosphere-based ellipsoid mesh (subdivision level `subdiv`: 10 * 4^subdiv + 2 vertices).
vtkSmartPointer<vtkPolyData> MakeEllipsoid(double a, double b, double c, int subdiv);

/// Two tracings with more than 10 polylines and the same points, bitwise, in the same order.
void ExpectSameLines(vtkPolyData* a, vtkPolyData* b);

/// Directory of the real scans (RIDGEVALLEY_DATA_DIR at configure time or in the environment); empty if
/// none.
std::string DataDirectory();
/// Reads a mesh with vtkTriangleMeshReader (empty if unreadable).
vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path);
} // namespace rvtest

#endif

// SPDX-License-Identifier: BSD-3-Clause
// Fuzz-style robustness: randomly perturbed and corrupted meshes through the whole pipeline never
// crash and always give structurally valid output (or an empty output with an error message).
#include "rvTestUtilities.h"

#include "vtkRidgeValleyArrayNames.h"
#include "vtkRidgeValleyLines.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <limits>
#include <array>
#include <random>
#include <vector>

using FuzzTest = rvtest::Test;
namespace names = vtkRidgeValleyArrayNames;

namespace
{
/// One random corruption of a copy of `base` (points and triangles).
vtkSmartPointer<vtkPolyData> Corrupt(vtkPolyData* base, std::mt19937& rng)
{
  std::uniform_int_distribution<int> kind(0, 7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const vtkIdType np = base->GetNumberOfPoints();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->DeepCopy(base->GetPoints());
  std::vector<std::array<vtkIdType, 3>> tris;
  vtkIdType n;
  const vtkIdType* ids;
  base->GetPolys()->InitTraversal();
  while (base->GetPolys()->GetNextCell(n, ids))
    tris.push_back({ ids[0], ids[1], ids[2] });
  const int k = kind(rng);
  const double rate = std::pow(10.0, -3.0 * u(rng)); // 1e-3 .. 1 of the elements
  std::normal_distribution<double> noise(0.0, 0.01 * u(rng));
  for (auto& t : tris)
  {
    if (u(rng) > rate)
      continue;
    switch (k)
    {
      case 0: t = { -1, -1, -1 }; break;                                    // delete
      case 1: std::swap(t[1], t[2]); break;                                  // flip
      case 2: t[2] = t[1]; break;                                            // degenerate
      case 3: t[0] = static_cast<vtkIdType>(u(rng) * (np - 1)); break;       // random rewiring
      default: break;
    }
  }
  for (vtkIdType i = 0; i < np; ++i)
  {
    double p[3];
    pts->GetPoint(i, p);
    if (k == 4 && u(rng) < rate) // NaN / infinite coordinates
      p[static_cast<int>(u(rng) * 2.99)] =
        u(rng) < 0.5 ? std::numeric_limits<double>::quiet_NaN() : std::numeric_limits<double>::infinity();
    if (k == 5) // noise on every vertex
      for (double& x : p)
        x += noise(rng);
    if (k == 6 && u(rng) < rate) // collapse onto a neighbour-ish point (duplicates)
      pts->GetPoint((i + 1) % np, p);
    pts->SetPoint(i, p);
  }
  vtkNew<vtkCellArray> cells;
  for (const auto& t : tris)
    if (t[0] >= 0)
      cells->InsertNextCell(3, t.data());
  if (k == 7) // only a handful of triangles left
  {
    cells->Initialize();
    const int keep = 1 + static_cast<int>(u(rng) * 10);
    for (int i = 0; i < keep && i < static_cast<int>(tris.size()); ++i)
      cells->InsertNextCell(3, tris[i * 37 % tris.size()].data());
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(pts);
  mesh->SetPolys(cells);
  return mesh;
}

/// Structural validity of the lines: ids in range, arrays of the right size, finite values.
void ExpectValidLines(vtkPolyData* lines)
{
  const vtkIdType np = lines->GetNumberOfPoints();
  vtkIdType n;
  const vtkIdType* ids;
  lines->GetLines()->InitTraversal();
  while (lines->GetLines()->GetNextCell(n, ids))
  {
    ASSERT_GE(n, 2);
    for (vtkIdType q = 0; q < n; ++q)
      ASSERT_TRUE(ids[q] >= 0 && ids[q] < np);
  }
  if (lines->GetNumberOfCells() == 0)
    return;
  for (const char* name : { names::FeatureType, names::Strength, names::LineId })
  {
    vtkDataArray* a = lines->GetCellData()->GetArray(name);
    ASSERT_TRUE(a) << name;
    ASSERT_EQ(a->GetNumberOfTuples(), lines->GetNumberOfCells()) << name;
  }
  for (const char* name : { names::Curvature, names::Thickness })
  {
    vtkDataArray* a = lines->GetPointData()->GetArray(name);
    ASSERT_TRUE(a) << name;
    ASSERT_EQ(a->GetNumberOfTuples(), np) << name;
    for (vtkIdType i = 0; i < np; ++i)
      ASSERT_TRUE(std::isfinite(a->GetComponent(i, 0))) << name;
  }
  for (vtkIdType i = 0; i < np; ++i)
  {
    double p[3];
    lines->GetPoint(i, p);
    ASSERT_TRUE(std::isfinite(p[0] + p[1] + p[2]));
  }
}
} // namespace

TEST_F(FuzzTest, CorruptedMeshesNeverCrashAndGiveValidOutput)
{
  vtkSmartPointer<vtkPolyData> base = rvtest::MakeEllipsoid(1.0, 0.8, 0.6, 3); // 642 vertices
  std::mt19937 rng(20261213);
  const int runs = 300;
  int withLines = 0;
  for (int run = 0; run < runs; ++run)
  {
    vtkSmartPointer<vtkPolyData> mesh = Corrupt(base, rng);
    vtkNew<vtkRidgeValleyLines> lines;
    lines->SetInputData(mesh);
    rvtest::ScopedExpectMessages expect; // errors and warnings are allowed here; crashes are not
    lines->Update();
    ExpectValidLines(lines->GetOutput());
    if (HasFatalFailure())
    {
      FAIL() << "run " << run << ":\n" << expect.All();
    }
    withLines += lines->GetOutput()->GetNumberOfCells() > 0 ? 1 : 0;
  }
  std::cout << withLines << " of " << runs << " corrupted meshes still gave lines\n";
  EXPECT_GT(withLines, runs / 4);
}

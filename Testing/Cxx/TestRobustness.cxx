// SPDX-License-Identifier: BSD-3-Clause
// Awkward input that is still usable: a result, at most a summary warning, never garbage.
#include "rvTestUtilities.h"

#include "rvCoincidentPoints.h"
#include "rvMeshEdges.h"
#include "rvMeshNormals.h"

#include "vtkPolynomialImplicitFunction.h"
#include "vtkRidgeValleyAccuracy.h"
#include "vtkRidgeValleyArrayNames.h"
#include "vtkRidgeValleyLines.h"
#include "vtkRidgeValleyMesh.h"

#include "vtkCellArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkCellData.h"
#include "vtkClipPolyData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkMath.h"
#include "vtkOBJReader.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkTriangleFilter.h"
#include "vtkCSRBFImplicitFitter.h"
#include "vtkImplicitCurvature.h"
#include "vtkRidgeValleyExtractor.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <utility>

using RobustnessTest = rvtest::Test;
namespace names = vtkRidgeValleyArrayNames;

namespace
{
using rvtest::Figure5Bounds;


/// Fraction of `a`'s lines (both classes) within tol of `b`'s: {precision, recall}.
std::array<double, 2> Match(vtkPolyData* a, vtkPolyData* b, double tol, int type)
{
  double c[5];
  vtkRidgeValleyAccuracy::Compare(a, b, type, tol, 0.0, 0.0, c);
  return { c[0], c[1] };
}
} // namespace

TEST(OrientationTest, ConsistentMeshesAreKeptAndFlippedTrianglesRepaired)
{
  // An octahedron, outward (counter-clockwise seen from outside): 6 vertices, 8 triangles.
  const std::vector<std::int64_t> octahedron = { 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2,
    5, 3, 1, 5, 0, 3, 5 };
  std::vector<std::int64_t> t = octahedron;
  EXPECT_EQ(rv::OrientConsistently(t), 0u);
  EXPECT_EQ(t, octahedron);
  // One triangle flipped: the minority is turned back.
  t = octahedron;
  std::swap(t[4], t[5]);
  EXPECT_EQ(rv::OrientConsistently(t), 1u);
  EXPECT_EQ(t, octahedron);
  // Three flipped, among them two neighbours: still the minority.
  t = octahedron;
  for (int tri : { 0, 1, 6 })
    std::swap(t[3 * tri + 1], t[3 * tri + 2]);
  EXPECT_EQ(rv::OrientConsistently(t), 3u);
  EXPECT_EQ(t, octahedron);
  // A degenerate triangle and a non-manifold fin (an edge in three triangles) leave the decision to
  // the edge tables (the fast check is undecided): nothing to flip, nothing changed.
  for (const std::vector<std::int64_t>& extra : { std::vector<std::int64_t>{ 0, 0, 2 },
         std::vector<std::int64_t>{ 0, 2, 6 } })
  {
    t = octahedron;
    t.insert(t.end(), extra.begin(), extra.end());
    const std::vector<std::int64_t> before = t;
    EXPECT_EQ(rv::OrientConsistently(t), 0u);
    EXPECT_EQ(t, before);
  }
  // The fin traversing its edge the same way as the octahedron's triangle there (0 -> 2): the pairs
  // with two triangles are still consistent, so nothing flips either.
  t = octahedron;
  t.insert(t.end(), { 2, 0, 6 });
  EXPECT_EQ(rv::OrientConsistently(t), 0u);
}

TEST_F(RobustnessTest, InconsistentlyOrientedTrianglesAreRepaired)
{
  vtkNew<vtkPolynomialImplicitFunction> f;
  f->SetToDodecahedronLike();
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MeshImplicit(f, Figure5Bounds, 80);
  vtkSmartPointer<vtkPolyData> clean = rvtest::RidgeValleyLines(mesh);
  // Flip 10 % of the triangles.
  vtkNew<vtkPolyData> messy;
  messy->SetPoints(mesh->GetPoints());
  vtkNew<vtkCellArray> polys;
  std::mt19937 rng(5);
  vtkIdType n;
  const vtkIdType* ids;
  mesh->GetPolys()->InitTraversal();
  while (mesh->GetPolys()->GetNextCell(n, ids))
  {
    const vtkIdType flipped[3] = { ids[0], ids[2], ids[1] };
    polys->InsertNextCell(3, rng() % 10 == 0 ? flipped : ids);
  }
  messy->SetPolys(polys);
  vtkSmartPointer<vtkPolyData> repaired;
  {
    rvtest::ScopedExpectMessages expect;
    repaired = rvtest::RidgeValleyLines(messy);
    EXPECT_EQ(expect.NumberOfWarnings(), 1) << expect.All();
    EXPECT_TRUE(expect.HasWarning("inconsistently oriented")) << expect.All();
  }
  const double tol = 0.005 * vtkRidgeValleyAccuracy::Diagonal(mesh);
  for (int type = 1; type <= 2; ++type)
  {
    const auto m = Match(repaired, clean, tol, type);
    EXPECT_GE(m[0], 0.99) << type;
    EXPECT_GE(m[1], 0.99) << type;
  }
}

TEST_F(RobustnessTest, OpenBoundariesGiveNoFalseLinesAlongTheBorder)
{
  vtkNew<vtkPolynomialImplicitFunction> f;
  f->SetToDodecahedronLike();
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MeshImplicit(f, Figure5Bounds, 80);
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(0, 0, 0.35);
  plane->SetNormal(0, 0, -1); // keep z < 0.35
  vtkNew<vtkClipPolyData> clip;
  clip->SetInputData(mesh);
  clip->SetClipFunction(plane);
  clip->Update();
  vtkSmartPointer<vtkPolyData> open = rvtest::RidgeValleyLines(clip->GetOutput());
  vtkSmartPointer<vtkPolyData> closed = rvtest::RidgeValleyLines(mesh);
  const double tol = 0.005 * vtkRidgeValleyAccuracy::Diagonal(mesh);
  // Every line of the open mesh is a line of the closed one (no false lines along the cut), and the
  // open mesh's lines stay away from the cut.
  for (int type = 1; type <= 2; ++type)
  {
    const auto m = Match(open, closed, tol, type);
    std::cout << "open mesh type " << type << ": precision against the closed mesh " << m[0] << "\n";
    EXPECT_GE(m[0], 0.98) << type;
  }
  double zmax = -1e9;
  for (vtkIdType i = 0; i < open->GetNumberOfPoints(); ++i)
  {
    double p[3];
    open->GetPoint(i, p);
    zmax = std::max(zmax, p[2]);
  }
  EXPECT_GT(open->GetNumberOfCells(), 10);
  EXPECT_LT(zmax, 0.35 - 0.01);
}

TEST_F(RobustnessTest, VertexAndLineCellsMixedWithTrianglesAreIgnored)
{
  vtkNew<vtkPolynomialImplicitFunction> f;
  f->SetToDodecahedronLike();
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MeshImplicit(f, Figure5Bounds, 60);
  vtkNew<vtkPolyData> mixed;
  mixed->DeepCopy(mesh);
  vtkNew<vtkCellArray> verts, lines;
  const vtkIdType v[1] = { 5 };
  const vtkIdType l[3] = { 1, 2, 3 };
  verts->InsertNextCell(1, v);
  lines->InsertNextCell(3, l);
  mixed->SetVerts(verts);
  mixed->SetLines(lines);
  vtkSmartPointer<vtkPolyData> a = rvtest::RidgeValleyLines(mesh), b = rvtest::RidgeValleyLines(mixed);
  EXPECT_EQ(a->GetNumberOfCells(), b->GetNumberOfCells());
  EXPECT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
}

TEST_F(RobustnessTest, CADPartWithSharpCreasesGivesPlausibleLines)
{
  const std::string dir = rvtest::DataDirectory();
  if (dir.empty())
    GTEST_SKIP() << "no RIDGEVALLEY_DATA_DIR";
  vtkSmartPointer<vtkPolyData> fandisk = rvtest::ReadMesh(dir + "/fandisk.obj");
  ASSERT_GT(fandisk->GetNumberOfPoints(), 6000);
  vtkSmartPointer<vtkPolyData> lines;
  {
    rvtest::ScopedExpectMessages expect;
    lines = rvtest::RidgeValleyLines(fandisk);
    EXPECT_EQ(expect.NumberOfErrors(), 0) << expect.All();
    EXPECT_LE(expect.NumberOfWarnings(), 2) << expect.All();
  }
  // The creases of a CAD part are strong lines: a smooth fit rounds them but they remain the most
  // salient features, so there are long lines of high strength.
  vtkDataArray* strength = lines->GetCellData()->GetArray(names::Strength);
  ASSERT_TRUE(strength);
  double strongest = 0.0;
  for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c)
    strongest = std::max(strongest, strength->GetComponent(c, 0));
  std::cout << "fandisk: " << lines->GetNumberOfCells() << " polylines, strongest line T = "
            << strongest << "\n";
  EXPECT_GT(lines->GetNumberOfCells(), 10);
  EXPECT_GT(strongest, 5.0);
}

TEST_F(RobustnessTest, DuplicateTrianglesAreTheLaterCopiesOfAVertexSet)
{
  // Random triangles over few vertices (many repeats, in every corner order) against a map of the
  // first triangle of each vertex set; ids outside [0, numPoints) take the comparison sort.
  std::mt19937_64 rng(5);
  for (const std::int64_t offset : { std::int64_t(0), std::int64_t(1) << 33, std::int64_t(-7), std::int64_t(5) })
  {
    std::uniform_int_distribution<std::int64_t> id(offset, offset + 11);
    std::vector<std::int64_t> tris;
    for (int t = 0; t < 3000; ++t)
    {
      for (int q = 0; q < 3; ++q)
        tris.push_back(id(rng));
    }
    std::map<std::array<std::int64_t, 3>, std::size_t> first;
    std::vector<unsigned char> expected(tris.size() / 3, 0);
    std::size_t expectedCount = 0;
    for (std::size_t t = 0; t < tris.size() / 3; ++t)
    {
      std::array<std::int64_t, 3> k{ tris[3 * t], tris[3 * t + 1], tris[3 * t + 2] };
      std::sort(k.begin(), k.end());
      if (!first.emplace(k, t).second)
      {
        expected[t] = 1;
        ++expectedCount;
      }
    }
    rv::BigVector<unsigned char> drop;
    EXPECT_EQ(rv::DuplicateTriangles(tris.data(), tris.size() / 3, 17, drop), expectedCount);
    EXPECT_TRUE(std::equal(drop.begin(), drop.end(), expected.begin(), expected.end()))
      << "offset " << offset;
    EXPECT_GT(expectedCount, 2000u);
  }
}

TEST_F(RobustnessTest, DuplicateTrianglesNonManifoldFinsAndSeveralComponents)
{
  // Two separate ellipsoids (two components), one with every 50th triangle duplicated, plus a
  // non-manifold fin (a triangle hanging off an edge shared by two others).
  vtkSmartPointer<vtkPolyData> a = rvtest::MakeEllipsoid(1.0, 0.8, 0.6, 4);
  vtkNew<vtkPolyData> mesh;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  const vtkIdType na = a->GetNumberOfPoints();
  for (int copy = 0; copy < 2; ++copy)
  {
    for (vtkIdType i = 0; i < na; ++i)
    {
      double p[3];
      a->GetPoint(i, p);
      p[0] += 3.0 * copy;
      pts->InsertNextPoint(p);
    }
    vtkIdType n;
    const vtkIdType* ids;
    int k = 0;
    a->GetPolys()->InitTraversal();
    while (a->GetPolys()->GetNextCell(n, ids))
    {
      const vtkIdType t[3] = { ids[0] + copy * na, ids[1] + copy * na, ids[2] + copy * na };
      polys->InsertNextCell(3, t);
      if (copy == 0 && k++ % 50 == 0)
        polys->InsertNextCell(3, t); // duplicate
    }
  }
  // The fin: an extra point outside the first ellipsoid joined to the edge of its first triangle.
  vtkIdType n;
  const vtkIdType* ids;
  a->GetPolys()->InitTraversal();
  a->GetPolys()->GetNextCell(n, ids);
  double p0[3];
  a->GetPoint(ids[0], p0);
  const vtkIdType tip = pts->InsertNextPoint(1.5 * p0[0], 1.5 * p0[1], 1.5 * p0[2]);
  const vtkIdType fin[3] = { ids[0], ids[1], tip };
  polys->InsertNextCell(3, fin);
  // A non-manifold vertex: a triangle attached to the ellipsoid at vertex ids[2] only.
  double p2[3];
  a->GetPoint(ids[2], p2);
  const vtkIdType b1 = pts->InsertNextPoint(1.4 * p2[0], 1.4 * p2[1] + 0.1, 1.4 * p2[2]);
  const vtkIdType b2 = pts->InsertNextPoint(1.4 * p2[0] + 0.1, 1.4 * p2[1], 1.4 * p2[2]);
  const vtkIdType bowtie[3] = { ids[2], b1, b2 };
  polys->InsertNextCell(3, bowtie);
  mesh->SetPoints(pts);
  mesh->SetPolys(polys);

  vtkNew<vtkRidgeValleyLines> lines;
  lines->SetInputData(mesh);
  rvtest::ScopedExpectMessages expect;
  lines->Update();
  EXPECT_EQ(expect.NumberOfErrors(), 0) << expect.All();
  // Both ellipsoids keep their ridges: the equator ridge of each (k_max ridge in z = 0).
  vtkPolyData* out = lines->GetOutput();
  int onFirst = 0, onSecond = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    (p[0] < 1.5 ? onFirst : onSecond) += 1;
  }
  EXPECT_GT(onFirst, 20);
  EXPECT_GT(onSecond, 20);
  // No line point near the fin's tip (the non-manifold edge and its rings take no part).
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3], t[3];
    out->GetPoint(i, p);
    pts->GetPoint(tip, t);
    EXPECT_GT(std::sqrt(vtkMath::Distance2BetweenPoints(p, t)), 0.1);
  }
}

TEST_F(RobustnessTest, RepeatedTrianglesGiveTheLinesOfTheCleanMesh)
{
  // 5 % of the triangles repeated after themselves, and every triangle repeated reversed: one
  // warning with the count, and the clean mesh's lines bit for bit.
  vtkNew<vtkPolynomialImplicitFunction> f;
  f->SetToDodecahedronLike();
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MeshImplicit(f, Figure5Bounds, 40);
  vtkSmartPointer<vtkPolyData> clean = rvtest::RidgeValleyLines(mesh);
  for (const int every : { 20, 1 })
  {
    vtkNew<vtkCellArray> polys;
    vtkIdType n, repeated = 0, k = 0;
    const vtkIdType* ids;
    mesh->GetPolys()->InitTraversal();
    while (mesh->GetPolys()->GetNextCell(n, ids))
    {
      polys->InsertNextCell(n, ids);
      if (k++ % every == 0)
      {
        const vtkIdType copy[3] = { ids[0], every == 1 ? ids[2] : ids[1], every == 1 ? ids[1] : ids[2] };
        polys->InsertNextCell(3, copy);
        ++repeated;
      }
    }
    vtkNew<vtkPolyData> doubled;
    doubled->SetPoints(mesh->GetPoints());
    doubled->SetPolys(polys);
    vtkNew<vtkRidgeValleyLines> lines;
    lines->SetInputData(doubled);
    rvtest::ScopedExpectMessages expect;
    lines->Update();
    EXPECT_EQ(expect.NumberOfErrors(), 0) << expect.All();
    EXPECT_EQ(expect.NumberOfWarnings(), 1) << expect.All();
    EXPECT_TRUE(expect.HasWarning(std::to_string(repeated) +
      " repeated triangles (the same three vertices as an earlier one) ignored."))
      << expect.All();
    rvtest::ExpectSameLines(clean, lines->GetOutput());
  }
}

TEST(TriangleExtractionTest, AllTriangleArraysGiveWhatTheCellIteratorGives)
{
  // All triangles (read from the arrays directly, 64- and 32-bit storage), one of them degenerate,
  // against the same cells with a quad appended (the cell iterator's path): the same triangles first.
  for (const bool storage64 : { true, false })
  {
    vtkNew<vtkCellArray> triangles, mixed;
    if (storage64)
    {
      triangles->Use64BitStorage();
      mixed->Use64BitStorage();
    }
    else
    {
      triangles->Use32BitStorage();
      mixed->Use32BitStorage();
    }
    const vtkIdType cells[4][3] = { { 0, 1, 2 }, { 2, 1, 3 }, { 3, 3, 4 }, { 4, 2, 3 } };
    for (const auto& c : cells)
    {
      triangles->InsertNextCell(3, c);
      mixed->InsertNextCell(3, c);
    }
    const vtkIdType quad[4] = { 0, 2, 4, 5 };
    mixed->InsertNextCell(4, quad);
    vtkNew<vtkPoints> points; // ids 0..5 (the cells' ids must be points of the mesh)
    for (int i = 0; i < 6; ++i)
    {
      points->InsertNextPoint(i, i * i, 0.5 * i);
    }
    vtkNew<vtkPolyData> a, b;
    a->SetPoints(points);
    b->SetPoints(points);
    a->SetPolys(triangles);
    b->SetPolys(mixed);
    vtkRidgeValleyMesh::TriangleStatistics sa, sb;
    const std::vector<std::int64_t> ta = vtkRidgeValleyMesh::ExtractTriangles(a, &sa);
    const std::vector<std::int64_t> tb = vtkRidgeValleyMesh::ExtractTriangles(b, &sb);
    EXPECT_EQ(ta, (std::vector<std::int64_t>{ 0, 1, 2, 2, 1, 3, 4, 2, 3 }));
    ASSERT_EQ(tb.size(), ta.size() + 6);
    EXPECT_TRUE(std::equal(ta.begin(), ta.end(), tb.begin()));
    EXPECT_EQ(sa.Triangles, 3);
    EXPECT_EQ(sa.Degenerate, 1);
    EXPECT_EQ(sb.Triangles, 3);
    EXPECT_EQ(sb.Degenerate, 1);
    EXPECT_EQ(sb.Triangulated, 2);
  }
}

TEST_F(RobustnessTest, QuadsAreFanTriangulated)
{
  // A bumpy height field built of quads (fan-triangulated internally, like any polygon) gives the
  // lines of the same surface triangulated by vtkTriangleFilter.
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  const int n = 90;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
    {
      const double x = -1.0 + 2.0 * i / n, y = -1.0 + 2.0 * j / n;
      pts->InsertNextPoint(x, y, 0.3 * std::exp(-4 * (x * x + 2 * y * y)) + 0.1 * std::sin(3 * x));
    }
  vtkNew<vtkCellArray> quads;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
    {
      const vtkIdType q[4] = { j * (n + 1) + i, j * (n + 1) + i + 1, (j + 1) * (n + 1) + i + 1,
        (j + 1) * (n + 1) + i };
      quads->InsertNextCell(4, q);
    }
  vtkNew<vtkPolyData> quadMesh;
  quadMesh->SetPoints(pts);
  quadMesh->SetPolys(quads);
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(quadMesh);
  triangulate->Update();
  vtkSmartPointer<vtkPolyData> fromQuads = rvtest::RidgeValleyLines(quadMesh);
  vtkSmartPointer<vtkPolyData> fromTriangles = rvtest::RidgeValleyLines(triangulate->GetOutput());
  ASSERT_GT(fromQuads->GetNumberOfCells(), 3);
  const double tol = 0.005 * vtkRidgeValleyAccuracy::Diagonal(quadMesh);
  for (int type = 1; type <= 2; ++type)
  {
    double c[5];
    vtkRidgeValleyAccuracy::Compare(fromQuads, fromTriangles, type, tol, 0.5, 0.25, c);
    std::cout << "quads vs triangles, type " << type << ": precision " << c[0] << " (length " << c[3]
              << ")\n";
    EXPECT_GE(c[0], 0.95) << type;
  }
}

TEST_F(RobustnessTest, IsolatedVerticesAreIgnoredAndMarkedInvalid)
{
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MakeEllipsoid(1.0, 0.8, 0.6, 4);
  vtkSmartPointer<vtkPolyData> clean = rvtest::RidgeValleyLines(mesh);
  vtkNew<vtkPolyData> withIsolated;
  withIsolated->DeepCopy(mesh);
  withIsolated->GetPoints()->InsertNextPoint(3.0, 3.0, 3.0); // far away, in no triangle
  withIsolated->GetPoints()->InsertNextPoint(0.0, 0.0, 0.0); // inside, in no triangle
  vtkNew<vtkRidgeValleyLines> lines;
  lines->SetInputData(withIsolated);
  rvtest::ScopedExpectMessages expect;
  lines->Update();
  EXPECT_EQ(expect.NumberOfErrors(), 0) << expect.All();
  EXPECT_TRUE(expect.HasWarning("2 point(s) without a usable normal")) << expect.All();
  EXPECT_EQ(lines->GetOutput()->GetNumberOfCells(), clean->GetNumberOfCells());
  vtkDataArray* valid =
    lines->GetCurvature()->GetOutput()->GetPointData()->GetArray(names::IsValid);
  EXPECT_EQ(valid->GetComponent(mesh->GetNumberOfPoints(), 0), 0.0); // the far one cannot project
}

TEST_F(RobustnessTest, CellPointIdsOutOfRangeAreAnErrorInEveryStage)
{
  // A triangle referring to a point past the last one, or to a negative id, or a cell array whose
  // offsets are not a cell array (decreasing; not ending at the connectivity's size): every stage
  // that reads the cells reports the mesh as unusable (one error) and gives an empty output, without
  // reading through the bad ids.
  vtkNew<vtkPolynomialImplicitFunction> f;
  f->SetToDodecahedronLike();
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MeshImplicit(f, Figure5Bounds, 30);
  const vtkIdType n = mesh->GetNumberOfPoints();
  std::vector<std::pair<std::string, vtkSmartPointer<vtkCellArray>>> cases;
  for (const vtkIdType bad : { n, n + 1000000, static_cast<vtkIdType>(-1) })
  {
    auto polys = vtkSmartPointer<vtkCellArray>::New();
    polys->DeepCopy(mesh->GetPolys());
    const vtkIdType ids[3] = { 0, 1, bad };
    polys->InsertNextCell(3, ids);
    cases.emplace_back("cells with point ids outside 0.." + std::to_string(n - 1) + " (e.g. " +
        std::to_string(bad) + "): not a usable mesh.",
      polys);
  }
  const std::string malformed = "Input has a malformed polygon or strip array (offsets not "
                                "increasing from 0 to the connectivity's size): not a usable mesh.";
  for (const bool decreasing : { true, false })
  {
    vtkNew<vtkIdTypeArray> offsets, connectivity;
    connectivity->DeepCopy(mesh->GetPolys()->GetConnectivityArray());
    offsets->DeepCopy(mesh->GetPolys()->GetOffsetsArray());
    const vtkIdType last = offsets->GetNumberOfValues() - 1;
    if (decreasing)
      offsets->SetValue(last / 2, offsets->GetValue(last / 2 - 1) - 2);
    else
      offsets->SetValue(last, offsets->GetValue(last) + 1000000);
    auto polys = vtkSmartPointer<vtkCellArray>::New();
    polys->SetData(offsets, connectivity);
    cases.emplace_back(malformed, polys);
  }
  for (const auto& c : cases)
  {
    vtkNew<vtkPolyData> broken;
    broken->DeepCopy(mesh);
    broken->SetPolys(c.second);
    const std::string& what = c.first;
    // One error, this one, and an empty output.
    auto expectUnusable = [&what](vtkPolyDataAlgorithm* stage)
    {
      rvtest::ScopedExpectMessages expect;
      stage->Update();
      EXPECT_EQ(expect.NumberOfErrors(), 1) << what << expect.All();
      EXPECT_TRUE(expect.HasError(what)) << what << "\n" << expect.All();
      EXPECT_EQ(stage->GetOutput()->GetNumberOfPoints(), 0) << what;
    };
    vtkNew<vtkRidgeValleyLines> lines;
    lines->SetInputData(broken);
    expectUnusable(lines);
    // The curvature stage and the extractor on their own, with a usable fit of the clean mesh.
    vtkNew<vtkCSRBFImplicitFitter> fit;
    fit->SetInputData(mesh);
    fit->Update();
    vtkNew<vtkImplicitCurvature> curvature;
    curvature->SetInputData(broken);
    curvature->SetFitConnection(fit->GetOutputPort());
    expectUnusable(curvature);
    vtkNew<vtkImplicitCurvature> clean;
    clean->SetInputData(mesh);
    clean->SetImplicitFunction(f);
    clean->Update();
    vtkNew<vtkPolyData> arrays;
    arrays->DeepCopy(clean->GetOutput());
    arrays->SetPolys(c.second);
    vtkNew<vtkRidgeValleyExtractor> extract;
    extract->SetInputData(arrays);
    expectUnusable(extract);
  }
}

TEST_F(RobustnessTest, MeshSizesOutsideTheNumericalRangeAreAnError)
{
  // Inside 1e-30..1e30 (bounding-box diagonal) a scaled mesh gives the scaled lines; outside, where
  // the curvature derivatives under- or overflow (at 1e-50 every vertex was an "umbilic", at 1e70
  // no line came out, without a message), one error and an empty output.
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MakeEllipsoid(1.0, 0.8, 0.6, 4);
  vtkSmartPointer<vtkPolyData> unit = rvtest::RidgeValleyLines(mesh);
  ASSERT_GT(unit->GetNumberOfCells(), 0);
  auto scaled = [](vtkPolyData* data, double s)
  {
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->DeepCopy(data);
    vtkPoints* p = copy->GetPoints();
    for (vtkIdType i = 0; i < p->GetNumberOfPoints(); ++i)
    {
      double x[3];
      p->GetPoint(i, x);
      p->SetPoint(i, s * x[0], s * x[1], s * x[2]);
    }
    return copy;
  };
  const double diagonal = vtkRidgeValleyAccuracy::Diagonal(mesh);
  for (const double s : { 1e-28, 1e28 })
  {
    vtkSmartPointer<vtkPolyData> lines = rvtest::RidgeValleyLines(scaled(mesh, s));
    vtkSmartPointer<vtkPolyData> back = scaled(lines, 1.0 / s);
    for (int type : { names::Ridge, names::Valley })
    {
      const std::array<double, 2> pr = Match(back, unit, 1e-3 * diagonal, type);
      EXPECT_EQ(pr[0], 1.0) << "scale " << s << ", type " << type;
      EXPECT_EQ(pr[1], 1.0) << "scale " << s << ", type " << type;
    }
  }
  for (const double s : { 1e-35, 1e35, 1e-200, 1e200 })
  {
    vtkNew<vtkRidgeValleyLines> lines;
    lines->SetInputData(scaled(mesh, s));
    rvtest::ScopedExpectMessages expect;
    lines->Update();
    EXPECT_EQ(expect.NumberOfErrors(), 1) << expect.All();
    EXPECT_TRUE(expect.HasError("is outside 1e-30 to 1e+30 in its units")) << s << expect.All();
    EXPECT_EQ(expect.NumberOfWarnings(), 0) << expect.All();
    EXPECT_EQ(lines->GetOutput()->GetNumberOfCells(), 0);
  }
}

TEST_F(RobustnessTest, AFitCappedBelowThePointSpacingSaysSo)
{
  // Two copies of an ellipsoid 1e5 of its sizes apart need more levels (21) than MaximumLevel
  // allows: the fit is too coarse for either copy, and a warning says why (it gave no lines,
  // silently).
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MakeEllipsoid(1.0, 0.8, 0.6, 4);
  auto twoCopies = [&](double distance)
  {
    auto both = vtkSmartPointer<vtkPolyData>::New();
    both->DeepCopy(mesh);
    vtkPoints* p = both->GetPoints();
    const vtkIdType n = p->GetNumberOfPoints();
    vtkCellArray* polys = both->GetPolys();
    for (vtkIdType i = 0; i < n; ++i)
    {
      double x[3];
      p->GetPoint(i, x);
      p->InsertNextPoint(x[0] + distance, x[1], x[2]);
    }
    vtkNew<vtkIdList> cell;
    const vtkIdType cells = polys->GetNumberOfCells();
    for (vtkIdType c = 0; c < cells; ++c)
    {
      polys->GetCellAtId(c, cell);
      for (vtkIdType j = 0; j < cell->GetNumberOfIds(); ++j)
        cell->SetId(j, cell->GetId(j) + n);
      polys->InsertNextCell(cell);
    }
    return both;
  };
  for (const double distance : { 10.0, 1e4 })
  {
    // 1e4 apart needs 18 levels: within the default cap of 20.
    vtkNew<vtkCSRBFImplicitFitter> fitter;
    fitter->SetInputData(twoCopies(distance));
    fitter->Update(); // no message (any would fail the test)
    EXPECT_LE(fitter->GetNumberOfLevels(), 19);
  }
  for (const auto& [distance, maximumLevel] :
    { std::pair<double, int>{ 1e5, 20 }, { 1e4, 16 }, { 10.0, 3 } })
  {
    vtkNew<vtkCSRBFImplicitFitter> fitter;
    fitter->SetInputData(twoCopies(distance));
    fitter->SetMaximumLevel(maximumLevel);
    rvtest::ScopedExpectMessages expect;
    fitter->Update();
    EXPECT_EQ(expect.NumberOfErrors(), 0) << expect.All();
    EXPECT_EQ(expect.NumberOfWarnings(), 1) << expect.All();
    EXPECT_TRUE(expect.HasWarning("The fit stops at MaximumLevel " + std::to_string(maximumLevel) +
      " but the mesh needs"))
      << expect.All();
    EXPECT_EQ(fitter->GetNumberOfLevels(), maximumLevel);
  }
}

TEST(CoincidentPointsTest, CopiesMapToTheirFirstPoint)
{
  // Points 0, 2 and 4 coincide (4 as -0.0 for 0.0), 1 and 5; a NaN point coincides with nothing.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> p = { 0, 1, 2, /**/ 3, 4, 5, /**/ 0, 1, 2, /**/ nan, 0, 0, /**/ -0.0, 1, 2,
    /**/ 3, 4, 5, /**/ nan, 0, 0, /**/ 6, 7, 8 };
  const rv::CoincidentPoints c = rv::FindCoincidentPoints(p.data(), p.size() / 3);
  EXPECT_EQ(c.FirstCopy, (std::vector<std::size_t>{ 0, 1, 3, 6, 7 }));
  EXPECT_EQ(c.Merged, (std::vector<std::size_t>{ 0, 1, 0, 2, 0, 1, 3, 4 }));
  EXPECT_EQ(c.NumberOfCopies(), 3u);
  const std::vector<double> distinct = { 0, 0, 0, 1, 0, 0, 0, 1, 0 };
  EXPECT_EQ(rv::FindCoincidentPoints(distinct.data(), 3).NumberOfCopies(), 0u);
}

TEST_F(RobustnessTest, ATexturedObjGivesTheLinesOfItsVertices)
{
  // A textured OBJ whose faces index two texture charts: VTK's OBJ reader gives every face corner
  // its own point (a triangle soup, 6x the vertices), on which the lines were lost entirely (0 of
  // 30 on the Fig. 5 mesh). vtkRidgeValleyLines merges the coincident points: the lines of the
  // mesh as written, with MeshEdge ids of the reader's points; the fitter on its own warns.
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MakeEllipsoid(1.0, 0.8, 0.6, 4);
  const std::string path = std::string(RIDGEVALLEY_TEST_OUTPUT_DIR) + "/textured-ellipsoid.obj";
  {
    std::ofstream obj(path);
    obj.precision(17);
    const vtkIdType n = mesh->GetNumberOfPoints();
    for (vtkIdType i = 0; i < n; ++i)
    {
      double x[3];
      mesh->GetPoint(i, x);
      obj << "v " << x[0] << " " << x[1] << " " << x[2] << "\n";
    }
    for (int chart = 0; chart < 2; ++chart)
    {
      for (vtkIdType i = 0; i < n; ++i)
      {
        double x[3];
        mesh->GetPoint(i, x);
        obj << "vt " << 0.5 + 0.4 * x[0] << " " << 0.25 + 0.5 * chart + 0.2 * x[2] << "\n";
      }
    }
    vtkNew<vtkIdList> cell;
    for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
    {
      mesh->GetCellPoints(c, cell);
      double centroid = 0.0;
      for (vtkIdType j = 0; j < 3; ++j)
        centroid += mesh->GetPoint(cell->GetId(j))[1] / 3.0;
      const vtkIdType chart = centroid > 0.1 ? n : 0;
      obj << "f";
      for (vtkIdType j = 0; j < 3; ++j)
        obj << " " << cell->GetId(j) + 1 << "/" << cell->GetId(j) + 1 + chart;
      obj << "\n";
    }
  }
  vtkNew<vtkOBJReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* soup = reader->GetOutput();
  ASSERT_GT(soup->GetNumberOfPoints(), 2 * mesh->GetNumberOfPoints()); // what VTK's reader does

  vtkSmartPointer<vtkPolyData> expected = rvtest::RidgeValleyLines(mesh);
  ASSERT_GT(expected->GetNumberOfCells(), 0);
  vtkSmartPointer<vtkPolyData> lines = rvtest::RidgeValleyLines(soup); // no message
  const double tol = 1e-3 * vtkRidgeValleyAccuracy::Diagonal(mesh); // (the reader orders the points differently)
  for (int type : { names::Ridge, names::Valley })
  {
    const std::array<double, 2> pr = Match(lines, expected, tol, type);
    EXPECT_EQ(pr[0], 1.0) << type;
    EXPECT_EQ(pr[1], 1.0) << type;
  }
  EXPECT_EQ(lines->GetNumberOfCells(), expected->GetNumberOfCells());
  // MeshEdge: ids of the reader's points, whose segment holds the line point.
  vtkDataArray* edges = lines->GetPointData()->GetArray(names::MeshEdge);
  ASSERT_NE(edges, nullptr);
  for (vtkIdType i = 0; i < lines->GetNumberOfPoints(); ++i)
  {
    const vtkIdType a = static_cast<vtkIdType>(edges->GetComponent(i, 0));
    const vtkIdType b = static_cast<vtkIdType>(edges->GetComponent(i, 1));
    if (a < 0)
      continue; // a junction
    ASSERT_LT(a, soup->GetNumberOfPoints());
    ASSERT_LT(b, soup->GetNumberOfPoints());
    double pa[3], pb[3], x[3];
    soup->GetPoint(a, pa);
    soup->GetPoint(b, pb);
    lines->GetPoint(i, x);
    const double along = std::sqrt(vtkMath::Distance2BetweenPoints(pa, x)) +
      std::sqrt(vtkMath::Distance2BetweenPoints(x, pb));
    EXPECT_LT(along - std::sqrt(vtkMath::Distance2BetweenPoints(pa, pb)), 0.05) << i;
  }

  vtkNew<vtkCSRBFImplicitFitter> fitter;
  fitter->SetInputData(soup);
  rvtest::ScopedExpectMessages expect;
  fitter->Update();
  EXPECT_TRUE(expect.HasWarning("points are copies of another point")) << expect.All();
}

TEST_F(RobustnessTest, InputNormalsThatDoNotFitTheTrianglesAreReplaced)
{
  // A mesh whose Normals array is a placeholder (zeros, NaN) or belongs to something else (random,
  // all +z): the input normals made the fit fail ("0 of N points have ... a usable normal") or gave
  // other lines (39 and 67 instead of the Fig. 5 mesh's 30). Normals that fit the triangles, in
  // either orientation, are still used.
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MakeEllipsoid(1.0, 0.8, 0.6, 4);
  vtkSmartPointer<vtkPolyData> expected = rvtest::RidgeValleyLines(mesh);
  const vtkIdType n = mesh->GetNumberOfPoints();
  std::mt19937 rng(5);
  std::normal_distribution<double> gauss;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int kind = 0; kind < 4; ++kind)
  {
    vtkNew<vtkPolyData> withNormals;
    withNormals->DeepCopy(mesh);
    vtkNew<vtkDoubleArray> normals;
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      const double random[3] = { gauss(rng), gauss(rng), gauss(rng) };
      const double* v = kind == 0 ? std::array<double, 3>{ 0, 0, 0 }.data()
        : kind == 1               ? std::array<double, 3>{ nan, nan, nan }.data()
        : kind == 2               ? std::array<double, 3>{ 0, 0, 1 }.data()
                                  : random;
      normals->SetTuple(i, v);
    }
    withNormals->GetPointData()->SetNormals(normals);
    vtkNew<vtkRidgeValleyLines> lines;
    lines->SetInputData(withNormals);
    rvtest::ScopedExpectMessages expect;
    lines->Update();
    EXPECT_EQ(expect.NumberOfErrors(), 0) << kind << expect.All();
    EXPECT_EQ(expect.NumberOfWarnings(), 1) << kind << expect.All();
    EXPECT_TRUE(expect.HasWarning("the fit uses the normals of the triangles instead")) << expect.All();
    for (int type : { names::Ridge, names::Valley })
    {
      const std::array<double, 2> pr =
        Match(lines->GetOutput(), expected, 1e-3 * vtkRidgeValleyAccuracy::Diagonal(mesh), type);
      EXPECT_EQ(pr[0], 1.0) << kind << " " << type;
      EXPECT_EQ(pr[1], 1.0) << kind << " " << type;
    }
  }
  // The triangles' own area-weighted normals, as an input array: used, no message.
  std::vector<double> sums;
  std::vector<std::int64_t> triangles = vtkRidgeValleyMesh::ExtractTriangles(mesh);
  const std::vector<double> points = vtkRidgeValleyMesh::GetPoints(mesh);
  rv::AccumulateAreaWeightedNormals(points.data(), static_cast<std::size_t>(n), triangles, sums);
  vtkNew<vtkDoubleArray> good;
  good->SetName("Normals");
  good->SetNumberOfComponents(3);
  good->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
    good->SetTuple(i, &sums[3 * i]);
  vtkNew<vtkPolyData> withGood;
  withGood->DeepCopy(mesh);
  withGood->GetPointData()->SetNormals(good);
  vtkSmartPointer<vtkPolyData> lines = rvtest::RidgeValleyLines(withGood); // no message
  EXPECT_EQ(lines->GetNumberOfCells(), expected->GetNumberOfCells());
}

TEST_F(RobustnessTest, ComparingLinesAtATinyToleranceEndsWithAnAnswer)
{
  // vtkRidgeValleyAccuracy::Compare samples the lines every tolerance / 8: at 1e-9 of the lines'
  // length that was 8e9 samples (140 s, then std::bad_alloc, which ends a Python process). The
  // samples are now capped (rv::MaximumComparisonSamples): the same lines still match exactly.
  vtkNew<vtkPolyData> lines;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  const int n = 200;
  cells->InsertNextCell(n);
  for (int i = 0; i < n; ++i)
  {
    const double a = 2.0 * vtkMath::Pi() * i / (n - 1);
    cells->InsertCellPoint(points->InsertNextPoint(std::cos(a), std::sin(a), 0.0));
  }
  lines->SetPoints(points);
  lines->SetLines(cells);
  vtkNew<vtkIntArray> type;
  type->SetName(names::FeatureType);
  type->InsertNextValue(names::Ridge);
  vtkNew<vtkDoubleArray> strength;
  strength->SetName(names::Strength);
  strength->InsertNextValue(5.0);
  lines->GetCellData()->AddArray(type);
  lines->GetCellData()->AddArray(strength);
  double r[5];
  vtkRidgeValleyAccuracy::Compare(lines, lines, names::Ridge, 1e-9, 0.0, 0.0, r);
  EXPECT_EQ(r[0], 1.0);
  EXPECT_EQ(r[1], 1.0);
  EXPECT_NEAR(r[3], 2.0 * vtkMath::Pi(), 1e-3);
}

// SPDX-License-Identifier: BSD-3-Clause
// rv::TraceRidges on a planar grid with prescribed curvature data: where e is exactly 0 at vertices
// (a mirror plane of a symmetric mesh evaluated with exact derivatives) the line passes through those
// vertices, one point each, unbroken; and rv::SupportedLines under the Either test.
#include "rvRidgeTracing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace
{
/// A planar grid of (2 m + 1) x (rows + 1) vertices, spacing h, x from -m h to m h, split into
/// triangles along alternating diagonals; k_max = 2, k_min = 0, t_max = x, e_max = -(x - x0): a ridge
/// along x = x0.
struct Grid
{
  int Columns = 0, Rows = 0;
  std::vector<double> Points, KMax, KMin, TMax, TMin, EMax, EMin, DEMax, DEMin;
  std::vector<std::int64_t> Triangles;

  Grid(int m, int rows, double h, double x0)
    : Columns(2 * m + 1)
    , Rows(rows + 1)
  {
    for (int j = 0; j < this->Rows; ++j)
    {
      for (int i = 0; i < this->Columns; ++i)
      {
        const double x = (i - m) * h, y = j * h;
        this->Points.insert(this->Points.end(), { x, y, 0.0 });
        this->KMax.push_back(2.0);
        this->KMin.push_back(0.0);
        this->TMax.insert(this->TMax.end(), { 1.0, 0.0, 0.0 });
        this->TMin.insert(this->TMin.end(), { 0.0, 1.0, 0.0 });
        this->EMax.push_back(-(x - x0));
        this->EMin.push_back(1.0); // no valley: k_min does not dominate anyway
        this->DEMax.push_back(-1.0); // a maximum of k_max along t, as e says
        this->DEMin.push_back(0.0);
      }
    }
    for (int j = 0; j + 1 < this->Rows; ++j)
    {
      for (int i = 0; i + 1 < this->Columns; ++i)
      {
        const std::int64_t a = j * this->Columns + i, b = a + 1, c = a + this->Columns, d = c + 1;
        if ((i + j) % 2 == 0)
        {
          this->Triangles.insert(this->Triangles.end(), { a, b, d, a, d, c });
        }
        else
        {
          this->Triangles.insert(this->Triangles.end(), { a, b, c, b, d, c });
        }
      }
    }
  }

  rv::RidgeLines Trace(rv::DerivativeTest test = rv::DerivativeTest::FiniteDifference) const
  {
    rv::RidgeInput in;
    in.NumberOfPoints = this->KMax.size();
    in.Points = this->Points.data();
    in.Triangles = this->Triangles.data();
    in.NumberOfTriangles = this->Triangles.size() / 3;
    in.KMax = this->KMax.data();
    in.KMin = this->KMin.data();
    in.TMax = this->TMax.data();
    in.TMin = this->TMin.data();
    in.EMax = this->EMax.data();
    in.EMin = this->EMin.data();
    in.DEMax = this->DEMax.data();
    in.DEMin = this->DEMin.data();
    rv::RidgeParameters params;
    params.Test = test;
    params.BoundaryRings = 0; // the grid's border is not the point here
    return rv::TraceRidges(in, params, rv::ExecutionContext());
  }
};

void ExpectOneRidgeAlong(const rv::RidgeLines& lines, double x0, std::size_t points, double length)
{
  ASSERT_EQ(lines.Lines.size(), 1u);
  EXPECT_EQ(lines.LineType[0], 1);
  const std::vector<std::int64_t>& line = lines.Lines[0];
  EXPECT_EQ(line.size(), points);
  double total = 0.0;
  for (std::size_t i = 0; i < line.size(); ++i)
  {
    const double* p = &lines.Points[3 * line[i]];
    EXPECT_NEAR(p[0], x0, 1e-12);
    if (i > 0)
    {
      const double* q = &lines.Points[3 * line[i - 1]];
      const double step = std::hypot(p[0] - q[0], p[1] - q[1]);
      EXPECT_GT(step, 0.0) << "a repeated point at " << i;
      total += step;
    }
  }
  EXPECT_NEAR(total, length, 1e-12);
}
} // namespace

TEST(ZeroAtVerticesTest, ALineThroughVerticesWhereEIsExactlyZeroIsOneLineThroughThem)
{
  const double h = 0.1;
  const Grid grid(4, 8, h, 0.0); // the column x = 0 has e = 0 exactly
  const rv::RidgeLines lines = grid.Trace();
  ExpectOneRidgeAlong(lines, 0.0, 9, 8 * h);
  // Each point is a vertex of the column, recorded as MeshEdge v v with EdgeParameter 0.
  for (std::int64_t p : lines.Lines[0])
  {
    EXPECT_EQ(lines.EdgeA[p], lines.EdgeB[p]);
    EXPECT_EQ(lines.EdgeParameter[p], 0.0);
    EXPECT_EQ(lines.EdgeA[p] % grid.Columns, 4); // the middle column
  }
}

TEST(ZeroAtVerticesTest, ALineBetweenVerticesIsUnchanged)
{
  const double h = 0.1;
  const Grid grid(4, 8, h, 0.03); // between the columns x = 0 and x = 0.1
  const rv::RidgeLines lines = grid.Trace();
  // Crossings on the 9 horizontal edges and on the 8 diagonals of that strip.
  ExpectOneRidgeAlong(lines, 0.03, 17, 8 * h);
  for (std::int64_t p : lines.Lines[0])
  {
    EXPECT_NE(lines.EdgeA[p], lines.EdgeB[p]);
  }
}

TEST(ZeroAtVerticesTest, AnEdgeWithEZeroAtBothEndsHasNoCrossing)
{
  Grid grid(4, 8, 0.1, 0.0);
  for (double& e : grid.EMax)
  {
    e = 0.0; // no sign change anywhere: zeros count as positive
  }
  EXPECT_TRUE(grid.Trace().Lines.empty());
}

namespace
{
std::size_t SupportedCount(const rv::RidgeLines& lines)
{
  std::size_t n = 0;
  for (unsigned char kept : rv::SupportedLines(lines))
  {
    n += kept;
  }
  return n;
}
} // namespace

TEST(SupportedLinesTest, ALineThatTest4AloneCallsAMaximumIsDroppedUnderEither)
{
  // e = -(x - x0) changes sign across x0 as at a maximum (test (4) holds on every crossed edge), while
  // de/dt says a minimum everywhere: the zero line of e is not a crest of F.
  Grid grid(4, 8, 0.1, 0.03);
  for (double& de : grid.DEMax)
  {
    de = 1.0;
  }
  const rv::RidgeLines either = grid.Trace(rv::DerivativeTest::Either);
  ASSERT_EQ(either.Lines.size(), 1u); // traced: test (4) holds
  EXPECT_EQ(SupportedCount(either), 0u);
  EXPECT_TRUE(grid.Trace(rv::DerivativeTest::Analytic).Lines.empty());
  // Test (4) alone keeps it: Support is not known there.
  EXPECT_EQ(SupportedCount(grid.Trace(rv::DerivativeTest::FiniteDifference)), 1u);

  // One crossing where de/dt says a maximum supports the whole line.
  const std::int64_t middleRow = 4 * grid.Columns;
  grid.DEMax[middleRow + 4] = grid.DEMax[middleRow + 5] = -1.0; // the edge across x0 on that row
  EXPECT_EQ(SupportedCount(grid.Trace(rv::DerivativeTest::Either)), 1u);
}

TEST(SupportedLinesTest, ALineWithoutKnownSecondDerivativesIsKept)
{
  Grid grid(4, 8, 0.1, 0.03);
  for (double& de : grid.DEMax)
  {
    de = std::nan(""); // not computed (vtkImplicitCurvature's NaN)
  }
  const rv::RidgeLines either = grid.Trace(rv::DerivativeTest::Either);
  ASSERT_EQ(either.Lines.size(), 1u);
  EXPECT_EQ(SupportedCount(either), 1u);
  // A crest confirmed by de/dt is kept, of course.
  EXPECT_EQ(SupportedCount(Grid(4, 8, 0.1, 0.03).Trace(rv::DerivativeTest::Either)), 1u);
}

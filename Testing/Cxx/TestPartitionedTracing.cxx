// SPDX-License-Identifier: BSD-3-Clause
// Ridge tracing on the pieces of a partitioned mesh (the distributed path's core, without MPI): the
// whole-mesh boundary rings through rv::BoundaryExchange and the join of the pieces' lines
// (rv::JoinPieces) must give exactly the serial lines. Pieces run on threads, as ranks would.
#include "rvTestUtilities.h"

#include "rvMeshEdges.h"
#include "rvRidgeTracing.h"
#include "vtkImplicitCurvature.h"
#include "vtkPolynomialImplicitFunction.h"
#include "vtkRidgeValleyMesh.h"

#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <condition_variable>
#include <map>
#include <mutex>
#include <set>
#include <thread>

using PartitionedTracingTest = rvtest::Test;

namespace
{
/// A reusable barrier for the piece threads.
class Barrier
{
public:
  explicit Barrier(int n) : Count(n) {}
  void Wait()
  {
    std::unique_lock<std::mutex> lock(this->Mutex);
    const int generation = this->Generation;
    if (++this->Waiting == this->Count)
    {
      this->Waiting = 0;
      ++this->Generation;
      this->Condition.notify_all();
      return;
    }
    this->Condition.wait(lock, [&] { return generation != this->Generation; });
  }

private:
  std::mutex Mutex;
  std::condition_variable Condition;
  int Count, Waiting = 0, Generation = 0;
};

std::vector<double> Array(vtkPolyData* mesh, const char* name)
{
  vtkDataArray* a = mesh->GetPointData()->GetArray(name);
  std::vector<double> v(a->GetNumberOfTuples() * a->GetNumberOfComponents());
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < a->GetNumberOfComponents(); ++c)
    {
      v[i * a->GetNumberOfComponents() + c] = a->GetComponent(i, c);
    }
  }
  return v;
}

std::vector<double> SortedStrengths(const rv::RidgeLines& lines)
{
  std::vector<double> s;
  for (const auto& line : lines.Lines)
  {
    s.push_back(rv::LineStrength(lines, line));
  }
  std::sort(s.begin(), s.end());
  return s;
}
} // namespace

TEST_F(PartitionedTracingTest, PiecesJoinToTheSerialLines)
{
  vtkNew<vtkPolynomialImplicitFunction> f;
  f->SetToDodecahedronLike();
  vtkSmartPointer<vtkPolyData> mesh = rvtest::MeshImplicit(f, rvtest::Figure5Bounds, 60);
  vtkNew<vtkImplicitCurvature> curvature;
  curvature->SetInputData(mesh);
  curvature->SetImplicitFunction(f);
  curvature->Update();
  vtkPolyData* data = curvature->GetOutput();
  const std::size_t n = static_cast<std::size_t>(data->GetNumberOfPoints());
  const std::vector<double> points = vtkRidgeValleyMesh::GetPoints(data);
  const std::vector<std::int64_t> all = vtkRidgeValleyMesh::ExtractTriangles(data);
  // An open mesh (bottom cap removed), so that boundary rings cross the piece borders.
  std::vector<std::int64_t> triangles;
  for (std::size_t t = 0; t < all.size() / 3; ++t)
  {
    double z = 0.0;
    for (int q = 0; q < 3; ++q)
    {
      z += points[3 * all[3 * t + q] + 2] / 3.0;
    }
    if (z > -0.55)
    {
      triangles.insert(triangles.end(), &all[3 * t], &all[3 * t] + 3);
    }
  }
  const std::size_t nt = triangles.size() / 3;
  const std::vector<double> kmax = Array(data, "MaxCurvature"), kmin = Array(data, "MinCurvature"),
                            tmax = Array(data, "MaxDirection"), tmin = Array(data, "MinDirection"),
                            emax = Array(data, "MaxCurvatureDerivative"),
                            emin = Array(data, "MinCurvatureDerivative");
  auto inputOf = [&](const std::vector<double>& pts, const std::vector<std::int64_t>& tris,
                   const std::vector<double>* arrays, rv::RidgeInput& in)
  {
    in.NumberOfPoints = pts.size() / 3;
    in.Points = pts.data();
    in.Triangles = tris.data();
    in.NumberOfTriangles = tris.size() / 3;
    in.KMax = arrays[0].data();
    in.KMin = arrays[1].data();
    in.TMax = arrays[2].data();
    in.TMin = arrays[3].data();
    in.EMax = arrays[4].data();
    in.EMin = arrays[5].data();
  };
  const std::vector<double> wholeArrays[6] = { kmax, kmin, tmax, tmin, emax, emin };
  rv::RidgeInput whole;
  inputOf(points, triangles, wholeArrays, whole);
  const rv::RidgeParameters params;
  const rv::RidgeLines serial = rv::TraceRidges(whole, params, rv::ExecutionContext());
  // Serial lines with their ends joined across gaps of up to 6 mean edges (more than the noise
  // adaptation's 3, so that this clean mesh has gaps to join).
  rv::RidgeParameters joining;
  joining.JoinGaps = 6.0;
  const rv::RidgeLines serialJoined = rv::TraceRidges(whole, joining, rv::ExecutionContext());
  const rv::MeshEdges wholeEdges = rv::BuildEdges(triangles.data(), nt, n);
  const double meanEdge =
    rv::EdgeLengthSum(wholeEdges, points.data()) / static_cast<double>(wholeEdges.A.size());
  std::cout << "serial: " << serial.Lines.size() << " polylines, " << serialJoined.Lines.size()
            << " with gaps of up to 6 mean edges joined\n";
  EXPECT_LT(serialJoined.Lines.size(), serial.Lines.size()) << "no gap to join";
  rv::RidgeParameters unbridged;
  unbridged.BridgeGaps = false;
  std::set<std::pair<std::int64_t, std::int64_t>> bridged; // crossings that only gap bridging adds
  {
    const rv::RidgeLines plain = rv::TraceRidges(whole, unbridged, rv::ExecutionContext());
    std::set<std::tuple<std::int64_t, std::int64_t, int>> plainCrossings;
    for (std::size_t p = 0; p < plain.NumberOfPoints(); ++p)
      plainCrossings.emplace(plain.EdgeA[p], plain.EdgeB[p], plain.PointType[p]);
    for (std::size_t p = 0; p < serial.NumberOfPoints(); ++p)
      if (serial.EdgeA[p] >= 0 && !plainCrossings.count({ serial.EdgeA[p], serial.EdgeB[p], serial.PointType[p] }))
        bridged.emplace(serial.EdgeA[p], serial.EdgeB[p]);
    EXPECT_LT(serial.Lines.size(), plain.Lines.size()) << "bridging joins lines";
  }
  ASSERT_GT(bridged.size(), 5u);
  const std::vector<unsigned char> serialNear =
    rv::MarkNearBoundary(triangles.data(), nt, n, params.BoundaryRings);
  ASSERT_GT(serial.Lines.size(), 20u);

  for (int numPieces : { 2, 3, -2 })
  {
    // Triangles go to pieces by the angle of their centroid about z (pieces meet along the axis), or
    // for -2, to two pieces by the parity of their index: nearly every edge is then on a border.
    const bool scattered = numPieces < 0;
    numPieces = std::abs(numPieces);
    std::vector<int> pieceOfTriangle(nt);
    for (std::size_t t = 0; t < nt; ++t)
    {
      if (scattered)
      {
        pieceOfTriangle[t] = static_cast<int>(t % 2);
        continue;
      }
      double c[3] = { 0, 0, 0 };
      for (int q = 0; q < 3; ++q)
        for (int a = 0; a < 3; ++a)
          c[a] += points[3 * triangles[3 * t + q] + a];
      const double angle = std::atan2(c[1], c[0] + 0.1) + M_PI;
      pieceOfTriangle[t] = std::min(numPieces - 1, static_cast<int>(angle / (2 * M_PI) * numPieces));
    }
    // Local meshes, and the global id of every local vertex.
    std::vector<std::vector<std::int64_t>> globalId(numPieces), localTriangles(numPieces);
    std::vector<std::vector<double>> localPoints(numPieces);
    std::vector<std::array<std::vector<double>, 6>> localArrays(numPieces);
    std::map<std::pair<std::int64_t, std::int64_t>, std::vector<int>> edgePieces;
    for (int r = 0; r < numPieces; ++r)
    {
      std::vector<std::int64_t> local(n, -1);
      for (std::size_t t = 0; t < nt; ++t)
      {
        if (pieceOfTriangle[t] != r)
          continue;
        for (int q = 0; q < 3; ++q)
        {
          const std::int64_t g = triangles[3 * t + q];
          if (local[g] < 0)
          {
            local[g] = static_cast<std::int64_t>(globalId[r].size());
            globalId[r].push_back(g);
          }
          localTriangles[r].push_back(local[g]);
          const std::int64_t h = triangles[3 * t + (q + 1) % 3];
          edgePieces[{ std::min(g, h), std::max(g, h) }].push_back(r);
        }
      }
      for (std::int64_t g : globalId[r])
      {
        localPoints[r].insert(localPoints[r].end(), &points[3 * g], &points[3 * g] + 3);
        for (int a = 0; a < 6; ++a)
        {
          const int nc = (a == 2 || a == 3) ? 3 : 1;
          for (int c = 0; c < nc; ++c)
            localArrays[r][a].push_back(wholeArrays[a][nc * g + c]);
        }
      }
    }

    std::vector<unsigned char> sharedFlags(n, 0);
    std::vector<std::map<std::pair<std::int64_t, std::int64_t>, int>> posted(numPieces);
    Barrier barrier(numPieces);
    std::vector<rv::RidgeLines> pieceLines(numPieces);
    std::vector<std::vector<std::int64_t>> keys(numPieces);
    std::vector<std::vector<unsigned char>> pieceNear(numPieces);
    std::vector<std::thread> threads;
    for (int r = 0; r < numPieces; ++r)
    {
      threads.emplace_back(
        [&, r]()
        {
          rv::BoundaryExchange exchange;
          exchange.TrianglesElsewhere =
            [&](const std::vector<std::int64_t>& a, const std::vector<std::int64_t>& b)
          {
            std::vector<int> counts;
            for (std::size_t i = 0; i < a.size(); ++i)
            {
              const std::int64_t ga = globalId[r][a[i]], gb = globalId[r][b[i]];
              int c = 0;
              for (int other : edgePieces[{ std::min(ga, gb), std::max(ga, gb) }])
                c += other != r ? 1 : 0;
              counts.push_back(c);
            }
            return counts;
          };
          exchange.CombineShared = [&](std::vector<unsigned char>& flags)
          {
            barrier.Wait();
            {
              static std::mutex m;
              std::lock_guard<std::mutex> lock(m);
              for (std::size_t i = 0; i < flags.size(); ++i)
                sharedFlags[globalId[r][i]] |= flags[i];
            }
            barrier.Wait();
            for (std::size_t i = 0; i < flags.size(); ++i)
              flags[i] = sharedFlags[globalId[r][i]];
            barrier.Wait();
          };
          exchange.SumElsewhere = [&](const std::vector<std::int64_t>& a, const std::vector<std::int64_t>& b,
                                    const std::vector<int>& values)
          {
            auto global = [&](std::size_t i)
            {
              const std::int64_t ga = globalId[r][a[i]], gb = globalId[r][b[i]];
              return std::make_pair(std::min(ga, gb), std::max(ga, gb));
            };
            barrier.Wait();
            posted[r].clear();
            for (std::size_t i = 0; i < a.size(); ++i)
              posted[r][global(i)] += values[i];
            barrier.Wait();
            std::vector<int> sums(a.size(), 0);
            for (std::size_t i = 0; i < a.size(); ++i)
              for (int other = 0; other < numPieces; ++other)
                if (other != r && posted[other].count(global(i)))
                  sums[i] += posted[other].at(global(i));
            barrier.Wait();
            return sums;
          };
          pieceNear[r] = rv::MarkNearBoundary(localTriangles[r].data(), localTriangles[r].size() / 3,
            globalId[r].size(), params.BoundaryRings, &exchange);
          rv::RidgeInput in;
          inputOf(localPoints[r], localTriangles[r], localArrays[r].data(), in);
          in.NearBoundary = pieceNear[r].data();
          in.Exchange = &exchange;
          pieceLines[r] = rv::TraceRidges(in, params, rv::ExecutionContext());
          for (std::size_t p = 0; p < pieceLines[r].NumberOfPoints(); ++p)
          {
            const std::int64_t a = pieceLines[r].EdgeA[p], b = pieceLines[r].EdgeB[p];
            if (a < 0)
            {
              keys[r].push_back(-1);
              continue;
            }
            const std::int64_t ga = globalId[r][a], gb = globalId[r][b];
            keys[r].push_back(std::min(ga, gb) * static_cast<std::int64_t>(n) + std::max(ga, gb));
          }
        });
    }
    for (auto& t : threads)
      t.join();

    // The boundary rings are the serial ones on every piece.
    std::size_t differences = 0, crossing = 0;
    for (int r = 0; r < numPieces; ++r)
      for (std::size_t i = 0; i < globalId[r].size(); ++i)
        differences += pieceNear[r][i] != serialNear[globalId[r][i]] ? 1 : 0;
    EXPECT_EQ(differences, 0u) << numPieces << " pieces";
    // Some of the gaps bridged in the serial run lie on piece borders, where each piece sees one side.
    std::size_t bridgedOnBorders = 0;
    for (const auto& e : bridged)
    {
      const std::vector<int>& holders = edgePieces[{ std::min(e.first, e.second), std::max(e.first, e.second) }];
      bridgedOnBorders += std::set<int>(holders.begin(), holders.end()).size() > 1 ? 1 : 0;
    }
    std::cout << numPieces << " pieces: " << bridged.size() << " bridged gaps, " << bridgedOnBorders
              << " on piece borders\n";
    if (scattered)
    {
      EXPECT_GT(bridgedOnBorders, bridged.size() / 2);
    }

    const rv::JoinedLines joined = rv::JoinPieces(pieceLines, keys);
    EXPECT_EQ(joined.Lines.NumberOfPoints(), serial.NumberOfPoints()) << numPieces << " pieces";
    EXPECT_EQ(joined.Lines.Lines.size(), serial.Lines.size()) << numPieces << " pieces";
    const std::vector<double> a = SortedStrengths(serial), b = SortedStrengths(joined.Lines);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
      EXPECT_NEAR(a[i], b[i], 1e-9 * (1.0 + a[i])) << "polyline " << i << ", " << numPieces << " pieces";
    const rv::LineComponents cs = rv::ConnectLines(serial), cj = rv::ConnectLines(joined.Lines);
    EXPECT_EQ(cs.Strength.size(), cj.Strength.size());
    // Some lines do cross piece borders, and every connected line is output by one piece.
    std::map<std::int64_t, int> pieceOfComponent;
    std::size_t multiPiece = 0;
    for (std::size_t l = 0; l < joined.Lines.Lines.size(); ++l)
    {
      const std::int64_t c = cj.ComponentOfPolyline[l];
      if (!pieceOfComponent.count(c))
        pieceOfComponent[c] = joined.PieceOfLine[l];
      EXPECT_EQ(pieceOfComponent[c], joined.PieceOfLine[l]);
      std::set<int> contributing;
      for (std::int64_t p : joined.Lines.Lines[l])
        contributing.insert(joined.PieceOfPoint[p]);
      multiPiece += contributing.size() > 1 ? 1 : 0;
    }
    for (int r = 0; r < numPieces; ++r)
      crossing += pieceLines[r].NumberOfPoints();
    EXPECT_GT(multiPiece, 0u) << numPieces << " pieces";
    EXPECT_GT(crossing, joined.Lines.NumberOfPoints()) << "no crossing was shared by two pieces";

    // Gap joining (JoinGaps): the pieces do not join; the joined lines are then joined across gaps
    // with the whole mesh's mean edge, as the serial run joins them.
    const rv::JoinedLines gaps = rv::JoinPieces(pieceLines, keys, joining.JoinGaps * meanEdge);
    EXPECT_EQ(gaps.Lines.Lines.size(), serialJoined.Lines.size()) << numPieces << " pieces";
    const std::vector<double> sa = SortedStrengths(serialJoined), sb = SortedStrengths(gaps.Lines);
    ASSERT_EQ(sa.size(), sb.size());
    for (std::size_t i = 0; i < sa.size(); ++i)
      EXPECT_NEAR(sa[i], sb[i], 1e-9 * (1.0 + sa[i])) << "gap-joined polyline " << i;
  }
}

// SPDX-License-Identifier: BSD-3-Clause
#include "rvRidgeTracing.h"

#include "rvCellGrid.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>
#include <unordered_map>

namespace rv
{

namespace
{
/// Vertices within `rings` edge rings of a boundary (or non-manifold) edge of `edges` (see the header).
std::vector<unsigned char> MarkNearBoundaryOnEdges(
  const MeshEdges& edges, std::size_t numPoints, int rings, const BoundaryExchange* exchange)
{
  std::vector<unsigned char> near(numPoints, 0);
  if (rings <= 0)
  {
    return near;
  }
  std::vector<std::uint32_t> count(edges.TriangleCount.begin(), edges.TriangleCount.end());
  if (exchange && exchange->TrianglesElsewhere)
  {
    // Edges with one local triangle may have their second one on another piece.
    std::vector<std::int64_t> a, b;
    std::vector<std::size_t> which;
    for (std::size_t e = 0; e < edges.A.size(); ++e)
    {
      if (count[e] == 1)
      {
        a.push_back(edges.A[e]);
        b.push_back(edges.B[e]);
        which.push_back(e);
      }
    }
    const std::vector<int> elsewhere = exchange->TrianglesElsewhere(a, b);
    for (std::size_t i = 0; i < which.size() && i < elsewhere.size(); ++i)
    {
      count[which[i]] += static_cast<std::uint32_t>(elsewhere[i]);
    }
  }
  for (std::size_t e = 0; e < edges.A.size(); ++e)
  {
    if (count[e] != 2)
    {
      near[edges.A[e]] = 1;
      near[edges.B[e]] = 1;
    }
  }
  auto combine = [&]()
  {
    if (exchange && exchange->CombineShared)
    {
      exchange->CombineShared(near);
    }
  };
  combine();
  // Grow by rings - 1 more edge rings (across piece borders through the shared vertices).
  for (int r = 1; r < rings; ++r)
  {
    std::vector<unsigned char> next(near);
    for (std::size_t e = 0; e < edges.A.size(); ++e)
    {
      if (near[edges.A[e]] || near[edges.B[e]])
      {
        next[edges.A[e]] = 1;
        next[edges.B[e]] = 1;
      }
    }
    near.swap(next);
    combine();
  }
  return near;
}

double Dot3(const double* a, const double* b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

} // namespace

bool ZeroCrossingCondition(const RidgeInput& in, bool ridge, std::int64_t v1, std::int64_t v2,
  double& e1, double& e2, double t2[3])
{
  const double* K = ridge ? in.KMax : in.KMin;
  const double* Kother = ridge ? in.KMin : in.KMax;
  const double* T = ridge ? in.TMax : in.TMin;
  const double* E = ridge ? in.EMax : in.EMin;
  // Condition (3), dominance part.
  for (std::int64_t v : { v1, v2 })
  {
    if (ridge ? !(K[v] > std::abs(Kother[v])) : !(K[v] < -std::abs(Kother[v])))
    {
      return false;
    }
  }
  const double* t1 = T + 3 * v1;
  for (int a = 0; a < 3; ++a)
  {
    t2[a] = T[3 * v2 + a];
  }
  e1 = E[v1];
  e2 = E[v2];
  if (Dot3(t1, t2) < 0.0)
  {
    t2[0] = -t2[0];
    t2[1] = -t2[1];
    t2[2] = -t2[2];
    e2 = -e2;
  }
  // A sign change, with e = 0 taken as positive (as +0): a vertex exactly on the zero set (a mirror
  // plane of a symmetric mesh) then lies on one side, so the line passes through it.
  return (e1 < 0.0) != (e2 < 0.0);
}

namespace
{
/// The paper's extremum test (4) on an edge that passed ZeroCrossingCondition (with its e1, e2, t2):
/// e(v_i) [(v_{3-i} - v_i) . t(v_i)] > 0 (ridge; < 0 valley) for i = 1 or 2.
bool PassesDifferenceTest(const RidgeInput& in, bool ridge, std::int64_t v1, std::int64_t v2,
  double e1, double e2, const double t2[3])
{
  const double* t1 = (ridge ? in.TMax : in.TMin) + 3 * v1;
  const double* x1 = in.Points + 3 * v1;
  const double* x2 = in.Points + 3 * v2;
  const double d12[3] = { x2[0] - x1[0], x2[1] - x1[1], x2[2] - x1[2] };
  const double m1 = e1 * Dot3(d12, t1);  // e(v1) [(v2 - v1) . t(v1)]
  const double m2 = -e2 * Dot3(d12, t2); // e(v2) [(v1 - v2) . t(v2)]
  return ridge ? (m1 > 0.0 || m2 > 0.0) : (m1 < 0.0 || m2 < 0.0);
}

/// A crossing candidate on one edge for one class.
struct Crossing
{
  bool Found = false;
  /// A zero crossing of e that passes condition (3) but fails the extremum test: a gap bridge
  /// candidate (see RidgeParameters::BridgeGaps).
  bool Weak = false;
  double S = 0.0; ///< parameter from A to B
  double K = 0.0;
  signed char Support = -1; ///< RidgeLines::Support
};

Crossing TestEdge(const RidgeInput& in, const RidgeParameters& p, const std::vector<unsigned char>& usable,
  std::int64_t v1, std::int64_t v2, bool ridge)
{
  Crossing c;
  if (!usable[v1] || !usable[v2])
  {
    return c;
  }
  const double* K = ridge ? in.KMax : in.KMin;
  const double* T = ridge ? in.TMax : in.TMin;
  const double* DE = ridge ? in.DEMax : in.DEMin;
  double t2[3];
  double e1, e2;
  if (!ZeroCrossingCondition(in, ridge, v1, v2, e1, e2, t2))
  {
    return c;
  }
  const double s = std::abs(e1) / (std::abs(e1) + std::abs(e2));
  c.S = s;
  c.K = (1.0 - s) * K[v1] + s * K[v2];
  const auto analyticPasses = [&]()
  {
    const double de = (1.0 - s) * DE[v1] + s * DE[v2];
    return ridge ? de < 0.0 : de > 0.0;
  };
  const auto differencePasses = [&]() { return PassesDifferenceTest(in, ridge, v1, v2, e1, e2, t2); };
  bool extremum = false;
  if (p.Test == DerivativeTest::Either && DE)
  {
    const bool known = std::isfinite(DE[v1]) && std::isfinite(DE[v2]);
    const bool analytic = known && analyticPasses();
    c.Support = known ? (analytic ? 1 : 0) : -1;
    extremum = analytic || differencePasses();
  }
  else if (p.Test == DerivativeTest::Analytic && DE)
  {
    extremum = analyticPasses();
  }
  else
  {
    extremum = differencePasses();
  }
  if (!extremum)
  {
    c.Weak = true;
    return c;
  }
  c.Found = true;
  return c;
}

/**
 * Gap bridging (RidgeParameters::BridgeGaps): promotes a weak crossing to a crossing when each of the
 * edge's two triangles holds a line end, i.e. exactly one crossing whose edge carries a segment in the
 * neighbouring triangle (a lone crossing with no segment is not a line end: bridging two of those would
 * create a line from nothing). Decided from the crossings before any promotion, so the result does not
 * depend on the order. An edge with one local triangle is a mesh boundary or, with `exchange`, a piece
 * border whose other triangle is on another piece, which then contributes its side of the decision.
 */
void BridgeGaps(const MeshEdges& edges, std::size_t numTriangles, BigVector<Crossing>& crossings,
  const BoundaryExchange* exchange)
{
  const std::size_t numEdges = edges.A.size();
  const bool distributed = exchange && exchange->SumElsewhere;
  auto crossingsIn = [&](std::size_t t)
  {
    const std::int64_t* te = &edges.TriangleEdges[3 * t];
    return crossings[te[0]].Found + crossings[te[1]].Found + crossings[te[2]].Found;
  };
  // Edges whose crossing is joined by a segment in some triangle (one with 2 or 3 crossings).
  std::vector<unsigned char> joined(numEdges, 0);
  for (std::size_t t = 0; t < numTriangles; ++t)
  {
    if (crossingsIn(t) >= 2)
    {
      for (int q = 0; q < 3; ++q)
      {
        const std::int64_t e = edges.TriangleEdges[3 * t + q];
        joined[e] = joined[e] || crossings[e].Found;
      }
    }
  }
  // Across piece borders: the other piece's triangle on the edge may hold the segment.
  std::vector<std::int64_t> a, b;
  std::vector<int> values;
  std::vector<std::size_t> which;
  auto listBorderEdges = [&](auto&& selected, auto&& value)
  {
    a.clear();
    b.clear();
    values.clear();
    which.clear();
    for (std::size_t e = 0; e < numEdges; ++e)
    {
      if (edges.TriangleCount[e] == 1 && selected(e))
      {
        a.push_back(edges.A[e]);
        b.push_back(edges.B[e]);
        values.push_back(value(e));
        which.push_back(e);
      }
    }
    return exchange->SumElsewhere(a, b, values);
  };
  if (distributed)
  {
    const std::vector<int> elsewhere = listBorderEdges(
      [&](std::size_t e) { return crossings[e].Found; }, [&](std::size_t e) { return int(joined[e]); });
    for (std::size_t i = 0; i < which.size() && i < elsewhere.size(); ++i)
    {
      joined[which[i]] = joined[which[i]] || elsewhere[i] > 0;
    }
  }
  // Per weak edge, the number of its triangles that hold a line end.
  std::vector<unsigned char> facing(numEdges, 0);
  for (std::size_t t = 0; t < numTriangles; ++t)
  {
    const std::int64_t* te = &edges.TriangleEdges[3 * t];
    if (crossingsIn(t) != 1)
    {
      continue;
    }
    const int q0 = crossings[te[0]].Found ? 0 : (crossings[te[1]].Found ? 1 : 2);
    if (!joined[te[q0]])
    {
      continue; // a lone crossing, not a line end
    }
    for (int q = 0; q < 3; ++q)
    {
      if (crossings[te[q]].Weak)
      {
        ++facing[te[q]];
      }
    }
  }
  std::vector<int> elsewhere;
  if (distributed)
  {
    elsewhere = listBorderEdges(
      [&](std::size_t e) { return crossings[e].Weak; }, [&](std::size_t e) { return int(facing[e]); });
  }
  for (std::size_t e = 0; e < numEdges; ++e)
  {
    if (facing[e] == 2 && edges.TriangleCount[e] == 2)
    {
      crossings[e].Found = true;
    }
  }
  for (std::size_t i = 0; i < which.size() && i < elsewhere.size(); ++i)
  {
    if (facing[which[i]] == 1 && elsewhere[i] == 1)
    {
      crossings[which[i]].Found = true;
    }
  }
}
} // namespace

RidgeLines TraceRidges(const RidgeInput& in, const RidgeParameters& params, const ExecutionContext& ctx)
{
  RidgeLines out;
  const std::size_t n = in.NumberOfPoints;
  MeshEdges built;
  if (!in.Edges)
  {
    built = BuildEdges(in.Triangles, in.NumberOfTriangles, n);
  }
  const MeshEdges& edges = in.Edges ? *in.Edges : built;
  const std::size_t numEdges = edges.A.size();
  const double meanEdge = params.JoinGaps > 0.0 // the unit of JoinGaps
    ? EdgeLengthSum(edges, in.Points) / static_cast<double>(std::max<std::size_t>(1, numEdges))
    : 0.0;

  // Vertices usable for crossings: valid, away from umbilics and from boundaries.
  std::vector<unsigned char> computedNear;
  if (!in.NearBoundary)
  {
    computedNear = MarkNearBoundaryOnEdges(edges, n, params.BoundaryRings, nullptr);
  }
  const unsigned char* nearBoundary = in.NearBoundary ? in.NearBoundary : computedNear.data();
  std::vector<unsigned char> usable(n, 0);
  ctx.For(0, n, 4096,
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t v = b; v < e; ++v)
      {
        const bool valid = !in.Valid || in.Valid[v];
        const double k1 = in.KMax[v], k2 = in.KMin[v];
        const bool finite = std::isfinite(k1) && std::isfinite(k2) && std::isfinite(in.EMax[v]) &&
          std::isfinite(in.EMin[v]);
        const bool umbilic = !(k1 - k2 > params.UmbilicTolerance * (std::abs(k1) + std::abs(k2)));
        usable[v] = (valid && finite && !umbilic && !nearBoundary[v]) ? 1 : 0;
      }
    });

  // Per-edge tables, reused by both classes (BigVectors: huge pages, see BuildEdges).
  BigVector<Crossing> crossings(numEdges);
  BigVector<std::int64_t> pointOfEdge(numEdges);
  for (int cls = 1; cls <= 2; ++cls)
  {
    const bool ridge = cls == 1;
    if ((ridge && !params.Ridges) || (!ridge && !params.Valleys))
    {
      continue;
    }
    // Edge tests in parallel, then number the crossings in edge order (deterministic).
    ctx.For(0, numEdges, 4096,
      [&](std::size_t b, std::size_t e)
      {
        for (std::size_t i = b; i < e; ++i)
        {
          crossings[i] = TestEdge(in, params, usable, edges.A[i], edges.B[i], ridge);
        }
      });
    if (params.BridgeGaps)
    {
      BridgeGaps(edges, in.NumberOfTriangles, crossings, in.Exchange);
    }
    // A crossing at an end (e exactly 0 there) is that vertex: one point for all its edges.
    std::unordered_map<std::int64_t, std::int64_t> pointOfVertex;
    for (std::size_t i = 0; i < numEdges; ++i)
    {
      pointOfEdge[i] = -1;
      if (!crossings[i].Found)
      {
        continue;
      }
      const double s = crossings[i].S;
      const std::int64_t atVertex = s == 0.0 ? edges.A[i] : (s == 1.0 ? edges.B[i] : -1);
      if (atVertex >= 0)
      {
        const auto found = pointOfVertex.find(atVertex);
        if (found != pointOfVertex.end())
        {
          pointOfEdge[i] = found->second;
          continue;
        }
        pointOfVertex.emplace(atVertex, static_cast<std::int64_t>(out.NumberOfPoints()));
      }
      pointOfEdge[i] = static_cast<std::int64_t>(out.NumberOfPoints());
      const double* a = in.Points + 3 * edges.A[i];
      const double* b = in.Points + 3 * edges.B[i];
      for (int q = 0; q < 3; ++q)
      {
        out.Points.push_back((1.0 - s) * a[q] + s * b[q]);
      }
      out.Curvature.push_back(crossings[i].K);
      out.EdgeA.push_back(atVertex >= 0 ? atVertex : edges.A[i]);
      out.EdgeB.push_back(atVertex >= 0 ? atVertex : edges.B[i]);
      out.EdgeParameter.push_back(atVertex >= 0 ? 0.0 : s);
      out.PointType.push_back(cls);
      out.Support.push_back(crossings[i].Support);
    }

    // Segments per triangle (graph over the class's points).
    std::vector<std::pair<std::int64_t, std::int64_t>> segments;
    for (std::size_t t = 0; t < in.NumberOfTriangles; ++t)
    {
      std::int64_t pts[3];
      int count = 0;
      for (int q = 0; q < 3; ++q)
      {
        const std::int64_t p = pointOfEdge[edges.TriangleEdges[3 * t + q]];
        if (p >= 0 && std::find(pts, pts + count, p) == pts + count) // a vertex point counts once
        {
          pts[count++] = p;
        }
      }
      if (count == 2)
      {
        segments.emplace_back(pts[0], pts[1]);
      }
      else if (count == 3)
      {
        const std::int64_t centre = static_cast<std::int64_t>(out.NumberOfPoints());
        double k = 0.0;
        for (int q = 0; q < 3; ++q)
        {
          double c = 0.0;
          for (int r = 0; r < 3; ++r)
          {
            c += out.Points[3 * pts[r] + q];
          }
          out.Points.push_back(c / 3.0);
          k += out.Curvature[pts[q]] / 3.0;
        }
        out.Curvature.push_back(k);
        out.EdgeA.push_back(-1);
        out.EdgeB.push_back(-1);
        out.EdgeParameter.push_back(-1.0);
        out.PointType.push_back(cls);
        out.Support.push_back(-1);
        for (int q = 0; q < 3; ++q)
        {
          segments.emplace_back(pts[q], centre);
        }
      }
    }

    if (params.JoinGaps > 0.0 && !in.Exchange && numEdges > 0)
    {
      JoinLineEnds(out.Points, params.JoinGaps * meanEdge, segments);
    }
    ChainSegments(segments, cls, out);
  }
  return out;
}

std::size_t JoinLineEnds(const std::vector<double>& points, double maxGap,
  std::vector<std::pair<std::int64_t, std::int64_t>>& segments)
{
  if (!(maxGap > 0.0) || segments.empty())
  {
    return 0;
  }
  const std::size_t numPoints = points.size() / 3;
  std::vector<int> degree(numPoints, 0);
  std::vector<std::int64_t> neighbour(numPoints, -1);
  for (const auto& s : segments)
  {
    ++degree[s.first];
    ++degree[s.second];
    neighbour[s.first] = s.second;
    neighbour[s.second] = s.first;
  }
  // The ends and their outward directions.
  std::vector<std::int64_t> ends;
  std::vector<double> endPoints, directions;
  for (std::size_t p = 0; p < numPoints; ++p)
  {
    if (degree[p] != 1)
    {
      continue;
    }
    const double* x = &points[3 * p];
    const double* y = &points[3 * neighbour[p]];
    const double d[3] = { x[0] - y[0], x[1] - y[1], x[2] - y[2] };
    const double len = std::sqrt(Dot3(d, d));
    if (!(len > 0.0))
    {
      continue;
    }
    ends.push_back(static_cast<std::int64_t>(p));
    endPoints.insert(endPoints.end(), x, x + 3);
    for (int a = 0; a < 3; ++a)
    {
      directions.push_back(d[a] / len);
    }
  }
  if (ends.size() < 2)
  {
    return 0;
  }
  // The grid needs fewer than 2^21 buckets per axis: a gap that small against the extent joins
  // nothing worth a grid (and an extent that large would make CellGrid::Build throw).
  double extent = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    double lo = endPoints[a], hi = endPoints[a];
    for (std::size_t e = 1; e < ends.size(); ++e)
    {
      lo = std::min(lo, endPoints[3 * e + a]);
      hi = std::max(hi, endPoints[3 * e + a]);
    }
    extent = std::max(extent, hi - lo);
  }
  if (!(extent < 1e6 * maxGap))
  {
    return 0;
  }
  CellGrid grid;
  const BigVector<std::size_t> order = grid.Build(endPoints.data(), ends.size(), maxGap);
  std::vector<double> sorted(endPoints.size());
  for (std::size_t j = 0; j < ends.size(); ++j)
  {
    std::copy(&endPoints[3 * order[j]], &endPoints[3 * order[j]] + 3, &sorted[3 * j]);
  }
  const double cosLimit = std::sqrt(0.5); // cos 45 deg
  struct Candidate
  {
    double Gap;
    std::int64_t A, B; // indices into ends, A < B
    bool operator<(const Candidate& o) const
    {
      return Gap < o.Gap || (Gap == o.Gap && (A < o.A || (A == o.A && B < o.B)));
    }
  };
  std::vector<Candidate> candidates;
  for (std::size_t a = 0; a < ends.size(); ++a)
  {
    const double* xa = &endPoints[3 * a];
    const double* da = &directions[3 * a];
    grid.ForEachNearbyPoint(sorted, xa,
      [&](std::size_t j, double d2)
      {
        const std::size_t b = order[j];
        if (b <= a || d2 > maxGap * maxGap)
        {
          return;
        }
        const double* xb = &endPoints[3 * b];
        const double* db = &directions[3 * b];
        const double g[3] = { xb[0] - xa[0], xb[1] - xa[1], xb[2] - xa[2] };
        const double gap = std::sqrt(d2);
        if (Dot3(da, g) >= cosLimit * gap && -Dot3(db, g) >= cosLimit * gap)
        {
          candidates.push_back({ gap, static_cast<std::int64_t>(a), static_cast<std::int64_t>(b) });
        }
      });
  }
  std::sort(candidates.begin(), candidates.end());
  std::vector<unsigned char> joined(ends.size(), 0);
  std::size_t added = 0;
  for (const Candidate& c : candidates)
  {
    if (joined[c.A] || joined[c.B])
    {
      continue;
    }
    joined[c.A] = joined[c.B] = 1;
    segments.emplace_back(ends[c.A], ends[c.B]);
    ++added;
  }
  return added;
}

std::vector<unsigned char> MarkNearBoundary(
  const MeshEdges& edges, std::size_t numPoints, int rings, const BoundaryExchange* exchange)
{
  return MarkNearBoundaryOnEdges(edges, numPoints, rings, exchange);
}

std::vector<unsigned char> MarkNearBoundary(const std::int64_t* triangles, std::size_t numTriangles,
  std::size_t numPoints, int rings, const BoundaryExchange* exchange)
{
  return MarkNearBoundaryOnEdges(
    BuildEdges(triangles, numTriangles, numPoints), numPoints, rings, exchange);
}

void ChainSegments(
  const std::vector<std::pair<std::int64_t, std::int64_t>>& segments, int cls, RidgeLines& out)
{
  const std::size_t numPts = out.NumberOfPoints();
  std::vector<std::vector<std::size_t>> incident(numPts);
  for (std::size_t s = 0; s < segments.size(); ++s)
  {
    incident[segments[s].first].push_back(s);
    incident[segments[s].second].push_back(s);
  }
  std::vector<unsigned char> used(segments.size(), 0);
  auto other = [&](std::size_t s, std::int64_t p)
  { return segments[s].first == p ? segments[s].second : segments[s].first; };
  auto walk = [&](std::int64_t start, std::size_t firstSegment)
  {
    std::vector<std::int64_t> line{ start };
    std::size_t s = firstSegment;
    std::int64_t p = start;
    while (true)
    {
      used[s] = 1;
      p = other(s, p);
      line.push_back(p);
      if (incident[p].size() != 2)
      {
        break;
      }
      const std::size_t next = incident[p][0] == s ? incident[p][1] : incident[p][0];
      if (used[next])
      {
        break; // closed loop
      }
      s = next;
    }
    out.Lines.push_back(std::move(line));
    out.LineType.push_back(cls);
  };
  for (std::size_t p = 0; p < numPts; ++p)
  {
    if (incident[p].size() == 2)
    {
      continue;
    }
    for (std::size_t s : incident[p])
    {
      if (!used[s])
      {
        walk(static_cast<std::int64_t>(p), s);
      }
    }
  }
  for (std::size_t s = 0; s < segments.size(); ++s)
  {
    if (!used[s])
    {
      walk(segments[s].first, s);
    }
  }
}

JoinedLines JoinPieces(const std::vector<RidgeLines>& pieces,
  const std::vector<std::vector<std::int64_t>>& keys, double maxGap)
{
  JoinedLines joined;
  RidgeLines& out = joined.Lines;
  // Points: one per (key, class) for keyed crossings, every other point as it is.
  std::vector<std::vector<std::int64_t>> merged(pieces.size());
  std::vector<std::tuple<std::int64_t, int, std::int64_t>> keyed; // (key, class, joined point), sorted
  std::vector<std::tuple<std::int64_t, int, std::int64_t>> lookup;
  for (std::size_t r = 0; r < pieces.size(); ++r)
  {
    const RidgeLines& piece = pieces[r];
    merged[r].assign(piece.NumberOfPoints(), -1);
    // Sorted (key, class) -> joined id of the points kept so far.
    std::sort(keyed.begin(), keyed.end());
    for (std::size_t p = 0; p < piece.NumberOfPoints(); ++p)
    {
      const std::int64_t key = r < keys.size() && p < keys[r].size() ? keys[r][p] : -1;
      if (key >= 0)
      {
        const auto probe = std::make_tuple(key, piece.PointType[p], std::int64_t(-1));
        const auto it = std::lower_bound(keyed.begin(), keyed.end(), probe);
        if (it != keyed.end() && std::get<0>(*it) == key && std::get<1>(*it) == piece.PointType[p])
        {
          merged[r][p] = std::get<2>(*it);
          continue;
        }
      }
      const std::int64_t id = static_cast<std::int64_t>(out.NumberOfPoints());
      merged[r][p] = id;
      out.Points.insert(out.Points.end(), &piece.Points[3 * p], &piece.Points[3 * p] + 3);
      out.Curvature.push_back(piece.Curvature[p]);
      out.EdgeA.push_back(piece.EdgeA[p]);
      out.EdgeB.push_back(piece.EdgeB[p]);
      out.EdgeParameter.push_back(piece.EdgeParameter[p]);
      out.PointType.push_back(piece.PointType[p]);
      out.Support.push_back(p < piece.Support.size() ? piece.Support[p] : -1);
      joined.PieceOfPoint.push_back(static_cast<int>(r));
      if (key >= 0)
      {
        lookup.emplace_back(key, piece.PointType[p], id);
      }
    }
    // Points of this piece are matched by later pieces only (a piece never repeats its own edge).
    keyed.insert(keyed.end(), lookup.begin(), lookup.end());
    lookup.clear();
  }
  // Segments of every piece's polylines, per class, and the piece that contributed each.
  for (int cls = 1; cls <= 2; ++cls)
  {
    std::vector<std::pair<std::int64_t, std::int64_t>> segments;
    for (std::size_t r = 0; r < pieces.size(); ++r)
    {
      for (std::size_t l = 0; l < pieces[r].Lines.size(); ++l)
      {
        if (pieces[r].LineType[l] != cls)
        {
          continue;
        }
        const auto& line = pieces[r].Lines[l];
        for (std::size_t i = 0; i + 1 < line.size(); ++i)
        {
          segments.emplace_back(merged[r][line[i]], merged[r][line[i + 1]]);
        }
      }
    }
    // The whole mesh's segment graph: the gaps a serial run joins, including those across borders.
    JoinLineEnds(out.Points, maxGap, segments);
    ChainSegments(segments, cls, out);
  }
  // Each connected line goes to the lowest piece holding one of its points.
  const LineComponents components = ConnectLines(out);
  std::vector<int> pieceOfComponent(components.Strength.size(), static_cast<int>(pieces.size()));
  for (std::size_t l = 0; l < out.Lines.size(); ++l)
  {
    const std::int64_t c = components.ComponentOfPolyline[l];
    for (std::int64_t p : out.Lines[l])
    {
      if (c >= 0)
      {
        pieceOfComponent[c] = std::min(pieceOfComponent[c], joined.PieceOfPoint[p]);
      }
    }
  }
  for (std::size_t l = 0; l < out.Lines.size(); ++l)
  {
    const std::int64_t c = components.ComponentOfPolyline[l];
    joined.PieceOfLine.push_back(c >= 0 ? pieceOfComponent[c] : 0);
  }
  return joined;
}

double LineStrength(const RidgeLines& lines, const std::vector<std::int64_t>& polyline)
{
  double t = 0.0;
  for (std::size_t i = 0; i + 1 < polyline.size(); ++i)
  {
    const std::int64_t a = polyline[i], b = polyline[i + 1];
    const double* pa = &lines.Points[3 * a];
    const double* pb = &lines.Points[3 * b];
    const double len = std::sqrt((pa[0] - pb[0]) * (pa[0] - pb[0]) + (pa[1] - pb[1]) * (pa[1] - pb[1]) +
      (pa[2] - pb[2]) * (pa[2] - pb[2]));
    t += 0.5 * (std::abs(lines.Curvature[a]) + std::abs(lines.Curvature[b])) * len;
  }
  return t;
}

LineComponents ConnectLines(const RidgeLines& lines)
{
  // Union-find over points.
  std::vector<std::int64_t> parent(lines.NumberOfPoints());
  std::iota(parent.begin(), parent.end(), std::int64_t(0));
  auto find = [&parent](std::int64_t x)
  {
    while (parent[x] != x)
    {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  };
  for (const auto& line : lines.Lines)
  {
    for (std::size_t i = 1; i < line.size(); ++i)
    {
      const std::int64_t a = find(line[0]), b = find(line[i]);
      if (a != b)
      {
        parent[std::max(a, b)] = std::min(a, b);
      }
    }
  }
  LineComponents out;
  std::vector<std::int64_t> componentOfRoot(lines.NumberOfPoints(), -1);
  for (const auto& line : lines.Lines)
  {
    std::int64_t c = -1;
    if (!line.empty())
    {
      const std::int64_t root = find(line[0]);
      if (componentOfRoot[root] < 0)
      {
        componentOfRoot[root] = static_cast<std::int64_t>(out.Strength.size());
        out.Strength.push_back(0.0);
      }
      c = componentOfRoot[root];
      out.Strength[c] += LineStrength(lines, line);
    }
    out.ComponentOfPolyline.push_back(c);
  }
  return out;
}

std::vector<unsigned char> SupportedLines(const RidgeLines& lines)
{
  const LineComponents components = ConnectLines(lines);
  const std::size_t numComponents = components.Strength.size();
  std::vector<unsigned char> known(numComponents, 0), passes(numComponents, 0);
  for (std::size_t l = 0; l < lines.Lines.size(); ++l)
  {
    const std::int64_t c = components.ComponentOfPolyline[l];
    if (c < 0)
    {
      continue; // an empty polyline
    }
    for (std::int64_t p : lines.Lines[l])
    {
      const signed char support =
        p < static_cast<std::int64_t>(lines.Support.size()) ? lines.Support[p] : -1;
      known[c] = known[c] || support >= 0;
      passes[c] = passes[c] || support == 1;
    }
  }
  std::vector<unsigned char> kept(lines.Lines.size(), 1);
  for (std::size_t l = 0; l < lines.Lines.size(); ++l)
  {
    const std::int64_t c = components.ComponentOfPolyline[l];
    kept[l] = c < 0 || passes[c] || !known[c];
  }
  return kept;
}

} // namespace rv

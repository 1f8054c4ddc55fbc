// SPDX-License-Identifier: BSD-3-Clause
// RidgeValley numerical core (no VTK): ridge and valley lines from per-vertex curvature data
// (Ohtake, Belyaev & Seidel 2004, Section 3, "Tracing Ridges").
#ifndef rvRidgeTracing_h
#define rvRidgeTracing_h

#include "rvExecution.h"
#include "rvMeshEdges.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace rv
{

struct BoundaryExchange;

/// Per-vertex input (arrays of NumberOfPoints entries; directions and points 3 per vertex).
struct RidgeInput
{
  std::size_t NumberOfPoints = 0;
  const double* Points = nullptr;
  const std::int64_t* Triangles = nullptr; ///< 3 vertex ids per triangle
  std::size_t NumberOfTriangles = 0;
  const double* KMax = nullptr;
  const double* KMin = nullptr;
  const double* TMax = nullptr;
  const double* TMin = nullptr;
  const double* EMax = nullptr;
  const double* EMin = nullptr;
  const double* DEMax = nullptr; ///< d e_max / d t_max, for the analytic test (may be null)
  const double* DEMin = nullptr;
  const unsigned char* Valid = nullptr; ///< may be null: all valid
  /// Vertices near a mesh boundary (MarkNearBoundary); null: computed from Triangles.
  const unsigned char* NearBoundary = nullptr;
  /// The edges of Triangles (BuildEdges), when the caller has them already; null: built here.
  const MeshEdges* Edges = nullptr;
  /// A piece of a partitioned mesh: how gap bridging sees across piece borders (may be null: serial).
  const BoundaryExchange* Exchange = nullptr;
};

enum class DerivativeTest
{
  FiniteDifference, ///< the paper's test (4) on the edge's end values
  Analytic,         ///< sign of de/dt interpolated at the crossing (the paper's Fig. 5 left)
  Either            ///< a crossing that passes either of the two
};

struct RidgeParameters
{
  bool Ridges = true;
  bool Valleys = true;
  DerivativeTest Test = DerivativeTest::FiniteDifference;
  /// Vertices with k_max - k_min <= UmbilicTolerance (|k_max| + |k_min|) are near umbilics, where the
  /// principal directions are unreliable: edges touching them get no crossing.
  double UmbilicTolerance = 0.01;
  /// Vertices within this many edge rings of a mesh boundary get no crossing (the implicit surface
  /// extrapolates beyond a border, so curvatures there are one-sided).
  int BoundaryRings = 3;
  /// Bridge one-edge gaps: a zero crossing of e that satisfies condition (3) but fails the extremum
  /// test (4) (or the analytic one) becomes a crossing when both triangles of its edge would otherwise
  /// hold a lone line end, joining the two ends. On a mesh a few edges across a ridge, the discrete
  /// test (4) fails where the edge runs nearly along t or t turns quickly; such single-edge breaks cut
  /// long crests into pieces that fall below a strength threshold one by one.
  bool BridgeGaps = true;
  /// Join line ends across gaps of up to this many mean mesh edge lengths (0: off, the default):
  /// JoinLineEnds on each class's segment graph. For noisy meshes, where a crest is traced in pieces
  /// a few edges apart (vtkRidgeValleyLines' noise adaptation turns it on). A partitioned run
  /// (RidgeInput::Exchange) joins after its pieces' lines are joined (JoinPieces), not per piece.
  double JoinGaps = 0.0;
};

/**
 * The traced lines. Points are crossings (one per crossed mesh edge and class, shared by every
 * triangle of that edge, so lines connect across triangles; a crossing at an edge's end, where e is
 * exactly 0, is that vertex, one point for all its edges) and triple-junction centres. Lines are
 * polylines between end points and junctions (or closed loops, first point repeated at the end).
 */
struct RidgeLines
{
  std::vector<double> Points;        ///< 3 per point
  std::vector<double> Curvature;     ///< k_max (ridges) or k_min (valleys), interpolated
  /// Mesh edge of a crossing (vertex ids); v v for a crossing at vertex v; -1 for junctions.
  std::vector<std::int64_t> EdgeA;
  std::vector<std::int64_t> EdgeB;
  std::vector<double> EdgeParameter; ///< crossing = (1 - s) A + s B; 0 at a vertex; -1 for junctions
  std::vector<int> PointType;        ///< 1 ridge, 2 valley
  /// Per point, with DerivativeTest::Either and de/dt given: whether the analytic test holds at the
  /// crossing (1) or not (0); -1 where it is not known (de/dt not finite at an end of the edge,
  /// another test, a junction). Read by SupportedLines.
  std::vector<signed char> Support;
  std::vector<std::vector<std::int64_t>> Lines;
  std::vector<int> LineType;         ///< 1 ridge, 2 valley

  std::size_t NumberOfPoints() const { return this->Curvature.size(); }
};

/**
 * For each mesh edge [v1, v2] and each class (ridges; valleys mirrored):
 *  1. flip t(v2), e(v2) when t(v1) . t(v2) < 0;
 *  2. condition (3): k_max > |k_min| at both ends (valleys: k_min < -|k_max|) and e(v1) e(v2) < 0,
 *     e = 0 counting as positive (so a line through a vertex where e is exactly 0, e.g. on a mirror
 *     plane of a symmetric mesh with exact derivatives, passes through it instead of breaking);
 *  3. test (4): e(v_i) [(v_{3-i} - v_i) . t(v_i)] > 0 for i = 1 or 2 (valleys: < 0), or, with the
 *     analytic test, de/dt at the crossing < 0 (valleys: > 0), or, with Either, one of the two (the
 *     analytic test's outcome is kept in RidgeLines::Support for SupportedLines);
 *  4. the crossing p = (|e2| v1 + |e1| v2) / (|e1| + |e2|), with k interpolated by the same weights;
 *  5. with BridgeGaps, an edge passing 1-2 but not 3 gets its crossing when each of its two triangles
 *     holds a line end: exactly one other crossing, joined by a segment on its other side (a one-edge
 *     gap between two line ends).
 * In each triangle, two distinct crossing points of a class are joined by a segment, three by
 * segments to their centroid (a triple junction, whose curvature is the mean of the three).
 */
RidgeLines TraceRidges(const RidgeInput& in, const RidgeParameters& params, const ExecutionContext& ctx);

/**
 * Steps 1-2 of TraceRidges for edge (v1, v2) and one class (ridge or valley), without the validity
 * checks: both ends dominated and e changing sign once t(v2), e(v2) are flipped when t(v1) . t(v2) < 0.
 * Returns whether it holds, with e1, e2 and t2 after the flip. Only the curvature, direction and e
 * arrays of `in` are read (vtkImplicitCurvature uses it to find where de/dt is needed).
 */
bool ZeroCrossingCondition(const RidgeInput& in, bool ridge, std::int64_t v1, std::int64_t v2,
  double& e1, double& e2, double t2[3]);

/**
 * What one piece of a partitioned mesh needs from the other pieces to find the whole mesh's boundary
 * and to bridge gaps across piece borders. An edge on the border between two pieces has one triangle
 * on each, so locally it looks like a boundary edge; it is not one. The functions are collective:
 * every piece calls them at the same points of the computation (also a piece with nothing to send).
 */
struct BoundaryExchange
{
  /// For the piece's edges with one local triangle (end points a[i], b[i]), the number of triangles the
  /// other pieces have on the same edge.
  std::function<std::vector<int>(const std::vector<std::int64_t>& a, const std::vector<std::int64_t>& b)>
    TrianglesElsewhere;
  /// OR of the flags of every vertex shared with other pieces, over all pieces holding it, in place.
  std::function<void(std::vector<unsigned char>& flags)> CombineShared;
  /// For the piece's edges (a[i], b[i]), the sum of the values that the other pieces pass for the same
  /// edge in the same call (0 where none does). Used by gap bridging on piece borders.
  std::function<std::vector<int>(
    const std::vector<std::int64_t>& a, const std::vector<std::int64_t>& b, const std::vector<int>& values)>
    SumElsewhere;
};

/**
 * Vertices within `rings` edge rings of a boundary or non-manifold edge (an edge without exactly two
 * triangles). With `exchange`, the piece's edges and rings are counted over the whole partitioned mesh,
 * so every piece marks exactly the vertices a serial run marks.
 */
std::vector<unsigned char> MarkNearBoundary(const std::int64_t* triangles, std::size_t numTriangles,
  std::size_t numPoints, int rings, const BoundaryExchange* exchange = nullptr);
std::vector<unsigned char> MarkNearBoundary(const MeshEdges& edges, std::size_t numPoints, int rings,
  const BoundaryExchange* exchange = nullptr);

/**
 * Adds to a segment graph over `points` (3 doubles per point) a segment between pairs of line ends
 * (points of degree 1) at most maxGap apart whose lines point at each other: with d the unit
 * direction from an end's neighbour to the end and g the gap vector from one end to the other,
 * d_a . g >= cos 45 deg |g| and d_b . (-g) >= cos 45 deg |g|. Pairs are taken greedily by increasing
 * gap (ties by point ids), each end at most once. Returns the number of segments added.
 */
std::size_t JoinLineEnds(const std::vector<double>& points, double maxGap,
  std::vector<std::pair<std::int64_t, std::int64_t>>& segments);

/**
 * Appends to `out` the polylines of a segment graph over out's points, all of class `cls`: polylines
 * run between nodes whose degree is not 2; what remains are closed loops (first point repeated).
 */
void ChainSegments(const std::vector<std::pair<std::int64_t, std::int64_t>>& segments, int cls, RidgeLines& out);

/**
 * The lines traced on the pieces of a partitioned mesh, joined into the lines of the whole mesh.
 * keys[r][p] identifies the mesh edge of piece r's crossing p by a value every piece holding that edge
 * gives it, or is -1 for a point only piece r has (a junction, a crossing on an edge of no other piece).
 * Crossings with equal key and class are one point (the lowest piece's copy); all segments are chained
 * again (ChainSegments), so a line across piece borders is one polyline, as in a serial run, and the
 * whole joined output equals the serial output up to the order of points and lines. With maxGap > 0
 * the line ends of the joined graph are then joined across gaps (JoinLineEnds; maxGap is
 * RidgeParameters::JoinGaps times the mean edge length of the whole mesh), as a serial run joins them.
 */
struct JoinedLines
{
  RidgeLines Lines;
  /// Per polyline, the piece that outputs it: every polyline of a connected line (ConnectLines) goes to
  /// the lowest piece among those whose points the line kept, so that strengths, thresholds and
  /// thicknesses stay whole-line quantities computed on one piece.
  std::vector<int> PieceOfLine;
  /// Per point, the piece whose copy was kept.
  std::vector<int> PieceOfPoint;
};
JoinedLines JoinPieces(const std::vector<RidgeLines>& pieces,
  const std::vector<std::vector<std::int64_t>>& keys, double maxGap = 0.0);

/// Strength T = integral of |k| ds of a polyline by the trapezoid rule (paper, formula (5)).
double LineStrength(const RidgeLines& lines, const std::vector<std::int64_t>& polyline);

/**
 * Connected lines: polylines sharing a point (end points at junctions) belong to one line, so a line
 * is a connected component of the traced graph of one class (ridge and valley points are distinct).
 * Returns the component of every polyline (numbered in order of first appearance) and the strength of
 * every component, the sum of its polylines' strengths.
 */
struct LineComponents
{
  std::vector<std::int64_t> ComponentOfPolyline;
  std::vector<double> Strength;
};
LineComponents ConnectLines(const RidgeLines& lines);

/**
 * Per polyline, whether its connected line (ConnectLines) is a line of the Either test: one of its
 * crossings at least passes the analytic test (Support 1), or none of them has a known de/dt. A line
 * whose crossings all passed test (4) alone while the exact de/dt of F says a minimum at every one
 * lies where the zero set of e runs along t rather than across it, so that e changes sign along the
 * edges because it changes along the line, not across it; such lines are not crests. They are short
 * pieces next to the junctions of crests (where e's zero set crosses itself), more of them the finer
 * the mesh, with exact derivatives as with fitted ones.
 */
std::vector<unsigned char> SupportedLines(const RidgeLines& lines);

} // namespace rv

#endif

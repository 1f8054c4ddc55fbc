// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkRidgeValleyExtractor
 * @brief   ridge and valley lines as zero crossings of the curvature derivatives on mesh edges
 *
 * Stage 3 of RidgeValley (Ohtake, Belyaev & Seidel 2004, Section 3, "Tracing Ridges"). The input is
 * the output of vtkImplicitCurvature: a triangle mesh with the point arrays selected by
 * SetInputArrayToProcess (defaults in brackets):
 *   0 k_max [MaxCurvature], 1 k_min [MinCurvature], 2 t_max [MaxDirection], 3 t_min [MinDirection],
 *   4 e_max [MaxCurvatureDerivative], 5 e_min [MinCurvatureDerivative], 6 validity [IsValid],
 *   7 de_max/dt_max [MaxCurvatureSecondDerivative], 8 de_min/dt_min [MinCurvatureSecondDerivative]
 * (7 and 8 only for the analytic derivative test; 6 is optional).
 *
 * Ridges: for every mesh edge [v1, v2], t_max(v2) and e_max(v2) are flipped when the directions make an
 * obtuse angle; the edge holds a ridge point when k_max > |k_min| at both ends and e_max(v1) e_max(v2)
 * < 0 (conditions (3); e_max = 0 counts as positive, so a line through a vertex where e_max is
 * exactly 0 passes through that vertex) and e_max attains a maximum there: with DerivativeTest
 * FiniteDifference by the paper's test (4), e_max(v_i) [(v_{3-i} - v_i) . t_max(v_i)] > 0 for i = 1 or 2; with Analytic,
 * de_max/dt_max < 0 at the crossing (linearly interpolated; the paper's Fig. 5 left); with Either
 * (default), when one of the two holds. Test (4) alone misses crossings where an edge runs nearly along
 * t (it then compares two nearly equal values), the analytic test alone misses weak crests where de/dt
 * is small against its error; Either keeps both (see Documentation/accuracy.md). Either outputs a line
 * (a connected set of polylines) only when the analytic test holds at one of its crossings at least,
 * or de/dt is known at none of them (rv::SupportedLines): test (4) also takes for maxima the sign
 * changes of e along edges where e's zero set runs along t, short pieces next to the junctions of
 * crests that are minima by de/dt. Either without the de/dt arrays is test (4), with one warning.
 * The point is the linear zero of e_max on the edge. Valleys mirror this: k_min < -|k_max|, a
 * minimum of k_min.
 *
 * A crossing is one output point shared by both triangles of its edge, so lines are connected across
 * triangles; two crossings of a class in a triangle are joined by a segment, three are joined to their
 * centroid (a triple junction). Segments are chained into polylines that run between end points and
 * junctions (junction points are shared by the polylines meeting there) or form closed loops.
 *
 * Handled deliberately:
 * - invalid vertices (IsValid = 0, NaN values) never take part in a crossing;
 * - umbilic neighbourhoods: vertices with k_max - k_min <= UmbilicTolerance (|k_max| + |k_min|)
 *   (default 0.01) are skipped, since their principal directions are unreliable (ridges do not pass
 *   through generic umbilics, paper Section 3);
 * - mesh boundaries: vertices within BoundaryRings (default 10) edge rings of a boundary or
 *   non-manifold edge are skipped, because the implicit surface only extrapolates past a border; no
 *   lines are traced along borders. The fit's finest levels are value corrections whose supports
 *   span several rings (vtkCSRBFImplicitFitter::MinimumBlendCellSize): next to a border they are
 *   one-sided, and the curvature derivatives err over about ten rings, at every resolution
 *   (Documentation/accuracy.md, open meshes).
 *
 * - gaps (BridgeGaps, default on): on a mesh only a few edges across a ridge, test (4) fails on
 *   single edges along a crest (where the edge runs nearly along t, or t turns quickly), cutting it
 *   into pieces that a strength threshold then drops one by one. An edge with a zero crossing of e
 *   that satisfies conditions (3) but fails the extremum test becomes a crossing when each of its two
 *   triangles holds exactly one other crossing, i.e. when two line ends face each other across it.
 *   This keeps the crests of the test surfaces whole (TestRidgeAccuracy, Documentation/method.md).
 * - longer gaps (JoinGaps, default 0 = off): line ends at most JoinGaps mean edge lengths apart whose
 *   lines point at each other (within 45 degrees of the gap) are joined by a segment, closest pairs
 *   first (rv::JoinLineEnds). Meant for noisy meshes, where vtkRidgeValleyLines' noise adaptation
 *   sets 3; serial runs only (a distributed run does not join).
 *
 * Output polylines with cell array FeatureType (1 ridge, 2 valley; the active cell scalars) and point
 * arrays Curvature (k_max interpolated as in the paper for ridge points, k_min for valley points; the
 * mean of the three at a junction), MeshEdge (2 ids of the crossed edge; v v for a crossing at vertex
 * v, where e is exactly 0; -1 -1 at junctions) and EdgeParameter (s with p = (1 - s) v1 + s v2; 0 at
 * a vertex; -1 at junctions). Points are interpolated on the input's points.
 *
 * Errors (empty output): no triangles; a required array missing or of the wrong size; the analytic test
 * without second-derivative arrays.
 *
 * Distributed runs (SetController with several processes; the input one piece of a partitioned mesh,
 * a vtkPolyData or the vtkUnstructuredGrid of RedistributeDataSet, duplicate ghost cells skipped):
 * points on piece borders are matched across processes by their coordinates and take the lowest
 * rank's curvature data, so both sides decide alike on a shared edge; boundary rings count the whole
 * mesh (a piece border is not a boundary); every process's lines are gathered and joined
 * (rv::JoinPieces), and each connected line is output whole by one process (the lowest rank holding
 * one of its crossings). The union of the outputs is the serial result: no seam, no duplicate point.
 * MeshEdge then holds vertex ids of the piece given by the extra point array MeshEdgePiece.
 *
 * @sa vtkImplicitCurvature vtkRidgeStrengthFilter
 */
#ifndef vtkRidgeValleyExtractor_h
#define vtkRidgeValleyExtractor_h

#include "RidgeValleyFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <cstdint> // for std::int64_t
#include <vector>  // for the private helpers

class vtkMultiProcessController;
namespace rv
{
struct RidgeInput;
struct RidgeLines;
struct RidgeParameters;
}

class RIDGEVALLEYFILTERS_EXPORT vtkRidgeValleyExtractor : public vtkPolyDataAlgorithm
{
public:
  static vtkRidgeValleyExtractor* New();
  vtkTypeMacro(vtkRidgeValleyExtractor, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum DerivativeTestType
  {
    FINITE_DIFFERENCE = 0,
    ANALYTIC = 1,
    EITHER = 2
  };

  ///@{
  /// How a maximum (ridge) or minimum (valley) is told from the other extremum (default EITHER: the
  /// paper's test (4) or the sign of the analytic de/dt).
  vtkSetClampMacro(DerivativeTest, int, FINITE_DIFFERENCE, EITHER);
  vtkGetMacro(DerivativeTest, int);
  void SetDerivativeTestToFiniteDifference() { this->SetDerivativeTest(FINITE_DIFFERENCE); }
  void SetDerivativeTestToAnalytic() { this->SetDerivativeTest(ANALYTIC); }
  void SetDerivativeTestToEither() { this->SetDerivativeTest(EITHER); }
  ///@}

  ///@{
  /// Extract ridges / valleys (both on by default).
  vtkSetMacro(ExtractRidges, bool);
  vtkGetMacro(ExtractRidges, bool);
  vtkBooleanMacro(ExtractRidges, bool);
  vtkSetMacro(ExtractValleys, bool);
  vtkGetMacro(ExtractValleys, bool);
  vtkBooleanMacro(ExtractValleys, bool);
  ///@}

  ///@{
  /// Relative curvature gap below which a vertex counts as near an umbilic (default 0.01).
  vtkSetClampMacro(UmbilicTolerance, double, 0.0, 1.0);
  vtkGetMacro(UmbilicTolerance, double);
  ///@}

  ///@{
  /// Edge rings around mesh boundaries without crossings (default 10; 0 traces up to the border).
  vtkSetClampMacro(BoundaryRings, int, 0, 100);
  vtkGetMacro(BoundaryRings, int);
  ///@}

  ///@{
  /// Bridge one-edge gaps between line ends (default on; see the class description).
  vtkSetMacro(BridgeGaps, bool);
  vtkGetMacro(BridgeGaps, bool);
  vtkBooleanMacro(BridgeGaps, bool);
  ///@}

  ///@{
  /// Join line ends facing each other across gaps of up to this many mean edge lengths (default 0:
  /// off; see the class description). Serial runs only.
  vtkSetClampMacro(JoinGaps, double, 0.0, 100.0);
  vtkGetMacro(JoinGaps, double);
  ///@}

  ///@{
  /**
   * The controller of a distributed run: ParaView's (pvbatch, pvserver under MPI), by default
   * vtkMultiProcessController::GetGlobalController(). With more than one process the input is one
   * piece of a partitioned mesh and the lines are those of the whole mesh, each connected line output whole by one process; every process must then execute the filter (as ParaView
   * does), including those with an empty piece. Set nullptr to process the local data alone.
   */
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

protected:
  vtkRidgeValleyExtractor();
  ~vtkRidgeValleyExtractor() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// RequestData's work, which RequestData runs under vtkRidgeValleyGuard.
  int Process(vtkInformation*, vtkInformationVector**, vtkInformationVector*);

  int DerivativeTest = EITHER;
  bool ExtractRidges = true;
  bool ExtractValleys = true;
  double UmbilicTolerance = 0.01;
  int BoundaryRings = 10;
  bool BridgeGaps = true;
  double JoinGaps = 0.0;

  vtkMultiProcessController* Controller = nullptr;

private:
  vtkRidgeValleyExtractor(const vtkRidgeValleyExtractor&) = delete;
  void operator=(const vtkRidgeValleyExtractor&) = delete;

  struct CurvatureArrays;
  struct DistributedPiece;
  /// The input's triangles (false, with the error reported, when unusable; collective when distributed).
  bool ReadTriangles(vtkPolyData* input, bool distributed, std::vector<std::int64_t>& triangles);
  /// The curvature arrays by role (false, with the error reported, when one is missing or malformed);
  /// clears arrays.WithSecondDerivatives when the de/dt arrays are absent.
  bool ReadCurvature(vtkPolyData* input, bool distributed, CurvatureArrays& arrays);
  rv::RidgeParameters TracingParameters(bool withSecondDerivatives) const;
  /// The core's view of the piece (`valid`: storage for the validity flags it points to).
  static rv::RidgeInput TracingInput(const std::vector<double>& points,
    const std::vector<std::int64_t>& triangles, const CurvatureArrays& arrays,
    DistributedPiece* piece, std::vector<unsigned char>& valid);
  static void WriteJoinedLines(vtkMultiProcessController* controller, const rv::RidgeLines& lines,
    const DistributedPiece& piece, const std::vector<double>& points, double joinGaps,
    vtkPolyData* output);
};

#endif

// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRidgeValleyExtractor.h"

#include "rvRidgeTracing.h"
#include "vtkRidgeValleyArrayNames.h"
#include "vtkRidgeValleyExecution.h"
#include "vtkRidgeValleyDistributed.h"
#include "vtkRidgeValleyGuard.h"
#include "vtkRidgeValleyMesh.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <memory>
#include <string>

vtkStandardNewMacro(vtkRidgeValleyExtractor);
vtkCxxSetObjectMacro(vtkRidgeValleyExtractor, Controller, vtkMultiProcessController);

namespace names = vtkRidgeValleyArrayNames;

vtkRidgeValleyExtractor::vtkRidgeValleyExtractor()
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
  const char* defaults[9] = { names::MaxCurvature, names::MinCurvature, names::MaxDirection,
    names::MinDirection, names::MaxCurvatureDerivative, names::MinCurvatureDerivative, names::IsValid,
    names::MaxCurvatureSecondDerivative, names::MinCurvatureSecondDerivative };
  for (int i = 0; i < 9; ++i)
  {
    this->SetInputArrayToProcess(
      i, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, defaults[i]);
  }
}

vtkRidgeValleyExtractor::~vtkRidgeValleyExtractor()
{
  this->SetController(nullptr);
}

int vtkRidgeValleyExtractor::FillInputPortInformation(int, vtkInformation* info)
{
  vtkRidgeValleyMesh::AcceptSurfaces(info);
  return 1;
}

namespace
{
/// Per-point values of one crossing in the gathered line data.
constexpr int PointRecord = 10; // x y z, curvature, edge a, edge b, edge parameter, class, key, support

/**
 * The output polydata from `lines`, keeping the polylines for which keep(l) is true and their points
 * (renumbered in order of first use). piece: the piece of each point (distributed runs), or null.
 */
template <typename Keep>
void WriteLines(const rv::RidgeLines& lines, Keep keep, const std::vector<int>* piece, vtkPolyData* output)
{
  std::vector<vtkIdType> newId(lines.NumberOfPoints(), -1);
  std::vector<vtkIdType> kept;
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkIntArray> type;
  type->SetName(names::FeatureType);
  for (std::size_t l = 0; l < lines.Lines.size(); ++l)
  {
    if (!keep(l))
    {
      continue;
    }
    const auto& line = lines.Lines[l];
    cells->InsertNextCell(static_cast<vtkIdType>(line.size()));
    for (std::int64_t p : line)
    {
      if (newId[p] < 0)
      {
        newId[p] = static_cast<vtkIdType>(kept.size());
        kept.push_back(static_cast<vtkIdType>(p));
      }
      cells->InsertCellPoint(newId[p]);
    }
    type->InsertNextValue(lines.LineType[l]);
  }
  const vtkIdType np = static_cast<vtkIdType>(kept.size());
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(np);
  vtkNew<vtkDoubleArray> curvature;
  curvature->SetName(names::Curvature);
  curvature->SetNumberOfTuples(np);
  vtkNew<vtkIdTypeArray> edge;
  edge->SetName(names::MeshEdge);
  edge->SetNumberOfComponents(2);
  edge->SetNumberOfTuples(np);
  vtkNew<vtkDoubleArray> parameter;
  parameter->SetName(names::EdgeParameter);
  parameter->SetNumberOfTuples(np);
  vtkNew<vtkIntArray> edgePiece;
  edgePiece->SetName(names::MeshEdgePiece);
  edgePiece->SetNumberOfTuples(piece ? np : 0);
  for (vtkIdType i = 0; i < np; ++i)
  {
    const vtkIdType p = kept[i];
    pts->SetPoint(i, &lines.Points[3 * p]);
    curvature->SetValue(i, lines.Curvature[p]);
    edge->SetTypedComponent(i, 0, static_cast<vtkIdType>(lines.EdgeA[p]));
    edge->SetTypedComponent(i, 1, static_cast<vtkIdType>(lines.EdgeB[p]));
    parameter->SetValue(i, lines.EdgeParameter[p]);
    if (piece)
    {
      edgePiece->SetValue(i, (*piece)[p]);
    }
  }
  output->SetPoints(pts);
  output->SetLines(cells);
  output->GetPointData()->AddArray(curvature);
  output->GetPointData()->AddArray(edge);
  output->GetPointData()->AddArray(parameter);
  if (piece)
  {
    output->GetPointData()->AddArray(edgePiece);
  }
  output->GetCellData()->AddArray(type);
  output->GetCellData()->SetActiveScalars(names::FeatureType); // what ParaView colours by on Apply
}

/// Every rank's lines and crossing keys, gathered, joined into the whole mesh's lines.
rv::JoinedLines GatherAndJoin(vtkMultiProcessController* controller, const rv::RidgeLines& lines,
  const vtkRidgeValleyDistributed::SharedPoints& shared, double maxGap)
{
  std::vector<double> points;
  points.reserve(PointRecord * lines.NumberOfPoints());
  for (std::size_t p = 0; p < lines.NumberOfPoints(); ++p)
  {
    long long key = -1;
    if (lines.EdgeA[p] >= 0)
    {
      const long long a = shared.Key(lines.EdgeA[p]), b = shared.Key(lines.EdgeB[p]);
      if (a >= 0 && b >= 0)
      {
        key = (std::min(a, b) << 32) + std::max(a, b); // keys are gathered-entry indices < 2^31
      }
    }
    points.insert(points.end(), &lines.Points[3 * p], &lines.Points[3 * p] + 3);
    points.push_back(lines.Curvature[p]);
    points.push_back(static_cast<double>(lines.EdgeA[p]));
    points.push_back(static_cast<double>(lines.EdgeB[p]));
    points.push_back(lines.EdgeParameter[p]);
    points.push_back(lines.PointType[p]);
    points.push_back(static_cast<double>(key));
    points.push_back(p < lines.Support.size() ? lines.Support[p] : -1.0);
  }
  std::vector<long long> cells;
  for (std::size_t l = 0; l < lines.Lines.size(); ++l)
  {
    cells.push_back(lines.LineType[l]);
    cells.push_back(static_cast<long long>(lines.Lines[l].size()));
    cells.insert(cells.end(), lines.Lines[l].begin(), lines.Lines[l].end());
  }
  std::vector<vtkIdType> pointCounts, cellCounts;
  const std::vector<double> allPoints =
    vtkRidgeValleyDistributed::AllGather(controller, points, &pointCounts);
  const std::vector<long long> allCells =
    vtkRidgeValleyDistributed::AllGather(controller, cells, &cellCounts);
  const std::size_t np = pointCounts.size();
  std::vector<rv::RidgeLines> pieces(np);
  std::vector<std::vector<std::int64_t>> keys(np);
  std::size_t pOffset = 0, cOffset = 0;
  for (std::size_t r = 0; r < np; ++r)
  {
    rv::RidgeLines& piece = pieces[r];
    for (vtkIdType i = 0; i < pointCounts[r] / PointRecord; ++i)
    {
      const double* rec = &allPoints[pOffset + PointRecord * i];
      piece.Points.insert(piece.Points.end(), rec, rec + 3);
      piece.Curvature.push_back(rec[3]);
      piece.EdgeA.push_back(static_cast<std::int64_t>(rec[4]));
      piece.EdgeB.push_back(static_cast<std::int64_t>(rec[5]));
      piece.EdgeParameter.push_back(rec[6]);
      piece.PointType.push_back(static_cast<int>(rec[7]));
      keys[r].push_back(static_cast<std::int64_t>(rec[8]));
      piece.Support.push_back(static_cast<signed char>(rec[9]));
    }
    pOffset += pointCounts[r];
    const std::size_t cEnd = cOffset + cellCounts[r];
    while (cOffset < cEnd)
    {
      piece.LineType.push_back(static_cast<int>(allCells[cOffset]));
      const std::size_t len = static_cast<std::size_t>(allCells[cOffset + 1]);
      piece.Lines.emplace_back(&allCells[cOffset + 2], &allCells[cOffset + 2] + len);
      cOffset += 2 + len;
    }
  }
  return rv::JoinPieces(pieces, keys, maxGap);
}
} // namespace

/// The curvature arrays the tracing reads, by role (k_max, k_min, t_max, t_min, e_max, e_min,
/// validity, de_max/dt, de_min/dt): Values[i] points into the input's own double array or into
/// Data[i], a converted copy (always a copy in a distributed run, whose shared points then take
/// their owners' values; the input is not modified).
struct vtkRidgeValleyExtractor::CurvatureArrays
{
  static constexpr int Roles = 9;
  static constexpr int Components[Roles] = { 1, 1, 3, 3, 1, 1, 1, 1, 1 };
  rv::BigVector<double> Data[Roles]; // (huge pages)
  const double* Values[Roles] = {};
  bool WithSecondDerivatives = false;
};
constexpr int vtkRidgeValleyExtractor::CurvatureArrays::Components[];

bool vtkRidgeValleyExtractor::ReadCurvature(vtkPolyData* input, bool distributed, CurvatureArrays& arrays)
{
  const char* roles[CurvatureArrays::Roles] = { "k_max", "k_min", "t_max", "t_min", "e_max", "e_min",
    "validity", "de_max/dt", "de_min/dt" };
  const int* components = CurvatureArrays::Components;
  const vtkIdType n = input->GetNumberOfPoints();
  // A double array is read in place (vtkImplicitCurvature's are doubles: no copy of its 13 values
  // per point, 208 MB at 2e6 vertices); others are converted.
  for (int i = 0; i < CurvatureArrays::Roles; ++i)
  {
    const bool required = i < 6 || (i >= 7 && this->DerivativeTest == ANALYTIC);
    vtkDataArray* a = this->GetInputArrayToProcess(i, input);
    if (!a)
    {
      if (i >= 7)
      {
        arrays.WithSecondDerivatives = false;
      }
      if (required)
      {
        vtkErrorMacro("Missing input array for " << roles[i]
                                                 << (i >= 7 ? " (the Analytic derivative test needs "
                                                              "vtkImplicitCurvature's "
                                                              "ComputeSecondDerivatives)"
                                                            : " (run vtkImplicitCurvature first)")
                                                 << ".");
        return false;
      }
      continue;
    }
    if (a->GetNumberOfComponents() != components[i] || a->GetNumberOfTuples() != n)
    {
      vtkErrorMacro("Input array " << (a->GetName() ? a->GetName() : "(unnamed)") << " for "
                                   << roles[i] << " must have " << components[i]
                                   << " component(s) and one tuple per point.");
      return false;
    }
    auto* d = vtkDoubleArray::SafeDownCast(a);
    if (d && !distributed)
    {
      arrays.Values[i] = d->GetPointer(0);
      continue;
    }
    rv::BigVector<double>& data = arrays.Data[i];
    data.resize(static_cast<std::size_t>(n) * components[i]);
    if (d)
    {
      std::copy_n(d->GetPointer(0), data.size(), data.data());
      continue;
    }
    for (vtkIdType p = 0; p < n; ++p)
    {
      for (int c = 0; c < components[i]; ++c)
      {
        data[p * components[i] + c] = a->GetComponent(p, c);
      }
    }
  }
  return true;
}

/// Distributed: the points on the piece's border are shared with other pieces. They take the lowest
/// rank's values, so that every piece decides the same on a shared edge, and the boundary rings are
/// counted over the whole mesh (a piece border is not a mesh boundary).
struct vtkRidgeValleyExtractor::DistributedPiece
{
  std::unique_ptr<vtkRidgeValleyDistributed::SharedPoints> Shared;
  std::vector<unsigned char> NearBoundary;
  rv::MeshEdges Edges;
  rv::BoundaryExchange Exchange;

  DistributedPiece(vtkMultiProcessController* controller, const std::vector<std::int64_t>& triangles,
    const std::vector<double>& points, CurvatureArrays& arrays, int boundaryRings)
  {
    const std::size_t n = points.size() / 3;
    this->Edges = rv::BuildEdges(triangles.data(), triangles.size() / 3, n);
    std::vector<unsigned char> border(n, 0);
    for (std::size_t e = 0; e < this->Edges.A.size(); ++e)
    {
      if (this->Edges.TriangleCount[e] != 2)
      {
        border[this->Edges.A[e]] = border[this->Edges.B[e]] = 1;
      }
    }
    std::vector<std::int64_t> candidates;
    for (std::size_t p = 0; p < n; ++p)
    {
      if (border[p])
      {
        candidates.push_back(static_cast<std::int64_t>(p));
      }
    }
    this->Shared = std::make_unique<vtkRidgeValleyDistributed::SharedPoints>(controller, points, candidates);
    vtkRidgeValleyDistributed::SharedPoints* shared = this->Shared.get();
    for (int i = 0; i < CurvatureArrays::Roles; ++i)
    {
      // de/dt is computed only at the ends of a piece's own candidate edges
      // (vtkImplicitCurvature::SecondDerivativesAtCrossingsOnly): a shared point may have it on
      // one piece only.
      if (i >= 7)
        shared->CopyFirstFinite(arrays.Data[i].data());
      else
        shared->CopyFromOwner(arrays.Data[i].data(), CurvatureArrays::Components[i]);
    }
    this->Exchange.TrianglesElsewhere = [shared](const std::vector<std::int64_t>& a,
                                          const std::vector<std::int64_t>& b)
    { return shared->EdgesElsewhere(a, b); };
    this->Exchange.CombineShared = [shared](std::vector<unsigned char>& flags)
    { shared->CombineOr(flags); };
    this->Exchange.SumElsewhere = [shared](const std::vector<std::int64_t>& a,
                                    const std::vector<std::int64_t>& b, const std::vector<int>& values)
    { return shared->SumOnEdgesElsewhere(a, b, values); };
    this->NearBoundary = rv::MarkNearBoundary(this->Edges, n, boundaryRings, &this->Exchange);
  }
};

rv::RidgeParameters vtkRidgeValleyExtractor::TracingParameters(bool withSecondDerivatives) const
{
  rv::RidgeParameters params;
  params.Ridges = this->ExtractRidges;
  params.Valleys = this->ExtractValleys;
  params.Test = !withSecondDerivatives           ? rv::DerivativeTest::FiniteDifference
    : this->DerivativeTest == EITHER             ? rv::DerivativeTest::Either
                                                 : rv::DerivativeTest::Analytic;
  params.UmbilicTolerance = this->UmbilicTolerance;
  params.BoundaryRings = this->BoundaryRings;
  params.BridgeGaps = this->BridgeGaps;
  params.JoinGaps = this->JoinGaps;
  return params;
}

bool vtkRidgeValleyExtractor::ReadTriangles(
  vtkPolyData* input, bool distributed, std::vector<std::int64_t>& triangles)
{
  vtkMultiProcessController* controller = vtkRidgeValleyDistributed::Active(this->Controller);
  vtkRidgeValleyMesh::TriangleStatistics triangleStats;
  const vtkIdType n = input->GetNumberOfPoints();
  if (n > 0)
  {
    triangles = vtkRidgeValleyMesh::ExtractTriangles(input, &triangleStats);
  }
  const bool outOfRange = triangleStats.OutOfRange > 0;
  if (outOfRange)
  {
    vtkErrorMacro(<< vtkRidgeValleyMesh::DescribeOutOfRange(triangleStats, n));
  }
  const double badRanks = distributed
    ? vtkRidgeValleyDistributed::AllSum(controller, outOfRange ? 1.0 : 0.0)
    : (outOfRange ? 1.0 : 0.0);
  if (badRanks > 0.0)
  {
    if (!outOfRange)
    {
      vtkErrorMacro(<< "The pieces of " << badRanks
                    << " other rank(s) have cells with point ids out of range (those ranks name "
                       "them): not a usable mesh.");
    }
    return false;
  }
  if (triangleStats.Duplicates > 0)
  {
    vtkWarningMacro(<< triangleStats.Duplicates
                    << " repeated triangles (the same three vertices as an earlier one) ignored.");
  }
  if (triangles.empty() && !distributed)
  {
    vtkErrorMacro("Input has no triangles (polygons or strips): ridges are traced on mesh edges.");
    return false;
  }
  return true;
}


rv::RidgeInput vtkRidgeValleyExtractor::TracingInput(const std::vector<double>& points,
  const std::vector<std::int64_t>& triangles, const CurvatureArrays& arrays, DistributedPiece* piece,
  std::vector<unsigned char>& valid)
{
  const std::size_t n = points.size() / 3;
  valid.assign(n, 0); // no validity array: all valid
  for (std::size_t p = 0; p < n; ++p)
  {
    valid[p] = !arrays.Values[6] || arrays.Values[6][p] != 0.0 ? 1 : 0;
  }
  rv::RidgeInput in;
  in.NumberOfPoints = n;
  in.Points = points.data();
  in.Triangles = triangles.data();
  in.NumberOfTriangles = triangles.size() / 3;
  in.KMax = arrays.Values[0];
  in.KMin = arrays.Values[1];
  in.TMax = arrays.Values[2];
  in.TMin = arrays.Values[3];
  in.EMax = arrays.Values[4];
  in.EMin = arrays.Values[5];
  in.Valid = valid.data();
  in.DEMax = arrays.WithSecondDerivatives ? arrays.Values[7] : nullptr; // present unless an empty piece
  in.DEMin = arrays.WithSecondDerivatives ? arrays.Values[8] : nullptr;
  in.NearBoundary = piece ? piece->NearBoundary.data() : nullptr;
  in.Edges = piece ? &piece->Edges : nullptr;
  in.Exchange = piece ? &piece->Exchange : nullptr;
  return in;
}

void vtkRidgeValleyExtractor::WriteJoinedLines(vtkMultiProcessController* controller,
  const rv::RidgeLines& lines, const DistributedPiece& piece, const std::vector<double>& points,
  double joinGaps, vtkPolyData* output)
{
  // The whole mesh's lines on every rank; each rank outputs the connected lines assigned to it.
  // Gap joining (JoinGaps) needs the whole mesh's lines: after the pieces' lines are joined, with
  // the mean edge length over all pieces (an edge on a border counts once per piece holding it).
  double maxGap = 0.0;
  if (joinGaps > 0.0)
  {
    const double sum =
      vtkRidgeValleyDistributed::AllSum(controller, rv::EdgeLengthSum(piece.Edges, points.data()));
    const double count =
      vtkRidgeValleyDistributed::AllSum(controller, static_cast<double>(piece.Edges.A.size()));
    maxGap = count > 0.0 ? joinGaps * sum / count : 0.0;
  }
  const rv::JoinedLines joined = GatherAndJoin(controller, lines, *piece.Shared, maxGap);
  const int rank = controller->GetLocalProcessId();
  const std::vector<unsigned char> supported = rv::SupportedLines(joined.Lines);
  WriteLines(
    joined.Lines, [&](std::size_t l) { return joined.PieceOfLine[l] == rank && supported[l]; },
    &joined.PieceOfPoint, output);
}

int vtkRidgeValleyExtractor::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return vtkRidgeValleyGuard::Run(
    this, outputVector, [&]() { return this->Process(request, inputVector, outputVector); },
    this->Controller);
}

int vtkRidgeValleyExtractor::Process(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (this->CheckAbort())
  {
    return 1; // aborted (here or upstream): empty output, no error
  }
  vtkSmartPointer<vtkPolyData> input =
    vtkRidgeValleyMesh::AsSurface(vtkDataObject::GetData(inputVector[0]));
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  vtkMultiProcessController* controller = vtkRidgeValleyDistributed::Active(this->Controller);
  // In a distributed run an empty piece is normal, and every rank must reach the exchanges below:
  // a rank with bad input reports it and all ranks stop together.
  auto stopAll = [controller](bool failed)
  { return controller ? vtkRidgeValleyDistributed::AllSum(controller, failed ? 1.0 : 0.0) > 0.0 : failed; };
  const vtkIdType n = input ? input->GetNumberOfPoints() : 0;
  const bool emptyPiece = controller && n == 0;
  if (!input || (n == 0 && !controller))
  {
    vtkErrorMacro("Input has no points.");
    stopAll(true);
    return 1;
  }
  std::vector<std::int64_t> triangles;
  if (!this->ReadTriangles(input, controller != nullptr, triangles))
  {
    return 1;
  }
  CurvatureArrays arrays;
  // de/dt is read by the Analytic and Either tests (Either falls back to test (4) without it);
  // ReadCurvature clears this when the de/dt arrays are absent.
  arrays.WithSecondDerivatives = this->DerivativeTest != FINITE_DIFFERENCE;
  const bool read = emptyPiece || this->ReadCurvature(input, controller != nullptr, arrays);
  if (stopAll(!read))
  {
    return 1;
  }
  for (int i = 0; i < CurvatureArrays::Roles; ++i)
  {
    // Absent optional arrays: validity means all valid, the second derivatives are not read by
    // the FiniteDifference test. Distributed runs give every array storage (exchanged below).
    if (controller)
    {
      arrays.Data[i].resize(static_cast<std::size_t>(n) * CurvatureArrays::Components[i], i == 6 ? 1.0 : 0.0);
    }
    if (!arrays.Values[i] && !arrays.Data[i].empty())
    {
      arrays.Values[i] = arrays.Data[i].data();
    }
  }
  const std::vector<double> points =
    emptyPiece ? std::vector<double>() : vtkRidgeValleyMesh::GetPoints(input);
  if (this->DerivativeTest == EITHER && !arrays.WithSecondDerivatives && !emptyPiece &&
    (!controller || controller->GetLocalProcessId() == 0))
  {
    vtkWarningMacro("No de/dt arrays (vtkImplicitCurvature's ComputeSecondDerivatives): the "
                    "derivative test Either is the finite-difference test (4) alone.");
  }
  const rv::RidgeParameters params = this->TracingParameters(arrays.WithSecondDerivatives);
  std::unique_ptr<DistributedPiece> piece;
  if (controller)
  {
    piece = std::make_unique<DistributedPiece>(controller, triangles, points, arrays, params.BoundaryRings);
  }
  std::vector<unsigned char> valid;
  const rv::RidgeLines lines = rv::TraceRidges(TracingInput(points, triangles, arrays, piece.get(), valid),
    params, vtkRidgeValleyExecution::Make(this));
  this->UpdateProgress(0.9);
  if (!controller)
  {
    const std::vector<unsigned char> supported = rv::SupportedLines(lines);
    WriteLines(lines, [&](std::size_t l) { return supported[l] != 0; }, nullptr, output);
    return 1;
  }
  WriteJoinedLines(controller, lines, *piece, points, params.JoinGaps, output);
  return 1;
}

void vtkRidgeValleyExtractor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DerivativeTest: "
     << (this->DerivativeTest == ANALYTIC ? "Analytic"
            : this->DerivativeTest == EITHER ? "Either"
                                             : "FiniteDifference")
     << "\n";
  os << indent << "ExtractRidges: " << (this->ExtractRidges ? "On" : "Off") << "\n";
  os << indent << "ExtractValleys: " << (this->ExtractValleys ? "On" : "Off") << "\n";
  os << indent << "UmbilicTolerance: " << this->UmbilicTolerance << "\n";
  os << indent << "BoundaryRings: " << this->BoundaryRings << "\n";
  os << indent << "BridgeGaps: " << this->BridgeGaps << "\n";
  os << indent << "JoinGaps: " << this->JoinGaps << "\n";
}

// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCSRBFImplicitFitter.h"

#include "rvCSRBFFit.h"
#include "rvCoincidentPoints.h"
#include "rvMeshNormals.h"
#include "rvPrincipalExtents.h"
#include "vtkCSRBFImplicitFunction.h"
#include "vtkRidgeValleyArrayNames.h"
#include "vtkRidgeValleyExecution.h"
#include "vtkRidgeValleyDistributed.h"
#include "vtkRidgeValleyGuard.h"
#include "vtkRidgeValleyMesh.h"

#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

vtkStandardNewMacro(vtkCSRBFImplicitFitter);
vtkCxxSetObjectMacro(vtkCSRBFImplicitFitter, Controller, vtkMultiProcessController);

namespace names = vtkRidgeValleyArrayNames;

vtkCSRBFImplicitFitter::vtkCSRBFImplicitFitter()
  : ImplicitFunction(vtkCSRBFImplicitFunction::New())
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkCSRBFImplicitFitter::~vtkCSRBFImplicitFitter()
{
  this->SetController(nullptr);
  this->ImplicitFunction->Delete();
}

vtkCSRBFImplicitFunction* vtkCSRBFImplicitFitter::GetImplicitFunction()
{
  return this->ImplicitFunction;
}

int vtkCSRBFImplicitFitter::GetNumberOfLevels()
{
  return this->ImplicitFunction->GetNumberOfLevels();
}

namespace
{
/// Points whose second principal spread is at most this fraction of the first lie on a line (the
/// relative rounding of float coordinates is 6e-8).
constexpr double CollinearityTolerance = 1e-6;

/// Input normals are used only if at most this fraction of the points with a triangle normal have
/// an unusable one or one more than 60 degrees off the triangles' (split normals at a crease stay
/// within 45 degrees of the area-weighted normal, 55 at a cube's corner).
constexpr double BadInputNormalsFraction = 0.1;

/// The sizes (bounding-box diagonal, input units) a mesh may have. Curvature derivatives scale as
/// size^-3 and their products further: a unit ellipsoid scaled by 1e-45 to 1e65 gives the same lines,
/// by 1e-50 every vertex counts as an umbilic, by 1e70 no line comes out, by 1e+-80 the triangles'
/// normals under- or overflow. The range leaves 15 orders of magnitude on each side for features
/// small against the mesh.
constexpr double MinimumMeshSize = 1e-30;
constexpr double MaximumMeshSize = 1e30;

void AddLevelArray(vtkFieldData* fd, const char* name, const std::vector<rv::CSRBFLevelReport>& levels,
  double (*get)(const rv::CSRBFLevelReport&))
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  for (const auto& level : levels)
  {
    a->InsertNextValue(get(level));
  }
  fd->AddArray(a);
}
} // namespace

int vtkCSRBFImplicitFitter::FillInputPortInformation(int, vtkInformation* info)
{
  vtkRidgeValleyMesh::AcceptSurfaces(info);
  return 1;
}

namespace
{
/**
 * A distributed run: every rank's finite points with their normals (or, from triangles, the
 * un-normalised area-weighted sums), gathered on every rank, points shared by pieces merged (sums
 * added, so shared points get the serial normals). owner[i] = the lowest rank holding point i.
 * Identical on every rank.
 */
void GatherOrientedPoints(vtkMultiProcessController* controller, std::vector<double>& points,
  std::vector<double>& normals, std::vector<unsigned char>& usable, bool sums, std::vector<int>& owner)
{
  const std::size_t n = points.size() / 3;
  std::vector<double> local;
  local.reserve(7 * n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const double* p = &points[3 * i];
    if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))
    {
      local.insert(local.end(), p, p + 3);
      local.insert(local.end(), &normals[3 * i], &normals[3 * i] + 3);
      local.push_back(usable[i] ? 1.0 : 0.0);
    }
  }
  std::vector<vtkIdType> counts;
  const std::vector<double> all = vtkRidgeValleyDistributed::AllGather(controller, local, &counts);
  local.clear();
  local.shrink_to_fit();
  const std::size_t m = all.size() / 7;
  const std::vector<int> rankOf = vtkRidgeValleyDistributed::RanksOfRecords(counts, 7);
  std::vector<double> xyz(3 * m);
  for (std::size_t i = 0; i < m; ++i)
  {
    std::copy_n(&all[7 * i], 3, &xyz[3 * i]);
  }
  const std::vector<std::int64_t> first = vtkRidgeValleyDistributed::FirstCopies(xyz);
  xyz.clear();
  xyz.shrink_to_fit();
  std::vector<std::int64_t> merged(m, -1);
  points.clear();
  normals.clear();
  owner.clear();
  std::vector<unsigned char> any;
  for (std::size_t i = 0; i < m; ++i)
  {
    const double* entry = &all[7 * i];
    if (first[i] == static_cast<std::int64_t>(i))
    {
      merged[i] = static_cast<std::int64_t>(owner.size());
      points.insert(points.end(), entry, entry + 3);
      normals.insert(normals.end(), entry + 3, entry + 6);
      any.push_back(entry[6] != 0.0 ? 1 : 0);
      owner.push_back(rankOf[i]);
      continue;
    }
    const std::int64_t j = merged[first[i]];
    if (sums)
    {
      for (int a = 0; a < 3; ++a)
      {
        normals[3 * j + a] += entry[3 + a];
      }
    }
    else if (!any[j] && entry[6] != 0.0)
    {
      std::copy_n(entry + 3, 3, &normals[3 * j]);
      any[j] = 1;
    }
  }
  if (sums)
  {
    rv::NormalizeNormals(normals, usable);
  }
  else
  {
    usable = any;
  }
}
/**
 * The part of a partitioned fit one rank outputs: every level's centres in this rank's system (its own
 * and their halo, enough to evaluate F near its points), and for each whether another rank owns it.
 */
rv::CSRBFModel PieceOfModel(const rv::CSRBFFitResult& fit, int rank, std::vector<unsigned char>& duplicate)
{
  rv::CSRBFModel piece;
  piece.BaseValue = fit.Model.BaseValue;
  piece.GradientScale = fit.Model.GradientScale;
  piece.BlendFloor = fit.Model.BlendFloor;
  duplicate.clear();
  for (int k = 0; k < fit.Model.GetNumberOfLevels(); ++k)
  {
    const rv::CSRBFLevel& level = fit.Model.Levels[k];
    std::vector<double> centers, normals;
    std::vector<std::size_t> inPiece; // the level's centre of each kept one
    for (std::size_t j = 0; j < level.GetNumberOfCenters(); ++j)
    {
      if (fit.CenterInPiece[k][j])
      {
        centers.insert(centers.end(), &level.Centers[3 * j], &level.Centers[3 * j] + 3);
        normals.insert(normals.end(), &level.Normals[3 * j], &level.Normals[3 * j] + 3);
        inPiece.push_back(j);
      }
    }
    const rv::BigVector<std::size_t> order = piece.AddLevel(level.SupportRadius, centers, normals);
    for (std::size_t j = 0; j < order.size(); ++j)
    {
      const std::size_t c = inPiece[order[j]];
      piece.Levels[k].Coefficients[j] = level.Coefficients[c];
      duplicate.push_back(fit.CenterOwner[k][c] != rank ? 1 : 0);
    }
  }
  return piece;
}
} // namespace

/// The oriented points of the fit (this piece's, then, distributed, every piece's).
struct vtkCSRBFImplicitFitter::OrientedPoints
{
  std::vector<double> Points, Normals;
  std::vector<unsigned char> Usable; ///< per point: its normal is usable
  std::vector<int> Owner;            ///< distributed: the rank whose piece holds the point
  bool InputNormals = false;         ///< the input's normals (else area-weighted from triangles)
  vtkIdType NonFinite = 0, NoNormal = 0; ///< points left out of the fit, by cause
  vtkIdType NumberOfInputPoints = 0;     ///< of the whole mesh
};

bool vtkCSRBFImplicitFitter::ComputeNormals(vtkPolyData* input, OrientedPoints& o)
{
  vtkMultiProcessController* controller = vtkRidgeValleyDistributed::Active(this->Controller);
  const bool reporter = !controller || controller->GetLocalProcessId() == 0;
  const vtkIdType numLocal = input ? input->GetNumberOfPoints() : 0;
  // Normals: the input's, or area-weighted from its triangles.
  vtkDataArray* inputNormals = input ? input->GetPointData()->GetNormals() : nullptr;
  if (input && !inputNormals)
  {
    inputNormals = input->GetPointData()->GetArray(names::Normals);
  }
  bool useNormals =
    this->UseInputNormals && inputNormals && inputNormals->GetNumberOfComponents() == 3;
  if (controller)
  {
    // One choice for all pieces: input normals only if every non-empty piece has them.
    const double lacking = vtkRidgeValleyDistributed::AllSum(
      controller, (numLocal > 0 && !useNormals) ? 1.0 : 0.0);
    useNormals = this->UseInputNormals && lacking == 0.0 &&
      vtkRidgeValleyDistributed::AllSum(controller, useNormals ? 1.0 : 0.0) > 0.0;
  }
  // The triangles, consistently oriented (inconsistent faces would cancel in the normal sums; in a
  // distributed run, within each piece): the check of input normals and the area-weighted normals
  // both read them.
  vtkRidgeValleyMesh::TriangleStatistics stats;
  std::vector<std::int64_t> triangles =
    input ? vtkRidgeValleyMesh::ExtractTriangles(input, &stats) : std::vector<std::int64_t>();
  const std::size_t flipped = rv::OrientConsistently(triangles);
  if (useNormals && !this->InputNormalsFitTheTriangles(triangles, inputNormals, o.Points))
  {
    useNormals = false;
  }
  o.InputNormals = useNormals;
  if (useNormals)
  {
    o.Normals.assign(3 * numLocal, 0.0);
    o.Usable.assign(numLocal, 0);
    for (vtkIdType i = 0; i < numLocal; ++i)
    {
      double n[3];
      inputNormals->GetTuple(i, n);
      const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if (len > 0.0 && std::isfinite(len))
      {
        for (int a = 0; a < 3; ++a)
        {
          o.Normals[3 * i + a] = n[a] / len;
        }
        o.Usable[i] = 1;
      }
    }
    return true;
  }
  const double badCells = controller
    ? vtkRidgeValleyDistributed::AllSum(controller, static_cast<double>(stats.OutOfRange))
    : static_cast<double>(stats.OutOfRange);
  if (badCells > 0.0)
  {
    if (stats.OutOfRange > 0)
    {
      vtkErrorMacro(<< vtkRidgeValleyMesh::DescribeOutOfRange(stats, input->GetNumberOfPoints()));
    }
    else
    {
      vtkErrorMacro(<< "The pieces of other ranks have " << badCells
                    << " cells with point ids out of range (those ranks name them): not a usable mesh.");
    }
    return false;
  }
  const double numTriangles = controller
    ? vtkRidgeValleyDistributed::AllSum(controller, static_cast<double>(triangles.size()))
    : static_cast<double>(triangles.size());
  if (numTriangles == 0.0)
  {
    if (reporter)
    {
      vtkErrorMacro("Input has neither triangles (polygons or strips) nor a 3-component point "
                    "array 'Normals': the fit needs oriented points.");
    }
    return false;
  }
  if (flipped > 0)
  {
    vtkWarningMacro("" << flipped << " of " << triangles.size() / 3
                       << " triangles were inconsistently oriented; they are reoriented to agree "
                          "with the majority of their connected component for the normals.");
  }
  if (controller)
  {
    rv::AccumulateAreaWeightedNormals(
      o.Points.data(), static_cast<std::size_t>(numLocal), triangles, o.Normals);
    o.Usable.assign(numLocal, 1);
  }
  else
  {
    rv::ComputeAreaWeightedNormals(
      o.Points.data(), static_cast<std::size_t>(numLocal), triangles, o.Normals, o.Usable);
  }
  return true;
}

bool vtkCSRBFImplicitFitter::InputNormalsFitTheTriangles(const std::vector<std::int64_t>& triangles,
  vtkDataArray* inputNormals, const std::vector<double>& points)
{
  vtkMultiProcessController* controller = vtkRidgeValleyDistributed::Active(this->Controller);
  const bool reporter = !controller || controller->GetLocalProcessId() == 0;
  const std::size_t n = points.size() / 3;
  // The triangles' own normals (a piece's partial sums at its borders: directions enough here).
  std::vector<double> sums;
  if (!triangles.empty())
  {
    rv::AccumulateAreaWeightedNormals(points.data(), n, triangles, sums);
  }
  // Per point with a triangle normal: the input normal unusable, or (after one sign for the whole
  // mesh: the input may be oriented the other way) more than 60 degrees off.
  double counts[4] = { 0.0, 0.0, 0.0, 0.0 }; // compared, unusable, agreement sum, disagreeing
  std::vector<double> dots;
  for (std::size_t i = 0; i < n && !sums.empty(); ++i)
  {
    const double* t = &sums[3 * i];
    const double lt = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
    if (!(lt > 0.0) || !std::isfinite(lt))
    {
      continue;
    }
    counts[0] += 1.0;
    double m[3];
    inputNormals->GetTuple(static_cast<vtkIdType>(i), m);
    const double lm = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
    if (!(lm > 0.0) || !std::isfinite(lm))
    {
      counts[1] += 1.0;
      continue;
    }
    const double dot = (m[0] * t[0] + m[1] * t[1] + m[2] * t[2]) / (lm * lt);
    dots.push_back(dot);
    counts[2] += dot;
  }
  if (controller)
  {
    for (int c = 0; c < 3; ++c)
    {
      counts[c] = vtkRidgeValleyDistributed::AllSum(controller, counts[c]);
    }
  }
  const double sign = counts[2] < 0.0 ? -1.0 : 1.0;
  for (const double dot : dots)
  {
    counts[3] += sign * dot < 0.5 ? 1.0 : 0.0;
  }
  if (controller)
  {
    counts[3] = vtkRidgeValleyDistributed::AllSum(controller, counts[3]);
  }
  if (counts[0] == 0.0 || counts[1] + counts[3] <= BadInputNormalsFraction * counts[0])
  {
    return true;
  }
  if (reporter)
  {
    vtkWarningMacro("The input's point normals are unusable (zero or not finite) at "
      << counts[1] << " and more than 60 degrees off its triangles' normals (orientation aside) at "
      << counts[3] << " of " << counts[0]
      << " points: the fit uses the normals of the triangles instead.");
  }
  return false;
}

void vtkCSRBFImplicitFitter::SelectFitPoints(vtkIdType numLocal, OrientedPoints& o)
{
  vtkMultiProcessController* controller = vtkRidgeValleyDistributed::Active(this->Controller);
  vtkIdType gatheredNonFinite = 0;
  if (controller)
  {
    vtkIdType localNonFinite = 0;
    for (vtkIdType i = 0; i < numLocal; ++i)
    {
      localNonFinite +=
        std::isfinite(o.Points[3 * i] + o.Points[3 * i + 1] + o.Points[3 * i + 2]) ? 0 : 1;
    }
    gatheredNonFinite = static_cast<vtkIdType>(
      vtkRidgeValleyDistributed::AllSum(controller, static_cast<double>(localNonFinite)));
    GatherOrientedPoints(controller, o.Points, o.Normals, o.Usable, !o.InputNormals, o.Owner);
  }
  const vtkIdType numPoints = static_cast<vtkIdType>(o.Points.size() / 3);
  o.NumberOfInputPoints = controller
    ? static_cast<vtkIdType>(vtkRidgeValleyDistributed::AllSum(controller, double(numLocal)))
    : numLocal;
  // Keep finite points with a usable normal.
  std::vector<unsigned char> keep(numPoints, 0);
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    const double* p = &o.Points[3 * i];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      ++o.NonFinite;
    }
    else if (!o.Usable[i])
    {
      ++o.NoNormal;
    }
    else
    {
      keep[i] = 1;
    }
  }
  if (o.NonFinite > 0 || o.NoNormal > 0)
  {
    // (The usual case, every point fitted, needs no copy: at 2e6 points 96 MB written anew.)
    const std::size_t kept = static_cast<std::size_t>(numPoints - o.NonFinite - o.NoNormal);
    std::vector<double> points(3 * kept), normals(3 * kept);
    std::vector<int> owner;
    std::size_t j = 0;
    for (vtkIdType i = 0; i < numPoints; ++i)
    {
      if (keep[i])
      {
        std::copy(&o.Points[3 * i], &o.Points[3 * i] + 3, &points[3 * j]);
        std::copy(&o.Normals[3 * i], &o.Normals[3 * i] + 3, &normals[3 * j]);
        if (controller)
        {
          owner.push_back(o.Owner[i]);
        }
        ++j;
      }
    }
    o.Points = std::move(points);
    o.Normals = std::move(normals);
    o.Owner = std::move(owner);
  }
  o.NonFinite += gatheredNonFinite;
}

bool vtkCSRBFImplicitFitter::CheckSize(const std::vector<double>& points)
{
  vtkMultiProcessController* controller = vtkRidgeValleyDistributed::Active(this->Controller);
  const int rank = controller ? controller->GetLocalProcessId() : 0;
  // Bounds of the finite points: min x, y, z, then -max x, y, z (one minimum for both).
  std::vector<double> bounds(6, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i + 2 < points.size(); i += 3)
  {
    const double* p = &points[i];
    if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))
    {
      for (int c = 0; c < 3; ++c)
      {
        bounds[c] = std::min(bounds[c], p[c]);
        bounds[3 + c] = std::min(bounds[3 + c], -p[c]);
      }
    }
  }
  if (controller)
  {
    const std::vector<double> all = vtkRidgeValleyDistributed::AllGather(controller, bounds);
    for (std::size_t j = 0; j < all.size(); ++j)
    {
      bounds[j % 6] = std::min(bounds[j % 6], all[j]);
    }
  }
  if (!std::isfinite(bounds[0]))
  {
    return true; // no finite point: the checks that follow say so
  }
  const double size =
    std::hypot(-bounds[3] - bounds[0], -bounds[4] - bounds[1], -bounds[5] - bounds[2]);
  if (size == 0.0 || (size >= MinimumMeshSize && size <= MaximumMeshSize))
  {
    return true; // (all points in one: CheckSpansSurface's error)
  }
  if (rank == 0)
  {
    vtkErrorMacro("The mesh's size (bounding-box diagonal " << size << ") is outside "
                  << MinimumMeshSize << " to " << MaximumMeshSize
                  << " in its units, where curvature derivatives underflow or overflow: rescale it.");
  }
  return false;
}

bool vtkCSRBFImplicitFitter::CheckSpansSurface(const OrientedPoints& o)
{
  vtkMultiProcessController* controller = vtkRidgeValleyDistributed::Active(this->Controller);
  const int rank = controller ? controller->GetLocalProcessId() : 0;
  const std::size_t n = o.Points.size() / 3;
  if (n < 4)
  {
    if (rank == 0)
    {
      vtkErrorMacro("Only " << n << " of " << o.NumberOfInputPoints
                          << " points have finite coordinates and a usable normal; at least 4 are "
                             "needed to fit a surface.");
    }
    return false;
  }
  // A set that lies on a line (or in a point) spans no surface, whatever normals rounding gave its
  // slivers: an error, not lines. Moments about one point of the set (rank 0's first,
  // distributed): no cancellation far from 0.
  double origin[3] = { o.Points[0], o.Points[1], o.Points[2] };
  if (controller)
  {
    for (double& c : origin)
      c = vtkRidgeValleyDistributed::AllSum(controller, rank == 0 ? c : 0.0);
  }
  rv::PointMoments moments = rv::ComputePointMoments(o.Points.data(), n, origin);
  if (controller)
  {
    for (double& m : moments)
      m = vtkRidgeValleyDistributed::AllSum(controller, m);
  }
  const std::array<double, 3> extents = rv::PrincipalExtents(moments);
  if (extents[1] > CollinearityTolerance * extents[0])
  {
    return true;
  }
  if (rank == 0)
  {
    if (extents[0] == 0.0)
    {
      vtkErrorMacro("All " << o.NumberOfInputPoints << " points coincide: there is no surface to fit.");
    }
    else
    {
      vtkErrorMacro("The points lie on a line, or in parts far apart along one (spread along their "
                    "principal axes "
        << extents[0] << ", " << extents[1] << ", " << extents[2] << "): there is no surface to fit.");
    }
  }
  return false;
}

void vtkCSRBFImplicitFitter::WarnAboutInput(const OrientedPoints& o, bool reporter)
{
  if (reporter && (o.NonFinite > 0 || o.NoNormal > 0))
  {
    vtkWarningMacro("Fit ignores " << o.NonFinite << " point(s) with non-finite coordinates and "
                                   << o.NoNormal
                                   << " point(s) without a usable normal (isolated, in degenerate "
                                      "triangles only, or zero input normal).");
  }
  // Orientation heuristic: outward normals point away from the centroid on average.
  const std::size_t n = o.Points.size() / 3;
  if (reporter && rv::OutwardNormalSum(o.Points.data(), o.Normals.data(), n) < -0.25 * static_cast<double>(n))
  {
    vtkWarningMacro("The normals point towards the centroid on average: the mesh looks inward-"
                    "oriented, so the fitted surface is mirrored (F > 0 inside) and ridges and "
                    "valleys will be swapped. Reverse the mesh orientation if this is unintended.");
  }
}

void vtkCSRBFImplicitFitter::WarnAboutUnconvergedLevels(const rv::CSRBFFitResult& fit)
{
  std::ostringstream unconverged;
  int numUnconverged = 0;
  for (const auto& level : fit.Levels)
  {
    if (!level.Converged)
    {
      unconverged << (numUnconverged++ ? ", " : "") << level.Level << " (residual "
                  << level.RelativeResidual << " after " << level.Iterations << " iterations)";
    }
  }
  if (numUnconverged > 0)
  {
    vtkWarningMacro("The solver did not reach SolverTolerance " << this->SolverTolerance
                                                                << " on level(s) "
                                                                << unconverged.str() << ".");
  }
}

void vtkCSRBFImplicitFitter::WarnAboutCoincidentPoints(const std::vector<double>& points, bool surface)
{
  vtkMultiProcessController* controller = vtkRidgeValleyDistributed::Active(this->Controller);
  // (A point cloud's copies are just more samples: only a surface's triangles can fail to share.)
  double copies = surface ? static_cast<double>(
    rv::FindCoincidentPoints(points.data(), points.size() / 3).NumberOfCopies()) : 0.0;
  double total = static_cast<double>(points.size() / 3);
  if (controller)
  {
    copies = vtkRidgeValleyDistributed::AllSum(controller, copies);
    total = vtkRidgeValleyDistributed::AllSum(controller, total);
  }
  if (copies > 0.0 && (!controller || controller->GetLocalProcessId() == 0))
  {
    vtkWarningMacro(<< copies << " of the " << total
                    << " points are copies of another point (exactly the same coordinates), which "
                       "their triangles do not share (e.g. the texture seams that VTK's OBJ reader "
                       "splits): the lines cross no edge between such triangles. Merge them first "
                       "(vtkRidgeValleyLines does; vtkStaticCleanPolyData or ParaView's Clean with "
                       "tolerance 0).");
  }
}

void vtkCSRBFImplicitFitter::WarnAboutCappedLevels(const rv::CSRBFFitResult& fit)
{
  const int levels = static_cast<int>(fit.Levels.size());
  if (fit.RequiredLevels <= levels)
  {
    return;
  }
  vtkWarningMacro("The fit stops at MaximumLevel " << levels << " but the mesh needs "
                  << fit.RequiredLevels << " levels: it extends over about 2^" << fit.RequiredLevels
                  << " point spacings (" << fit.PointSpacing
                  << "), e.g. parts far apart. F smooths away details smaller than its finest cells ("
                  << fit.Cube.CellSize(levels)
                  << ") and lines may be missing or misplaced: raise MaximumLevel (at most 20) or "
                     "process far-apart parts separately.");
}

void vtkCSRBFImplicitFitter::WriteFit(rv::CSRBFFitResult& fit, vtkPolyData* output)
{
  vtkMultiProcessController* controller = vtkRidgeValleyDistributed::Active(this->Controller);
  // Distributed: this rank's part of F, each centre marked as a duplicate on every rank but its owner,
  // so that the union of the ranks' outputs holds every centre once.
  std::vector<unsigned char> duplicate;
  // (Not `controller ? PieceOfModel(...) : fit.Model`: that conditional is a prvalue, a copy of the
  // whole model, ~0.45 s at 2e6 vertices.)
  rv::CSRBFModel piece;
  if (controller)
  {
    piece = PieceOfModel(fit, controller->GetLocalProcessId(), duplicate);
  }
  vtkSmartPointer<vtkPolyData> fitData =
    vtkCSRBFImplicitFunction::CreateFitData(controller ? piece : fit.Model);
  output->ShallowCopy(fitData);
  if (controller)
  {
    vtkNew<vtkUnsignedCharArray> ghosts;
    ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
    ghosts->SetNumberOfTuples(output->GetNumberOfPoints());
    for (vtkIdType id = 0; id < output->GetNumberOfPoints(); ++id)
    {
      ghosts->SetValue(id, duplicate[id] ? vtkDataSetAttributes::DUPLICATEPOINT : 0);
    }
    output->GetPointData()->AddArray(ghosts);
  }
  vtkFieldData* fd = output->GetFieldData();
  AddLevelArray(fd, names::FitLevelCenters, fit.Levels,
    [](const rv::CSRBFLevelReport& l) { return static_cast<double>(l.NumberOfCenters); });
  AddLevelArray(fd, names::FitLevelNonZeros, fit.Levels,
    [](const rv::CSRBFLevelReport& l) { return static_cast<double>(l.NumberOfNonZeros); });
  AddLevelArray(fd, names::FitLevelIterations, fit.Levels,
    [](const rv::CSRBFLevelReport& l) { return static_cast<double>(l.Iterations); });
  AddLevelArray(fd, names::FitLevelResidual, fit.Levels,
    [](const rv::CSRBFLevelReport& l) { return l.RelativeResidual; });
  AddLevelArray(fd, names::FitLevelConverged, fit.Levels,
    [](const rv::CSRBFLevelReport& l) { return l.Converged ? 1.0 : 0.0; });
  AddLevelArray(fd, names::FitLevelAssemblySeconds, fit.Levels,
    [](const rv::CSRBFLevelReport& l) { return l.AssemblySeconds; });
  AddLevelArray(fd, names::FitLevelSeconds, fit.Levels,
    [](const rv::CSRBFLevelReport& l) { return l.Seconds; });
  AddLevelArray(fd, names::FitLevelSupportRadius, fit.Levels,
    [](const rv::CSRBFLevelReport& l) { return l.SupportRadius; });
  vtkNew<vtkDoubleArray> cube;
  cube->SetName(names::FitBoundingCube);
  cube->SetNumberOfComponents(4);
  const double cubeTuple[4] = { fit.Cube.Origin[0], fit.Cube.Origin[1], fit.Cube.Origin[2],
    fit.Cube.Edge };
  cube->InsertNextTypedTuple(cubeTuple);
  fd->AddArray(cube);

  if (output->GetNumberOfPoints() > 0) // (a distributed run's empty piece needs no F)
  {
    if (controller)
    {
      // This rank's piece of F, shared with the filters given this output.
      if (this->ImplicitFunction->SetFitData(output))
      {
        this->ImplicitFunction->SetFittedModel(this->ImplicitFunction->GetModel(), output);
      }
    }
    else
    {
      // The output defines exactly this model (the format round-trips bit for bit; tested), so no
      // rebuild from it; filters given the output share it through FITTED_FUNCTION.
      this->ImplicitFunction->SetFittedModel(
        std::make_shared<const rv::CSRBFModel>(std::move(fit.Model)), output);
    }
  }
}

int vtkCSRBFImplicitFitter::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return vtkRidgeValleyGuard::Run(
    this, outputVector, [&]() { return this->Process(request, inputVector, outputVector); },
    this->Controller);
}

int vtkCSRBFImplicitFitter::Process(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (this->CheckAbort())
  {
    return 1; // aborted (here or upstream): empty output, no error
  }
  vtkSmartPointer<vtkPolyData> input =
    vtkRidgeValleyMesh::AsSurface(vtkDataObject::GetData(inputVector[0]));
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->ImplicitFunction->SetFitData(nullptr);
  vtkMultiProcessController* controller = vtkRidgeValleyDistributed::Active(this->Controller);
  const int rank = controller ? controller->GetLocalProcessId() : 0;
  // In a distributed run the data checked below are the whole mesh's, identical on every rank: rank 0
  // reports for all.
  const vtkIdType numLocal = input ? input->GetNumberOfPoints() : 0;
  if (!controller && numLocal == 0)
  {
    vtkErrorMacro("Input has no points: nothing to fit.");
    return 1;
  }
  OrientedPoints o;
  o.Points = input ? vtkRidgeValleyMesh::GetPoints(input) : std::vector<double>();
  if (!this->CheckSize(o.Points) || !this->ComputeNormals(input, o))
  {
    return 1;
  }
  this->WarnAboutCoincidentPoints(o.Points,
    input && (input->GetNumberOfPolys() > 0 || input->GetNumberOfStrips() > 0));
  this->SelectFitPoints(numLocal, o);
  if (!this->CheckSpansSurface(o))
  {
    return 1;
  }
  this->WarnAboutInput(o, rank == 0);

  rv::CSRBFFitParameters params;
  params.SupportFactor = this->SupportFactor;
  params.FinestSupportFactor = this->FinestSupportFactor;
  params.RepresentativeFitRadius = this->RepresentativeFitRadius;
  params.MinimumBlendCellSize = this->MinimumBlendCellSize;
  params.Regularization = this->Regularization;
  params.MaximumLevel = this->MaximumLevel;
  params.SolverTolerance = this->SolverTolerance;
  params.MaximumIterations = this->MaximumIterations;
  // Distributed: every rank solves each level for its own centres and a halo, and the ranks exchange
  // their own coefficients (rv::CSRBFPartition).
  rv::CSRBFPartition partition;
  partition.Owner = o.Owner.data();
  partition.Piece = rank;
  partition.NumberOfPieces = controller ? controller->GetNumberOfProcesses() : 1;
  partition.AllGather = [controller](const std::vector<double>& own)
  { return vtkRidgeValleyDistributed::AllGather(controller, own); };
  rv::CSRBFFitResult fit = rv::FitCSRBF(o.Points.data(), o.Normals.data(), o.Points.size() / 3,
    params, vtkRidgeValleyExecution::Make(this), controller ? &partition : nullptr);
  if (fit.Aborted)
  {
    return 1;
  }
  if (!fit.Success)
  {
    vtkErrorMacro("Fit failed: " << fit.Error << ".");
    return 1;
  }
  this->WarnAboutUnconvergedLevels(fit);
  if (rank == 0)
  {
    this->WarnAboutCappedLevels(fit);
  }
  this->WriteFit(fit, output);
  return 1;
}

void vtkCSRBFImplicitFitter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "UseInputNormals: " << (this->UseInputNormals ? "On" : "Off") << "\n";
  os << indent << "MaximumLevel: " << this->MaximumLevel << "\n";
  os << indent << "SupportFactor: " << this->SupportFactor << "\n";
  os << indent << "FinestSupportFactor: " << this->FinestSupportFactor << "\n";
  os << indent << "RepresentativeFitRadius: " << this->RepresentativeFitRadius << "\n";
  os << indent << "MinimumBlendCellSize: " << this->MinimumBlendCellSize << "\n";
  os << indent << "Regularization: " << this->Regularization << "\n";
  os << indent << "SolverTolerance: " << this->SolverTolerance << "\n";
  os << indent << "MaximumIterations: " << this->MaximumIterations << "\n";
}

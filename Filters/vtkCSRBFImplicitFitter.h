// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCSRBFImplicitFitter
 * @brief   fits a multi-level compactly supported RBF implicit surface to a mesh or oriented points
 *
 * Stage 1 of RidgeValley (Ohtake, Belyaev & Seidel, "Ridge-Valley Lines on Meshes via Implicit Surface
 * Fitting", SIGGRAPH 2004, Section 2). The input is a triangle mesh, or a point set with a 3-component
 * point array "Normals" (oriented points).
 *
 * Normals: when UseInputNormals is on (default) and the input has point normals (the active normals,
 * else an array named "Normals"), they are used after normalisation, unless the input has triangles
 * and more than a tenth of its points have an unusable normal (zero, not finite) or one more than
 * 60 degrees off the triangles' normals (one sign for the whole mesh: the orientation may differ): a
 * placeholder or foreign normal array is then replaced, with one warning. Otherwise each vertex normal is
 * the normalised sum of its incident triangles' normals weighted by triangle area. Quads and polygons
 * are fan-triangulated and triangle strips decomposed for this. The fit requires consistently oriented
 * outward normals: normals pointing inward give the mirrored surface (F > 0 inside), which swaps
 * ridges and valleys downstream; a warning is issued when the normals point inward on average.
 * Inconsistently oriented triangles (which would cancel in the sums) are reoriented first to agree
 * with the majority of their connected component, with one summary warning
 * (rv::OrientConsistently). Input normals are used as given.
 *
 * The fit: the points' bounding cube (edge a) in their principal frame (axes of decreasing spread,
 * rv::ComputePrincipalFrame; the input's axes where the points do not determine them) is subdivided
 * as an octree, so that the fit turns with the mesh. Level k = 1..n-1 are the
 * non-empty cells at depth k (cells of edge h_k = a / 2^k), each represented by the point of its
 * points nearest to their centroid (a point on the surface) and the normalised sum of their normals;
 * level n is the input points themselves. n is the smallest depth at which at least half as many cells
 * as points are occupied (the depth whose cells match the point spacing), capped by MaximumLevel; when
 * the cap applies, level n = MaximumLevel is a clustering too. Levels are fitted bottom-up, F_k = F_{k-1} + Q_k + sum_i lambda_i phi_i with Q_k the
 * partition-of-unity blend of the local linear approximations g_i(x) = s n_i . (x - c_i) (see
 * vtkCSRBFImplicitFunction), Wendland's C^4 kernel of support radius
 * sigma_k = SupportFactor sqrt(3) h_k, and the regularised system (Phi_k + Regularization I) lambda =
 * -F_{k-1}(c) - Q_k(c) solved by conjugate gradients preconditioned by the row sums to SolverTolerance.
 * The finest level's support is FinestSupportFactor times the measured point spacing instead.
 * Internally all scales follow the paper's normalisation (bounding-cube diagonal d = 20 sqrt 3, via
 * the gradient scale s = 20 / a); the function evaluates in the input's own coordinates.
 *
 * Output: a polydata holding the centres of all levels (see vtkCSRBFImplicitFunction for the arrays
 * that define F) plus field data reporting each level: FitLevelNumberOfCenters, FitLevelNumberOfNonZeros,
 * FitLevelIterations, FitLevelRelativeResidual, FitLevelConverged, FitLevelSeconds (assembly and
 * solve), FitLevelAssemblySeconds (of which matrix and right-hand side),
 * FitLevelSupportRadius (one tuple per level), and FitBoundingCube (origin, edge: the octree's cube,
 * in the points' principal frame, rv::ComputePrincipalFrame). The non-zeros are
 * the entries assembled: kernel values below half a step of the matrix's 16-bit fixed point
 * (r > 0.901 sigma) are exact zeros and left out (rv::QuantizedSymmetricMatrix::ZeroCodeBound), and the
 * zeros the matrix stores in its chunks' gaps are not counted.
 * GetImplicitFunction() returns the fitted function, rebuilt from this output after every update.
 *
 * Errors (empty output): no points; a mesh size (bounding-box diagonal of the finite points) outside
 * 1e-30 to 1e30 in its units, where curvature derivatives underflow or overflow; no normals and no
 * triangles to estimate them; fewer than 4 usable points; all points coincident or on a line (second
 * principal spread <= 1e-6 of the first). Points with non-finite coordinates or without a usable normal are left
 * out of the fit with one summary warning; a level whose solver does not converge gives one warning;
 * so does a fit capped by MaximumLevel below the levels its point spacing needs (the finest cells
 * wider than the spacing: an extent of many spacings, e.g. parts far apart), and a surface with
 * points at exactly the same coordinates (copies that the triangles do not share, such as the
 * texture seams VTK's OBJ reader splits; vtkRidgeValleyLines merges them before its stages).
 *
 * Distributed runs (SetController with several processes, each input one piece of a partitioned mesh,
 * a vtkPolyData or the vtkUnstructuredGrid of RedistributeDataSet): the fit is one global F. The
 * pieces' oriented points are gathered on every process (points shared by pieces merged by their
 * coordinates, their area-weighted normal sums added, so they get the serial normals); every process
 * builds the same hierarchy, solves each level for the centres its piece owns plus a halo of two
 * support radii (rv::CSRBFPartition), and the owners' coefficients are exchanged level by level.
 * Each process outputs the centres its piece needs (own and halo) with a vtkGhostType point array
 * marking the ones another process owns (DUPLICATEPOINT), so the union of the outputs holds every
 * centre of F once. Inconsistent triangle orientation is repaired within each piece only.
 *
 * @warning Threaded with vtkSMPTools (neighbour search, assembly, the solver's products, evaluation);
 * results are identical for any number of threads. Without a backend chosen (VTK_SMP_BACKEND_IN_USE
 * unset, VTK's default Sequential) it runs on STDThread with every core (vtkRidgeValleyExecution.h).
 * @sa vtkCSRBFImplicitFunction vtkImplicitCurvature
 */
#ifndef vtkCSRBFImplicitFitter_h
#define vtkCSRBFImplicitFitter_h

#include "RidgeValleyFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <cstdint> // for the private helpers' triangle lists
#include <vector>  // for the private helpers' point lists

class vtkDataArray;
class vtkMultiProcessController;

class vtkCSRBFImplicitFunction;
namespace rv
{
struct CSRBFFitResult;
}

class RIDGEVALLEYFILTERS_EXPORT vtkCSRBFImplicitFitter : public vtkPolyDataAlgorithm
{
public:
  static vtkCSRBFImplicitFitter* New();
  vtkTypeMacro(vtkCSRBFImplicitFitter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Use the input's point normals when present (default on); otherwise estimate them from triangles.
  vtkSetMacro(UseInputNormals, bool);
  vtkGetMacro(UseInputNormals, bool);
  vtkBooleanMacro(UseInputNormals, bool);
  ///@}

  ///@{
  /**
   * Upper bound on the number of levels n (default 20, range 1..20). The automatic depth rule decides
   * below it; a lower cap makes the finest level a clustering (a smoother fit that never interpolates the
   * raw points).
   */
  vtkSetClampMacro(MaximumLevel, int, 1, 20);
  vtkGetMacro(MaximumLevel, int);
  ///@}

  ///@{
  /**
   * Support radius of every level in cell diagonals: sigma_k = SupportFactor * sqrt(3) * h_k
   * (default 4, range 0.75..8). A larger factor gives more accurate third derivatives (each centre
   * overlaps more neighbours) at a cost that grows with its square (neighbours per centre); 4
   * balances the two.
   * Cost grows with the square of the factor (neighbours per centre). 4 balances derivative accuracy and cost.
   */
  vtkSetClampMacro(SupportFactor, double, 0.75, 8.0);
  vtkGetMacro(SupportFactor, double);
  ///@}

  ///@{
  /**
   * Support radius of the finest level (the input points) in units of the measured point spacing s
   * (one point per s^2 of surface; see rvPointHierarchy.h), default 6, at most 0.9 times the next
   * coarser level's radius. Tying it to the sampling rather than to the octree cell keeps the ratio
   * fixed from mesh to mesh. With the finest levels as value corrections (MinimumBlendCellSize), 6
   * gives smaller errors of e than 8 on the analytic test surfaces and a sparser system
   * (Documentation/accuracy.md).
   */
  vtkSetClampMacro(FinestSupportFactor, double, 2.0, 32.0);
  vtkGetMacro(FinestSupportFactor, double);
  ///@}

  ///@{
  /**
   * Where the centres of the clustered levels sit (rvPointHierarchy.h, PointOctree::PlaceOnQuadrics): on a
   * weighted least-squares quadric of the input points within this many cell edges of the cell's
   * centroid, with the quadric's normal (default 0, range 0..8); 0 places them on the input point
   * nearest the centroid with the normalised normal sum. A cell with fewer than 12 points in reach
   * keeps the nearest point. On clean meshes the nearest point is the better centre: a quadric's
   * position and normal differ from cell to cell by the quadric's own fitting error, and that
   * difference shows in the third derivatives of F; noise adaptation (vtkRidgeValleyLines) uses 4,
   * where averaging the noise of the points matters more.
   */
  static constexpr double DefaultRepresentativeFitRadius = 0.0;
  vtkSetClampMacro(RepresentativeFitRadius, double, 0.0, 8.0);
  vtkGetMacro(RepresentativeFitRadius, double);
  ///@}

  ///@{
  /**
   * Levels whose octree cells are narrower than this many point spacings carry no local linear
   * approximations (default 4, range 0..64; 0: every level blends them, the paper's form): their
   * O_k = sum_i lambda_i phi_i is a pure value correction, and the blend of tangent planes, which gives
   * F its gradient, comes from the coarser levels (the three coarsest always blend). On the finest
   * levels the blend of tangent planes of a curved surface carries a bias that depends on the local
   * spacing of the points and leaves ripples in F's third derivatives between them (see
   * rv::CSRBFFitParameters). Centres of such levels are written with zero normals.
   */
  static constexpr double DefaultMinimumBlendCellSize = 4.0;
  vtkSetClampMacro(MinimumBlendCellSize, double, 0.0, 64.0);
  vtkGetMacro(MinimumBlendCellSize, double);
  ///@}

  ///@{
  /// rho of the regularised systems (Phi + rho I), relative to phi(0) = 1 (default 0.1, the paper's).
  vtkSetClampMacro(Regularization, double, 0.0, 100.0);
  vtkGetMacro(Regularization, double);
  ///@}

  ///@{
  /**
   * Relative residual at which each level's CG stops (default 1e-4) and its iteration cap (2000).
   * Tighter tolerances leave the lines and the curvature fields of the test surfaces unchanged
   * (TestRidgeAccuracy, TestImplicitCurvature check them at the default) and cost iterations.
   */
  vtkSetClampMacro(SolverTolerance, double, 1e-14, 1e-1);
  vtkGetMacro(SolverTolerance, double);
  vtkSetClampMacro(MaximumIterations, int, 1, 100000);
  vtkGetMacro(MaximumIterations, int);
  ///@}

  /// The fitted function (built from the output); empty before the first update or after an error.
  vtkCSRBFImplicitFunction* GetImplicitFunction();

  /// Number of levels fitted by the last update (0 if none).
  int GetNumberOfLevels();

  ///@{
  /**
   * The controller of a distributed run: ParaView's (pvbatch, pvserver under MPI), by default
   * vtkMultiProcessController::GetGlobalController(). With more than one process the input is one
   * piece of a partitioned mesh and the fit is one global F: see the README, "Distributed runs"; every process must then execute the filter (as ParaView
   * does), including those with an empty piece. Set nullptr to process the local data alone.
   */
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

protected:
  vtkCSRBFImplicitFitter();
  ~vtkCSRBFImplicitFitter() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// RequestData's work, which RequestData runs under vtkRidgeValleyGuard.
  int Process(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  int FillInputPortInformation(int port, vtkInformation* info) override;

  bool UseInputNormals = true;
  int MaximumLevel = 20;
  double SupportFactor = 4.0;
  double FinestSupportFactor = 6.0;
  double RepresentativeFitRadius = DefaultRepresentativeFitRadius;
  double MinimumBlendCellSize = DefaultMinimumBlendCellSize;
  double Regularization = 0.1;
  double SolverTolerance = 1e-4;
  int MaximumIterations = 2000;
  vtkCSRBFImplicitFunction* ImplicitFunction;

  vtkMultiProcessController* Controller = nullptr;

private:
  vtkCSRBFImplicitFitter(const vtkCSRBFImplicitFitter&) = delete;
  void operator=(const vtkCSRBFImplicitFitter&) = delete;

  struct OrientedPoints;
  /// The normals of the input's points (o.Points): the input's, or area-weighted from its triangles
  /// (false, with the error reported, when there are neither; collective when distributed).
  bool ComputeNormals(vtkPolyData* input, OrientedPoints& o);
  /// Whether the input's normals may be used: true unless, on a mesh with (oriented) triangles, more than a
  /// tenth of them are unusable or disagree with the triangles (warning; collective when
  /// distributed).
  bool InputNormalsFitTheTriangles(const std::vector<std::int64_t>& triangles,
    vtkDataArray* inputNormals, const std::vector<double>& points);
  /// Distributed: gathers every piece's points; then keeps the finite ones with a usable normal.
  void SelectFitPoints(vtkIdType numLocal, OrientedPoints& o);
  /// The mesh size within the range the numerics hold in (false, with the error reported;
  /// collective when distributed).
  bool CheckSize(const std::vector<double>& points);
  /// At least 4 points not on one line (false, with the error reported).
  bool CheckSpansSurface(const OrientedPoints& o);
  void WarnAboutInput(const OrientedPoints& o, bool reporter);
  void WarnAboutUnconvergedLevels(const rv::CSRBFFitResult& fit);
  /// When points of a surface (an input with polygons or strips) coincide exactly (collective when
  /// distributed).
  void WarnAboutCoincidentPoints(const std::vector<double>& points, bool surface);
  /// When MaximumLevel capped the fit below the levels the point spacing needs.
  void WarnAboutCappedLevels(const rv::CSRBFFitResult& fit);
  /// The fit data (this rank's piece, distributed), its field data, and the ImplicitFunction.
  void WriteFit(rv::CSRBFFitResult& fit, vtkPolyData* output);
};

#endif

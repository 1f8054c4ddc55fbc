// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkRidgeValleyLines
 * @brief   ridge and valley lines of a triangle mesh in one step (fit, curvature, tracing, strength)
 *
 * Runs the four RidgeValley stages internally: vtkCSRBFImplicitFitter -> vtkImplicitCurvature ->
 * vtkRidgeValleyExtractor -> vtkRidgeStrengthFilter (Ohtake, Belyaev & Seidel, SIGGRAPH 2004), and
 * exposes the properties a user tunes. Each stage re-runs only when its own inputs or properties
 * changed: moving Threshold or ThicknessScale re-runs only the strength stage, switching ridges/valleys
 * only tracing and strength, SmoothingLevels or Precision the curvature stage onwards; only the fit
 * properties or a new input refit (the expensive part).
 *
 * Smoothing (the paper's Section 4): SmoothingLevels = s evaluates the fitted F_{n-s}, i.e. drops the s
 * finest levels of the n fitted ones without refitting; MaximumLevel caps the fit itself.
 *
 * Noise (NoiseAdaptation, default AUTO): the finest level interpolates every vertex, so vertex noise of
 * even a few percent of the mesh spacing turns the third derivatives in e into noise. Unless
 * NoiseAdaptation is OFF, after the default fit the noise is estimated as
 * sigma = median |F_{n-1}(v)| / |grad F_{n-1}(v)| / 0.6745 over (up to 4,000) vertices v: their
 * distances to the fit without its finest level, which follows the shape but not the noise; and
 * sigma_{n-2} in the same way against F_{n-2}. The mesh counts as noisy when sigma > 0.04 h (h: mean
 * edge length), or when sigma > 1e-4 h and sigma_{n-2} < 8 sigma: a residual that hardly shrinks
 * from one level to the next is not the fitting error of a resolved surface (which falls faster than
 * the third power of the cell size) but an offset of the vertices below the sampling scale, such as
 * the interpolation error of marching cubes without projection (a CT iso-surface) or a scanner's
 * texture; or always with ON. A noisy mesh is refitted with Regularization and SupportFactor raised
 * to at least 2 and 8 (each level averages over more centres and fits them loosely), with
 * sigma > 0.04 h every level blending its tangent planes (MinimumBlendCellSize 0: the coarse level
 * evaluated needs them; below that, the default blend rule) and the clustered centres placed on
 * quadrics fitted over 4 cell edges instead of the nearest point
 * (vtkCSRBFImplicitFitter::RepresentativeFitRadius: they average the noise of many points);
 * curvature is evaluated on F_k, k the finest level below n whose octree cells are at least 20 sigma
 * wide, but none coarser than level 5 (cells of 1/32 of the bounding cube, so that features of a few
 * percent of the object's size survive); the lines use the analytic derivative test (DerivativeTest
 * 1, whatever it is set to: on the smoothed F_k the finite-difference test (4) breaks the crests into
 * pieces that a strength threshold drops one by one), line ends facing each other across up to 3
 * mean edge lengths are joined (vtkRidgeValleyExtractor::JoinGaps), and the default (automatic)
 * Threshold drops lines with T < 1. SmoothingLevels > 0 overrides the level choice. The analytic
 * test's de/dt is computed only where the extractor reads it
 * (vtkImplicitCurvature::SecondDerivativesAtCrossingsOnly). The rules and their constants are
 * rv::IsNoisy, rv::FitSettingsFor and rv::AdaptedEvaluationLevel (Filters/Core/rvNoiseAdaptation.h).
 * What this gives on the noisy test surfaces, and where it falls short, is in
 * Documentation/accuracy.md.
 *
 * Points with exactly the same coordinates are one vertex: they are merged before the stages
 * (vtkRidgeValleyMesh::MergeCoincidentPoints; VTK's OBJ reader gives every corner of a textured mesh
 * its own point, and triangles that share no vertex would leave the tracing no edge to cross), so
 * GetFitter(), GetCurvature() and GetExtractor() then hold the merged mesh's results; MeshEdge ids
 * are input ids (a merged point's first copy).
 *
 * Output: the lines of vtkRidgeStrengthFilter (cell arrays FeatureType, Strength, LineId; point arrays
 * Curvature, MeshEdge, EdgeParameter, Thickness; MeshEdgePiece in distributed runs) and field data
 * StageSeconds (4 values: wall seconds of the fit, curvature, tracing and strength stages in the last
 * update, 0 for a stage that did not re-run), EvaluationLevel (the F_k traced, 0: all levels),
 * StrengthThreshold (the T applied, see SetThreshold),
 * NoiseEstimate (unless NoiseAdaptation is OFF: sigma, h and sigma_{n-2}, input units) and ReceivedBytes (bytes this process received from the
 * others during the update; 0 serially). The intermediate results are available through
 * GetFitter(), GetCurvature(), GetExtractor() and GetStrengthFilter() after an update.
 *
 * Distributed runs (pvbatch/pvserver under MPI, input partitioned e.g. by RedistributeDataSet, which
 * produces the vtkUnstructuredGrid this filter also accepts): see SetController() and the README.
 *
 * Progress of the stages is reported as one range (fit 0-0.5, curvature 0.5-0.9, tracing and strength
 * 0.9-1). This filter is the stages' container algorithm, so setting its AbortExecute stops the running
 * stage; the output is then empty and the next update runs the aborted stages again.
 *
 * @sa vtkCSRBFImplicitFitter vtkImplicitCurvature vtkRidgeValleyExtractor vtkRidgeStrengthFilter
 */
#ifndef vtkRidgeValleyLines_h
#define vtkRidgeValleyLines_h

#include "RidgeValleyFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class vtkMultiProcessController;
#include "vtkSmartPointer.h" // for members

#include <array> // for Stages()
#include <cstdint> // for std::uint64_t
#include <vector>  // for InputFirstCopy

namespace rv
{
struct NoiseEstimate;
}

class vtkCSRBFImplicitFitter;
class vtkImplicitCurvature;
class vtkRidgeValleyExtractor;
class vtkRidgeStrengthFilter;
class vtkCallbackCommand;

class RIDGEVALLEYFILTERS_EXPORT vtkRidgeValleyLines : public vtkPolyDataAlgorithm
{
public:
  static vtkRidgeValleyLines* New();
  vtkTypeMacro(vtkRidgeValleyLines, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Fit: level cap (default 20), support factor (4), regularisation (0.1); see vtkCSRBFImplicitFitter.
  vtkSetClampMacro(MaximumLevel, int, 1, 20);
  vtkGetMacro(MaximumLevel, int);
  vtkSetClampMacro(SupportFactor, double, 0.75, 8.0);
  vtkGetMacro(SupportFactor, double);
  vtkSetClampMacro(Regularization, double, 0.0, 100.0);
  vtkGetMacro(Regularization, double);
  ///@}

  ///@{
  /// Drop this many of the finest fitted levels when evaluating curvature (default 0).
  vtkSetClampMacro(SmoothingLevels, int, 0, 19);
  vtkGetMacro(SmoothingLevels, int);
  ///@}

  enum NoiseAdaptationMode
  {
    NOISE_ADAPTATION_OFF = 0,  ///< the mesh is taken as exact
    NOISE_ADAPTATION_AUTO = 1, ///< estimate the noise; adapt when the mesh is noisy (default)
    NOISE_ADAPTATION_ON = 2    ///< estimate the noise; always adapt (level chosen from the estimate)
  };

  ///@{
  /**
   * Noise adaptation (default AUTO; see the class description): estimate the vertex noise after the
   * fit and, on a noisy mesh (AUTO) or always (ON), refit smoother and evaluate a coarser level chosen
   * from the estimate. A clean mesh under AUTO gets the lines of OFF (the estimate costs one
   * evaluation of F at up to 4,000 vertices) and the NoiseEstimate field data. On noisy round shapes
   * (the blob, torus and bumpy sphere of Documentation/accuracy.md) the adapted lines are better than
   * OFF's but still far from the true ones; OFF takes every mesh as exact.
   */
  vtkSetClampMacro(NoiseAdaptation, int, NOISE_ADAPTATION_OFF, NOISE_ADAPTATION_ON);
  vtkGetMacro(NoiseAdaptation, int);
  void SetNoiseAdaptationToOff() { this->SetNoiseAdaptation(NOISE_ADAPTATION_OFF); }
  void SetNoiseAdaptationToAuto() { this->SetNoiseAdaptation(NOISE_ADAPTATION_AUTO); }
  void SetNoiseAdaptationToOn() { this->SetNoiseAdaptation(NOISE_ADAPTATION_ON); }
  ///@}

  ///@{
  /// The boolean form of NoiseAdaptation: on is AUTO, off is OFF; "on" when the mode is not OFF.
  void SetNoiseAdaptive(bool on)
  {
    this->SetNoiseAdaptation(on ? NOISE_ADAPTATION_AUTO : NOISE_ADAPTATION_OFF);
  }
  bool GetNoiseAdaptive() const { return this->NoiseAdaptation != NOISE_ADAPTATION_OFF; }
  void NoiseAdaptiveOn() { this->SetNoiseAdaptive(true); }
  void NoiseAdaptiveOff() { this->SetNoiseAdaptive(false); }
  ///@}

  ///@{
  /// Projection precision epsilon (default 1e-4); see vtkImplicitCurvature.
  vtkSetClampMacro(Precision, double, 1e-12, 1.0);
  vtkGetMacro(Precision, double);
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
  /// Tracing options (see vtkRidgeValleyExtractor): derivative test (0 finite difference, 1 analytic,
  /// 2 either, default; a mesh adapted to noise always gets 1), umbilic tolerance (0.01), boundary
  /// rings (10), gap bridging (on).
  vtkSetClampMacro(DerivativeTest, int, 0, 2);
  vtkGetMacro(DerivativeTest, int);
  vtkSetClampMacro(UmbilicTolerance, double, 0.0, 1.0);
  vtkGetMacro(UmbilicTolerance, double);
  vtkSetClampMacro(BoundaryRings, int, 0, 100);
  vtkGetMacro(BoundaryRings, int);
  vtkSetMacro(BridgeGaps, bool);
  vtkGetMacro(BridgeGaps, bool);
  vtkBooleanMacro(BridgeGaps, bool);
  ///@}

  ///@{
  /**
   * Strength threshold T and thickness scale (0.5); see vtkRidgeStrengthFilter. Any T >= 0 is applied
   * as is. The default, -1 (any negative value: automatic), keeps every line on a mesh taken as exact
   * (T >= 0) and drops those with T < 1 on a noise-adapted one, whose weak lines are mostly the
   * residual noise (the measurements that decided: Documentation/method.md, Noise). The threshold
   * applied is field data StrengthThreshold.
   */
  vtkSetClampMacro(Threshold, double, -1.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Threshold, double);
  vtkSetClampMacro(ThicknessScale, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ThicknessScale, double);
  ///@}

  ///@{
  /// The internal stages (their outputs are the intermediate results of the last update).
  vtkCSRBFImplicitFitter* GetFitter();
  vtkImplicitCurvature* GetCurvature();
  vtkRidgeValleyExtractor* GetExtractor();
  vtkRidgeStrengthFilter* GetStrengthFilter();
  ///@}

  ///@{
  /**
   * The controller of a distributed run: ParaView's (pvbatch, pvserver under MPI), by default
   * vtkMultiProcessController::GetGlobalController(). With more than one process the input is one
   * piece of a partitioned mesh and its stages run distributed (see each stage); every process must then execute the filter (as ParaView
   * does), including those with an empty piece. Set nullptr to process the local data alone.
   */
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

protected:
  vtkRidgeValleyLines();
  ~vtkRidgeValleyLines() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// RequestData's work, which RequestData runs under vtkRidgeValleyGuard.
  int Process(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  int FillInputPortInformation(int port, vtkInformation* info) override;

  int MaximumLevel = 20;
  double SupportFactor = 4.0;
  double Regularization = 0.1;
  int SmoothingLevels = 0;
  double Precision = 1e-4;
  bool ExtractRidges = true;
  bool ExtractValleys = true;
  int DerivativeTest = 2;
  double UmbilicTolerance = 0.01;
  int BoundaryRings = 10;
  bool BridgeGaps = true;
  int NoiseAdaptation = NOISE_ADAPTATION_AUTO;
  double Threshold = -1.0;
  double ThicknessScale = 0.5;

  vtkMultiProcessController* Controller = nullptr;

private:
  vtkRidgeValleyLines(const vtkRidgeValleyLines&) = delete;
  void operator=(const vtkRidgeValleyLines&) = delete;

  static void OnStageProgress(vtkObject* caller, unsigned long, void* clientData, void* callData);
  std::array<vtkAlgorithm*, 4> Stages();

  vtkSmartPointer<vtkPolyData> Input; ///< the stages' input, replaced only when the real input changes
  vtkMTimeType InputTime = 0;
  /// When the input had coincident points (merged for the stages): the input id of each merged point.
  std::vector<vtkIdType> InputFirstCopy;

  /// The last noise decision and what it was made for (so that an update refits only when needed).
  struct NoiseDecision
  {
    vtkMTimeType InputTime = 0;
    double FitProperties[3] = { -1, -1, -1 }; ///< MaximumLevel, SupportFactor, Regularization
    int Mode = -1; ///< the NoiseAdaptation it was made under
    double Sigma = 0.0, CoarseSigma = 0.0, Spacing = 0.0;
    bool Noisy = false;
  };
  NoiseDecision Noise;
  /// Estimates the vertex noise of the input against the current fit: sigma against F_{n-1},
  /// coarseSigma the same against F_{n-2} (0 with fewer than 3 levels), h (collective).
  void EstimateNoise(double& sigma, double& coarseSigma, double& spacing);
  rv::NoiseEstimate NoiseEstimate() const;
  struct StageClock;
  bool StageAborted(vtkAlgorithm* stage);
  /// The fit with the user's or the noisy-mesh settings (rvNoiseAdaptation.h), deciding on the noise
  /// when the input or the fit settings changed; false when it failed or was aborted.
  bool Fit(StageClock& clock);
  void ConfigureFit(bool noisy);
  /// The output's MeshEdge ids as input ids (after coincident points were merged).
  void MapMeshEdgesToInput(vtkPolyData* output);
  /// The F_k traced: SmoothingLevels, else the noise-adapted level, else 0 (all levels).
  int EvaluationLevel(bool adapted);
  void AddFieldData(vtkPolyData* output, const double seconds[4], int evaluationLevel,
    double threshold, std::uint64_t receivedBytes);
  vtkSmartPointer<vtkCSRBFImplicitFitter> Fitter;
  vtkSmartPointer<vtkImplicitCurvature> CurvatureStage;
  vtkSmartPointer<vtkRidgeValleyExtractor> Extractor;
  vtkSmartPointer<vtkRidgeStrengthFilter> Strength;
  vtkSmartPointer<vtkCallbackCommand> ProgressObserver;
};

#endif

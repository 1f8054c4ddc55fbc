// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkRidgeValleyArrayNames.h
 * @brief the names of every array RidgeValley's filters read and write, written once.
 *
 * Fit output (vtkCSRBFImplicitFitter; the format vtkCSRBFImplicitFunction reads):
 * - point arrays Normals (3 doubles, unit), Coefficient (lambda_i), SupportRadius (sigma of the centre's
 *   level, input units), Level (1-based, coarse to fine);
 * - field data CSRBFBaseValue, CSRBFGradientScale, CSRBFBlendFloor, CSRBFKernel, CSRBFFormatVersion, and the per-level
 *   report arrays FitLevel*.
 *
 * Curvature output (vtkImplicitCurvature point arrays): Normals, MaxCurvature, MinCurvature,
 * MaxDirection, MinDirection, MaxCurvatureDerivative, MinCurvatureDerivative, ProjectionDistance, IsValid,
 * and optionally MaxCurvatureSecondDerivative, MinCurvatureSecondDerivative.
 *
 * Lines: cell arrays FeatureType (1 ridge, 2 valley), Strength, LineId; point arrays Curvature, MeshEdge,
 * EdgeParameter, Thickness.
 */
#ifndef vtkRidgeValleyArrayNames_h
#define vtkRidgeValleyArrayNames_h

namespace vtkRidgeValleyArrayNames
{
// Fit (centres of the CS-RBF levels)
constexpr const char* Normals = "Normals";
constexpr const char* Coefficient = "Coefficient";
constexpr const char* SupportRadius = "SupportRadius";
constexpr const char* Level = "Level";
constexpr const char* BaseValue = "CSRBFBaseValue";
constexpr const char* GradientScale = "CSRBFGradientScale";
constexpr const char* BlendFloor = "CSRBFBlendFloor";
constexpr const char* Kernel = "CSRBFKernel";
constexpr const char* FormatVersion = "CSRBFFormatVersion";
constexpr const char* KernelName = "WendlandC4";
constexpr int CurrentFormatVersion = 1;
// Curvature (vtkImplicitCurvature point arrays)
constexpr const char* MaxCurvature = "MaxCurvature";
constexpr const char* MinCurvature = "MinCurvature";
constexpr const char* MaxDirection = "MaxDirection";
constexpr const char* MinDirection = "MinDirection";
constexpr const char* MaxCurvatureDerivative = "MaxCurvatureDerivative";
constexpr const char* MinCurvatureDerivative = "MinCurvatureDerivative";
constexpr const char* MaxCurvatureSecondDerivative = "MaxCurvatureSecondDerivative";
constexpr const char* MinCurvatureSecondDerivative = "MinCurvatureSecondDerivative";
constexpr const char* ProjectionDistance = "ProjectionDistance";
constexpr const char* IsValid = "IsValid";
// Lines (vtkRidgeValleyExtractor, vtkRidgeStrengthFilter)
constexpr const char* FeatureType = "FeatureType"; ///< cell array: 1 ridge, 2 valley
constexpr const char* Curvature = "Curvature";     ///< point array: k_max (ridges), k_min (valleys)
constexpr const char* MeshEdge = "MeshEdge";       ///< point array: the crossed mesh edge (-1 -1: junction)
/// field data of vtkRidgeValleyLines: wall seconds of fit, curvature, extraction, strength in its last
/// update (0 for a stage that did not re-run), and the bytes received from other ranks (0 serially)
constexpr const char* StageSeconds = "StageSeconds";
constexpr const char* EvaluationLevel = "EvaluationLevel"; ///< field data: the F_k traced (0: all levels)
constexpr const char* StrengthThreshold = "StrengthThreshold"; ///< field data: the threshold applied
constexpr const char* NoiseEstimate = "NoiseEstimate";     ///< field data: sigma, mean edge length, sigma_{n-2}
constexpr const char* ReceivedBytes = "ReceivedBytes";
/// point array of distributed runs only: the rank whose piece MeshEdge's vertex ids refer to
constexpr const char* MeshEdgePiece = "MeshEdgePiece";
constexpr const char* EdgeParameter = "EdgeParameter";
constexpr const char* Strength = "Strength"; ///< cell array: integral of |k| ds over the whole line
constexpr const char* LineId = "LineId";     ///< cell array: connected line of the polyline
constexpr const char* Thickness = "Thickness"; ///< point array, for rendering
constexpr int Ridge = 1;
constexpr int Valley = 2;
// Fit report (field data, one tuple per level)
constexpr const char* FitLevelCenters = "FitLevelNumberOfCenters";
constexpr const char* FitLevelNonZeros = "FitLevelNumberOfNonZeros";
constexpr const char* FitLevelIterations = "FitLevelIterations";
constexpr const char* FitLevelResidual = "FitLevelRelativeResidual";
constexpr const char* FitLevelSeconds = "FitLevelSeconds";
constexpr const char* FitLevelAssemblySeconds = "FitLevelAssemblySeconds"; ///< part of FitLevelSeconds
constexpr const char* FitLevelSupportRadius = "FitLevelSupportRadius";
constexpr const char* FitLevelConverged = "FitLevelConverged";
constexpr const char* FitBoundingCube = "FitBoundingCube"; ///< origin x, y, z and edge
} // namespace vtkRidgeValleyArrayNames

#endif

# SPDX-License-Identifier: BSD-3-Clause
# RidgeValley::Filters: the numerical core (Core/, no VTK) and the VTK classes over it.
set(classes
  vtkAnalyticSurfaceFunction
  vtkAnalyticSurfaceMeshes
  vtkCSRBFImplicitFitter
  vtkCSRBFImplicitFunction
  vtkDifferentiableImplicitFunction
  vtkImplicitCurvature
  vtkImplicitSurfaceSource
  vtkPolynomialImplicitFunction
  vtkRidgeStrengthFilter
  vtkRidgeValleyAccuracy
  vtkRidgeValleyExtractor
  vtkRidgeValleyLines
  vtkTriangleMeshReader)

# The VTK-free numerical core: Eigen and the standard library only, tested directly by Testing/Cxx.
set(core_sources
  Core/rvAnalyticSurface.cxx
  Core/rvCellGrid.cxx
  Core/rvCSRBFFit.cxx
  Core/rvCSRBFModel.cxx
  Core/rvCurvature.cxx
  Core/rvJet.cxx
  Core/rvLevelSums.cxx
  Core/rvLineComparison.cxx
  Core/rvMeshEdges.cxx
  Core/rvMeshFile.cxx
  Core/rvMeshNormals.cxx
  Core/rvPointHierarchy.cxx
  Core/rvPlatform.cxx
  Core/rvPolynomial.cxx
  Core/rvPrincipalExtents.cxx
  Core/rvProjection.cxx
  Core/rvRidgeTracing.cxx
  Core/rvSampledLevels.cxx
  Core/rvSparseSolver.cxx
  Core/rvTaylor.cxx
  Core/rvWendland.cxx)
set(core_headers
  Core/rvAnalyticSurface.h
  Core/rvCellGrid.h
  Core/rvCSRBFFit.h
  Core/rvCSRBFModel.h
  Core/rvCurvature.h
  Core/rvDual.h
  Core/rvExecution.h
  Core/rvJet.h
  Core/rvLevelSums.h
  Core/rvLineComparison.h
  Core/rvMeshEdges.h
  Core/rvMeshFile.h
  Core/rvMeshNormals.h
  Core/rvPointHierarchy.h
  Core/rvPlatform.h
  Core/rvPolynomial.h
  Core/rvPrincipalExtents.h
  Core/rvProjection.h
  Core/rvRadixSort.h
  Core/rvRidgeTracing.h
  Core/rvSampledLevels.h
  Core/rvSparseSolver.h
  Core/rvTaylor.h
  Core/rvUninitializedAllocator.h
  Core/rvWendland.h)

vtk_module_add_module(RidgeValley::Filters
  CLASSES ${classes}
  HEADERS vtkRidgeValleyArrayNames.h vtkRidgeValleyMessages.h ${core_headers}
  SOURCES ${core_sources} vtkRidgeValleyMesh.cxx vtkRidgeValleyDistributed.cxx
  PRIVATE_HEADERS vtkRidgeValleyDistributed.h vtkRidgeValleyExecution.h vtkRidgeValleyMesh.h)
# Core headers are included without a prefix, so installed headers stay flat under include/RidgeValley.
vtk_module_include(RidgeValley::Filters PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Core>")
vtk_module_link(RidgeValley::Filters PRIVATE Eigen3::Eigen)
# The kernel sums are compiled for several instruction sets (RV_CLONES, rvPlatform.h); no contraction
# into FMA, so every clone and every derivative order rounds alike. -fno-math-errno lets sqrt
# vectorise (its arguments are sums of squares; errno is never read). The fit's own arithmetic
# (right-hand sides, piece selection) and the matrix product's row kernel are compiled without
# contraction too, so that they round alike under any -march flags (the flags of GCC and clang).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(Core/rvLevelSums.cxx PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno")
  set_source_files_properties(Core/rvCSRBFFit.cxx Core/rvSparseSolver.cxx PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
endif()

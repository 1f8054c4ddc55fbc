# SPDX-License-Identifier: BSD-3-Clause
# RidgeValley::Core (Core/, no VTK) and RidgeValley::Filters, the VTK classes over it.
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
  Core/rvCoincidentPoints.cxx
  Core/rvCSRBFFit.cxx
  Core/rvCSRBFModel.cxx
  Core/rvCurvature.cxx
  Core/rvJet.cxx
  Core/rvLevelSums.cxx
  Core/rvLineComparison.cxx
  Core/rvLineSelection.cxx
  Core/rvMeshEdges.cxx
  Core/rvMeshFile.cxx
  Core/rvMeshNormals.cxx
  Core/rvNoiseAdaptation.cxx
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
  Core/rvCoincidentPoints.h
  Core/rvCSRBFFit.h
  Core/rvCSRBFModel.h
  Core/rvCurvature.h
  Core/rvDual.h
  Core/rvExecution.h
  Core/rvHugePageArena.h
  Core/rvJet.h
  Core/rvLevelSums.h
  Core/rvLineComparison.h
  Core/rvLineSelection.h
  Core/rvMeshEdges.h
  Core/rvMeshFile.h
  Core/rvMeshNormals.h
  Core/rvNoiseAdaptation.h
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

# RidgeValley::Core: the numerical core as its own shared library, built without VTK's include paths
# or libraries (Eigen and the standard library only), so that a VTK include or symbol in it fails the
# build; the test Build.CoreLinksNoVTK checks the library's dependencies too.
add_library(RidgeValleyCore SHARED ${core_sources} ${core_headers})
add_library(RidgeValley::Core ALIAS RidgeValleyCore)
set_target_properties(RidgeValleyCore PROPERTIES
  EXPORT_NAME Core
  OUTPUT_NAME RidgeValleyCore
  VERSION "${PROJECT_VERSION}"
  SOVERSION 1)
target_include_directories(RidgeValleyCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Core>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/RidgeValley>")
target_link_libraries(RidgeValleyCore PRIVATE Eigen3::Eigen)
find_package(Threads REQUIRED)
target_link_libraries(RidgeValleyCore PUBLIC Threads::Threads)
get_target_property(_ridgevalley_core_links RidgeValleyCore LINK_LIBRARIES)
if(_ridgevalley_core_links MATCHES "VTK::|ParaView::")
  message(FATAL_ERROR "RidgeValley::Core must not link VTK: ${_ridgevalley_core_links}")
endif()
install(TARGETS RidgeValleyCore EXPORT RidgeValley
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

# The core headers that the module's public headers include (rv::Jet, rv::AnalyticSurface,
# rv::Polynomial) are installed with them; the others are the core's own.
set(core_public_headers Core/rvAnalyticSurface.h Core/rvJet.h Core/rvPolynomial.h)

vtk_module_add_module(RidgeValley::Filters
  CLASSES ${classes}
  HEADERS vtkRidgeValleyArrayNames.h vtkRidgeValleyMessages.h ${core_public_headers}
  SOURCES vtkRidgeValleyMesh.cxx vtkRidgeValleyDistributed.cxx vtkRidgeValleyThreadPool.cxx
  PRIVATE_HEADERS vtkRidgeValleyDistributed.h vtkRidgeValleyExecution.h vtkRidgeValleyGuard.h
    vtkRidgeValleyMesh.h vtkRidgeValleyThreadPool.h)
vtk_module_link(RidgeValley::Filters PUBLIC RidgeValley::Core)
# The kernel sums are compiled for several instruction sets (RV_CLONES, rvPlatform.h); no contraction
# into FMA, so every clone and every derivative order rounds alike. -fno-math-errno lets sqrt
# vectorise (its arguments are sums of squares; errno is never read). The fit's own arithmetic
# (right-hand sides, piece selection) and the matrix product's row kernel are compiled without
# contraction too, so that they round alike under any -march flags (the flags of GCC and clang).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(Core/rvLevelSums.cxx PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno")
  set_source_files_properties(Core/rvCSRBFFit.cxx Core/rvSparseSolver.cxx PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
endif()

# SPDX-License-Identifier: BSD-3-Clause
# Applications: thin mains over the VTK classes.

add_executable(ridgevalley ridgevalley.cxx rvLineFiles.cxx rvOutputFile.cxx rvRender.cxx)
target_compile_definitions(ridgevalley PRIVATE RIDGEVALLEY_VERSION="${PROJECT_VERSION}")
target_link_libraries(ridgevalley PRIVATE
  RidgeValley::Filters CLI11::CLI11
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersGeometry VTK::IOGeometry VTK::IOImage VTK::IOLegacy VTK::IOPLY VTK::IOXML
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle)
vtk_module_autoinit(TARGETS ridgevalley MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
install(TARGETS ridgevalley RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

# The benchmark driver (a timed program, not a test); its --quick mode runs in ctest.
add_executable(ridgevalley-benchmark ridgevalley-benchmark.cxx)
target_link_libraries(ridgevalley-benchmark PRIVATE
  RidgeValley::Filters VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersModeling
  VTK::IOXML)

# The solver comparison (a program, not a test): the fit's CG on its 16-bit matrix against Eigen's
# ConjugateGradient on the same finest-level kernel matrix (Documentation/performance.md).
add_executable(ridgevalley-solvers ridgevalley-solvers.cxx)
target_link_libraries(ridgevalley-solvers PRIVATE
  RidgeValley::Filters VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel Eigen3::Eigen)

# The accuracy program (a program, not a test): the defaults on a matrix of analytic surfaces,
# triangulations, resolutions and noise levels; writes Documentation/accuracy.md's tables.
add_executable(ridgevalley-accuracy ridgevalley-accuracy.cxx rvOutputFile.cxx rvRender.cxx)
target_link_libraries(ridgevalley-accuracy PRIVATE
  RidgeValley::Filters VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore
  VTK::FiltersGeneral VTK::FiltersGeometry VTK::IOImage VTK::IOXML VTK::RenderingCore VTK::vtksys
  VTK::RenderingOpenGL2 VTK::InteractionStyle)
vtk_module_autoinit(TARGETS ridgevalley-accuracy MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)

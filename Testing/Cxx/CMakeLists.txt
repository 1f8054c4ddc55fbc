# SPDX-License-Identifier: BSD-3-Clause
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(RidgeValleyTests
  rvTestMain.cxx
  rvTestUtilities.cxx
  TestRidgeAccuracy.cxx
  TestRidgeInvariants.cxx
  TestRobustness.cxx
  TestAbort.cxx
  TestAnalyticSurface.cxx
  TestCellGrid.cxx
  TestCommandLine.cxx
  TestCSRBFFitter.cxx
  TestCSRBFFunction.cxx
  TestCurvature.cxx
  TestExecution.cxx
  TestDefaultsAccuracy.cxx
  TestFuzz.cxx
  TestImplicitCurvature.cxx
  TestJet.cxx
  TestLineJoining.cxx
  TestMeshReader.cxx
  TestOutputFile.cxx
  TestPartitionedFit.cxx
  TestPartitionedTracing.cxx
  TestPointHierarchy.cxx
  TestSparseSolver.cxx
  TestWendland.cxx
  TestTracingOnAGrid.cxx)
# The command line's output files, tested directly (the tool's own tests run it as a program).
target_sources(RidgeValleyTests PRIVATE "${PROJECT_SOURCE_DIR}/Applications/rvOutputFile.cxx")
target_include_directories(RidgeValleyTests PRIVATE "${PROJECT_SOURCE_DIR}/Applications")
target_link_libraries(RidgeValleyTests PRIVATE
  RidgeValley::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersSources VTK::FiltersModeling
  VTK::ImagingHybrid VTK::IOGeometry VTK::IOInfovis VTK::IOLegacy VTK::IOPLY VTK::IOXML
  GTest::gtest)
if(RIDGEVALLEY_DATA_DIR)
  target_compile_definitions(RidgeValleyTests PRIVATE
    RIDGEVALLEY_TEST_DATA_DIR="${RIDGEVALLEY_DATA_DIR}")
endif()
target_compile_definitions(RidgeValleyTests PRIVATE
  RIDGEVALLEY_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  RIDGEVALLEY_TOOL="$<TARGET_FILE:ridgevalley>")
add_dependencies(RidgeValleyTests ridgevalley)
# Time limit per test: 600 s; the sanitizer build runs the same tests 5-16x slower (measured), so
# its limit is 1800 s (its slowest tests take ~200-230 s on 2 cores).
if(RIDGEVALLEY_ENABLE_SANITIZERS)
  set(ridgevalley_test_timeout 1800)
else()
  set(ridgevalley_test_timeout 600)
endif()
gtest_discover_tests(RidgeValleyTests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${ridgevalley_test_timeout})

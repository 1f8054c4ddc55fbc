# SPDX-License-Identifier: BSD-3-Clause
# Fuzzing: ridgevalley-fuzz (mutations of real files of every format through the reader and the
# one-step filter; any build) and, with clang, the libFuzzer target of the PLY/OFF parsers
# (run-libfuzzer.sh; .ci/run runs it after the sanitizer pass).
add_executable(ridgevalley-fuzz ridgevalley-fuzz.cxx)
target_link_libraries(ridgevalley-fuzz PRIVATE
  RidgeValley::Filters VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::IOGeometry
  VTK::IOLegacy VTK::IOPLY VTK::IOXML)

# A short fixed-seed run: every execution's file read without a crash, a hang or an inconsistent
# output (and, in the sanitizer build, without a sanitizer report).
add_test(NAME FuzzTest.ReadersAndPipeline
  COMMAND ridgevalley-fuzz --seed 1 --seconds 30 --work "${CMAKE_CURRENT_BINARY_DIR}/work")
set_tests_properties(FuzzTest.ReadersAndPipeline PROPERTIES TIMEOUT 600
  PASS_REGULAR_EXPRESSION " 0 findings" FAIL_REGULAR_EXPRESSION "FINDING|ERROR: AddressSanitizer|runtime error")

add_subdirectory(Cxx)

# pvpython: the plugin's proxies by their XML names.
find_program(RIDGEVALLEY_PVPYTHON pvpython)
if(RIDGEVALLEY_PVPYTHON)
  add_test(NAME Python.PluginProxies
    COMMAND "${RIDGEVALLEY_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPluginProxies.py"
            "$<TARGET_FILE:RidgeValley>")
  set_tests_properties(Python.PluginProxies PROPERTIES TIMEOUT 300
    FAIL_REGULAR_EXPRESSION "ERROR|Traceback")
  # The user-facing example script, with pvpython and with pvbatch.
  find_program(RIDGEVALLEY_PVBATCH pvbatch)
  foreach(runner IN ITEMS RIDGEVALLEY_PVPYTHON RIDGEVALLEY_PVBATCH)
    if(${runner})
      get_filename_component(runner_name "${${runner}}" NAME)
      add_test(NAME Python.Example.${runner_name}
        COMMAND "${${runner}}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/example_lines_from_mesh.py"
                "$<TARGET_FILE:RidgeValley>" "${PROJECT_SOURCE_DIR}/Data/fig5-10k.ply"
                "${CMAKE_CURRENT_BINARY_DIR}/example-lines-${runner_name}.vtp" 0.3)
      set_tests_properties(Python.Example.${runner_name} PROPERTIES TIMEOUT 300
        PASS_REGULAR_EXPRESSION "ridge and [0-9]+ valley polylines" FAIL_REGULAR_EXPRESSION "ERROR|Traceback")
    endif()
  endforeach()
endif()

# Plain VTK Python on the wrapped module (no plugin).
if(RIDGEVALLEY_WRAP_PYTHON)
  add_test(NAME Python.Wrapping
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestWrapping.py")
  set_tests_properties(Python.Wrapping PROPERTIES TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${ridgevalley_python_destination}"
    FAIL_REGULAR_EXPRESSION "ERROR|Traceback")
endif()

# An external CMake project that find_package()s the installed module (install, configure, build, run).
add_test(NAME Install.Consumer
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/Consumer/run-consumer.sh" "${CMAKE_BINARY_DIR}"
          "${CMAKE_CURRENT_SOURCE_DIR}/Consumer")
set_tests_properties(Install.Consumer PROPERTIES TIMEOUT 600 PASS_REGULAR_EXPRESSION "consumer OK")

# ParaView GUI smoke test under Xvfb (the screenshots land in the build tree for a look).
find_program(RIDGEVALLEY_PARAVIEW paraview)
find_program(RIDGEVALLEY_XVFB_RUN xvfb-run)
if(RIDGEVALLEY_PARAVIEW AND RIDGEVALLEY_XVFB_RUN)
  add_test(NAME GUI.ParaViewRidgeValleyLines
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/GUI/run-gui-test.sh"
            "$<TARGET_FILE_DIR:RidgeValley>" "${PROJECT_SOURCE_DIR}/Data/fig5-10k.ply"
            "${CMAKE_CURRENT_BINARY_DIR}/gui-test")
  set_tests_properties(GUI.ParaViewRidgeValleyLines PROPERTIES TIMEOUT 300
    PASS_REGULAR_EXPRESSION "GUI test OK")
endif()

# The benchmark's quick mode (timings are printed, never asserted).
add_test(NAME Benchmark.Quick COMMAND ridgevalley-benchmark --quick)
set_tests_properties(Benchmark.Quick PROPERTIES TIMEOUT 300
  PASS_REGULAR_EXPRESSION "\"vertices_per_second\"" FAIL_REGULAR_EXPRESSION "failed")

# The README's main command on the built-in example, as users run it (no display: no picture).
add_test(NAME CommandLine.Demo COMMAND ridgevalley --demo -o "${CMAKE_CURRENT_BINARY_DIR}/demo-lines.vtp")
set_tests_properties(CommandLine.Demo PROPERTIES TIMEOUT 300
  PASS_REGULAR_EXPRESSION "accuracy of ridges" FAIL_REGULAR_EXPRESSION "error")

# SPDX-License-Identifier: BSD-3-Clause
add_subdirectory(Cxx)
add_subdirectory(Fuzz)

# The numerical core links no VTK (its library's dynamic dependencies).
add_test(NAME Build.CoreLinksNoVTK
  COMMAND "${CMAKE_COMMAND}" -DLIBRARY=$<TARGET_FILE:RidgeValley::Core>
          -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckCoreLinksNoVTK.cmake")
set_tests_properties(Build.CoreLinksNoVTK PROPERTIES PASS_REGULAR_EXPRESSION "core dependencies: .*libstdc")

# pvpython: the plugin's proxies by their XML names.
find_program(RIDGEVALLEY_PVPYTHON pvpython)
if(RIDGEVALLEY_PVPYTHON AND TARGET RidgeValley)
  add_test(NAME Python.PluginProxies
    COMMAND "${RIDGEVALLEY_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPluginProxies.py"
            "$<TARGET_FILE:RidgeValley>")
  set_tests_properties(Python.PluginProxies PROPERTIES TIMEOUT 300
    FAIL_REGULAR_EXPRESSION "ERROR|Traceback")
  # A mesh with a bad cell point id: the error message, an empty output, and pvpython goes on.
  add_test(NAME Python.BadInput
    COMMAND "${RIDGEVALLEY_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestBadInput.py"
            "$<TARGET_FILE:RidgeValley>")
  set_tests_properties(Python.BadInput PROPERTIES TIMEOUT 300
    PASS_REGULAR_EXPRESSION "cells with point ids outside 0\\.\\.3 \\(e\\.g\\. 9\\): not a usable mesh.*bad id: empty output and still running"
    FAIL_REGULAR_EXPRESSION "Traceback|Segmentation|Abort")
  # The plugin's reader: offered for .ply/.off, reads triangle strips.
  add_test(NAME Python.PluginReader
    COMMAND "${RIDGEVALLEY_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPluginReader.py"
            "$<TARGET_FILE:RidgeValley>" "${CMAKE_CURRENT_BINARY_DIR}/plugin-reader")
  set_tests_properties(Python.PluginReader PROPERTIES TIMEOUT 300
    PASS_REGULAR_EXPRESSION "reader test OK" FAIL_REGULAR_EXPRESSION "ERROR|Traceback")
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

# Distributed runs: RidgeValleyLines under mpirun pvbatch (2 ranks, and 3 oversubscribed) on a mesh
# ParaView redistributes, against the serial result of the same script under pvpython; and the
# client/server path (pvserver on 2 ranks, pvpython client). Needs the Python wrapping (the checks
# use vtkRidgeValleyAccuracy).
find_program(RIDGEVALLEY_MPIEXEC NAMES mpiexec mpirun)
find_program(RIDGEVALLEY_PVSERVER pvserver)
if(RIDGEVALLEY_WRAP_PYTHON AND RIDGEVALLEY_PVPYTHON AND RIDGEVALLEY_PVBATCH AND RIDGEVALLEY_MPIEXEC AND
  TARGET RidgeValley)
  set(distributed_script "${CMAKE_CURRENT_SOURCE_DIR}/Parallel/TestDistributed.py")
  # OpenMPI refuses root (CI containers) unless told, and needs no cross-memory attach there.
  set(distributed_env
    "PYTHONPATH=${CMAKE_BINARY_DIR}/${ridgevalley_python_destination}"
    "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
    "OMPI_MCA_btl_vader_single_copy_mechanism=none" "OMPI_MCA_rmaps_base_oversubscribe=1")
  set(distributed_meshes "fig5=${PROJECT_SOURCE_DIR}/Data/fig5-10k.ply")
  # The benchmark's 1e5-vertex Fig. 5 mesh: lines next to the crest junctions that the Either test
  # drops (rv::SupportedLines) only once the pieces' lines are joined.
  set(benchmark_mesh "${CMAKE_CURRENT_BINARY_DIR}/distributed-fig5-1e5.vtp")
  add_test(NAME Distributed.WriteMesh.fig5-1e5
    COMMAND ridgevalley-benchmark --sizes 1e5 --write-mesh "${benchmark_mesh}")
  set_tests_properties(Distributed.WriteMesh.fig5-1e5 PROPERTIES TIMEOUT 300
    FIXTURES_SETUP dist_mesh_fig5-1e5)
  list(APPEND distributed_meshes "fig5-1e5=${benchmark_mesh}")
  if(RIDGEVALLEY_DATA_DIR)
    list(APPEND distributed_meshes "bunny=${RIDGEVALLEY_DATA_DIR}/stanford-bunny.obj")
  endif()
  foreach(entry IN LISTS distributed_meshes)
    string(REPLACE "=" ";" entry "${entry}")
    list(GET entry 0 name)
    list(GET entry 1 mesh)
    set(reference "${CMAKE_CURRENT_BINARY_DIR}/distributed-reference-${name}.vtp")
    add_test(NAME Distributed.Serial.${name}
      COMMAND "${RIDGEVALLEY_PVPYTHON}" "${distributed_script}" "$<TARGET_FILE:RidgeValley>" "${mesh}"
              --write-reference "${reference}")
    set_tests_properties(Distributed.Serial.${name} PROPERTIES TIMEOUT 300 FIXTURES_SETUP dist_${name}
      ENVIRONMENT "${distributed_env}" PASS_REGULAR_EXPRESSION "reference written"
      FAIL_REGULAR_EXPRESSION "ERROR|Traceback")
    if(name STREQUAL "fig5-1e5")
      set_tests_properties(Distributed.Serial.${name} PROPERTIES FIXTURES_REQUIRED dist_mesh_fig5-1e5)
    endif()
    foreach(ranks IN ITEMS 2 3)
      add_test(NAME Distributed.MPI${ranks}.${name}
        COMMAND "${RIDGEVALLEY_MPIEXEC}" --oversubscribe -np ${ranks} "${RIDGEVALLEY_PVBATCH}"
                "${distributed_script}" "$<TARGET_FILE:RidgeValley>" "${mesh}" --reference "${reference}"
                --output "${CMAKE_CURRENT_BINARY_DIR}/distributed-${name}-${ranks}.vtp")
      set_tests_properties(Distributed.MPI${ranks}.${name} PROPERTIES TIMEOUT 600 PROCESSORS 2
        FIXTURES_REQUIRED dist_${name} ENVIRONMENT "${distributed_env}"
        PASS_REGULAR_EXPRESSION "distributed test OK" FAIL_REGULAR_EXPRESSION "ERROR|Traceback|FAIL")
    endforeach()
  endforeach()
  # The four stage proxies one after the other, each distributed (fit output per rank -> curvature).
  add_test(NAME Distributed.MPI2Stages.fig5
    COMMAND "${RIDGEVALLEY_MPIEXEC}" --oversubscribe -np 2 "${RIDGEVALLEY_PVBATCH}"
            "${distributed_script}" "$<TARGET_FILE:RidgeValley>" "${PROJECT_SOURCE_DIR}/Data/fig5-10k.ply"
            --reference "${CMAKE_CURRENT_BINARY_DIR}/distributed-reference-fig5.vtp" --stages)
  set_tests_properties(Distributed.MPI2Stages.fig5 PROPERTIES TIMEOUT 600 PROCESSORS 2
    FIXTURES_REQUIRED dist_fig5 ENVIRONMENT "${distributed_env}"
    PASS_REGULAR_EXPRESSION "distributed test OK" FAIL_REGULAR_EXPRESSION "ERROR|Traceback|FAIL")
  # A bad piece on one rank ends every rank with the error (no rank waits in a collective).
  add_test(NAME Distributed.MPI3BadPiece.fig5
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/Parallel/run-bad-piece-test.sh" "${RIDGEVALLEY_MPIEXEC}"
            "${RIDGEVALLEY_PVBATCH}" 3 "${CMAKE_CURRENT_SOURCE_DIR}/Parallel/TestBadPiece.py"
            "$<TARGET_FILE:RidgeValley>" "${PROJECT_SOURCE_DIR}/Data/fig5-10k.ply")
  set_tests_properties(Distributed.MPI3BadPiece.fig5 PROPERTIES TIMEOUT 300 PROCESSORS 2
    ENVIRONMENT "${distributed_env}" PASS_REGULAR_EXPRESSION "bad piece test OK"
    FAIL_REGULAR_EXPRESSION "Traceback|test FAILED")
  if(RIDGEVALLEY_PVSERVER)
    add_test(NAME Distributed.ClientServer.fig5
      COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/Parallel/run-pvserver-test.sh" "${RIDGEVALLEY_MPIEXEC}"
              "${RIDGEVALLEY_PVSERVER}" "${RIDGEVALLEY_PVPYTHON}" "${distributed_script}"
              "$<TARGET_FILE:RidgeValley>" "${PROJECT_SOURCE_DIR}/Data/fig5-10k.ply"
              "${CMAKE_CURRENT_BINARY_DIR}/distributed-reference-fig5.vtp"
              "${CMAKE_CURRENT_BINARY_DIR}/pvserver-test")
    set_tests_properties(Distributed.ClientServer.fig5 PROPERTIES TIMEOUT 300
      FIXTURES_REQUIRED dist_fig5 ENVIRONMENT "${distributed_env}"
      PASS_REGULAR_EXPRESSION "distributed test OK" FAIL_REGULAR_EXPRESSION "ERROR|Traceback|FAIL")
  endif()
endif()

# An external CMake project that find_package()s the installed module (install, configure, build, run).
add_test(NAME Install.Consumer
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/Consumer/run-consumer.sh" "${CMAKE_BINARY_DIR}"
          "${CMAKE_CURRENT_SOURCE_DIR}/Consumer")
set_tests_properties(Install.Consumer PROPERTIES TIMEOUT 600 PASS_REGULAR_EXPRESSION "consumer OK")

# ParaView GUI smoke test under Xvfb (the screenshots land in the build tree for a look).
find_program(RIDGEVALLEY_PARAVIEW paraview)
find_program(RIDGEVALLEY_XVFB_RUN xvfb-run)
if(RIDGEVALLEY_PARAVIEW AND RIDGEVALLEY_XVFB_RUN AND TARGET RidgeValley)
  # A real scan when the data directory is configured.
  set(_gui_mesh "${PROJECT_SOURCE_DIR}/Data/fig5-10k.ply")
  if(RIDGEVALLEY_DATA_DIR)
    set(_gui_mesh "${RIDGEVALLEY_DATA_DIR}/rocker-arm.obj")
  endif()
  add_test(NAME GUI.ParaViewRidgeValleyLines
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/GUI/run-gui-test.sh"
            "$<TARGET_FILE_DIR:RidgeValley>" "${_gui_mesh}"
            "${CMAKE_CURRENT_BINARY_DIR}/gui-test")
  set_tests_properties(GUI.ParaViewRidgeValleyLines PROPERTIES TIMEOUT 300
    PASS_REGULAR_EXPRESSION "GUI test OK")
  # File > Open of a PLY with triangle strips through the plugin's reader, then RidgeValleyLines
  # from the Filters menu, all by ParaView's widgets (the README's picture is its gui-window.png).
  if(RIDGEVALLEY_DATA_DIR)
    add_test(NAME GUI.FileOpenStripsPly
      COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/GUI/run-gui-open-test.sh"
              "$<TARGET_FILE_DIR:RidgeValley>" "${RIDGEVALLEY_DATA_DIR}/igea.ply"
              "${CMAKE_CURRENT_BINARY_DIR}/gui-open-test")
    set_tests_properties(GUI.FileOpenStripsPly PROPERTIES TIMEOUT 300
      PASS_REGULAR_EXPRESSION "GUI open test OK")
  endif()
endif()

# Out of memory (ulimit -v) is an error and an empty output, never an abort: the command line and
# pvpython with the plugin; with MPI, 2 pvbatch ranks end the run with the error instead of waiting.
# Not with the sanitizers, whose shadow memory needs more address space than any of these limits.
if(RIDGEVALLEY_PVPYTHON AND TARGET RidgeValley AND NOT RIDGEVALLEY_ENABLE_SANITIZERS)
  set(memory_limit_mpi "")
  if(RIDGEVALLEY_MPIEXEC AND RIDGEVALLEY_PVBATCH)
    set(memory_limit_mpi "${RIDGEVALLEY_MPIEXEC}" "${RIDGEVALLEY_PVBATCH}")
  endif()
  add_test(NAME Robustness.MemoryLimit
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/run-memory-limit-test.sh" "$<TARGET_FILE:ridgevalley>"
            "$<TARGET_FILE:ridgevalley-benchmark>" "${RIDGEVALLEY_PVPYTHON}" "$<TARGET_FILE:RidgeValley>"
            "${CMAKE_CURRENT_BINARY_DIR}/memory-limit" ${memory_limit_mpi})
  set_tests_properties(Robustness.MemoryLimit PROPERTIES TIMEOUT 900 PROCESSORS 2
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none;OMPI_MCA_rmaps_base_oversubscribe=1"
    PASS_REGULAR_EXPRESSION "memory limit test OK")
endif()

# The benchmark's quick mode (timings are printed, never asserted): on 1 and then 2 threads the same
# fit (6 levels, 24,536 centres) and the same 30 lines.
add_test(NAME Benchmark.Quick COMMAND ridgevalley-benchmark --quick)
set_tests_properties(Benchmark.Quick PROPERTIES TIMEOUT 300
  PASS_REGULAR_EXPRESSION "\"threads\": 1,[^\n]*\"levels\": 6, \"centers\": 24536,[^\n]*\"lines\": 30,[^\n]*\n[^\n]*\"threads\": 2,[^\n]*\"levels\": 6, \"centers\": 24536,[^\n]*\"lines\": 30,"
  FAIL_REGULAR_EXPRESSION "failed")

# The pvpython thread benchmark once each way on a small mesh (times printed, never asserted): no SMP
# setting and VTK_SMP_BACKEND_IN_USE=Sequential give the same lines.
if(RIDGEVALLEY_PVPYTHON AND TARGET RidgeValley)
  add_test(NAME Benchmark.PvpythonThreads
    COMMAND "${RIDGEVALLEY_PVPYTHON}" "${PROJECT_SOURCE_DIR}/Applications/benchmark-pvpython-threads.py"
            "$<TARGET_FILE:RidgeValley>" "${PROJECT_SOURCE_DIR}/Data/fig5-10k.ply" 1)
  set_tests_properties(Benchmark.PvpythonThreads PROPERTIES TIMEOUT 300
    ENVIRONMENT "PVPYTHON=${RIDGEVALLEY_PVPYTHON}"
    PASS_REGULAR_EXPRESSION "\"polylines\": [1-9][0-9]*, \"same_lines\": true")
endif()

# The solver comparison on a small fit: both solvers reach the fit's tolerance (x within 1 %).
add_test(NAME Benchmark.Solvers COMMAND ridgevalley-solvers --sizes 2e4)
set_tests_properties(Benchmark.Solvers PROPERTIES TIMEOUT 300
  PASS_REGULAR_EXPRESSION "\\| [0-9]+ / [0-9]+ \\| [0-9.]+ / [0-9.]+ \\| [0-9.]+ / [0-9.]+ \\| 0\\.00[0-9]+ / 0\\.00[0-9]+ \\|")

# The README's main command on the built-in example, as users run it (no display: no picture).
# Ridges and valleys each with precision and recall >= 0.95 against the exact-derivative lines.
add_test(NAME CommandLine.Demo COMMAND ridgevalley --demo -o "${CMAKE_CURRENT_BINARY_DIR}/demo-lines.vtp")
set(ridgevalley_good "(1|0\\.9[5-9][0-9]*)")
set_tests_properties(CommandLine.Demo PROPERTIES TIMEOUT 300
  PASS_REGULAR_EXPRESSION "accuracy of ridges [^\n]*: precision ${ridgevalley_good}, recall ${ridgevalley_good},[^\n]*\n[^\n]*accuracy of valleys [^\n]*: precision ${ridgevalley_good}, recall ${ridgevalley_good},"
  FAIL_REGULAR_EXPRESSION "error")

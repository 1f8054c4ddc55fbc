# SPDX-License-Identifier: BSD-3-Clause
# RidgeValley: ridge and valley lines on triangle meshes via multi-level CS-RBF implicit fitting
# (Ohtake, Belyaev & Seidel, SIGGRAPH 2004), as VTK filters, a ParaView plugin and a command-line tool.
cmake_minimum_required(VERSION 3.16)
project(RidgeValley VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# ParaView's plugin machinery only produces loadable plugins from shared libraries.
set(BUILD_SHARED_LIBS ON)
option(BUILD_TESTING "Build the RidgeValley tests" ON)
option(RIDGEVALLEY_WRAP_PYTHON "Python-wrap the VTK module (import ridgevalley in pvpython or /usr/bin/python3)" ON)
option(RIDGEVALLEY_ENABLE_SANITIZERS "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RIDGEVALLEY_BUILD_PLUGIN "Build the ParaView plugin (OFF: the VTK module, the command line and the Python package only)" ON)
set(RIDGEVALLEY_DATA_DIR "" CACHE PATH
  "Directory holding the real scans (stanford-bunny.obj, igea.ply, ...); tests that need them are skipped when empty")

if(RIDGEVALLEY_ENABLE_SANITIZERS)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(ParaView 5.11 REQUIRED COMPONENTS
  RemotingCore RemotingServerManager RemotingClientServerStream WrapClientServer ProcessXML)
# Every VTK component used anywhere is found here: the dependencies they import (X11, GLEW, ...) are
# directory-scoped and must be visible where ParaView's config imported the VTK targets.
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMisc FiltersCore FiltersGeneral FiltersGeometry
  FiltersModeling FiltersSources ImagingHybrid IOGeometry IOImage IOInfovis IOLegacy IOPLY IOXML ParallelCore vtksys
  RenderingCore RenderingOpenGL2 InteractionStyle)
if(RIDGEVALLEY_WRAP_PYTHON)
  find_package(VTK REQUIRED COMPONENTS WrappingPythonCore Python)
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development)
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 2.1 REQUIRED CONFIG) # the command line's argument parser (libcli11-dev)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR};${ParaView_PREFIX_PATH}/${CMAKE_INSTALL_LIBDIR}/paraview-5.11")

# The VTK module. Its vtk.module lives in Filters/ (next to its sources): vtk_module_build adds the folder
# holding each vtk.module as a subdirectory, so a vtk.module at the repository root cannot be built.
vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  REQUEST_MODULES RidgeValley::Filters
  PROVIDES_MODULES ridgevalley_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${ridgevalley_modules}
  INSTALL_EXPORT RidgeValley
  PACKAGE RidgeValley
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/RidgeValley"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/RidgeValley"
  VERSION "${PROJECT_VERSION}"
  SOVERSION "1")

# Package config for find_package(RidgeValley) (vtk_module_build writes the targets, not a config).
include(CMakePackageConfigHelpers)
configure_file(Filters/RidgeValleyConfig.cmake.in "${CMAKE_BINARY_DIR}/RidgeValleyConfig.cmake" @ONLY)
write_basic_package_version_file("${CMAKE_BINARY_DIR}/RidgeValleyConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMajorVersion)
install(FILES "${CMAKE_BINARY_DIR}/RidgeValleyConfig.cmake" "${CMAKE_BINARY_DIR}/RidgeValleyConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/RidgeValley")

# Python wrapping: the module as the package `ridgevalley` (its classes also import the VTK they need).
if(RIDGEVALLEY_WRAP_PYTHON)
  set(ridgevalley_python_destination "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")
  vtk_module_wrap_python(
    MODULES ${ridgevalley_modules}
    TARGET RidgeValley::RidgeValleyPython
    PYTHON_PACKAGE "ridgevalley"
    MODULE_DESTINATION "${ridgevalley_python_destination}"
    CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/RidgeValley"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    INSTALL_EXPORT RidgeValleyPython
    BUILD_STATIC OFF
    INSTALL_HEADERS OFF)
  set(ridgevalley_init "${CMAKE_BINARY_DIR}/${ridgevalley_python_destination}/ridgevalley/__init__.py")
  file(WRITE "${ridgevalley_init}"
    "\"\"\"RidgeValley: ridge and valley lines via implicit surface fitting (VTK classes; numpy\n"
    "arrays of the lines of a file: ridgevalley.lines.lines_from_file).\"\"\"\n"
    "from .RidgeValleyFilters import *  # noqa: F401,F403\n")
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/Filters/Python/lines.py"
    "${CMAKE_BINARY_DIR}/${ridgevalley_python_destination}/ridgevalley/lines.py" COPYONLY)
  install(FILES "${ridgevalley_init}" "${CMAKE_CURRENT_SOURCE_DIR}/Filters/Python/lines.py"
    DESTINATION "${ridgevalley_python_destination}/ridgevalley")
endif()

# The ParaView plugin (XML over the module's classes).
if(RIDGEVALLEY_BUILD_PLUGIN)
  paraview_plugin_scan(
    PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS ridgevalley_plugins
    ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(
    PLUGINS ${ridgevalley_plugins}
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "paraview-plugins"
    PLUGINS_FILE_NAME "ridgevalley.plugins.xml"
    DISABLE_XML_DOCUMENTATION ON)
endif()

add_subdirectory(Applications)

if(BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif()

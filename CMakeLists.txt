cmake_minimum_required(VERSION 3.25)
# VTK 9.1's package needs the C language enabled (its MPI target otherwise fails).
project(WireMeshWorkbench VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WM_BUILD_GUI "Build the Qt6/VTK workbench (src/ui, apps/wiremesh)" ON)
option(WM_BUILD_TESTS "Build the QtTest suites" ON)
option(WM_BUILD_BENCH "Build the benchmarks under bench/" ON)
option(WM_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

include(cmake/WireMeshTargets.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui)
if(WM_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets OpenGL OpenGLWidgets)
  # Only VTK modules that do not depend on Qt: Debian's VTK::GUISupportQt is built
  # against Qt5 and must never enter our Qt6 process (see docs/architecture.md).
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonColor FiltersCore FiltersSources
    RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingFreeType
    InteractionStyle InteractionWidgets
    IOLegacy IOXML)  # only tests: they read exported nets back with VTK's own readers
endif()
if(WM_BUILD_TESTS)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
  enable_testing()
endif()

set(CMAKE_AUTOMOC ON)
# Our static libraries are linked into the solver plugins (shared modules) too.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# The Ceres reference backend (plugins/ceres_backend), when Ceres is there.
find_package(Ceres 2.1 QUIET)
option(WM_BUILD_CERES_BACKEND "Build the Ceres reference solver plugin" ${Ceres_FOUND})
set(WM_EXPECTED_SOLVER_PLUGINS "")
if(WM_BUILD_CERES_BACKEND)
  find_package(Ceres 2.1 REQUIRED)
  set(WM_EXPECTED_SOLVER_PLUGINS "ceres")
endif()
# Plugins go where the executables look for them: <bin>/../lib/wiremesh/plugins,
# the same relative place in the build tree and in the install tree.
set(WM_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/lib/wiremesh/plugins)

# One target per package; each depends only on packages before it
# (docs/architecture.md; tests/architecture checks the includes).
add_subdirectory(src/core)
add_subdirectory(src/io)
add_subdirectory(src/spatial)
add_subdirectory(src/design)
add_subdirectory(src/document)
add_subdirectory(src/solvers)
add_subdirectory(src/analysis)
add_subdirectory(src/fabrication)
add_subdirectory(src/operations)
if(WM_BUILD_GUI)
  add_subdirectory(src/report)
  add_subdirectory(src/ui)
endif()
add_subdirectory(plugins)
add_subdirectory(apps)
if(WM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(WM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(WM_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

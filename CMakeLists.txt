cmake_minimum_required(VERSION 3.16)
# The version's one home is lib3dsc.h (LIB3DSC_VERSION_MAJOR/MINOR/PATCH);
# pyproject.toml reads it there too, and the test version:sources checks them.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/lib3dsc/include/lib3dsc/lib3dsc.h" lib3dsc_version_defines
  REGEX "^#define LIB3DSC_VERSION_(MAJOR|MINOR|PATCH) [0-9]+$")
set(lib3dsc_version "")
foreach(part MAJOR MINOR PATCH)
  string(REGEX MATCH "LIB3DSC_VERSION_${part} ([0-9]+)" found "${lib3dsc_version_defines}")
  if(NOT found)
    message(FATAL_ERROR "lib3dsc.h defines no LIB3DSC_VERSION_${part}")
  endif()
  list(APPEND lib3dsc_version ${CMAKE_MATCH_1})
endforeach()
string(REPLACE ";" "." lib3dsc_version "${lib3dsc_version}")
project(lib3dsc VERSION ${lib3dsc_version} LANGUAGES C)

include(GNUInstallDirs)
include(CMakeDependentOption)

option(LIB3DSC_BUILD_TOOLS "Build the 3dsc command-line tool" ON)
option(LIB3DSC_BUILD_TESTS "Build the tests (ctest)" ON)
option(LIB3DSC_BUILD_EXAMPLES "Build the examples" ON)
option(LIB3DSC_REQUIRE_PEERS "Fail when lib3ds or assimp (peer test readers) are missing" OFF)
option(LIB3DSC_BUILD_CXX "Build and install the C++17 scene layer lib3dsc::cxx (on with any adapter)" OFF)
option(LIB3DSC_BUILD_GLTF "Build the glTF export and import (lib3dsc::gltf, 3dsc-gltf; import needs tinygltf) with the scene layer" ON)
option(LIB3DSC_BUILD_VTK "Build vtk3DSReader against the system VTK 9" OFF)
option(LIB3DSC_BUILD_PARAVIEW "Build the ParaView 5.11 plugin" OFF)
option(LIB3DSC_BUILD_OPENMESH "Build the OpenMesh IO module" OFF)
option(LIB3DSC_BUILD_MESHLAB "Build the MeshLab 2020.09 IO plugin" OFF)
option(LIB3DSC_BUILD_FUZZ "Build the libFuzzer targets (clang)" OFF)
option(LIB3DSC_BUILD_OBJ "Build the Wavefront OBJ importer lib3dsc::obj and 3dsc-obj (with the scene layer; needs tinyobjloader)" ON)
option(LIB3DSC_BUILD_PYTHON "Build the Python module lib3dsc (nanobind) and its tests" OFF)
option(LIB3DSC_REQUIRE_BLENDER "Fail when Blender is missing for the add-on's tests (with LIB3DSC_BUILD_PYTHON)" OFF)
option(LIB3DSC_BUILD_BENCH "Build the benchmark generator and peer harnesses" OFF)
option(LIB3DSC_WITH_STDIO "Include the FILE*/path helpers (hosted builds)" ON)
option(LIB3DSC_WERROR "Treat warnings as errors in the core" ON)
# Build-time profile of the core (lib3dsc/include/lib3dsc/config.h): what the decoder decodes.
set(LIB3DSC_PROFILE full CACHE STRING "What the core decodes: full (every chunk) or geometry (meshes only)")
set_property(CACHE LIB3DSC_PROFILE PROPERTY STRINGS full geometry)
option(LIB3DSC_NAMES "Chunk names and message texts in the core" ON)
if(NOT LIB3DSC_PROFILE MATCHES "^(full|geometry)$")
  message(FATAL_ERROR "LIB3DSC_PROFILE is full or geometry, not ${LIB3DSC_PROFILE}")
endif()
# The desktop tools and the adapters read every chunk and print names.
if(NOT LIB3DSC_PROFILE STREQUAL "full" OR NOT LIB3DSC_NAMES)
  foreach(opt LIB3DSC_BUILD_TOOLS LIB3DSC_BUILD_CXX LIB3DSC_BUILD_VTK LIB3DSC_BUILD_PARAVIEW LIB3DSC_BUILD_OPENMESH
              LIB3DSC_BUILD_MESHLAB LIB3DSC_BUILD_PYTHON LIB3DSC_BUILD_BENCH)
    if(${opt})
      message(FATAL_ERROR "${opt} needs the full profile with names (LIB3DSC_PROFILE=full, LIB3DSC_NAMES=ON); "
                          "configure a build of the core alone with -D${opt}=OFF")
    endif()
  endforeach()
endif()

if(LIB3DSC_BUILD_TESTS)
  include(CTest)
elseif(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  enable_testing()  # the firmware's budgets and its runs under QEMU (examples/firmware)
endif()
# The peer readers (lib3ds, assimp) and the list of tests not registered.
if(LIB3DSC_BUILD_TESTS OR LIB3DSC_BUILD_BENCH)
  include(cmake/lib3dscTests.cmake)
endif()

add_subdirectory(lib3dsc)
# 3dsc before the adapters: their tests are registered only where it is a target.
if(LIB3DSC_BUILD_TOOLS)
  add_subdirectory(tools/3dsc)
endif()

# C++ adapters: the scene layer they share (lib3dsc::cxx), then the VTK reader.
if(LIB3DSC_BUILD_CXX OR LIB3DSC_BUILD_VTK OR LIB3DSC_BUILD_PARAVIEW OR LIB3DSC_BUILD_OPENMESH
   OR LIB3DSC_BUILD_MESHLAB OR LIB3DSC_BUILD_PYTHON)
  if(NOT TARGET lib3dsc_cxx)
    add_subdirectory(scene)
  endif()
endif()
if(LIB3DSC_BUILD_VTK)
  add_subdirectory(vtk_common)  # what the VTK adapters share, linked into each
  add_subdirectory(vtk_reader)
  add_subdirectory(vtk_importer)
  add_subdirectory(vtk_writer)
endif()
# ParaView plugin: its own folder, as it finds ParaView's own VTK.
if(LIB3DSC_BUILD_PARAVIEW)
  add_subdirectory(paraview)
endif()

if(LIB3DSC_BUILD_OPENMESH)
  add_subdirectory(openmesh_io)
endif()

if(LIB3DSC_BUILD_MESHLAB)
  add_subdirectory(meshlab_io)
endif()

if(LIB3DSC_BUILD_PYTHON)
  add_subdirectory(python)
  if(LIB3DSC_BUILD_TESTS AND BUILD_TESTING)
    add_subdirectory(blender)   # the add-on's tests, on the package laid out above
  endif()
endif()

if(LIB3DSC_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# write_scene is a hosted program (stdio); bare-metal builds have only the firmware example.
if(LIB3DSC_BUILD_EXAMPLES AND NOT CMAKE_SYSTEM_NAME STREQUAL "Generic")
  add_subdirectory(examples)
endif()

if(LIB3DSC_BUILD_TESTS AND BUILD_TESTING)
  add_subdirectory(tests)
  # Facts with one home and copies elsewhere: the copies must agree with it.
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  add_test(NAME version:sources
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_version.py
            ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION})
  add_test(NAME bench:readme_figures
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/report.py --check-readmes)
endif()

# glTF export (lib3dsc::gltf, 3dsc-gltf): on the scene layer only, so built whenever
# it is; after tests/, whose peer readers (assimp) its tests use.
if(TARGET lib3dsc_cxx AND LIB3DSC_BUILD_GLTF)
  add_subdirectory(gltf)
endif()
# OBJ import (lib3dsc::obj, 3dsc-obj): on the scene layer and tinyobjloader; after tests/, as gltf.
if(TARGET lib3dsc_cxx AND LIB3DSC_BUILD_OBJ)
  add_subdirectory(obj)
endif()
# The programs 3dsc convert runs: after the glTF exporter and the VTK reader they are built on.
if(TARGET lib3dsc_cxx)
  add_subdirectory(tools/convert)
endif()

# Hardening: the fuzz target's replay tests (any compiler) and libFuzzer
# build, and the firmware example (host test, or the Cortex-M image).
if((LIB3DSC_BUILD_TESTS AND BUILD_TESTING) OR LIB3DSC_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(CMAKE_SYSTEM_NAME STREQUAL "Generic" OR (LIB3DSC_BUILD_TESTS AND BUILD_TESTING))
  add_subdirectory(examples/firmware)
endif()

if(COMMAND lib3dsc_report_skipped_tests)
  lib3dsc_report_skipped_tests()
endif()

cmake_minimum_required(VERSION 3.16)
project(lib3dsc VERSION 0.1.0 LANGUAGES C)

include(GNUInstallDirs)
include(CMakeDependentOption)

option(LIB3DSC_BUILD_TOOLS "Build the 3dsc command-line tool" ON)
option(LIB3DSC_BUILD_TESTS "Build the tests (ctest)" ON)
option(LIB3DSC_BUILD_EXAMPLES "Build the examples" ON)
option(LIB3DSC_REQUIRE_PEERS "Fail when lib3ds or assimp (peer test readers) are missing" OFF)
option(LIB3DSC_BUILD_CXX "Build and install the C++17 scene layer lib3dsc::cxx (on with any adapter)" OFF)
option(LIB3DSC_BUILD_VTK "Build vtk3DSReader against the system VTK 9" OFF)
option(LIB3DSC_BUILD_PARAVIEW "Build the ParaView 5.11 plugin" OFF)
option(LIB3DSC_BUILD_OPENMESH "Build the OpenMesh IO module" OFF)
option(LIB3DSC_BUILD_MESHLAB "Build the MeshLab 2020.09 IO plugin" OFF)
option(LIB3DSC_BUILD_FUZZ "Build the libFuzzer targets (clang)" OFF)
option(LIB3DSC_BUILD_PYTHON "Build the Python module lib3dsc (nanobind) and its tests" OFF)
option(LIB3DSC_REQUIRE_BLENDER "Fail when Blender is missing for the add-on's tests (with LIB3DSC_BUILD_PYTHON)" OFF)
option(LIB3DSC_BUILD_BENCH "Build the benchmark generator and peer harnesses" OFF)
option(LIB3DSC_WITH_STDIO "Include the FILE*/path helpers (hosted builds)" ON)
option(LIB3DSC_WERROR "Treat warnings as errors in the core" ON)

if(LIB3DSC_BUILD_TESTS)
  include(CTest)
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
  add_subdirectory(vtk_reader)
  add_subdirectory(vtk_importer)  # links vtk_reader's module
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
endif()

# glTF export (lib3dsc::gltf, 3dsc-gltf): on the scene layer only, so built whenever
# it is; after tests/, whose peer readers (assimp) its tests use.
if(TARGET lib3dsc_cxx)
  add_subdirectory(gltf)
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

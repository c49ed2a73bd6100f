# Benchmark: the .3ds generator, the peer harnesses and a smoke test.
# The peers (lib3ds 1.3, assimp) are linked into these executables only,
# never into lib3dsc.  bench/run.sh drives the measurements.

# (found by cmake/lib3dscTests.cmake)
if(NOT LIB3DSC_HAVE_PEERS)
  message(FATAL_ERROR "LIB3DSC_BUILD_BENCH needs lib3ds 1.3 and assimp "
                      "(Debian: scripts/deps.sh bench)")
endif()

set(LIB3DSC_BENCH_WARNINGS "")
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  set(LIB3DSC_BENCH_WARNINGS -Wall -Wextra)
endif()

function(lib3dsc_bench_exe name)
  add_executable(${name} ${name}.c)
  set_target_properties(${name} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
  target_compile_options(${name} PRIVATE ${LIB3DSC_BENCH_WARNINGS})
endfunction()

lib3dsc_bench_exe(gen3ds)
# writes through the core's writer
target_link_libraries(gen3ds PRIVATE lib3dsc::core)
find_library(LIB3DSC_LIBM m)
if(LIB3DSC_LIBM)
  target_link_libraries(gen3ds PRIVATE ${LIB3DSC_LIBM})
endif()

lib3dsc_bench_exe(bench_readsum)
# read(), open(): POSIX, not C99
target_compile_definitions(bench_readsum PRIVATE _POSIX_C_SOURCE=200809L)

# The memory half of a reader's floor: fresh pages written on every core.
lib3dsc_bench_exe(touch_floor)
target_compile_definitions(touch_floor PRIVATE _POSIX_C_SOURCE=200809L)
find_package(Threads REQUIRED)
target_link_libraries(touch_floor PRIVATE Threads::Threads)

lib3dsc_bench_exe(bench_lib3ds)
target_link_libraries(bench_lib3ds PRIVATE lib3dsc::peer_lib3ds)

lib3dsc_bench_exe(bench_assimp)
target_link_libraries(bench_assimp PRIVATE lib3dsc::peer_assimp)
# the glTF import bench's peer: assimp's 3DS exporter (bench/gltf_import.sh)
lib3dsc_bench_exe(bench_assimp_export)
target_link_libraries(bench_assimp_export PRIVATE lib3dsc::peer_assimp)

# OpenMesh reading the same geometry as .3ds (lib3dsc's module), binary PLY
# and OM (OpenMesh's readers), when the module is built.
if(TARGET lib3dsc::openmesh)
  enable_language(CXX)
  add_executable(bench_openmesh bench_openmesh.cc)
  target_link_libraries(bench_openmesh PRIVATE lib3dsc::openmesh OpenMeshCore)
  set_target_properties(bench_openmesh PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # -Wno-maybe-uninitialized: OpenMesh's default VectorT, see openmesh_io/tests
    target_compile_options(bench_openmesh PRIVATE -Wall -Wextra -Werror -Wno-maybe-uninitialized)
  endif()
endif()

# The scene layer's keyframer placement: read as stored (meshes streamed)
# against read, kept and placed at two frames.
if(TARGET lib3dsc::cxx)
  enable_language(CXX)
  add_executable(bench_placement bench_placement.cc)
  target_link_libraries(bench_placement PRIVATE lib3dsc::cxx)
  set_target_properties(bench_placement PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
  target_compile_options(bench_placement PRIVATE ${LIB3DSC_CXX_WARNINGS})
  # The smoothing-group normals alone, ns per face (smooth, faceted, a file's meshes).
  add_executable(bench_normals bench_normals.cc)
  target_link_libraries(bench_normals PRIVATE lib3dsc::cxx)
  set_target_properties(bench_normals PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
  target_compile_options(bench_normals PRIVATE ${LIB3DSC_CXX_WARNINGS})
  # Ranks that read only their share: the index pass, the plan, read_objects.
  add_executable(bench_index bench_index.cc)
  target_link_libraries(bench_index PRIVATE lib3dsc::cxx)
  set_target_properties(bench_index PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
  target_compile_options(bench_index PRIVATE ${LIB3DSC_CXX_WARNINGS})
  # write_scene from memory, against `3dsc copy` (bench/write_scene.sh).
  add_executable(bench_write_scene bench_write_scene.cc)
  target_link_libraries(bench_write_scene PRIVATE lib3dsc::cxx)
  set_target_properties(bench_write_scene PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
  target_compile_options(bench_write_scene PRIVATE ${LIB3DSC_CXX_WARNINGS})
endif()

# Smoke test: a small generated file, and every reader agrees with the
# generator's counts and bounding box.
find_package(Python3 COMPONENTS Interpreter)
if(TARGET 3dsc AND NOT Python3_Interpreter_FOUND)
  lib3dsc_test_skipped(bench:smoke "no Python 3 interpreter found")
elseif(TARGET 3dsc)
  add_test(NAME bench:smoke
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_counts.py
            --gen3ds $<TARGET_FILE:gen3ds>
            --3dsc $<TARGET_FILE:3dsc>
            --lib3ds $<TARGET_FILE:bench_lib3ds>
            --assimp $<TARGET_FILE:bench_assimp>
            --readsum $<TARGET_FILE:bench_readsum>
            --workdir ${CMAKE_CURRENT_BINARY_DIR}/smoke
            --objects 3)
  lib3dsc_python_tests(bench:smoke)
endif()

# The real profile: deterministic, counted, and shaped like the corpus
# (bench/shape.py reads through the Python package).
if(TARGET 3dsc AND TARGET lib3dsc_python)
  add_test(NAME bench:gen_real
    COMMAND ${LIB3DSC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_gen_real.py
            --gen3ds $<TARGET_FILE:gen3ds> --3dsc $<TARGET_FILE:3dsc>
            --workdir ${CMAKE_CURRENT_BINARY_DIR}/gen_real)
  set_tests_properties(bench:gen_real PROPERTIES ENVIRONMENT
    "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${CMAKE_BINARY_DIR}/python")
  lib3dsc_python_tests(bench:gen_real)
elseif(TARGET 3dsc)
  lib3dsc_test_skipped(bench:gen_real "the Python package is not built (LIB3DSC_BUILD_PYTHON)")
endif()

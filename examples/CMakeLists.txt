# Examples: programs a user can read first.  write_scene writes a scene from
# scratch to a pipe; its output is checked with lib3ds and assimp in tests/.
add_executable(write_scene write_scene.c)
target_link_libraries(write_scene PRIVATE lib3dsc::core)
set_target_properties(write_scene PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(write_scene PRIVATE -pedantic -Wall -Wextra -Wconversion -Werror)
endif()

# ---- OpenMesh: openmesh_decimate reads a .3ds, simplifies it with OpenMesh's
# quadric decimater and writes a .3ds (its test is in openmesh_io/tests).
if(LIB3DSC_BUILD_OPENMESH)
  enable_language(CXX)
  add_executable(openmesh_decimate openmesh_decimate.cc)
  target_link_libraries(openmesh_decimate PRIVATE lib3dsc::openmesh OpenMeshTools OpenMeshCore)
  set_target_properties(openmesh_decimate PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  # gcc 12 at -O2 reports OpenMesh's own default-constructed vectors.
  target_compile_options(openmesh_decimate PRIVATE ${LIB3DSC_CXX_WARNINGS}
    $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endif()

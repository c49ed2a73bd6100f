# The glTF export's tests: unit checks of real values (test_gltf), and every
# data file's export through Khronos' validator (npm gltf-validator, pinned in
# package-lock.json, installed by scripts/test.sh into build/npm) and read back
# by assimp (test-only peer).
add_executable(test_gltf test_gltf.cpp)
target_include_directories(test_gltf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)
target_link_libraries(test_gltf PRIVATE lib3dsc::gltf lib3dsc_test_support)
target_compile_options(test_gltf PRIVATE ${LIB3DSC_CXX_WARNINGS} $<$<CXX_COMPILER_ID:GNU,Clang>:-pedantic>)
add_test(NAME gltf:unit COMMAND test_gltf ${PROJECT_SOURCE_DIR}/data)
set_tests_properties(gltf:unit PROPERTIES LABELS adapter)

if(NOT LIB3DSC_HAVE_PEERS)
  lib3dsc_peer_missing(gltf:export "${LIB3DSC_PEERS_WHAT}")
else()
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  add_executable(probe_gltf_assimp probe_gltf_assimp.c)
  target_link_libraries(probe_gltf_assimp PRIVATE lib3dsc::peer_assimp)
  # node and the validator's node_modules: scripts/test.sh runs `npm ci` into build/npm.
  set(LIB3DSC_GLTF_NODE_MODULES "${PROJECT_SOURCE_DIR}/build/npm/node_modules" CACHE PATH
      "node_modules holding gltf-validator (scripts/test.sh installs it there)")
  find_program(LIB3DSC_NODE NAMES node nodejs)
  add_test(NAME gltf:export COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_gltf.py
           --data ${PROJECT_SOURCE_DIR}/data --work ${CMAKE_CURRENT_BINARY_DIR}/work
           --gltf $<TARGET_FILE:3dsc-gltf> --dsc $<TARGET_FILE:3dsc> --facts $<TARGET_FILE:test_gltf>
           --probe $<TARGET_FILE:probe_gltf_assimp> --node ${LIB3DSC_NODE}
           --validate ${CMAKE_CURRENT_SOURCE_DIR}/validate.js --node-modules ${LIB3DSC_GLTF_NODE_MODULES})
  set_tests_properties(gltf:export PROPERTIES LABELS peer)
  lib3dsc_python_tests(gltf:export)
endif()

# The import (gltf:import:*): 3ds -> glb -> 3ds over the data files, hand-made
# glTF edge cases (read back by lib3ds and assimp where they are), smoothing groups.
add_executable(test_gltf_import test_gltf_import.cpp)
target_link_libraries(test_gltf_import PRIVATE lib3dsc::gltf lib3dsc_test_support)
target_compile_options(test_gltf_import PRIVATE ${LIB3DSC_CXX_WARNINGS} $<$<CXX_COMPILER_ID:GNU,Clang>:-pedantic>)
add_test(NAME gltf:import:roundtrip COMMAND test_gltf_import roundtrip ${PROJECT_SOURCE_DIR}/data
         ${CMAKE_CURRENT_BINARY_DIR}/import-roundtrip)
set_tests_properties(gltf:import:roundtrip PROPERTIES LABELS adapter)
add_test(NAME gltf:import:smoothing COMMAND test_gltf_import smoothing ${CMAKE_CURRENT_BINARY_DIR}/import-smoothing)
set_tests_properties(gltf:import:smoothing PROPERTIES LABELS adapter)
# The edge cases' written files are also read by lib3ds 1.3 and assimp (test-only peers).
if(LIB3DSC_HAVE_PEERS)
  add_test(NAME gltf:import:edge COMMAND test_gltf_import edge ${CMAKE_CURRENT_BINARY_DIR}/import-edge
           $<TARGET_FILE:3dsc-gltf> $<TARGET_FILE:probe_lib3ds> $<TARGET_FILE:probe_assimp>)
else()
  add_test(NAME gltf:import:edge COMMAND test_gltf_import edge ${CMAKE_CURRENT_BINARY_DIR}/import-edge
           $<TARGET_FILE:3dsc-gltf>)
  lib3dsc_peer_missing(gltf:import:peers "${LIB3DSC_PEERS_WHAT}")
endif()
set_tests_properties(gltf:import:edge PROPERTIES LABELS adapter)
# A glTF file from an independent writer: Blender's own exporter, on a scene its
# script builds; Blender's world-space triangles are the oracle.  Not labelled
# adapter (no valgrind over Blender).
find_program(LIB3DSC_BLENDER blender)
if(LIB3DSC_BLENDER)
  add_test(NAME gltf:import:blender COMMAND test_gltf_import blender ${LIB3DSC_BLENDER}
           ${CMAKE_CURRENT_SOURCE_DIR}/blender_scene.py ${CMAKE_CURRENT_BINARY_DIR}/import-blender
           $<$<BOOL:${LIB3DSC_HAVE_PEERS}>:$<TARGET_FILE:probe_lib3ds>>
           $<$<BOOL:${LIB3DSC_HAVE_PEERS}>:$<TARGET_FILE:probe_assimp>>)
  set_tests_properties(gltf:import:blender PROPERTIES LABELS peer)
else()
  lib3dsc_test_skipped(gltf:import:blender "Blender not found (scripts/deps.sh blender)")
endif()

# The glTF export's tests: unit checks of real values (test_gltf), and every
# data file's export through Khronos' validator and three.js's GLTFLoader (npm
# gltf-validator and three, pinned in package-lock.json, installed by
# scripts/test.sh into build/npm) and read back by assimp (test-only peer).
add_executable(test_gltf test_gltf.cpp)
target_include_directories(test_gltf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)
target_link_libraries(test_gltf PRIVATE lib3dsc::gltf lib3dsc_test_support)
target_compile_options(test_gltf PRIVATE ${LIB3DSC_CXX_WARNINGS} $<$<CXX_COMPILER_ID:GNU,Clang>:-pedantic>)
add_test(NAME gltf:unit COMMAND test_gltf ${PROJECT_SOURCE_DIR}/data)
set_tests_properties(gltf:unit PROPERTIES LABELS adapter)

# Import: cameras, lights and animation, on glTF files the test writes.
add_executable(test_gltf_import_anim test_gltf_import_anim.cpp)
target_include_directories(test_gltf_import_anim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)
target_link_libraries(test_gltf_import_anim PRIVATE lib3dsc::gltf TinyGLTF::TinyGLTF lib3dsc_test_support)
target_compile_options(test_gltf_import_anim PRIVATE ${LIB3DSC_CXX_WARNINGS} $<$<CXX_COMPILER_ID:GNU,Clang>:-pedantic>)
foreach(part tracks views)
  add_test(NAME gltf:import:anim:${part} COMMAND test_gltf_import_anim ${part} ${CMAKE_CURRENT_BINARY_DIR}/import_anim)
  set_tests_properties(gltf:import:anim:${part} PROPERTIES LABELS adapter)
endforeach()
add_test(NAME gltf:import:anim:roundtrip COMMAND test_gltf_import_anim roundtrip ${CMAKE_CURRENT_BINARY_DIR}/import_anim
         ${PROJECT_SOURCE_DIR}/data)
set_tests_properties(gltf:import:anim:roundtrip PROPERTIES LABELS adapter)

# node and the test-only node_modules (gltf-validator, three): scripts/test.sh runs
# `npm ci` into build/npm.
set(LIB3DSC_GLTF_NODE_MODULES "${PROJECT_SOURCE_DIR}/build/npm/node_modules" CACHE PATH
    "node_modules holding gltf-validator and three (scripts/test.sh installs them there)")
find_program(LIB3DSC_NODE NAMES node nodejs)
find_package(Python3 COMPONENTS Interpreter REQUIRED)

if(NOT LIB3DSC_HAVE_PEERS)
  lib3dsc_peer_missing(gltf:export "${LIB3DSC_PEERS_WHAT}")
else()
  add_executable(probe_gltf_assimp probe_gltf_assimp.c)
  target_link_libraries(probe_gltf_assimp PRIVATE lib3dsc::peer_assimp)
  add_test(NAME gltf:export COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_gltf.py
           --data ${PROJECT_SOURCE_DIR}/data --work ${CMAKE_CURRENT_BINARY_DIR}/work
           --gltf $<TARGET_FILE:3dsc-gltf> --dsc $<TARGET_FILE:3dsc> --facts $<TARGET_FILE:test_gltf>
           --probe $<TARGET_FILE:probe_gltf_assimp> --three ${CMAKE_CURRENT_SOURCE_DIR}/probe_gltf_three.mjs
           --node ${LIB3DSC_NODE}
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

# The glTF import's independent inputs and oracles (README.md here): glTF files
# Blender wrote (data/gltf) with Blender's evaluation, checked against three.js's
# (gltf:oracles); three.js's TDSLoader against `3dsc info` (gltf:tds_probe); the
# inputs re-made by Blender, the big mesh made only then (gltf:blender_inputs).
# numpy: the Python of the Python package's tests (build/venv by default).
if(DEFINED LIB3DSC_PYTHON)
  set(gltf_numpy_python "${LIB3DSC_PYTHON}")
else()
  set(gltf_numpy_python "${PROJECT_SOURCE_DIR}/build/venv/bin/python")
endif()
set(gltf_three --node ${LIB3DSC_NODE} --node-modules ${LIB3DSC_GLTF_NODE_MODULES})
if(NOT LIB3DSC_NODE)
  lib3dsc_test_skipped(gltf:tds_probe "node not found")
  lib3dsc_test_skipped(gltf:oracles "node not found")
else()
  add_test(NAME gltf:tds_probe COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_tds_probe.py
           --data ${PROJECT_SOURCE_DIR}/data --dsc $<TARGET_FILE:3dsc> --probe ${CMAKE_CURRENT_SOURCE_DIR}/tds_probe.mjs
           ${gltf_three})
  if(EXISTS "${gltf_numpy_python}")
    add_test(NAME gltf:oracles COMMAND ${gltf_numpy_python} ${CMAKE_CURRENT_SOURCE_DIR}/check_oracles.py
             --dir ${PROJECT_SOURCE_DIR}/data/gltf --script ${CMAKE_CURRENT_SOURCE_DIR}/gltf_frames.mjs ${gltf_three})
    find_program(LIB3DSC_BLENDER blender)
    if(LIB3DSC_BLENDER)
      add_test(NAME gltf:blender_inputs COMMAND ${gltf_numpy_python} ${CMAKE_CURRENT_SOURCE_DIR}/check_blender_inputs.py
               --blender ${LIB3DSC_BLENDER} --data ${PROJECT_SOURCE_DIR}/data/gltf
               --work ${CMAKE_CURRENT_BINARY_DIR}/blender_inputs --python ${gltf_numpy_python}
               --script ${CMAKE_CURRENT_SOURCE_DIR}/gltf_frames.mjs ${gltf_three})
      set_tests_properties(gltf:blender_inputs PROPERTIES TIMEOUT 120)
      lib3dsc_python_tests(gltf:blender_inputs)
      # The conversion measured: every Blender-written input through 3dsc-gltf, the
      # output read by our reader (the Python package), lib3ds, assimp and TDSLoader,
      # drawn at every frame against three.js's evaluation of the glTF.
      if(TARGET lib3dsc_python AND LIB3DSC_HAVE_PEERS)
        add_test(NAME gltf:import COMMAND ${gltf_numpy_python} ${CMAKE_CURRENT_SOURCE_DIR}/check_import.py
                 --importer $<TARGET_FILE:3dsc-gltf> --data ${PROJECT_SOURCE_DIR}/data/gltf
                 --input ${CMAKE_CURRENT_BINARY_DIR}/blender_inputs/bigmesh.glb --work ${CMAKE_CURRENT_BINARY_DIR}/import
                 --frames ${CMAKE_CURRENT_SOURCE_DIR}/gltf_frames.mjs --tds-probe ${CMAKE_CURRENT_SOURCE_DIR}/tds_probe.mjs
                 --probe-lib3ds $<TARGET_FILE:probe_lib3ds> --probe-assimp $<TARGET_FILE:probe_assimp> ${gltf_three})
        set_tests_properties(gltf:import PROPERTIES DEPENDS gltf:blender_inputs TIMEOUT 300
          ENVIRONMENT_MODIFICATION "PYTHONPATH=path_list_append:${CMAKE_BINARY_DIR}/python")
        lib3dsc_python_tests(gltf:import)
      else()
        lib3dsc_test_skipped(gltf:import "needs the Python package (LIB3DSC_BUILD_PYTHON) and the peers")
      endif()
    else()
      lib3dsc_test_skipped(gltf:blender_inputs "Blender not found (Debian: scripts/deps.sh blender)")
    endif()
    lib3dsc_python_tests(gltf:oracles)
  else()
    lib3dsc_test_skipped(gltf:oracles "no Python with numpy at ${gltf_numpy_python}")
  endif()
  lib3dsc_python_tests(gltf:tds_probe)
endif()

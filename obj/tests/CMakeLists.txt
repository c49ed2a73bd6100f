# The OBJ importer's tests (test_obj.cpp): imports of OBJ/MTL files the test
# writes, checked on the .3ds read back; the peers' triangle counts; the
# tools' exit codes and `3dsc convert`'s routing.
add_executable(test_obj test_obj.cpp)
target_link_libraries(test_obj PRIVATE lib3dsc::obj lib3dsc_test_support)
target_compile_options(test_obj PRIVATE ${LIB3DSC_CXX_WARNINGS} $<$<CXX_COMPILER_ID:GNU,Clang>:-pedantic>)
set(obj_work ${CMAKE_CURRENT_BINARY_DIR}/work)
add_test(NAME obj:import COMMAND test_obj import ${obj_work}/import)
set_tests_properties(obj:import PROPERTIES LABELS adapter)

if(NOT LIB3DSC_HAVE_PEERS)
  lib3dsc_peer_missing(obj:peers "${LIB3DSC_PEERS_WHAT}")
else()
  add_test(NAME obj:peers COMMAND test_obj peers ${obj_work}/peers
           $<TARGET_FILE:probe_lib3ds> $<TARGET_FILE:probe_assimp>)
  set_tests_properties(obj:peers PROPERTIES LABELS peer)
endif()

# 3dsc-obj is defined later (tools/convert); 3dsc before the adapters.
if(TARGET 3dsc)
  # --gltf: 3dsc-gltf (tools/convert, with lib3dsc::gltf) is beside 3dsc to route .glb to.
  add_test(NAME obj:cli COMMAND test_obj cli ${obj_work}/cli $<TARGET_FILE:3dsc-obj> $<TARGET_FILE:3dsc>
           $<$<TARGET_EXISTS:lib3dsc_gltf>:--gltf>)
  set_tests_properties(obj:cli PROPERTIES LABELS tool)
  if(LIB3DSC_BUILD_VTK)
    add_test(NAME obj:convert_vtk COMMAND test_obj vtk ${obj_work}/vtk $<TARGET_FILE:3dsc>)
    set_tests_properties(obj:convert_vtk PROPERTIES LABELS tool)
  endif()
endif()

# Blender's own OBJ exporter as an independent writer of the input (blender_obj.py).
find_program(LIB3DSC_BLENDER blender)
if(LIB3DSC_BLENDER)
  add_test(NAME obj:blender COMMAND test_obj blender ${obj_work}/blender ${LIB3DSC_BLENDER}
           ${CMAKE_CURRENT_SOURCE_DIR}/blender_obj.py)
  set_tests_properties(obj:blender PROPERTIES TIMEOUT 120 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
elseif(LIB3DSC_REQUIRE_BLENDER)
  message(FATAL_ERROR "obj:blender: Blender not found (LIB3DSC_REQUIRE_BLENDER is ON; Debian: scripts/deps.sh blender)")
else()
  lib3dsc_test_skipped(obj:blender "Blender not found")
endif()

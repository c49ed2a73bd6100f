# Debian's meshlabserver from private plugin trees (check_meshlab.py), under a
# private Xvfb: meshlabserver needs an X server even to convert.  Main build
# only: MeshLab is not built with sanitizers, and valgrind would only watch
# the Python driver, so these carry no `adapter` label.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(LIB3DSC_MESHLABSERVER meshlabserver REQUIRED)
find_program(LIB3DSC_XVFB Xvfb REQUIRED)

# A test program that loads the built plugin: MeshLab's headers and library.
function(ml_test_program name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE lib3dsc::cxx lib3dsc_meshlab_sdk lib3dsc_test_support)
  set_target_properties(${name} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
    BUILD_RPATH "${LIB3DSC_MESHLAB_LIBDIR}")
  target_compile_options(${name} PRIVATE ${LIB3DSC_CXX_WARNINGS})
  add_dependencies(${name} lib3dsc_meshlab)
endfunction()

# The plugin loaded as MeshLab loads it, opening into a MeshDocument: layers,
# colours, textures, names, a failed open (no X server needed).
ml_test_program(test_ml_plugin)
add_test(NAME meshlab:plugin COMMAND test_ml_plugin $<TARGET_FILE:lib3dsc_meshlab> ${PROJECT_SOURCE_DIR}/data)
set_tests_properties(meshlab:plugin PROPERTIES TIMEOUT 120 ENVIRONMENT QT_QPA_PLATFORM=offscreen)

# The save as MeshLab calls it (its save parameters), read back by lib3dsc,
# lib3ds 1.3 and assimp (no X server needed).
if(LIB3DSC_HAVE_PEERS)
  ml_test_program(test_ml_save)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/save-work)
  add_test(NAME meshlab:save_peers COMMAND test_ml_save $<TARGET_FILE:lib3dsc_meshlab>
    ${CMAKE_CURRENT_BINARY_DIR}/save-work $<TARGET_FILE:probe_lib3ds> $<TARGET_FILE:probe_assimp>)
  set_tests_properties(meshlab:save_peers PROPERTIES TIMEOUT 120 ENVIRONMENT QT_QPA_PLATFORM=offscreen LABELS peer)
else()
  lib3dsc_peer_missing(meshlab:save_peers "${LIB3DSC_PEERS_WHAT}")
endif()

set(ml_xvfb ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/paraview/tests/with_xvfb.py)
set(ml_args --server ${LIB3DSC_MESHLABSERVER} --plugin $<TARGET_FILE:lib3dsc_meshlab>
  --tool $<TARGET_FILE:3dsc> --data ${PROJECT_SOURCE_DIR}/data --work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(ml_modes convert room stock invalid damaged)
if(LIB3DSC_HAVE_PEERS)
  list(APPEND ml_modes roundtrip)
  list(APPEND ml_args --probe-lib3ds $<TARGET_FILE:probe_lib3ds> --probe-assimp $<TARGET_FILE:probe_assimp>)
else()
  lib3dsc_peer_missing(meshlab:roundtrip "${LIB3DSC_PEERS_WHAT}")
endif()
set(ml_tests "")
foreach(mode ${ml_modes})
  add_test(NAME meshlab:${mode}
    COMMAND ${ml_xvfb} ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_meshlab.py ${mode} ${ml_args})
  list(APPEND ml_tests meshlab:${mode})
endforeach()
# A hang fails (each meshlabserver run also has its own 60 s limit); one X
# server at a time, as the ParaView tests.
set_tests_properties(${ml_tests} PROPERTIES TIMEOUT 600 RESOURCE_LOCK xvfb)

# The install component, staged under DESTDIR.
add_test(NAME meshlab:install
  COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install-work
          -DPLUGIN_DIR=${LIB3DSC_MESHLAB_PLUGIN_DIR}
          -DPLUGIN_FILE=$<TARGET_FILE_NAME:lib3dsc_meshlab> -P ${CMAKE_CURRENT_SOURCE_DIR}/install.cmake)
set_tests_properties(meshlab:install PROPERTIES TIMEOUT 120)

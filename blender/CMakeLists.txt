# The Blender add-on's headless tests, on the package this build lays out in
# ${CMAKE_BINARY_DIR}/python (built for build/venv's Python: Debian's 3.11, the
# one Debian's Blender embeds).  Not labelled `adapter`: no valgrind over Blender.
find_program(LIB3DSC_BLENDER blender)
if(NOT LIB3DSC_BLENDER)
  if(LIB3DSC_REQUIRE_BLENDER)
    message(FATAL_ERROR "Blender not found for the add-on's tests (Debian: scripts/deps.sh blender)")
  endif()
  message(STATUS "Blender not found: no blender:* tests")
  return()
endif()
set(bl ${LIB3DSC_BLENDER} -b --factory-startup --python-exit-code 1 --python)
add_test(NAME blender:import
  COMMAND ${bl} ${CMAKE_CURRENT_SOURCE_DIR}/tests/import_data.py --
          ${PROJECT_SOURCE_DIR}/data ${CMAKE_BINARY_DIR}/python ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(blender:import PROPERTIES TIMEOUT 900 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
# File > Export on a scene built in Blender and on data/ files: read back by
# lib3dsc, File > Import, lib3ds 1.3 and assimp (the probes of tests/peers).
if(LIB3DSC_HAVE_PEERS)
  add_test(NAME blender:export
    COMMAND ${bl} ${CMAKE_CURRENT_SOURCE_DIR}/tests/export_scene.py --
            ${PROJECT_SOURCE_DIR}/data ${CMAKE_BINARY_DIR}/python ${CMAKE_CURRENT_SOURCE_DIR}
            $<TARGET_FILE:probe_lib3ds> $<TARGET_FILE:probe_assimp> ${CMAKE_CURRENT_BINARY_DIR}/export)
  set_tests_properties(blender:export PROPERTIES TIMEOUT 300 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
else()
  lib3dsc_peer_missing(blender:export "${LIB3DSC_PEERS_WHAT}")
endif()
# install.sh into folders of this build (pip builds the package from the tree:
# the package registry or pip's cache), then a Blender with those preferences.
set(user ${CMAKE_CURRENT_BINARY_DIR}/user)
add_test(NAME blender:install
  COMMAND sh -c "rm -rf '${user}' && '${CMAKE_CURRENT_SOURCE_DIR}/install.sh' '${LIB3DSC_BLENDER}' && '${LIB3DSC_BLENDER}' -b --python-exit-code 1 --python '${CMAKE_CURRENT_SOURCE_DIR}/tests/installed.py' -- '${PROJECT_SOURCE_DIR}/data/irrlicht/media/room.3ds' '${user}/scripts'")
set_tests_properties(blender:install PROPERTIES TIMEOUT 1200
  ENVIRONMENT "BLENDER_USER_SCRIPTS=${user}/scripts;BLENDER_USER_CONFIG=${user}/config;PYTHONDONTWRITEBYTECODE=1")
# Workbench needs an OpenGL context: under Xvfb.  blender/picture.png is this render.
find_program(LIB3DSC_XVFB_RUN xvfb-run)
if(LIB3DSC_XVFB_RUN)
  add_test(NAME blender:render
    COMMAND ${LIB3DSC_XVFB_RUN} -a ${bl} ${CMAKE_CURRENT_SOURCE_DIR}/tests/render.py --
            ${CMAKE_BINARY_DIR}/python ${CMAKE_CURRENT_SOURCE_DIR}
            ${PROJECT_SOURCE_DIR}/data/assimp/models/3DS/cube_with_diffuse_texture.3DS
            ${CMAKE_CURRENT_BINARY_DIR}/picture.png)
  set_tests_properties(blender:render PROPERTIES TIMEOUT 300 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
elseif(LIB3DSC_REQUIRE_BLENDER)
  message(FATAL_ERROR "xvfb-run not found for blender:render (Debian: scripts/deps.sh blender)")
endif()

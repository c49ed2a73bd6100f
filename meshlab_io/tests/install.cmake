# cmake -DBUILD=<build dir> -DWORK=<scratch> -DPLUGIN_DIR=<LIB3DSC_MESHLAB_PLUGIN_DIR>
#       -DPLUGIN_FILE=<the plugin's file name> -P install.cmake
# The meshlab install component, staged with DESTDIR (the system folder is
# never touched): exactly the plugin, in the plugin folder, under a name that
# sorts before the stock libio_3ds.so; a plain install into a prefix leaves
# it out (MeshLab would not look there).
file(REMOVE_RECURSE ${WORK})
set(ENV{DESTDIR} ${WORK}/destdir)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --component meshlab
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "cmake --install --component meshlab failed")
endif()
file(GLOB_RECURSE staged RELATIVE ${WORK}/destdir ${WORK}/destdir/*)
set(want "${PLUGIN_DIR}/${PLUGIN_FILE}")
string(REGEX REPLACE "^/" "" want "${want}")
if(NOT staged STREQUAL want)
  message(FATAL_ERROR "the meshlab component installed [${staged}], want [${want}]")
endif()
string(TOLOWER "${PLUGIN_FILE}" lower)
if(NOT PLUGIN_FILE STRLESS "libio_3ds.so" OR NOT lower STRLESS "libio_3ds.so")
  message(FATAL_ERROR "${PLUGIN_FILE} does not sort before libio_3ds.so")
endif()
unset(ENV{DESTDIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET)
file(GLOB_RECURSE plain ${WORK}/prefix/*${PLUGIN_FILE})
if(rc OR plain)
  message(FATAL_ERROR "a plain install failed (${rc}) or holds the plugin: ${plain}")
endif()
message(STATUS "meshlab component: ${want} only; a plain install leaves it out")

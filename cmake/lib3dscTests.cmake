# What the tests of every layer share.  The peer readers the tests and
# benchmarks check our files with (test-only, never linked into lib3dsc):
# lib3ds 1.3 and assimp, found once for the tree.
#   LIB3DSC_HAVE_PEERS                   both found (with LIB3DSC_REQUIRE_PEERS, or an error)
#   lib3dsc::peer_lib3ds, ::peer_assimp  their headers and library, to link
# And how a test that is not registered says so:
#   lib3dsc_test_skipped(<test> <reason>)  listed by lib3dsc_report_skipped_tests()
#                                          at the end of the configure
#   lib3dsc_peer_missing(<test> <what>)    a configure error with LIB3DSC_REQUIRE_PEERS,
#                                          else lib3dsc_test_skipped
# And the scripted tests' shared check tally (tests/support/checking.py):
#   lib3dsc_python_tests(<test>...)        puts tests/support on their PYTHONPATH
include_guard(GLOBAL)

set(LIB3DSC_TEST_SUPPORT_DIR "${CMAKE_CURRENT_LIST_DIR}/../tests/support")
get_filename_component(LIB3DSC_TEST_SUPPORT_DIR "${LIB3DSC_TEST_SUPPORT_DIR}" ABSOLUTE)
# Appended after what ENVIRONMENT or ENVIRONMENT_MODIFICATION already set
# (ParaView's python, the build tree's packages), which come first.
function(lib3dsc_python_tests)
  set_property(TEST ${ARGN} APPEND PROPERTY ENVIRONMENT_MODIFICATION
    "PYTHONPATH=path_list_append:${LIB3DSC_TEST_SUPPORT_DIR}")
endfunction()

function(lib3dsc_test_skipped name reason)
  set_property(GLOBAL APPEND PROPERTY LIB3DSC_SKIPPED_TESTS "${name}: ${reason}")
endfunction()

function(lib3dsc_peer_missing name what)
  if(LIB3DSC_REQUIRE_PEERS)
    message(FATAL_ERROR "${name}: ${what} not found (LIB3DSC_REQUIRE_PEERS is ON; Debian: scripts/deps.sh bench openmesh)")
  endif()
  lib3dsc_test_skipped(${name} "${what} not found")
endfunction()

function(lib3dsc_report_skipped_tests)
  get_property(skipped GLOBAL PROPERTY LIB3DSC_SKIPPED_TESTS)
  list(LENGTH skipped n)
  if(n EQUAL 0)
    message(STATUS "lib3dsc: no test left unregistered for something missing")
  else()
    list(JOIN skipped "\n     " lines)
    message(STATUS "lib3dsc: tests not registered (${n}):\n     ${lines}")
  endif()
endfunction()

find_path(LIB3DSC_PEER_LIB3DS_INCLUDE lib3ds/file.h)
find_library(LIB3DSC_PEER_LIB3DS NAMES 3ds)
find_path(LIB3DSC_PEER_ASSIMP_INCLUDE assimp/cimport.h)
find_library(LIB3DSC_PEER_ASSIMP NAMES assimp)
if(LIB3DSC_PEER_LIB3DS AND LIB3DSC_PEER_LIB3DS_INCLUDE AND LIB3DSC_PEER_ASSIMP AND LIB3DSC_PEER_ASSIMP_INCLUDE)
  set(LIB3DSC_HAVE_PEERS ON)
  foreach(peer LIB3DS ASSIMP)
    string(TOLOWER ${peer} name)
    add_library(lib3dsc::peer_${name} INTERFACE IMPORTED)
    set_target_properties(lib3dsc::peer_${name} PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES "${LIB3DSC_PEER_${peer}_INCLUDE}"
      INTERFACE_LINK_LIBRARIES "${LIB3DSC_PEER_${peer}}")
  endforeach()
elseif(LIB3DSC_REQUIRE_PEERS)
  message(FATAL_ERROR "lib3ds 1.3 and assimp are needed for the peer tests (Debian: scripts/deps.sh bench)")
else()
  set(LIB3DSC_HAVE_PEERS OFF)
endif()
set(LIB3DSC_PEERS_WHAT "lib3ds 1.3 or assimp")

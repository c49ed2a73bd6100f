# Tests of the OpenMesh module.  The reference side reads files with the
# core's C API directly (reference.cc), never with the scene layer.
set(LIB3DSC_DATA ${PROJECT_SOURCE_DIR}/data)
set(om_work ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${om_work})
set(om_test_warnings ${LIB3DSC_OM_WARNINGS})
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # OpenMesh's PropertyT::push_back() copies a default VectorT (uninitialised
  # by design); gcc 12 reports it at -O2 where mesh types are instantiated.
  list(APPEND om_test_warnings -Wno-maybe-uninitialized)
endif()

add_executable(test_om_read test_om_read.cc reference.cc)
target_link_libraries(test_om_read PRIVATE lib3dsc::openmesh lib3dsc::core lib3dsc_testkit)
set_target_properties(test_om_read PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(test_om_read PRIVATE ${om_test_warnings})

# Every well-formed .3ds in data/, into a TriMesh and a PolyMesh.
file(GLOB_RECURSE om_files RELATIVE ${LIB3DSC_DATA} ${LIB3DSC_DATA}/*.3ds ${LIB3DSC_DATA}/*.3DS)
list(FILTER om_files EXCLUDE REGEX "^invalid/")
list(SORT om_files)
foreach(f ${om_files})
  add_test(NAME om:read:${f} COMMAND test_om_read file ${LIB3DSC_DATA}/${f} ${om_work})
endforeach()

# Every file the core rejects: false with the core's message, then a good read.
file(GLOB_RECURSE om_bad RELATIVE ${LIB3DSC_DATA} ${LIB3DSC_DATA}/invalid/*.3ds ${LIB3DSC_DATA}/invalid/*.3DS)
list(SORT om_bad)
foreach(f ${om_bad})
  add_test(NAME om:damaged:${f}
    COMMAND test_om_read damaged ${LIB3DSC_DATA}/${f} ${LIB3DSC_DATA}/assimp/models/3DS/test1.3ds ${om_work})
endforeach()

add_test(NAME om:api
  COMMAND test_om_read api ${LIB3DSC_DATA}/assimp/models/3DS/cubes_with_alpha.3DS ${om_work})
# Keyframer placement (instances): drawn counts and bounds of data/expected.jsonl.
add_test(NAME om:placed COMMAND test_om_read placed ${LIB3DSC_DATA} secondreality/VISU/C/CITY.3DS)

# The exporter dialect (lists beside the face array): normals as the original's.
add_test(NAME om:dialect:shield COMMAND test_om_read dialect
  ${LIB3DSC_DATA}/misc-github/PlayeRom_OpenGLFramework-3dsLoader/shield.3DS
  ${LIB3DSC_DATA}/dialects/shield-smoothing-beside.3DS)
add_test(NAME om:dialect:room COMMAND test_om_read dialect
  ${LIB3DSC_DATA}/irrlicht/media/room.3ds ${LIB3DSC_DATA}/dialects/room-lists-beside.3ds)

# Registration: a program that only links lib3dsc::openmesh (Debian's gcc
# links with --as-needed), and one on a static build that calls register_io().
lib3dsc_om_library(lib3dsc_openmesh_static STATIC)
add_library(test_om_link_main OBJECT test_om_link.cc)
target_link_libraries(test_om_link_main PRIVATE OpenMeshCore)
set_target_properties(test_om_link_main PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(test_om_link_main PRIVATE ${om_test_warnings})
foreach(variant shared static)
  add_executable(test_om_link_${variant} $<TARGET_OBJECTS:test_om_link_main>)
  set_target_properties(test_om_link_${variant} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  target_compile_options(test_om_link_${variant} PRIVATE ${om_test_warnings})
  add_test(NAME om:link:${variant}
    COMMAND test_om_link_${variant} ${LIB3DSC_DATA}/assimp/models/3DS/test1.3ds 288 108)
endforeach()
target_sources(test_om_link_shared PRIVATE link_nothing.cc)
target_link_libraries(test_om_link_shared PRIVATE lib3dsc::openmesh OpenMeshCore)
target_sources(test_om_link_static PRIVATE link_register.cc)
target_link_libraries(test_om_link_static PRIVATE lib3dsc_openmesh_static)

# The writer: round trips, fans, smoothing, errors; a 150k-vertex grid split
# and reassembled.
add_executable(test_om_write test_om_write.cc reference.cc)
target_link_libraries(test_om_write PRIVATE lib3dsc::openmesh lib3dsc::core lib3dsc_testkit)
set_target_properties(test_om_write PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(test_om_write PRIVATE ${om_test_warnings})
foreach(mode api big)
  file(MAKE_DIRECTORY ${om_work}/write-${mode})
  add_test(NAME om:write:${mode} COMMAND test_om_write ${mode} ${om_work}/write-${mode})
endforeach()
# "adapter": scripts/test.sh runs these again under valgrind (the sanitizer
# builds have no adapters).
set_tests_properties(om:write:api om:write:big PROPERTIES LABELS adapter)

# Written files read by 3dsc, lib3ds 1.3 and assimp (the probes of tests/,
# cmake/lib3dscTests.cmake), and the decimate example on a real file.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
if(LIB3DSC_BUILD_TOOLS AND NOT LIB3DSC_HAVE_PEERS)
  lib3dsc_peer_missing(om:write:peers "${LIB3DSC_PEERS_WHAT}")
  if(LIB3DSC_BUILD_EXAMPLES)
    lib3dsc_peer_missing(om:example:decimate "${LIB3DSC_PEERS_WHAT}")
  endif()
elseif(LIB3DSC_BUILD_TOOLS)
  file(MAKE_DIRECTORY ${om_work}/write-peers)
  add_test(NAME om:write:peers
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_om_write.py peers
            $<TARGET_FILE:test_om_write> $<TARGET_FILE:3dsc> $<TARGET_FILE:probe_lib3ds>
            $<TARGET_FILE:probe_assimp> ${om_work}/write-peers)
  if(LIB3DSC_BUILD_EXAMPLES)
    add_test(NAME om:example:decimate
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_om_write.py decimate
              $<TARGET_FILE:openmesh_decimate> $<TARGET_FILE:3dsc> $<TARGET_FILE:probe_lib3ds>
              ${LIB3DSC_DATA}/irrlicht/media/sphere.3ds ${om_work}/sphere-2000.3ds 2000)
    lib3dsc_python_tests(om:example:decimate)
  endif()
  lib3dsc_python_tests(om:write:peers)
endif()

# Debian's prebuilt OpenMesh-mconvert (a peer reader: OpenMesh's own program)
# with the module preloaded.
find_program(LIB3DSC_OM_MCONVERT OpenMesh-mconvert)
if(LIB3DSC_BUILD_TOOLS AND NOT LIB3DSC_OM_MCONVERT)
  lib3dsc_peer_missing(om:mconvert "OpenMesh-mconvert")
elseif(LIB3DSC_BUILD_TOOLS)
  add_test(NAME om:mconvert
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_mconvert.py
            ${LIB3DSC_OM_MCONVERT} $<TARGET_FILE:lib3dsc_openmesh_module> $<TARGET_FILE:3dsc>
            ${LIB3DSC_DATA} ${om_work}/mconvert)
  lib3dsc_python_tests(om:mconvert)
endif()

# lib3dsc::cxx, the C++17 scene layer the adapters share (built with LIB3DSC_BUILD_CXX or any adapter).
enable_language(CXX)

# By job: the model's queries, the event-to-scene builder, the sources (one
# read loop for paths, streams and buffers), smoothing-group normals, and the
# keyframer (tracks and their splines; the node tree and matrices), placement and the
# posing of cameras and lights;
# reading a share: the seekable file, the index pass, rank assignment, decoding chosen objects;
# the string rule and the texture lookup rule every adapter follows; the AVX2 check;
# writing: the whole scene through the core's writer (write.cpp, the stored forms
# the builder records in forms.cpp) and the write rules (names.cpp).
add_library(lib3dsc_cxx STATIC src/scene.cpp src/builder.cpp src/forms.cpp src/sources.cpp src/normals.cpp
  src/keyframer.cpp src/keyframer_tracks.cpp src/placement.cpp src/posing.cpp
  src/seekable_file.cpp src/index.cpp src/ranks.cpp src/objects.cpp
  src/text.cpp src/texture.cpp src/cpu.cpp src/write.cpp src/names.cpp src/smoothing.cpp)
add_library(lib3dsc::cxx ALIAS lib3dsc_cxx)
target_include_directories(lib3dsc_cxx PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(lib3dsc_cxx PUBLIC lib3dsc::core)
target_compile_features(lib3dsc_cxx PUBLIC cxx_std_17)
# Adapters are shared libraries and Python modules: everything they link must be PIC.
set_target_properties(lib3dsc_cxx PROPERTIES
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF
  POSITION_INDEPENDENT_CODE ON)
set_property(TARGET lib3dsc_core PROPERTY POSITION_INDEPENDENT_CODE ON)

set(LIB3DSC_CXX_WARNINGS "")
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(LIB3DSC_CXX_WARNINGS -Wall -Wextra -Werror)
endif()
# For every C++ target of ours; not -pedantic, which VTK's class macros trip.
set(LIB3DSC_CXX_WARNINGS ${LIB3DSC_CXX_WARNINGS} CACHE INTERNAL "warning flags of our C++ targets")
target_compile_options(lib3dsc_cxx PRIVATE ${LIB3DSC_CXX_WARNINGS} $<$<CXX_COMPILER_ID:GNU,Clang>:-pedantic>)

# ---- install: the component cxx (find_package(lib3dsc COMPONENTS cxx), lib3dsc-cxx.pc) ----
# A public API from 0.1.0 on, versioned with the project.  Static (PIC, so shared
# consumers can link it): its API is C++ structs with std:: members, which grow
# source-compatibly from release to release but would break a shared library's ABI
# each time; the adapters that ship as shared objects carry their own copy.
include(${PROJECT_SOURCE_DIR}/cmake/lib3dscInstall.cmake)
set_target_properties(lib3dsc_cxx PROPERTIES OUTPUT_NAME 3dsc_cxx EXPORT_NAME cxx)
install(TARGETS lib3dsc_cxx EXPORT lib3dscCxxTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
# every public header of the layer (install:consumer:headers compiles each alone)
install(DIRECTORY include/lib3dsc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
lib3dsc_install_component(cxx EXPORT lib3dscCxxTargets)
configure_file(${PROJECT_SOURCE_DIR}/cmake/lib3dsc-cxx.pc.in ${CMAKE_CURRENT_BINARY_DIR}/lib3dsc-cxx.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lib3dsc-cxx.pc DESTINATION ${LIB3DSC_INSTALL_PKGCONFIGDIR})

if(LIB3DSC_BUILD_TESTS AND BUILD_TESTING)
  # lib3dsc_cxx_test(<test> <source> [ARGS...]): tests/<source>.cpp built as
  # <source> on the layer and the test support, registered as cxx:<test>,
  # labelled adapter (scripts/test.sh runs these again under valgrind).
  function(lib3dsc_cxx_test name source)
    add_executable(${source} tests/${source}.cpp)
    target_link_libraries(${source} PRIVATE lib3dsc::cxx lib3dsc_test_support)
    target_compile_options(${source} PRIVATE ${LIB3DSC_CXX_WARNINGS} $<$<CXX_COMPILER_ID:GNU,Clang>:-pedantic>)
    add_test(NAME cxx:${name} COMMAND ${source} ${ARGN})
    set_tests_properties(cxx:${name} PROPERTIES LABELS adapter)
  endfunction()
  set(scene_data "${PROJECT_SOURCE_DIR}/data")
  lib3dsc_cxx_test(scene test_scene ${scene_data})
  lib3dsc_cxx_test(text test_text ${CMAKE_CURRENT_BINARY_DIR})
  lib3dsc_cxx_test(keyframer test_keyframer)
  lib3dsc_cxx_test(placement test_scene_placement ${scene_data})
  # The object index, rank assignment and share decoding against whole reads
  # of every data file, and the bytes the index pass reads of a gen3ds file.
  if(LIB3DSC_BUILD_BENCH)
    lib3dsc_cxx_test(index test_index ${scene_data} ${CMAKE_CURRENT_BINARY_DIR}/index-test $<TARGET_FILE:gen3ds>)
  else()
    lib3dsc_cxx_test(index test_index ${scene_data} ${CMAKE_CURRENT_BINARY_DIR}/index-test)
  endif()
  # The keyframer against lib3ds 1.3's evaluation (the peer probe of tests/peers).
  if(LIB3DSC_HAVE_PEERS)
    lib3dsc_cxx_test(keyframer_lib3ds test_keyframer_peer $<TARGET_FILE:probe_lib3ds_eval> ${scene_data})
    # what lib3ds and assimp read of files write_scene wrote
    lib3dsc_cxx_test(write_peers test_write_peers $<TARGET_FILE:probe_lib3ds> $<TARGET_FILE:probe_assimp>
                     ${scene_data} ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(cxx:keyframer_lib3ds cxx:write_peers PROPERTIES LABELS peer)
  else()
    lib3dsc_peer_missing(cxx:keyframer_lib3ds "${LIB3DSC_PEERS_WHAT}")
    lib3dsc_peer_missing(cxx:write_peers "${LIB3DSC_PEERS_WHAT}")
  endif()
  # The public header compiles with nothing before it.
  add_library(scene_header_alone OBJECT tests/header_alone.cpp)
  target_link_libraries(scene_header_alone PRIVATE lib3dsc::cxx)
  target_compile_options(scene_header_alone PRIVATE ${LIB3DSC_CXX_WARNINGS} $<$<CXX_COMPILER_ID:GNU,Clang>:-pedantic>)
  # write_scene: every data file read, written and read back (bytes too), edits.
  lib3dsc_cxx_test(write test_write ${scene_data} ${CMAKE_CURRENT_SOURCE_DIR}/tests/write_regressions)
  lib3dsc_cxx_test(write_edit test_write_edit ${scene_data})
  # drawn at every keyframer frame: the written scene as the read one, and one key edited
  lib3dsc_cxx_test(write_frames test_write_frames ${scene_data})
endif()

# lib3dsc::cxx, the C++17 scene layer the adapters share (built with LIB3DSC_BUILD_CXX or any adapter).
enable_language(CXX)

# By job: the model's queries, the event-to-scene builder, the sources (one
# read loop for paths, streams and buffers), smoothing-group normals, and the
# keyframer (tracks and their splines; the node tree and matrices), placement and the
# posing of cameras and lights;
# reading a share: the seekable file, the index pass, rank assignment, decoding chosen objects;
# the string rule and the texture lookup rule every adapter follows.
add_library(lib3dsc_cxx STATIC src/scene.cpp src/builder.cpp src/forms.cpp src/sources.cpp src/normals.cpp
  src/keyframer.cpp src/keyframer_tracks.cpp src/placement.cpp src/posing.cpp
  src/seekable_file.cpp src/index.cpp src/ranks.cpp src/objects.cpp
  src/text.cpp src/texture.cpp src/write.cpp src/names.cpp)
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
  add_executable(test_scene tests/test_scene.cpp)
  target_link_libraries(test_scene PRIVATE lib3dsc::cxx lib3dsc_testkit)
  target_compile_options(test_scene PRIVATE ${LIB3DSC_CXX_WARNINGS} $<$<CXX_COMPILER_ID:GNU,Clang>:-pedantic>)
  add_test(NAME cxx:scene COMMAND test_scene ${PROJECT_SOURCE_DIR}/data)
  set_tests_properties(cxx:scene PROPERTIES LABELS adapter)  # scripts/test.sh runs these under valgrind
  # The public header compiles with nothing before it.
  add_library(scene_header_alone OBJECT tests/header_alone.cpp)
  target_link_libraries(scene_header_alone PRIVATE lib3dsc::cxx)
  target_compile_options(scene_header_alone PRIVATE ${LIB3DSC_CXX_WARNINGS} $<$<CXX_COMPILER_ID:GNU,Clang>:-pedantic>)
  add_executable(test_text tests/test_text.cpp)
  target_link_libraries(test_text PRIVATE lib3dsc::cxx lib3dsc_testkit)
  target_compile_options(test_text PRIVATE ${LIB3DSC_CXX_WARNINGS} $<$<CXX_COMPILER_ID:GNU,Clang>:-pedantic>)
  add_test(NAME cxx:text COMMAND test_text ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(cxx:text PROPERTIES LABELS adapter)
  add_executable(test_keyframer tests/test_keyframer.cpp)
  target_link_libraries(test_keyframer PRIVATE lib3dsc::cxx lib3dsc_testkit)
  target_compile_options(test_keyframer PRIVATE ${LIB3DSC_CXX_WARNINGS} $<$<CXX_COMPILER_ID:GNU,Clang>:-pedantic>)
  add_test(NAME cxx:keyframer COMMAND test_keyframer)
  set_tests_properties(cxx:keyframer PROPERTIES LABELS adapter)
  add_executable(test_scene_placement tests/test_scene_placement.cpp)
  target_link_libraries(test_scene_placement PRIVATE lib3dsc::cxx lib3dsc_testkit)
  target_compile_options(test_scene_placement PRIVATE ${LIB3DSC_CXX_WARNINGS} $<$<CXX_COMPILER_ID:GNU,Clang>:-pedantic>)
  add_test(NAME cxx:placement COMMAND test_scene_placement ${PROJECT_SOURCE_DIR}/data)
  set_tests_properties(cxx:placement PROPERTIES LABELS adapter)
  # The object index, rank assignment and share decoding against whole reads
  # of every data file, and the bytes the index pass reads of a gen3ds file.
  add_executable(test_index tests/test_index.cpp)
  target_link_libraries(test_index PRIVATE lib3dsc::cxx lib3dsc_testkit)
  target_compile_options(test_index PRIVATE ${LIB3DSC_CXX_WARNINGS} $<$<CXX_COMPILER_ID:GNU,Clang>:-pedantic>)
  if(LIB3DSC_BUILD_BENCH)
    add_test(NAME cxx:index COMMAND test_index ${PROJECT_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/index-test
             $<TARGET_FILE:gen3ds>)
  else()
    add_test(NAME cxx:index COMMAND test_index ${PROJECT_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/index-test)
  endif()
  set_tests_properties(cxx:index PROPERTIES LABELS adapter)
  add_executable(test_write tests/test_write.cpp)
  target_link_libraries(test_write PRIVATE lib3dsc::cxx lib3dsc_testkit)
  target_compile_options(test_write PRIVATE ${LIB3DSC_CXX_WARNINGS} $<$<CXX_COMPILER_ID:GNU,Clang>:-pedantic>)
  add_test(NAME cxx:write COMMAND test_write ${PROJECT_SOURCE_DIR}/data ${CMAKE_CURRENT_SOURCE_DIR}/tests/write_regressions)
  set_tests_properties(cxx:write PROPERTIES LABELS adapter)
  add_executable(test_write_edit tests/test_write_edit.cpp)
  target_link_libraries(test_write_edit PRIVATE lib3dsc::cxx lib3dsc_testkit)
  target_compile_options(test_write_edit PRIVATE ${LIB3DSC_CXX_WARNINGS} $<$<CXX_COMPILER_ID:GNU,Clang>:-pedantic>)
  add_test(NAME cxx:write_edit COMMAND test_write_edit ${PROJECT_SOURCE_DIR}/data)
  set_tests_properties(cxx:write_edit PROPERTIES LABELS adapter)
endif()

# lib3dsc::cxx, the C++17 scene layer the adapters share (built when one is ON).
enable_language(CXX)

add_library(lib3dsc_cxx STATIC src/scene.cpp src/keyframer.cpp src/keyframer_tracks.cpp)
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

install(FILES include/lib3dsc/scene.hpp include/lib3dsc/keyframer.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lib3dsc)

if(LIB3DSC_BUILD_TESTS AND BUILD_TESTING)
  add_executable(test_scene tests/test_scene.cpp)
  target_link_libraries(test_scene PRIVATE lib3dsc::cxx)
  target_compile_options(test_scene PRIVATE ${LIB3DSC_CXX_WARNINGS} $<$<CXX_COMPILER_ID:GNU,Clang>:-pedantic>)
  add_test(NAME cxx:scene COMMAND test_scene ${PROJECT_SOURCE_DIR}/data)
  set_tests_properties(cxx:scene PROPERTIES LABELS adapter)  # scripts/test.sh runs these under valgrind
  add_executable(test_keyframer tests/test_keyframer.cpp)
  target_link_libraries(test_keyframer PRIVATE lib3dsc::cxx)
  target_compile_options(test_keyframer PRIVATE ${LIB3DSC_CXX_WARNINGS} $<$<CXX_COMPILER_ID:GNU,Clang>:-pedantic>)
  add_test(NAME cxx:keyframer COMMAND test_keyframer)
  set_tests_properties(cxx:keyframer PROPERTIES LABELS adapter)
endif()

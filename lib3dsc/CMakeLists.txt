# The C99 core: freestanding sources, plus the optional stdio helpers.
set(LIB3DSC_CORE_SOURCES
  src/reader.c
  src/layout.c
  src/writer.c
  src/mesh.c
  src/table.c
  src/error.c
  src/pull.c
  src/summary.c
  src/info.c
  src/probe.c
  src/repair.c)
set(LIB3DSC_SOURCES ${LIB3DSC_CORE_SOURCES})
if(LIB3DSC_WITH_STDIO)
  list(APPEND LIB3DSC_SOURCES src/file_stdio.c)
endif()

add_library(lib3dsc_core ${LIB3DSC_SOURCES})
add_library(lib3dsc::core ALIAS lib3dsc_core)
set_target_properties(lib3dsc_core PROPERTIES
  OUTPUT_NAME 3dsc
  EXPORT_NAME core
  C_VISIBILITY_PRESET hidden
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(lib3dsc_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(lib3dsc_core PUBLIC c_std_99)
set_target_properties(lib3dsc_core PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
if(NOT BUILD_SHARED_LIBS)
  target_compile_definitions(lib3dsc_core PUBLIC LIB3DSC_STATIC)
endif()
# The profile's macros (config.h), for the core and everything that includes its header.
set(LIB3DSC_CONFIG_DEFINITIONS "")
if(LIB3DSC_PROFILE STREQUAL "geometry")
  list(APPEND LIB3DSC_CONFIG_DEFINITIONS LIB3DSC_PROFILE_GEOMETRY)
endif()
if(NOT LIB3DSC_NAMES)
  list(APPEND LIB3DSC_CONFIG_DEFINITIONS LIB3DSC_NO_NAMES)
endif()
target_compile_definitions(lib3dsc_core PUBLIC ${LIB3DSC_CONFIG_DEFINITIONS})
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  set(LIB3DSC_CORE_WARNINGS -pedantic -Wall -Wextra -Wconversion)
  if(LIB3DSC_WERROR)
    list(APPEND LIB3DSC_CORE_WARNINGS -Werror)
  endif()
  # the C tools (tools/3dsc) build with the same warnings
  set(LIB3DSC_CORE_WARNINGS ${LIB3DSC_CORE_WARNINGS} CACHE INTERNAL "warning flags of our C targets")
  target_compile_options(lib3dsc_core PRIVATE ${LIB3DSC_CORE_WARNINGS})
  # The core proper must not depend on a hosted C library.
  set_source_files_properties(${LIB3DSC_CORE_SOURCES} PROPERTIES COMPILE_OPTIONS -ffreestanding)
endif()

# ---- install: library, headers, CMake package, pkg-config ----
# The components (cxx, vtk, openmesh) add their own files: cmake/lib3dscInstall.cmake.
include(CMakePackageConfigHelpers)
include(${PROJECT_SOURCE_DIR}/cmake/lib3dscInstall.cmake)
install(TARGETS lib3dsc_core EXPORT lib3dscTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set(LIB3DSC_HEADERS_LEFT_OUT "")
if(NOT LIB3DSC_WITH_STDIO)
  set(LIB3DSC_HEADERS_LEFT_OUT PATTERN lib3dsc_stdio.h EXCLUDE)  # its functions are not built
endif()
install(DIRECTORY include/lib3dsc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} ${LIB3DSC_HEADERS_LEFT_OUT})
install(EXPORT lib3dscTargets NAMESPACE lib3dsc:: DESTINATION ${LIB3DSC_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/lib3dscConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/lib3dscConfig.cmake
  INSTALL_DESTINATION ${LIB3DSC_INSTALL_CMAKEDIR})
# One version for the package and all its components.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/lib3dscConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lib3dscConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/lib3dscConfigVersion.cmake
  DESTINATION ${LIB3DSC_INSTALL_CMAKEDIR})
if(BUILD_SHARED_LIBS)
  set(LIB3DSC_PC_CFLAGS_PRIVATE "")
else()
  set(LIB3DSC_PC_CFLAGS_PRIVATE "-DLIB3DSC_STATIC")
endif()
set(LIB3DSC_PC_CFLAGS "")  # the profile's macros, shared or static
foreach(def ${LIB3DSC_CONFIG_DEFINITIONS})
  string(APPEND LIB3DSC_PC_CFLAGS " -D${def}")
endforeach()
configure_file(${PROJECT_SOURCE_DIR}/cmake/lib3dsc.pc.in ${CMAKE_CURRENT_BINARY_DIR}/lib3dsc.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lib3dsc.pc DESTINATION ${LIB3DSC_INSTALL_PKGCONFIGDIR})

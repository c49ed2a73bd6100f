# The MeshLab 2020.09 IO plugin (LIB3DSC_BUILD_MESHLAB): .3ds and .prj in,
# .3ds out, for Debian 12's MeshLab.  Built against the 2020.09 headers
# (cmake/meshlab_sources.cmake) and the installed libmeshlab-common.so.
# The built plugin links GPL MeshLab: it is a GPL-3 combination (README.md).
enable_language(CXX)
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/meshlab_sources.cmake)
lib3dsc_meshlab_sources(LIB3DSC_MESHLAB_TREE)

find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets OpenGL Xml)
find_package(OpenGL REQUIRED)
find_package(GLEW REQUIRED)
find_path(LIB3DSC_EIGEN3_INCLUDE Eigen/Core PATH_SUFFIXES eigen3 REQUIRED)
find_library(LIB3DSC_MESHLAB_COMMON meshlab-common PATH_SUFFIXES meshlab
  DOC "MeshLab's libmeshlab-common.so (Debian: scripts/deps.sh meshlab)")
if(NOT LIB3DSC_MESHLAB_COMMON)
  message(FATAL_ERROR "libmeshlab-common.so not found (Debian: scripts/deps.sh meshlab)")
endif()
get_filename_component(LIB3DSC_MESHLAB_LIBDIR "${LIB3DSC_MESHLAB_COMMON}" DIRECTORY)
set(LIB3DSC_MESHLAB_PLUGIN_DIR "${LIB3DSC_MESHLAB_LIBDIR}/plugins" CACHE PATH
  "Where the meshlab install component puts the plugin: the MeshLab plugin folder")

# The plugin's file name must sort before the stock libio_3ds.so: MeshLab
# loads plugins in name order and the first to claim an extension keeps it.
set(LIB3DSC_MESHLAB_PLUGIN_NAME io_0_3dsc)

# What code built against MeshLab needs: the plugin and its test program.
add_library(lib3dsc_meshlab_sdk INTERFACE)
# MeshLab's and vcglib's headers are not ours: no warnings from them.
target_include_directories(lib3dsc_meshlab_sdk SYSTEM INTERFACE
  ${LIB3DSC_MESHLAB_TREE}/src ${LIB3DSC_MESHLAB_TREE}/vcglib ${LIB3DSC_EIGEN3_INCLUDE})
target_compile_definitions(lib3dsc_meshlab_sdk INTERFACE MESHLAB_SCALAR=float)
target_link_libraries(lib3dsc_meshlab_sdk INTERFACE ${LIB3DSC_MESHLAB_COMMON}
  Qt5::Widgets Qt5::OpenGL Qt5::Xml GLEW::GLEW OpenGL::GL)

add_library(lib3dsc_meshlab MODULE src/plugin.cpp src/import.cpp src/place.cpp src/export.cpp)
set_target_properties(lib3dsc_meshlab PROPERTIES
  OUTPUT_NAME ${LIB3DSC_MESHLAB_PLUGIN_NAME}
  AUTOMOC ON
  # Debian builds MeshLab with -std=gnu++14; the headers are fine with C++17.
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  INSTALL_RPATH "${LIB3DSC_MESHLAB_LIBDIR}"
  BUILD_RPATH "${LIB3DSC_MESHLAB_LIBDIR}")
target_link_libraries(lib3dsc_meshlab PRIVATE lib3dsc::cxx lib3dsc::core lib3dsc_meshlab_sdk)
target_compile_options(lib3dsc_meshlab PRIVATE ${LIB3DSC_CXX_WARNINGS})
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  # A missing symbol fails here, not when MeshLab loads the plugin; the
  # static core and scene layer stay inside it.
  target_link_options(lib3dsc_meshlab PRIVATE "LINKER:--no-undefined" "LINKER:--exclude-libs,ALL")
endif()

# Only `cmake --install <build> --component meshlab` installs it (a plain
# install into a prefix would not be found: MeshLab looks beside its binary).
install(TARGETS lib3dsc_meshlab LIBRARY DESTINATION "${LIB3DSC_MESHLAB_PLUGIN_DIR}"
  COMPONENT meshlab EXCLUDE_FROM_ALL)

if(LIB3DSC_BUILD_TESTS AND BUILD_TESTING)
  add_subdirectory(tests)
endif()

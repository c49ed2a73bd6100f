# The OpenMesh IO module (LIB3DSC_BUILD_OPENMESH): a BaseReader and a
# BaseWriter for .3ds that register themselves with OpenMesh's IOManager.
#
#   lib3dsc_openmesh_module  the shared module (libOpenMesh-style .so): the
#                            reader, the writer and their registration at load time; what
#                            LD_PRELOAD hands to a prebuilt OpenMesh tool
#   lib3dsc::openmesh        what programs link: the module plus a one-object
#                            static anchor that keeps it linked (see
#                            src/link_anchor.cc)
enable_language(CXX)

# Debian's OpenMeshConfig.cmake has no version file (find_package(OpenMesh 9)
# fails) and bare target names: OpenMeshCore, OpenMeshTools.
find_package(OpenMesh REQUIRED)
if(NOT TARGET OpenMeshCore)
  message(FATAL_ERROR "OpenMesh found without its OpenMeshCore target (Debian: scripts/deps.sh openmesh)")
endif()

set(LIB3DSC_OM_WARNINGS "")
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(LIB3DSC_OM_WARNINGS -Wall -Wextra -Werror)
endif()

# Sources and settings shared by the module and the static test variant.
find_package(Threads REQUIRED)
set(LIB3DSC_OM_DIR ${CMAKE_CURRENT_SOURCE_DIR})
function(lib3dsc_om_library name type)
  add_library(${name} ${type} ${LIB3DSC_OM_DIR}/src/reader.cc ${LIB3DSC_OM_DIR}/src/writer.cc
    ${LIB3DSC_OM_DIR}/src/format.cc ${LIB3DSC_OM_DIR}/src/register.cc
    ${LIB3DSC_OM_DIR}/src/halfedges.cc ${LIB3DSC_OM_DIR}/src/read_ahead.cc)
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${LIB3DSC_OM_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  # Threads: the read's parse runs on a second thread (src/read_ahead.cc)
  target_link_libraries(${name} PUBLIC OpenMeshCore PRIVATE lib3dsc::cxx lib3dsc::core Threads::Threads)
  set_target_properties(${name} PROPERTIES
    CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_compile_options(${name} PRIVATE ${LIB3DSC_OM_WARNINGS})
endfunction()

lib3dsc_om_library(lib3dsc_openmesh_module SHARED)
set_target_properties(lib3dsc_openmesh_module PROPERTIES
  OUTPUT_NAME 3dsc_openmesh
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR})
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  # The static core and scene layer stay inside the module, not exported.
  target_link_options(lib3dsc_openmesh_module PRIVATE "LINKER:--exclude-libs,ALL")
endif()

add_library(lib3dsc_openmesh STATIC src/link_anchor.cc)
add_library(lib3dsc::openmesh ALIAS lib3dsc_openmesh)
set_target_properties(lib3dsc_openmesh PROPERTIES
  OUTPUT_NAME 3dsc_openmesh_link
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(lib3dsc_openmesh PRIVATE ${LIB3DSC_OM_WARNINGS})
target_link_libraries(lib3dsc_openmesh PUBLIC lib3dsc_openmesh_module)
target_link_options(lib3dsc_openmesh INTERFACE "LINKER:--undefined=lib3dsc_openmesh_link_anchor")

# ---- install: the component openmesh (find_package(lib3dsc COMPONENTS openmesh)) ----
# lib3dsc::openmesh is the anchor and the module, as in this tree.
include(${PROJECT_SOURCE_DIR}/cmake/lib3dscInstall.cmake)
set_target_properties(lib3dsc_openmesh PROPERTIES EXPORT_NAME openmesh)
set_target_properties(lib3dsc_openmesh_module PROPERTIES EXPORT_NAME openmesh_module)
install(TARGETS lib3dsc_openmesh lib3dsc_openmesh_module EXPORT lib3dscOpenMeshTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES include/lib3dsc/openmesh.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lib3dsc)
lib3dsc_install_component(openmesh EXPORT lib3dscOpenMeshTargets)

if(LIB3DSC_BUILD_TESTS AND BUILD_TESTING)
  add_subdirectory(tests)
endif()

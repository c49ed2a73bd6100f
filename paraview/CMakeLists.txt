# The ParaView 5.11 plugin: vtk3DSReader compiled against ParaView's own VTK (9.2, libvtk*-pv5.11).
# This directory must stay a sibling of every directory that finds the system VTK 9.1: imported
# VTK:: targets of one VTK must never be visible where the other one is found.
if(CMAKE_VERSION VERSION_LESS 3.22)
  message(FATAL_ERROR "The ParaView plugin needs CMake 3.22 (ENVIRONMENT_MODIFICATION)")
endif()
enable_language(CXX)
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/DebianParaView.cmake)

set(LIB3DSC_PYTHON3_PARAVIEW_ROOT "" CACHE PATH
  "An unpacked python3-paraview .deb (empty: fetch and unpack the one matching paraview)")
if(NOT ParaView_DIR)
  set(ParaView_DIR "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-5.11")
endif()
# Normal variable, not cache: a VTK_DIR cached by the system-VTK adapter would otherwise make
# paraview-config.cmake load VTK 9.1.
set(VTK_DIR "${ParaView_DIR}/vtk")

lib3dsc_pv_predeclare_python_targets("${ParaView_DIR}")
# What a server-side reader, writer (VTKExtensionsIOCore: vtkParallelSerialWriter) and
# representation (RemotingViews) need; the full set (no COMPONENTS) requires Qt5 development files.
# Debian's paraview-config asks its VTK for the component by its old name ('vtkm'): a
# deprecation warning about their files, silenced for this call only.
if(DEFINED CMAKE_WARN_DEPRECATED)
  set(lib3dsc_warn_deprecated "${CMAKE_WARN_DEPRECATED}")
endif()
set(CMAKE_WARN_DEPRECATED OFF)
find_package(ParaView 5.11 REQUIRED
  COMPONENTS RemotingCore RemotingServerManager RemotingViews ProcessXML WrapClientServer VTKExtensionsIOCore)
if(DEFINED lib3dsc_warn_deprecated)
  set(CMAKE_WARN_DEPRECATED "${lib3dsc_warn_deprecated}")
else()
  unset(CMAKE_WARN_DEPRECATED)
endif()
if(NOT VTK_VERSION VERSION_GREATER_EQUAL 9.2)
  message(FATAL_ERROR "ParaView plugin: expected ParaView's VTK 9.2, got ${VTK_VERSION} from ${VTK_DIR}")
endif()
lib3dsc_pv_python3_paraview_root(LIB3DSC_PV_PYTHON_ROOT)
lib3dsc_pv_redirect_hierarchies("${LIB3DSC_PV_PYTHON_ROOT}")
message(STATUS "ParaView plugin: ParaView ${ParaView_VERSION}, its VTK ${VTK_VERSION} (${VTK_DIR})")

# paraview_add_plugin builds its module under the package name "lib3dsc" (the plugin's name);
# vtk_reader/ names its package lib3dscVTK so that both fit in one tree.
set(BUILD_SHARED_LIBS ON)
paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/plugin/paraview.plugin"
  PROVIDES_PLUGINS lib3dsc_pv_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
paraview_plugin_build(
  PLUGINS ${lib3dsc_pv_plugins}
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
  PLUGINS_FILE_NAME "lib3dsc.plugins.xml"
  ADD_INSTALL_RPATHS ON
  # A plugin is loaded, not compiled against; programs compile against the component vtk's
  # vtk3DSReader.h (include/lib3dsc/vtk), not a second copy for ParaView's VTK in include/.
  INSTALL_HEADERS OFF
  # The XML documentation step builds Qt help and needs Qt5 development files.
  DISABLE_XML_DOCUMENTATION ON)

if(LIB3DSC_BUILD_TESTS AND BUILD_TESTING)
  add_subdirectory(tests)
endif()

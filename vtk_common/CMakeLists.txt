# lib3dsc_vtk_common: what the VTK adapters share (sources.cmake), a static PIC
# library against Debian's VTK 9.1 that vtk_reader, vtk_importer and vtk_writer
# link into their modules.  Internal: linked in at build time only, never installed.
set(LIB3DSC_VTK_COMPONENTS CommonCore CommonDataModel)
include(${PROJECT_SOURCE_DIR}/cmake/lib3dscVTKModule.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
add_library(lib3dsc_vtk_common STATIC ${LIB3DSC_VTK_COMMON_SOURCES} ${LIB3DSC_VTK_COMMON_HEADERS})
add_library(lib3dsc::vtk_common ALIAS lib3dsc_vtk_common)
target_include_directories(lib3dsc_vtk_common PUBLIC "${LIB3DSC_VTK_COMMON_DIR}")
target_link_libraries(lib3dsc_vtk_common PUBLIC lib3dsc::cxx
  VTK::CommonCore VTK::CommonDataModel)
target_compile_options(lib3dsc_vtk_common PRIVATE ${LIB3DSC_CXX_WARNINGS})
set_target_properties(lib3dsc_vtk_common PROPERTIES POSITION_INDEPENDENT_CODE ON)

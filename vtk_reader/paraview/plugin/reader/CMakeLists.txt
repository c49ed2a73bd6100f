# The reader's own sources (vtk_reader/), compiled here against ParaView's VTK. The export shim
# vtk3DSReaderExport.h picks this module's generated header when LIB3DSC_VTK_PARAVIEW is set;
# PUBLIC so the client-server wrappers compiled from the header see it too.
set(reader_dir "${PROJECT_SOURCE_DIR}/vtk_reader")
include("${reader_dir}/sources.cmake")
vtk_module_add_module(lib3dsc::lib3dscPVReader
  SOURCES ${LIB3DSC_VTK_READER_SOURCES}
  HEADERS ${LIB3DSC_VTK_READER_CLASS}
  PRIVATE_HEADERS "${reader_dir}/vtk3DSReaderExport.h" ${LIB3DSC_VTK_READER_PARTS})
vtk_module_include(lib3dsc::lib3dscPVReader PUBLIC "$<BUILD_INTERFACE:${reader_dir}>")
vtk_module_definitions(lib3dsc::lib3dscPVReader PUBLIC LIB3DSC_VTK_PARAVIEW)
# Static, linked into the module: not part of any export set.
vtk_module_link(lib3dsc::lib3dscPVReader PRIVATE "$<BUILD_INTERFACE:lib3dsc::cxx>")
vtk_module_compile_options(lib3dsc::lib3dscPVReader PRIVATE ${LIB3DSC_CXX_WARNINGS})

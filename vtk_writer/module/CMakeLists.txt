# The module lib3dsc::VTKWriter (library lib3dscVTKWriter): the writer class from vtk_writer/
# (lib3dsc_vtk_class_module: cmake/lib3dscVTKModule.cmake).
set(writer_dir "${CMAKE_CURRENT_SOURCE_DIR}/..")
lib3dsc_vtk_class_module(lib3dsc::VTKWriter TARGET VTKWriter DIR "${writer_dir}" OUTPUT_NAME 3dscVTKWriter
  EXPORT_HEADER "${writer_dir}/vtk3DSWriterExport.h"
  SOURCES ${LIB3DSC_VTK_WRITER_SOURCES}
  CLASS ${LIB3DSC_VTK_WRITER_CLASS}
  PARTS ${LIB3DSC_VTK_WRITER_PARTS})
# The reader's array names (vtk_reader/vtk3DSArrayNames.h, header only): what
# the writer reads back from the reader's output.
vtk_module_include(lib3dsc::VTKWriter PRIVATE "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/vtk_reader>")

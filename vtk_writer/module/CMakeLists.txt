# The module lib3dsc::VTKWriter (library lib3dscVTKWriter): the writer class from vtk_writer/
# (lib3dsc_vtk_class_module: cmake/lib3dscVTKModule.cmake).
set(writer_dir "${CMAKE_CURRENT_SOURCE_DIR}/..")
lib3dsc_vtk_class_module(lib3dsc::VTKWriter TARGET VTKWriter DIR "${writer_dir}" OUTPUT_NAME 3dscVTKWriter
  EXPORT_HEADER "${writer_dir}/vtk3DSWriterExport.h"
  SOURCES ${LIB3DSC_VTK_WRITER_SOURCES}
  CLASS ${LIB3DSC_VTK_WRITER_CLASS}
  PARTS ${LIB3DSC_VTK_WRITER_PARTS})

# The module lib3dsc::VTKReader (library lib3dscVTK): the reader class from vtk_reader/
# (lib3dsc_vtk_class_module: cmake/lib3dscVTKModule.cmake).
set(reader_dir "${CMAKE_CURRENT_SOURCE_DIR}/..")
# lib3dscVTK.so rather than liblib3dscVTK.so; the Python module keeps the library name.
lib3dsc_vtk_class_module(lib3dsc::VTKReader TARGET VTKReader DIR "${reader_dir}" OUTPUT_NAME 3dscVTK
  EXPORT_HEADER "${reader_dir}/vtk3DSReaderExport.h"
  SOURCES ${LIB3DSC_VTK_READER_SOURCES}
  CLASS ${LIB3DSC_VTK_READER_CLASS}
  PARTS ${LIB3DSC_VTK_READER_PARTS})

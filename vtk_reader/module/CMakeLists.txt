# The module lib3dsc::VTKReader (library lib3dscVTK): the reader class from vtk_reader/.
set(reader_dir "${CMAKE_CURRENT_SOURCE_DIR}/..")
vtk_module_add_module(lib3dsc::VTKReader
  SOURCES ${LIB3DSC_VTK_READER_SOURCES}
  HEADERS ${LIB3DSC_VTK_READER_CLASS}
  PRIVATE_HEADERS ${LIB3DSC_VTK_READER_PARTS}
  # Installed, as vtk3DSReader.h includes it; not wrapped (no class).
  NOWRAP_HEADERS "${reader_dir}/vtk3DSReaderExport.h")
vtk_module_include(lib3dsc::VTKReader PUBLIC "$<BUILD_INTERFACE:${reader_dir}>")
# Static and not exported: linked into the module, so kept out of its export set.
vtk_module_link(lib3dsc::VTKReader PRIVATE "$<BUILD_INTERFACE:lib3dsc::cxx>")
vtk_module_compile_options(lib3dsc::VTKReader PRIVATE ${LIB3DSC_CXX_WARNINGS})
# lib3dscVTK.so rather than liblib3dscVTK.so; the Python module keeps the library name.
# Versioned with the project here: vtk_module_build(SOVERSION 0) would take 0 as "none".
set_target_properties(VTKReader PROPERTIES OUTPUT_NAME 3dscVTK
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

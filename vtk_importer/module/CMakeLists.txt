# The module lib3dsc::VTKImporter (library lib3dscVTKImporter): vtk3DSSceneImporter
# from vtk_importer/.  It builds on vtk_common (the mesh as polydata, the reader's
# array names) and the scene layer (the posed cameras and lights).
set(importer_dir "${CMAKE_CURRENT_SOURCE_DIR}/..")
vtk_module_add_module(lib3dsc::VTKImporter
  SOURCES
    "${importer_dir}/vtk3DSSceneImporter.cxx"
    "${importer_dir}/vtk3DSImportMaterials.cxx"
    "${importer_dir}/vtk3DSImportParts.cxx"
    "${importer_dir}/vtk3DSImportViews.cxx"
  HEADERS "${importer_dir}/vtk3DSSceneImporter.h"
  PRIVATE_HEADERS
    "${importer_dir}/vtk3DSImportMaterials.h"
    "${importer_dir}/vtk3DSImportParts.h"
    "${importer_dir}/vtk3DSImportViews.h")
vtk_module_include(lib3dsc::VTKImporter PUBLIC "$<BUILD_INTERFACE:${importer_dir}>")
# The scene layer and vtk_common, static, linked in, kept out of the export set
# as the reader keeps them.
vtk_module_link(lib3dsc::VTKImporter PRIVATE "$<BUILD_INTERFACE:lib3dsc::cxx>" "$<BUILD_INTERFACE:lib3dsc::vtk_common>")
vtk_module_compile_options(lib3dsc::VTKImporter PRIVATE ${LIB3DSC_CXX_WARNINGS})
set_target_properties(VTKImporter PROPERTIES OUTPUT_NAME 3dscVTKImporter
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

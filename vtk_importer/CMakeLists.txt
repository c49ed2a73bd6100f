# vtk3DSSceneImporter against Debian's VTK 9.1, as the VTK module
# lib3dsc::VTKImporter with Python wrapping (lib3dsc.vtk), installed as the
# find_package(lib3dsc) component vtkimporter; its tests render under Xvfb.
set(LIB3DSC_VTK_COMPONENTS CommonCore CommonDataModel CommonExecutionModel CommonMath
  IOImport IOImage RenderingCore RenderingOpenGL2)
include(${PROJECT_SOURCE_DIR}/cmake/lib3dscVTKModule.cmake)
vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/module/vtk.module"
  REQUEST_MODULES lib3dsc::VTKImporter
  PROVIDES_MODULES lib3dsc_importer_modules
  ENABLE_TESTS OFF)
# Installed as the component vtkimporter, wrapped for Python beside the
# reader (vtk.py, vtk_reader/python, imports both).
lib3dsc_vtk_module(MODULES ${lib3dsc_importer_modules} MODULE lib3dsc::VTKImporter
  PACKAGE lib3dscVTKImporter COMPONENT vtkimporter DEPENDS_VAR LIB3DSC_VTKIMPORTER_DEPENDS
  PYTHON_TARGET lib3dsc::VTKImporterPython)
add_library(lib3dsc::vtkimporter ALIAS VTKImporter)

if(LIB3DSC_BUILD_TESTS AND BUILD_TESTING)
  set(lib3dsc_data "${PROJECT_SOURCE_DIR}/data")
  set(work "${CMAKE_CURRENT_BINARY_DIR}/test-work")
  file(MAKE_DIRECTORY "${work}")
  set(xvfb "${PROJECT_SOURCE_DIR}/paraview/tests/with_xvfb.py")
  set(pyenv "PYTHONPATH=${CMAKE_BINARY_DIR}/${lib3dsc_python_dest}")
  # What the importer makes, without rendering: counts, properties, time.
  add_test(NAME vtk:importer
    COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/tests/test_importer.py" "${lib3dsc_data}" "${work}")
  # Rendered under a private Xvfb, checked by pixels.
  add_test(NAME vtk:importer-render
    COMMAND ${Python3_EXECUTABLE} "${xvfb}" ${Python3_EXECUTABLE}
            "${CMAKE_CURRENT_SOURCE_DIR}/tests/test_importer_render.py" "${lib3dsc_data}" "${work}")
  set_tests_properties(vtk:importer vtk:importer-render PROPERTIES ENVIRONMENT "${pyenv}")
  lib3dsc_python_tests(vtk:importer vtk:importer-render)
endif()

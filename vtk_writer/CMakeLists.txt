# vtk3DSWriter against Debian's VTK 9.1, as its own VTK module lib3dsc::VTKWriter with Python
# wrapping (lib3dsc.vtk), installed as the component vtkwriter of find_package(lib3dsc).
# The ParaView plugin compiles the same sources (sources.cmake).
set(LIB3DSC_VTK_COMPONENTS CommonCore CommonDataModel CommonExecutionModel CommonMisc IOCore)
include(${PROJECT_SOURCE_DIR}/cmake/lib3dscVTKModule.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/module/vtk.module"
  REQUEST_MODULES lib3dsc::VTKWriter
  PROVIDES_MODULES lib3dsc_writer_modules
  ENABLE_TESTS OFF)
# Installed as the component vtkwriter, wrapped for Python beside the reader (vtk.py,
# vtk_reader/python, imports both).
lib3dsc_vtk_module(MODULES ${lib3dsc_writer_modules} MODULE lib3dsc::VTKWriter
  PACKAGE lib3dscVTKWriter COMPONENT vtkwriter DEPENDS_VAR LIB3DSC_VTK_WRITER_DEPENDS
  PYTHON_TARGET lib3dsc::VTKWriterPython)
add_library(lib3dsc::vtkwriter ALIAS VTKWriter)

# ---- tests ----
if(LIB3DSC_BUILD_TESTS AND BUILD_TESTING)
  set(lib3dsc_data "${PROJECT_SOURCE_DIR}/data")
  set(lib3dsc_writer_work "${CMAKE_CURRENT_BINARY_DIR}/test-work")
  file(MAKE_DIRECTORY "${lib3dsc_writer_work}")
  add_executable(test_vtk3ds_writer tests/test_vtk3ds_writer.cxx)
  target_link_libraries(test_vtk3ds_writer PRIVATE lib3dsc_testkit lib3dsc::VTKWriter lib3dsc::VTKReader
    lib3dsc::cxx VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOCore)
  target_include_directories(test_vtk3ds_writer PRIVATE "${PROJECT_SOURCE_DIR}/lib3dsc/cxx/tests")
  target_compile_options(test_vtk3ds_writer PRIVATE ${LIB3DSC_CXX_WARNINGS})
  vtk_module_autoinit(TARGETS test_vtk3ds_writer MODULES VTK::CommonDataModel VTK::CommonExecutionModel)
  set(writer_tools "")
  if(TARGET 3dsc)
    list(APPEND writer_tools --3dsc $<TARGET_FILE:3dsc>)
  endif()
  # The peer probes are defined later, in tests/: required where they are asked for.
  if(LIB3DSC_REQUIRE_PEERS)
    list(APPEND writer_tools --lib3ds $<TARGET_FILE:probe_lib3ds> --assimp $<TARGET_FILE:probe_assimp>)
  endif()
  add_test(NAME vtk:writer
    COMMAND test_vtk3ds_writer "${lib3dsc_data}" "${lib3dsc_writer_work}" ${writer_tools})
  set_tests_properties(vtk:writer PROPERTIES LABELS adapter)
endif()

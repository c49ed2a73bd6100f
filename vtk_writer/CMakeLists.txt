# vtk3DSWriter against Debian's VTK 9.1, as its own VTK module lib3dsc::VTKWriter with Python
# wrapping (lib3dsc.vtk), installed as the component vtkwriter of find_package(lib3dsc).
# The ParaView plugin compiles the same sources (sources.cmake).
set(LIB3DSC_VTK_COMPONENTS CommonCore CommonDataModel CommonExecutionModel CommonMisc IOCore)
include(${PROJECT_SOURCE_DIR}/cmake/lib3dscVTKModule.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
# Scanned, built, installed as the component vtkwriter and wrapped for Python beside the
# reader (vtk.py, vtk_reader/python, imports all the classes).
lib3dsc_vtk_module(MODULE_FILE "${CMAKE_CURRENT_SOURCE_DIR}/module/vtk.module" MODULE lib3dsc::VTKWriter
  PACKAGE lib3dscVTKWriter COMPONENT vtkwriter DEPENDS_VAR LIB3DSC_VTK_WRITER_DEPENDS
  PYTHON_TARGET lib3dsc::VTKWriterPython)
add_library(lib3dsc::vtkwriter ALIAS VTKWriter)

# ---- tests ----
if(LIB3DSC_BUILD_TESTS AND BUILD_TESTING)
  add_executable(test_vtk3ds_writer tests/test_vtk3ds_writer.cxx)
  target_link_libraries(test_vtk3ds_writer PRIVATE lib3dsc_test_support lib3dsc::VTKWriter lib3dsc::VTKReader
    lib3dsc::cxx VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOCore)
  target_compile_options(test_vtk3ds_writer PRIVATE ${LIB3DSC_CXX_WARNINGS})
  vtk_module_autoinit(TARGETS test_vtk3ds_writer MODULES VTK::CommonDataModel VTK::CommonExecutionModel)
  set(writer_tools "")
  if(TARGET 3dsc)
    list(APPEND writer_tools --3dsc $<TARGET_FILE:3dsc>)
  endif()
  # The peer probes are defined later, in tests/ (cmake/lib3dscTests.cmake found the peers).
  if(LIB3DSC_HAVE_PEERS)
    list(APPEND writer_tools --lib3ds $<TARGET_FILE:probe_lib3ds> --assimp $<TARGET_FILE:probe_assimp>)
  endif()
  # Its written files stay in test-work/ for a look.
  file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/test-work")
  add_test(NAME vtk:writer
    COMMAND test_vtk3ds_writer "${PROJECT_SOURCE_DIR}/data" "${CMAKE_CURRENT_BINARY_DIR}/test-work" ${writer_tools})
  set_tests_properties(vtk:writer PROPERTIES LABELS adapter)
endif()

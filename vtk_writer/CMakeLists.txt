# vtk3DSWriter against Debian's VTK 9.1, as its own VTK module lib3dsc::VTKWriter with Python
# wrapping (lib3dsc.vtk), installed as the component vtkwriter of find_package(lib3dsc).
# The ParaView plugin compiles the same sources (sources.cmake).
# The system VTK 9.1 and its Python pinned, C++17 (cmake/lib3dscVTKModule.cmake).
include(${PROJECT_SOURCE_DIR}/cmake/lib3dscVTKModule.cmake)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMisc IOCore WrappingPythonCore)
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)

include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)

# A package name of its own (vtk_module_build takes each once per tree): lib3dscVTKWriter.
lib3dsc_vtk_build_package(lib3dsc::VTKWriter MODULE_FILE "${CMAKE_CURRENT_SOURCE_DIR}/module/vtk.module"
  PACKAGE lib3dscVTKWriter DEPENDS_VAR LIB3DSC_VTK_WRITER_DEPENDS)
add_library(lib3dsc::vtkwriter ALIAS VTKWriter)
lib3dsc_install_component(vtkwriter)

# Python: the module lib3dsc.lib3dscVTKWriter beside the reader's lib3dscVTK; lib3dsc/vtk.py
# (vtk_reader/python) imports both classes.
lib3dsc_vtk_wrap_python(lib3dsc::VTKWriter TARGET lib3dsc::VTKWriterPython)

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

# The programs `3dsc convert` runs (tools/3dsc/convert_exec.c), beside 3dsc in bin/:
# 3dsc-gltf on the glTF exporter (built with the scene layer), 3dsc-obj on the
# OBJ importer (LIB3DSC_BUILD_OBJ), 3dsc-convert on the VTK reader and VTK's own
# writers (built with LIB3DSC_BUILD_VTK).
enable_language(CXX)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")

if(TARGET lib3dsc_gltf)
  add_executable(3dsc-gltf 3dsc_gltf.cpp)
  target_link_libraries(3dsc-gltf PRIVATE lib3dsc::gltf)
  target_compile_options(3dsc-gltf PRIVATE ${LIB3DSC_CXX_WARNINGS} $<$<CXX_COMPILER_ID:GNU,Clang>:-pedantic>)
  install(TARGETS 3dsc-gltf RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

if(TARGET lib3dsc_obj)
  add_executable(3dsc-obj 3dsc_obj.cpp)
  target_link_libraries(3dsc-obj PRIVATE lib3dsc::obj)
  target_compile_options(3dsc-obj PRIVATE ${LIB3DSC_CXX_WARNINGS} $<$<CXX_COMPILER_ID:GNU,Clang>:-pedantic>)
  install(TARGETS 3dsc-obj RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

if(LIB3DSC_BUILD_VTK)
  set(LIB3DSC_VTK_COMPONENTS CommonCore CommonDataModel CommonExecutionModel
    IOXML IOParallelXML IOLegacy IOPLY IOGeometry FiltersCore)
  include(${PROJECT_SOURCE_DIR}/cmake/lib3dscVTKModule.cmake)
  add_executable(3dsc-convert 3dsc_convert.cxx)
  target_link_libraries(3dsc-convert PRIVATE lib3dsc::VTKReader
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersCore
    VTK::IOXML VTK::IOParallelXML VTK::IOLegacy VTK::IOPLY VTK::IOGeometry)
  target_compile_options(3dsc-convert PRIVATE ${LIB3DSC_CXX_WARNINGS})
  vtk_module_autoinit(TARGETS 3dsc-convert MODULES VTK::CommonDataModel VTK::IOXML VTK::IOParallelXML)
  set_target_properties(3dsc-convert PROPERTIES
    INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
  install(TARGETS 3dsc-convert RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

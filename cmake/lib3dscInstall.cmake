# Install layout shared by the core and the components (included by each
# CMakeLists.txt that installs): lib3dscConfig.cmake in LIB3DSC_INSTALL_CMAKEDIR
# loads the core's targets, and for each component find_package asks for,
# the lib3dsc-<name>.cmake that the component installed beside it.
set(LIB3DSC_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/lib3dsc")
set(LIB3DSC_INSTALL_PKGCONFIGDIR "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
# Where the install tests (tests/install, vtk:install) install this build.
set(LIB3DSC_INSTALL_TEST_PREFIX "${PROJECT_BINARY_DIR}/install-test/prefix")
# .pc files find the prefix from their own place, so the installed tree can move.
file(RELATIVE_PATH LIB3DSC_PC_UP "/p/${LIB3DSC_INSTALL_PKGCONFIGDIR}" /p)

# lib3dsc_install_component(<name> [EXPORT <export set>]): installs the export
# set as lib3dsc-<name>-targets.cmake (namespace lib3dsc::) and
# cmake/lib3dsc-<name>.cmake.in, configured with the caller's variables, as
# lib3dsc-<name>.cmake.
function(lib3dsc_install_component name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "EXPORT" "")
  if(arg_EXPORT)
    install(EXPORT ${arg_EXPORT} NAMESPACE lib3dsc::
      DESTINATION ${LIB3DSC_INSTALL_CMAKEDIR} FILE lib3dsc-${name}-targets.cmake)
  endif()
  configure_file(${PROJECT_SOURCE_DIR}/cmake/lib3dsc-${name}.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/lib3dsc-${name}.cmake @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lib3dsc-${name}.cmake DESTINATION ${LIB3DSC_INSTALL_CMAKEDIR})
endfunction()

# lib3dsc_vtk_module(MODULES <scanned modules> MODULE <name> PACKAGE <package>
#                    COMPONENT <component> DEPENDS_VAR <variable> PYTHON_TARGET <target>)
# Builds a lib3dsc VTK module (vtk_reader/, vtk_importer/) against the system
# VTK 9.1, one layout for both: installed as the find_package(lib3dsc)
# component <component> (<package>-targets.cmake and the module's properties
# beside lib3dscConfig.cmake, headers in include/lib3dsc/vtk), with
# <DEPENDS_VAR> set to the VTK modules it needs (without "VTK::") for
# cmake/lib3dsc-<component>.cmake.in; and wrapped for Python in the package
# lib3dsc, in lib3dsc_python_dest.  The package name must differ from the
# ParaView plugin's module build in the same tree (vtk_module_build takes a
# package name once).
include(${CMAKE_CURRENT_LIST_DIR}/lib3dscInstall.cmake)

function(lib3dsc_vtk_module)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "MODULE;PACKAGE;COMPONENT;DEPENDS_VAR;PYTHON_TARGET" "MODULES")
  vtk_module_build(
    MODULES ${arg_MODULES}
    PACKAGE ${arg_PACKAGE}
    INSTALL_HEADERS ON
    INSTALL_EXPORT ${arg_PACKAGE}
    HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/lib3dsc/vtk"
    CMAKE_DESTINATION "${LIB3DSC_INSTALL_CMAKEDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}")
  # The VTK modules the installed config finds: those of the module's
  # vtk.module (as vtk_module_scan recorded them).
  set(depends "")
  foreach(kind depends private_depends)
    get_property(deps GLOBAL PROPERTY _vtk_module_${arg_MODULE}_${kind})
    list(TRANSFORM deps REPLACE "^VTK::" "")
    list(APPEND depends ${deps})
  endforeach()
  list(JOIN depends " " ${arg_DEPENDS_VAR})
  lib3dsc_install_component(${arg_COMPONENT})

  vtk_module_python_default_destination(python_dest)
  set(lib3dsc_python_dest "${python_dest}" CACHE INTERNAL "")
  vtk_module_wrap_python(
    MODULES ${arg_MODULES}
    TARGET ${arg_PYTHON_TARGET}
    PYTHON_PACKAGE "lib3dsc"
    MODULE_DESTINATION "${python_dest}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    CMAKE_DESTINATION "${LIB3DSC_INSTALL_CMAKEDIR}"
    INSTALL_HEADERS OFF
    BUILD_STATIC OFF)
endfunction()

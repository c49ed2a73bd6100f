# lib3dsc_vtk_module(MODULES <scanned modules> | MODULE_FILE <vtk.module to scan>
#                    MODULE <name> PACKAGE <package>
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
#
# Included at the top of those directories, it also sets them up alike: C++17,
# Debian's VTK 9.1 and /usr/bin/python3, then finds the VTK components
# LIB3DSC_VTK_COMPONENTS names (the directory's own) with the Python wrapping's.
include(${CMAKE_CURRENT_LIST_DIR}/lib3dscInstall.cmake)
enable_language(CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Pinned, as a normal variable: ParaView's VTK 9.2 would also satisfy "9.1".
set(VTK_DIR "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/vtk-9.1")
# python3-vtk9 is built for Debian's interpreter, not whatever python3 is first on PATH.
set(Python3_EXECUTABLE /usr/bin/python3)
find_package(VTK 9.1 REQUIRED COMPONENTS ${LIB3DSC_VTK_COMPONENTS} WrappingPythonCore)
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
set(_vtk_out "${CMAKE_CURRENT_BINARY_DIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${_vtk_out}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${_vtk_out}/${CMAKE_INSTALL_LIBDIR}")
set(BUILD_SHARED_LIBS ON)

function(lib3dsc_vtk_module)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "MODULE;MODULE_FILE;PACKAGE;COMPONENT;DEPENDS_VAR;PYTHON_TARGET" "MODULES")
  if(arg_MODULE_FILE)
    vtk_module_scan(
      MODULE_FILES "${arg_MODULE_FILE}"
      REQUEST_MODULES ${arg_MODULE}
      PROVIDES_MODULES arg_MODULES
      ENABLE_TESTS OFF)
  endif()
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

# lib3dsc_vtk_class_module(<module> TARGET <target> DIR <dir> OUTPUT_NAME <name>
#   EXPORT_HEADER <header> SOURCES ... CLASS ... PARTS ...): in a module/CMakeLists.txt, the
# module of one class (vtk_reader/, vtk_writer/): the class headers CLASS (wrapped, installed)
# with its private PARTS; EXPORT_HEADER installed, not wrapped (no class); DIR on the include
# path; the scene layer and vtk_common linked in (static, so kept out of the export set); the library named
# lib<OUTPUT_NAME>.so and versioned with the project here (vtk_module_build(SOVERSION 0) would
# take 0 as "none").
function(lib3dsc_vtk_class_module module)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "TARGET;DIR;OUTPUT_NAME;EXPORT_HEADER" "SOURCES;CLASS;PARTS")
  vtk_module_add_module(${module}
    SOURCES ${arg_SOURCES}
    HEADERS ${arg_CLASS}
    PRIVATE_HEADERS ${arg_PARTS}
    NOWRAP_HEADERS "${arg_EXPORT_HEADER}")
  vtk_module_include(${module} PUBLIC "$<BUILD_INTERFACE:${arg_DIR}>")
  vtk_module_link(${module} PRIVATE "$<BUILD_INTERFACE:lib3dsc::cxx>" "$<BUILD_INTERFACE:lib3dsc::vtk_common>")
  vtk_module_compile_options(${module} PRIVATE ${LIB3DSC_CXX_WARNINGS})
  set_target_properties(${arg_TARGET} PROPERTIES OUTPUT_NAME ${arg_OUTPUT_NAME}
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
endfunction()

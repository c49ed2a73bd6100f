# The system-VTK modules of vtk_reader/ and vtk_writer/ (each a class plus its private parts,
# built on the scene layer), made and packaged the same way.  Included (so in the including
# directory's scope, before its find_package(VTK)) it also pins the system VTK 9.1 and the
# Python it is built for, sets C++17, makes that directory's libraries shared, in <its binary
# dir>/lib, and brings the install layout.
enable_language(CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Pinned, as a normal variable: ParaView's VTK 9.2 would also satisfy "9.1".
set(VTK_DIR "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/vtk-9.1")
# python3-vtk9 is built for Debian's interpreter, not whatever python3 is first on PATH.
set(Python3_EXECUTABLE /usr/bin/python3)
include(${CMAKE_CURRENT_LIST_DIR}/lib3dscInstall.cmake)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(BUILD_SHARED_LIBS ON)

# lib3dsc_vtk_class_module(<module> TARGET <target> DIR <dir> OUTPUT_NAME <name>
#   EXPORT_HEADER <header> SOURCES ... CLASS ... PARTS ...): the module of the class headers
# CLASS (wrapped, installed) with the private PARTS; EXPORT_HEADER installed, not wrapped;
# DIR on the include path; lib3dsc::cxx linked in (static, out of the export set); the library
# named lib<OUTPUT_NAME>.so and versioned with the project (vtk_module_build(SOVERSION 0)
# would take 0 as "none").
function(lib3dsc_vtk_class_module module)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "TARGET;DIR;OUTPUT_NAME;EXPORT_HEADER" "SOURCES;CLASS;PARTS")
  vtk_module_add_module(${module}
    SOURCES ${arg_SOURCES}
    HEADERS ${arg_CLASS}
    PRIVATE_HEADERS ${arg_PARTS}
    NOWRAP_HEADERS "${arg_EXPORT_HEADER}")
  vtk_module_include(${module} PUBLIC "$<BUILD_INTERFACE:${arg_DIR}>")
  vtk_module_link(${module} PRIVATE "$<BUILD_INTERFACE:lib3dsc::cxx>")
  vtk_module_compile_options(${module} PRIVATE ${LIB3DSC_CXX_WARNINGS})
  set_target_properties(${arg_TARGET} PROPERTIES OUTPUT_NAME ${arg_OUTPUT_NAME}
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
endfunction()

# lib3dsc_vtk_build_package(<module> MODULE_FILE <vtk.module> PACKAGE <package> DEPENDS_VAR <var>):
# scans and builds the module as the CMake package
# <package> (headers in include/lib3dsc/vtk, files beside
# lib3dscConfig.cmake), and sets <var> in the caller to the VTK modules it depends on, without
# the "VTK::" prefix, space-separated (for the component's find_dependency).
function(lib3dsc_vtk_build_package module)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "MODULE_FILE;PACKAGE;DEPENDS_VAR" "")
  vtk_module_scan(
    MODULE_FILES "${arg_MODULE_FILE}"
    REQUEST_MODULES ${module}
    PROVIDES_MODULES provided
    ENABLE_TESTS OFF)
  vtk_module_build(
    MODULES ${module}
    PACKAGE ${arg_PACKAGE}
    INSTALL_HEADERS ON
    INSTALL_EXPORT ${arg_PACKAGE}
    HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/lib3dsc/vtk"
    CMAKE_DESTINATION "${LIB3DSC_INSTALL_CMAKEDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}")
  set(depends "")
  foreach(kind depends private_depends)
    get_property(deps GLOBAL PROPERTY _vtk_module_${module}_${kind})
    list(TRANSFORM deps REPLACE "^VTK::" "")
    list(APPEND depends ${deps})
  endforeach()
  list(JOIN depends " " depends)
  set(${arg_DEPENDS_VAR} "${depends}" PARENT_SCOPE)
endfunction()

# lib3dsc_vtk_wrap_python(<module> TARGET <target>): the module's Python wrapping in the package
# lib3dsc (lib3dsc.<library name>), in lib3dsc_python_dest (VTK's default, set on first use).
function(lib3dsc_vtk_wrap_python module)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "TARGET" "")
  if(NOT lib3dsc_python_dest)
    vtk_module_python_default_destination(dest)
    set(lib3dsc_python_dest "${dest}" CACHE INTERNAL "")
  endif()
  vtk_module_wrap_python(
    MODULES ${module}
    TARGET ${arg_TARGET}
    PYTHON_PACKAGE "lib3dsc"
    MODULE_DESTINATION "${lib3dsc_python_dest}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    CMAKE_DESTINATION "${LIB3DSC_INSTALL_CMAKEDIR}"
    INSTALL_HEADERS OFF
    BUILD_STATIC OFF)
endfunction()

# lib3dsc::obj, Wavefront OBJ/MTL import into a lib3dsc::Scene, read by
# Debian's tinyobjloader (libtinyobjloader-dev); the 3dsc-obj tool
# (tools/convert) that `3dsc convert IN.obj OUT.3ds` runs is built on it.
enable_language(CXX)
find_package(tinyobjloader QUIET)
if(NOT tinyobjloader_FOUND)
  message(FATAL_ERROR "LIB3DSC_BUILD_OBJ needs tinyobjloader (Debian: libtinyobjloader-dev, "
                      "scripts/deps.sh import); or configure with -DLIB3DSC_BUILD_OBJ=OFF")
endif()

# By job: the OBJ/MTL mapping into the scene, the texture files' copies.
add_library(lib3dsc_obj STATIC src/obj_import.cpp)
add_library(lib3dsc::obj ALIAS lib3dsc_obj)
target_include_directories(lib3dsc_obj PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(lib3dsc_obj PUBLIC lib3dsc::cxx PRIVATE tinyobjloader::tinyobjloader)
set_target_properties(lib3dsc_obj PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(lib3dsc_obj PRIVATE ${LIB3DSC_CXX_WARNINGS} $<$<CXX_COMPILER_ID:GNU,Clang>:-pedantic>)

if(LIB3DSC_BUILD_TESTS AND BUILD_TESTING)
  add_subdirectory(tests)
endif()

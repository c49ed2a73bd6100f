# lib3dsc::gltf, glTF 2.0 export from the scene layer (no VTK) and import (tinygltf), which the
# 3dsc-gltf tool (tools/convert) that `3dsc convert IN OUT.gltf|.glb` runs is
# built on; built with the scene layer.
enable_language(CXX)

# By job: the JSON document, the buffer and accessors, meshes, materials and
# textures, poses of the driven nodes, cameras and lights, animation sampling, the scene graph,
# the .gltf/.glb containers, and the mapping decisions.  Import (read by
# tinygltf): the glTF's own motion, cameras and lights, the animation.
# The import reads glTF with Debian's tinygltf (scripts/deps.sh, group import).
find_package(TinyGLTF REQUIRED)
# Global: the static library's users elsewhere (tools/convert) link it too.
set_target_properties(TinyGLTF::TinyGLTF PROPERTIES IMPORTED_GLOBAL TRUE)
add_library(lib3dsc_gltf STATIC src/json.cpp src/document.cpp src/geometry.cpp src/materials.cpp
  src/pose.cpp src/views.cpp src/animation.cpp src/exporter.cpp src/container.cpp src/mapping.cpp
  src/import_motion.cpp src/import_views.cpp src/import_animation.cpp
  # the import (glTF -> Scene): the driver, accessors, materials and images, meshes, the node tree
  src/import_gltf.cpp src/import_accessors.cpp src/import_materials.cpp src/import_meshes.cpp src/import_tree.cpp)
add_library(lib3dsc::gltf ALIAS lib3dsc_gltf)
target_include_directories(lib3dsc_gltf PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(lib3dsc_gltf PUBLIC lib3dsc::cxx PRIVATE TinyGLTF::TinyGLTF)
set_target_properties(lib3dsc_gltf PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(lib3dsc_gltf PRIVATE ${LIB3DSC_CXX_WARNINGS} $<$<CXX_COMPILER_ID:GNU,Clang>:-pedantic>)

if(LIB3DSC_BUILD_TESTS AND BUILD_TESTING)
  add_subdirectory(tests)
endif()

// SPDX-License-Identifier: BSD-3-Clause
//
// lib3dsc OBJ import (C++17, target lib3dsc::obj): a Wavefront .obj with its
// .mtl files, read by tinyobjloader, made a lib3dsc::Scene that write_scene
// (write.hpp) writes as .3ds.  obj/README.md documents every mapping decision
// (objects and groups, smoothing groups, materials, the up axis).
//
//     lib3dsc::Scene scene;
//     lib3dsc::obj::ImportOptions opt;
//     opt.texture_dir = "out";                       // where the texture files go
//     lib3dsc::obj::ImportResult r = lib3dsc::obj::import_obj("x.obj", scene, opt);
//     if (!r) std::cerr << r.message << "\n";
//     lib3dsc::write_path("out/x.3ds", scene);
//
// This header is a public API, versioned with the project: it is extended,
// not broken.
#ifndef LIB3DSC_OBJ_IMPORT_HPP
#define LIB3DSC_OBJ_IMPORT_HPP

#include <string>
#include <utility>
#include <vector>

#include "lib3dsc/import.hpp"
#include "lib3dsc/scene.hpp"

namespace lib3dsc {
namespace obj {

struct ImportOptions {
    // The OBJ's up axis.  Y (the default, what Blender's OBJ exporter and
    // most others write): (x, y, z) -> (x, -z, y), turned to 3DS's Z up.
    // Z: the coordinates kept as they are.
    enum class Up { y, z };
    Up up = Up::y;
    // Where the texture files are copied, under unique 8.3 names that the
    // maps name.  "": none copied (the maps still get those names).
    std::string texture_dir;
};

using ImportResult = lib3dsc::ImportResult;   // import.hpp; renames: OBJ name -> 3DS name

// Read path (and the .mtl files it names) into scene, which is reset first.
// An OBJ that cannot be read is an error with tinyobjloader's message and
// leaves the scene empty; a missing .mtl or texture file is a warning (the
// materials stay untextured, or faces without a material).
ImportResult import_obj(const std::string &path, Scene &scene, const ImportOptions &opt = {});

}  // namespace obj
}  // namespace lib3dsc

#endif

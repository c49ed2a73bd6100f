// SPDX-License-Identifier: BSD-3-Clause
//
// lib3dsc glTF import (C++17, target lib3dsc::gltf): a glTF 2.0 file (.gltf
// with external or data-URI buffers and images, or .glb), read by tinygltf,
// made a lib3dsc::Scene that write_scene (write.hpp) writes as .3ds.
// gltf/README.md documents every mapping decision.
//
//     lib3dsc::Scene scene;
//     lib3dsc::gltf::ImportOptions opt;
//     opt.texture_dir = "out";                       // where the images go
//     lib3dsc::gltf::ImportResult r = lib3dsc::gltf::import_gltf("x.glb", scene, opt);
//     if (!r) std::cerr << r.message << "\n";
//     lib3dsc::write_path("out/x.3ds", scene);
//
// This header is a public, installed API, versioned with the project: it is
// extended, not broken.
#ifndef LIB3DSC_GLTF_IMPORT_HPP
#define LIB3DSC_GLTF_IMPORT_HPP

#include <string>
#include <utility>
#include <vector>

#include "lib3dsc/gltf.hpp"
#include "lib3dsc/import.hpp"
#include "lib3dsc/scene.hpp"

namespace lib3dsc {
namespace gltf {

struct ImportOptions {
    // Which animation becomes the keyframer: "" the first, a decimal index,
    // or an animation's name.
    std::string animation;
    double fps = 30.0;               // keyframer frames per second of glTF time
    std::string texture_dir;         // where images are written ("" : none written)
};

using ImportResult = lib3dsc::ImportResult;   // import.hpp; renames: glTF name -> 3DS name

// Read path into scene (which should be empty).  An input this importer
// cannot take (not glTF 2.0, a required extension it lacks, Draco or meshopt
// compressed meshes) is an error naming the reason, never a partial scene.
ImportResult import_gltf(const std::string &path, Scene &scene, const ImportOptions &opt = {});

// ---- the mapping decisions of the import (gltf/README.md, "Import") ----

// A map's U/V scale, offset and rotation (degrees) from KHR_texture_transform:
// the inverse of texture_transform (gltf.hpp), V flip included, so
// texture_transform(map_of_texture_transform(t)) == t.  Only those five
// MapInfo fields are set.
MapInfo map_of_texture_transform(const TextureTransform &t);

// glTF's Y up to 3DS's Z up, (x, y, z) -> (x, -z, y): +90 degrees about X,
// applied to the scene's root nodes (the inverse of gltf.hpp's yup_rotation).
constexpr double zup_rotation[4] = {0.70710678118654752, 0, 0, 0.70710678118654752};   // x y z w

}  // namespace gltf
}  // namespace lib3dsc

#endif

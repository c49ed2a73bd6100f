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

struct ImportResult {
    bool ok = false;
    std::string message;                                   // why not ok
    std::vector<std::string> warnings;                     // what was changed or left out
    std::vector<std::pair<std::string, std::string>> renames;  // glTF name -> 3DS name
    explicit operator bool() const { return ok; }
};

// Read path into scene (which should be empty).  An input this importer
// cannot take (not glTF 2.0, a required extension it lacks, Draco or meshopt
// compressed meshes) is an error naming the reason, never a partial scene.
ImportResult import_gltf(const std::string &path, Scene &scene, const ImportOptions &opt = {});

}  // namespace gltf
}  // namespace lib3dsc

#endif

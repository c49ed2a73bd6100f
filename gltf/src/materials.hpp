// SPDX-License-Identifier: BSD-3-Clause
// Materials (metallic-roughness from the 3DS colours) and their texture1
// maps as images by file name, with KHR_texture_transform.
#ifndef LIB3DSC_GLTF_MATERIALS_HPP
#define LIB3DSC_GLTF_MATERIALS_HPP

#include <string>

#include "document.hpp"
#include "lib3dsc/scene.hpp"
#include "lib3dsc/texture.hpp"

namespace lib3dsc {
namespace gltf {

// One glTF material per Scene::materials entry, same order.  Images are
// found through finder; out_dir is the folder their uris are relative to.
void add_materials(Document &doc, const Scene &scene, TextureFinder &finder, const std::string &out_dir);

// A relative file path as a URI reference: RFC 3986's unreserved bytes and
// '/' kept, every other byte %XX (so spaces and UTF-8 names stay valid).
std::string path_uri(const std::string &path);

}  // namespace gltf
}  // namespace lib3dsc

#endif

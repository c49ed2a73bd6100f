// SPDX-License-Identifier: BSD-3-Clause
// Meshes: one glTF mesh per stored 3DS mesh (instances share it), one
// primitive per material, smoothing-group normals, V-flipped UVs.
#ifndef LIB3DSC_GLTF_GEOMETRY_HPP
#define LIB3DSC_GLTF_GEOMETRY_HPP

#include "document.hpp"
#include "lib3dsc/scene.hpp"

namespace lib3dsc {
namespace gltf {

// The glTF mesh index of each scene mesh, or -1 for a mesh without faces
// (glTF meshes need a primitive).  Materials keep the scene's indices.
std::vector<int> add_meshes(Document &doc, const Scene &scene);

}  // namespace gltf
}  // namespace lib3dsc

#endif
